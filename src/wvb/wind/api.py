"""The wind of a scenario: the field a run would use, and `wind.nc` (CONTRACT.md) from it.

This is the one place where the wind package reads the whole scenario: the deck's length (from
`wvb.solve.extent.bridge_length`, no modal analysis), its height (`wind.height` or the bridge's)
and the record's duration (`wind.duration` or what the run needs).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from wvb.scenario import Scenario, provenance
from wvb.scenario.wind import DeckCoefficients
from wvb.wind.deck import (
    TABLE3_EMPTY,
    TABLE3_LOADED,
    TABLE3_WIDTH,
    DeckAerodynamics,
    DeckCoefficientSet,
)
from wvb.wind.field import WindField, build_wind_field

DECK_HEIGHT = {"hongyancun": 65.242, "rigid": 10.0, "simple-beam": 10.0}
"""[m] The deck's height above ground or water by bridge model ([P]: 65.242 m above the river)."""


def wind_height(scenario: Scenario) -> float:
    """[m] `wind.height`, or the deck's height of the bridge model."""
    if scenario.wind.height is not None:
        return scenario.wind.height
    return DECK_HEIGHT.get(scenario.bridge.model, 10.0)


def wind_duration(scenario: Scenario) -> float:
    """[s] `wind.duration`, or the duration of the run the scenario describes."""
    if scenario.wind.duration is not None:
        return scenario.wind.duration
    from wvb.solve.extent import run_extent

    return run_extent(scenario).duration


SPIN_UP = 400.0
"""[s] How long before t = 0 the bridge's modes are integrated under the deck's wind (the spin-up,
docs/solver.md): Hongyancun's slowest mode (0.27 Hz, zeta 0.67 %) keeps e^-4.6 = 1 % of its
start transient at t = 0, and under its Rayleigh damping any mode at most e^-3.3 = 3.8 % (the
mass part bounds the decay rates by alpha / 2). A fixed time, so that `wvb wind` knows the record
a run uses without a modal analysis; a run warns when one of its modes keeps more than 5 %."""


def spin_up_time(scenario: Scenario) -> float:
    """[s] The bridge's spin-up before t = 0: `SPIN_UP` when the deck takes wind loads (a mean
    wind and deck coefficients, `deck_aerodynamics`), else 0 (a deck without wind load rests in
    its static state: no transient to spin away)."""
    if scenario.wind.mean_speed == 0.0 or deck_aerodynamics(scenario) is None:
        return 0.0
    return SPIN_UP


def scenario_wind_field(scenario: Scenario) -> WindField:
    """The wind field of a scenario, exactly as a run uses it: from -`spin_up_time` (the deck's
    spin-up) to the run's duration."""
    from wvb.solve.extent import bridge_length

    return build_wind_field(
        scenario.wind,
        scenario.seed,
        bridge_length(scenario),
        wind_height(scenario),
        wind_duration(scenario),
        spin_up_time(scenario),
    )


def wind_field_dataset(scenario: Scenario) -> xr.Dataset:
    """The content of `wind.nc`: u and w (time, station), the targets as attributes."""
    return field_dataset(scenario_wind_field(scenario), scenario)


def field_dataset(field: WindField, scenario: Scenario) -> xr.Dataset:
    """A WindField of the scenario as the Dataset of `wind.nc` (CONTRACT.md)."""
    model = field.model
    attrs: dict[str, object] = {
        "mean_speed": field.mean_speed,
        "height": model.height,
        "u_star": model.u_star,
        "roughness_length": model.roughness_length,
        "spectrum_u": model.spectrum_u,
        "spectrum_w": model.spectrum_w,
        "coherence": "davenport: exp(-lambda n D / U)",
        "coherence_decay": model.coherence_decay,
        "method": "spectral representation, double-indexed frequencies, closed-form Cholesky "
        "factor (Cao et al. 2000), FFT; u and w independent",
        **provenance(scenario),
        "spin_up": max(0.0, -float(field.time[0])),  # [s] the record before t = 0
    }
    for comp in ("u", "w"):
        scale = model.length_scale_u if comp == "u" else model.length_scale_w
        if scale is not None:
            attrs[f"length_scale_{comp}"] = scale
        attrs[f"turbulence_intensity_{comp}_target"] = model.intensity(comp)
        attrs[f"turbulence_intensity_{comp}_target_band"] = band_intensity(field, comp)
        attrs[f"turbulence_intensity_{comp}_simulated"] = simulated_intensity(field, comp)
    if field.grid is not None:
        attrs["frequency_step"] = field.grid.step
        attrs["cutoff_frequency"] = field.grid.cutoff
        attrs["period"] = field.grid.period
    time = xr.Variable("time", field.time, {"units": "s", "long_name": "time"})
    station = xr.Variable("station", field.station_x, {"units": "m", "long_name": "station x"})
    coords = {"time": time, "station_x": station}
    dims = ("time", "station")
    data = {
        "u": (dims, field.u, {"units": "m/s", "long_name": "along-wind fluctuation (+y)"}),
        "w": (dims, field.w, {"units": "m/s", "long_name": "vertical fluctuation (+z)"}),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def simulated_intensity(field: WindField, component: str) -> float:
    """[-] sqrt(mean over stations of the sample variance) / U of the simulated record."""
    if field.mean_speed == 0.0:
        return 0.0
    values = field.u if component == "u" else field.w
    return float(np.sqrt(values.var(axis=0).mean()) / field.mean_speed)


def band_intensity(field: WindField, component: str) -> float:
    """[-] The target intensity of the simulated band: sqrt(sum of S dn over the SRM grid) / U."""
    if field.grid is None:
        return 0.0
    grid = field.grid
    density = np.where(grid.active, field.model.spectrum(component, grid.frequency), 0.0)
    # each point sums one row m of the double-indexed grid per l; the mean over m is the variance
    variance = density.sum(axis=1).mean() * grid.step
    return float(np.sqrt(variance) / field.mean_speed)


def deck_aerodynamics(scenario: Scenario) -> DeckAerodynamics | None:
    """The deck's aerodynamic data of a scenario; None where the deck takes no wind load.

    `wind.deck_coefficients` (with `deck_width`) when given, `deck_coefficients_loaded` defaulting
    to them; else [P]'s Table 3 with B = 31 m for Hongyancun; other bridges (the rigid track, the
    simple beam, external models without coefficients) take no deck wind load.
    """
    wind = scenario.wind
    if wind.deck_coefficients is not None:
        empty = _coefficient_set(wind.deck_coefficients)
        given = wind.deck_coefficients_loaded
        loaded = empty if given is None else _coefficient_set(given)
        label = "wind.deck_coefficients"
        width = float(wind.deck_width)
    elif scenario.bridge.model == "hongyancun":
        empty, loaded, width = TABLE3_EMPTY, TABLE3_LOADED, TABLE3_WIDTH
        label = "[P] Table 3, B = 31 m (slopes per rad assumed)"
    else:
        return None
    return DeckAerodynamics(width, empty, loaded, wind.air_density, wind.aerodynamic_damping, label)


def _coefficient_set(section: DeckCoefficients) -> DeckCoefficientSet:
    return DeckCoefficientSet(**section.model_dump())
