"""`track.nc` and `wvb.track_irregularity`: the irregularity a run of the scenario would use."""

from __future__ import annotations

import numpy as np
import xarray as xr

from wvb.scenario import Scenario, provenance
from wvb.solve.extent import run_extent
from wvb.track.irregularity import TrackIrregularity, build_irregularity
from wvb.track.spectra import COMPONENTS, spectrum

LONG_NAMES = {
    "vertical": "vertical profile irregularity (positive up)",
    "alignment": "alignment irregularity (positive toward +y)",
    "cross_level": "cross-level: height of the left (+y) rail above the right one",
    "gauge": "gauge irregularity (positive when the track widens)",
}


def scenario_irregularity(scenario: Scenario) -> TrackIrregularity:
    """The irregularity over the run's extent (or `track.length` from the run's start)."""
    extent = run_extent(scenario)
    return build_irregularity(scenario.track, scenario.seed, extent.x_start, extent.x_end)


def sampled_band(scenario: Scenario) -> tuple[float, float]:
    """[m] The wavelengths actually sampled: the window, cut to where the spectrum is defined."""
    track = scenario.track
    lo, hi = 2 * np.pi / track.max_wavelength, 2 * np.pi / track.min_wavelength
    if track.spectrum not in ("none", "file"):
        lo, hi = spectrum(track.spectrum).band(lo, hi)
    return 2 * np.pi / hi, 2 * np.pi / lo


def irregularity_dataset(irr: TrackIrregularity, scenario: Scenario) -> xr.Dataset:
    """The content of `track.nc` for a sampled irregularity of the scenario."""
    track = scenario.track
    coords = {"x": ("x", irr.x, {"units": "m", "long_name": "position along x (bridge coords)"})}
    data = {
        c: ("x", np.array(irr.component(c)), {"units": "m", "long_name": LONG_NAMES[c]})
        for c in COMPONENTS
    }
    shortest, longest = sampled_band(scenario)
    attrs = {
        "spectrum": track.spectrum,
        "source": irr.source,
        **provenance(scenario),
        "min_wavelength": track.min_wavelength,
        "max_wavelength": track.max_wavelength,
        "sampled_min_wavelength": shortest,
        "sampled_max_wavelength": longest,
        "spacing": irr.dx,
        "unverified_components": ", ".join(irr.unverified_components),
        "missing_components": ", ".join(irr.missing_components),
        "psd_convention": "one-sided in the spatial angular frequency Omega, m^2/(rad/m)",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def track_dataset(scenario: Scenario) -> xr.Dataset:
    """The content of `track.nc`: the four components along x, over the run's extent.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario.

    Returns
    -------
    xarray.Dataset
        `vertical(x)`, `alignment(x)`, `cross_level(x)`, `gauge(x)` [m] with coordinate `x` [m];
        the attribute `unverified_components` names the components the spectrum has no verified
        form for (zero), `missing_components` those a file has no column for (zero).
    """
    return irregularity_dataset(scenario_irregularity(scenario), scenario)
