"""A modal basis read from a file that any FE program can write (docs/bridge.md, "Modal files").

Two forms. NetCDF (`.nc`): `frequency(mode)` and `shape(mode, station, component)` with the
coordinate `station_x` and components among lateral, vertical, torsion; optional
`damping_ratio(mode)`, `slope(mode, station, slope_component)` (lateral, vertical),
`energy_share(mode, share)`, `mass_per_length(station)` and `mass_moment(station)`. `wvb modes`
writes exactly this. CSV: `NAME.csv` with the column `station_x` and, per mode k = 1, 2, ...,
`lateral_k`, `vertical_k`, `torsion_k` (optionally `lateral_slope_k`, `vertical_slope_k`, and the
columns `mass_per_length`, `mass_moment`), beside `NAME.modes.csv` with the columns `mode`,
`frequency` and optionally `damping_ratio`. Shapes are mass-normalised displacements of the deck's
reference axis (m; torsion rad about that axis), x from the first station. Without slopes, the
slopes of a not-a-knot cubic spline through the shapes are used.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.interpolate as si
from numpy.typing import NDArray

from wvb.bridge.basis import COMPONENTS, SHARES
from wvb.bridge.energy import energy_shares
from wvb.errors import ScenarioError

Array = NDArray[np.float64]
KEY = "bridge.path"


@dataclass(frozen=True, slots=True)
class ModalFile:
    """What a modal file holds, checked and in wvb's layout."""

    frequency: Array  # (n_mode,) Hz
    damping_ratio: Array | None  # (n_mode,) -
    station_x: Array  # (n_station,) m, from 0
    node_shape: Array  # (n_mode, n_station, 6)
    energy_share: Array  # (n_mode, 4), NaN when the file gives neither shares nor masses
    deck_height: float | None
    deck_mass: Array | None = None  # (n_station, 2) kg/m, kg m^2/m, where the file gives them


def _fail(path: Path, reason: str) -> ScenarioError:
    return ScenarioError(f"{KEY}: {path.name} {reason}")


def read_modal_file(path: Path) -> ModalFile:
    """Read and check a modal file (.nc or .csv); a file that cannot be used is a ScenarioError."""
    if path.suffix.lower() == ".csv":
        raw = _read_csv(path)
    else:
        raw = _read_netcdf(path)
    return _assemble(path, **raw)


def _read_netcdf(path: Path) -> dict:
    import xarray as xr

    try:
        ds = xr.load_dataset(path)
    except Exception as exc:  # any reader failure: the file cannot be used
        raise _fail(path, f"cannot be read as NetCDF ({type(exc).__name__}: {exc})") from None
    return _from_dataset(path, ds)


def modal_file_from_dataset(ds, path: Path) -> ModalFile:
    """Check and convert a Dataset laid out as a modal NetCDF file (`path` names it in errors)."""
    return _assemble(path, **_from_dataset(path, ds))


def _from_dataset(path: Path, ds) -> dict:
    """The arrays of a modal NetCDF Dataset, by name; a layout that cannot be used is an error."""
    try:
        return _arrays(path, ds)
    except (KeyError, ValueError, TypeError) as exc:  # dims or labels other than the layout's
        raise _fail(path, f"does not have the layout of a modal file ({type(exc).__name__}: "
                    f"{exc})") from None  # fmt: skip


def _arrays(path: Path, ds) -> dict:
    for name in ("frequency", "shape", "station_x"):
        if name not in ds.variables:
            raise _fail(path, f"lacks '{name}'")
    shape = ds["shape"].transpose("mode", "station", "component")
    comps = [str(c) for c in shape["component"].values]
    unknown = [c for c in comps if c not in COMPONENTS]
    if unknown:
        raise _fail(path, f"has shape components {unknown} that are none of {list(COMPONENTS)}")
    if len(set(comps)) < len(comps):
        raise _fail(path, f"names a shape component twice ({comps})")
    values = {c: shape.sel(component=c).values for c in comps}
    slopes = {}
    if "slope" in ds:
        sl = ds["slope"].transpose("mode", "station", "slope_component")
        slopes = {str(c): sl.sel(slope_component=c).values for c in sl["slope_component"].values}
    share = None
    if "energy_share" in ds:
        share = ds["energy_share"].transpose("mode", "share").sel(share=list(SHARES)).values
    return dict(
        frequency=ds["frequency"].values,
        damping=ds["damping_ratio"].values if "damping_ratio" in ds else None,
        station_x=ds["station_x"].values,
        values=values,
        slopes=slopes,
        share=share,
        mass=_optional(ds, "mass_per_length"),
        moment=_optional(ds, "mass_moment"),
        deck_height=ds.attrs.get("deck_height"),
    )


def _optional(ds, name: str) -> Array | None:
    return ds[name].values if name in ds else None


def _read_table(path: Path) -> dict[str, Array]:
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    except OSError as exc:
        raise _fail(path, f"cannot be read ({exc})") from None
    if len(rows) < 2:
        raise _fail(path, "has no data rows")
    header = [h.strip() for h in rows[0]]
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:]], dtype=np.float64)
    except ValueError as exc:
        raise _fail(path, f"has a value that is not a number ({exc})") from None
    if data.shape[1] != len(header):
        raise _fail(path, "has rows whose length differs from its header")
    return {h: data[:, i] for i, h in enumerate(header)}


def _read_csv(path: Path) -> dict:
    table = _read_table(path)
    companion = path.with_name(path.stem + ".modes.csv")
    if not companion.is_file():
        raise _fail(path, f"needs its companion file {companion.name} (mode, frequency)")
    modes = _read_table(companion)
    if "frequency" not in modes:
        raise _fail(companion, "lacks 'frequency'")
    if "station_x" not in table:
        raise _fail(path, "lacks 'station_x'")
    n_mode = modes["frequency"].size
    values, slopes = {}, {}
    for comp in COMPONENTS:
        cols = [table.get(f"{comp}_{k}") for k in range(1, n_mode + 1)]
        if any(c is not None for c in cols):
            if any(c is None for c in cols):
                raise _fail(path, f"lacks '{comp}_k' for some mode k of {companion.name}")
            values[comp] = np.stack(cols)
    for comp in ("lateral", "vertical"):
        cols = [table.get(f"{comp}_slope_{k}") for k in range(1, n_mode + 1)]
        if all(c is not None for c in cols):
            slopes[comp] = np.stack(cols)
    return dict(
        frequency=modes["frequency"],
        damping=modes.get("damping_ratio"),
        station_x=table["station_x"],
        values=values,
        slopes=slopes,
        share=None,
        mass=table.get("mass_per_length"),
        moment=table.get("mass_moment"),
        deck_height=None,
    )


def _assemble(path: Path, frequency, damping, station_x, values, slopes, share, mass, moment,
              deck_height) -> ModalFile:  # fmt: skip
    try:
        frequency = np.asarray(frequency, dtype=np.float64).ravel()
        x = np.asarray(station_x, dtype=np.float64).ravel()
        values = {name: np.asarray(v, dtype=np.float64) for name, v in values.items()}
        slopes = {name: np.asarray(v, dtype=np.float64) for name, v in slopes.items()}
        damping, share, mass, moment = (
            None if a is None else np.asarray(a, dtype=np.float64)
            for a in (damping, share, mass, moment)
        )
    except (TypeError, ValueError) as exc:
        raise _fail(path, f"has values that are not numbers ({exc})") from None
    if frequency.size == 0:
        raise _fail(path, "has no modes")
    unknown = sorted(set(slopes) - {"lateral", "vertical"})
    if unknown:
        raise _fail(path, f"has slope components {unknown} that are none of lateral, vertical")
    if not values:
        raise _fail(path, "lacks 'shape' components (lateral, vertical or torsion)")
    if not np.all(np.isfinite(x)):
        raise _fail(path, "has stations that are not finite")
    if x.size < 2 or np.any(np.diff(x) <= 0):
        raise _fail(path, "has stations that do not rise along x")
    if not np.all(np.isfinite(frequency)) or np.any(frequency <= 0):
        raise _fail(path, "has a frequency that is not positive and finite")
    if np.any(np.diff(frequency) < 0):
        raise _fail(path, "has frequencies that do not rise")
    if damping is not None:
        d = np.asarray(damping, dtype=np.float64).ravel()
        if d.shape != frequency.shape or not np.all(np.isfinite(d)) or np.any((d < 0) | (d >= 1)):
            raise _fail(path, "has damping ratios that are not finite and in [0, 1), one per mode")
    x = x - x[0]
    shape = np.zeros((frequency.size, x.size, 6))
    for name, arr in list(values.items()) + list(slopes.items()):
        if np.shape(arr) != shape.shape[:2]:
            raise _fail(path, f"has {name} shapes of {np.shape(arr)}, not (mode, station) "
                        f"= {shape.shape[:2]}")  # fmt: skip
    for comp, dof in (("lateral", 1), ("vertical", 2), ("torsion", 3)):
        if comp in values:
            shape[:, :, dof] = values[comp]
    if not np.all(np.isfinite(shape)):
        raise _fail(path, "has shapes that are not finite")
    for comp, value_dof, slope_dof, sign in (("lateral", 1, 5, 1.0), ("vertical", 2, 4, -1.0)):
        if comp in slopes:
            shape[:, :, slope_dof] = sign * np.asarray(slopes[comp])
        else:
            spline = si.CubicSpline(x, shape[:, :, value_dof], axis=1)
            shape[:, :, slope_dof] = sign * spline(x, 1)
    if not np.all(np.isfinite(shape)):
        raise _fail(path, "has slopes that are not finite")
    _check_distinct_modes(path, frequency, shape)
    masses = None
    if mass is not None and moment is not None:
        mass, moment = np.ravel(mass).astype(float), np.ravel(moment).astype(float)
        if mass.size != x.size or moment.size != x.size:
            raise _fail(path, "has masses that are not given at every station")
        masses = np.column_stack([mass, moment])
        if not np.all(np.isfinite(masses)) or np.any(masses < 0):
            raise _fail(path, "has masses that are not finite and >= 0 at every station")
        _check_mass_normalised(path, x, shape, masses)
    if share is not None:
        share = np.asarray(share, dtype=np.float64)
        if share.shape != (frequency.size, len(SHARES)) or not np.all(
            (share >= 0.0) & (share <= 1.0 + 1e-9)
        ):
            raise _fail(path, f"has energy shares that are not in [0, 1], {len(SHARES)} a mode")
    return ModalFile(
        frequency=frequency,
        damping_ratio=None if damping is None else np.asarray(damping, dtype=np.float64),
        station_x=x,
        node_shape=shape,
        energy_share=_shares(x, shape, share, mass, moment),
        deck_height=_deck_height(path, deck_height),
        deck_mass=masses,
    )


def _deck_height(path: Path, value) -> float | None:
    """[m] The file's `deck_height` attribute, if it has one; a positive finite number."""
    if value is None:
        return None
    try:
        height = float(np.asarray(value).item())
    except (TypeError, ValueError):
        height = float("nan")
    if not np.isfinite(height) or height <= 0:
        raise _fail(path, f"has a deck_height attribute ({value!r}) that is not a positive number")
    return height


def _check_distinct_modes(path: Path, frequency: Array, shape: Array) -> None:
    """An input error for a mode without a shape on the deck (zero at every station) or one
    given twice (the same frequency and a parallel shape): either leaves the modal mass matrix
    singular."""
    flat = shape[:, :, 1:4].reshape(shape.shape[0], -1)
    peak = np.abs(flat).max(axis=1)
    zero = np.flatnonzero(peak == 0.0)
    if zero.size:
        raise _fail(path, f"mode {zero[0] + 1}: its shape is zero at every station")
    flat = flat / peak[:, None]
    norm = np.linalg.norm(flat, axis=1)
    for k in np.flatnonzero(np.isclose(frequency[1:], frequency[:-1], rtol=1e-9, atol=0.0)):
        cosine = abs(flat[k] @ flat[k + 1]) / (norm[k] * norm[k + 1])
        if cosine > 1.0 - 1e-9:
            raise _fail(path, f"modes {k + 1} and {k + 2} are the same mode (equal frequency "
                        "and shape)")  # fmt: skip


def tributary_lengths(x: Array) -> Array:
    """[m] Each station's share of the deck, half the distance to each neighbour (trapezoid
    lumping), shape (n_station,)."""
    return np.diff(np.concatenate([[x[0]], (x[1:] + x[:-1]) / 2.0, [x[-1]]]))


NORMALISATION_TOLERANCE = 0.05
"""[-] A mode's generalized mass over the deck may exceed 1 by this much: the stations' trapezoid
lumping against the FE program's own mass matrix."""


def deck_modal_mass(x: Array, shape: Array, masses: Array) -> Array:
    """[-] Each mode's generalized mass over the deck, sum of (m (u^2 + v^2 + w^2) + I rx^2) times
    each station's tributary length (trapezoid lumping), shape (n_mode,).

    For mass-normalised shapes (phi^T M phi = 1) it is the deck's share of the modal mass: 1 for
    a bridge that is all deck, less where towers, piers and cables carry part of it.

    Parameters
    ----------
    x : ndarray, shape (n_station,)
        [m] Stations.
    shape : ndarray, shape (n_mode, n_station, 6)
        Nodal DOFs ux, uy, uz, rx, ry, rz.
    masses : ndarray, shape (n_station, 2)
        [kg/m, kg m^2/m] Mass and polar mass moment per unit length.
    """
    tributary = tributary_lengths(x)
    translation = (shape[:, :, :3] ** 2).sum(axis=2) * masses[None, :, 0]
    rotation = shape[:, :, 3] ** 2 * masses[None, :, 1]
    return ((translation + rotation) * tributary[None, :]).sum(axis=1)


def _check_mass_normalised(path: Path, x: Array, shape: Array, masses: Array) -> None:
    """An input error naming the first mode whose shape gives the deck more than the whole modal
    mass: its shapes are not mass-normalised (unit peak, say)."""
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is a mass above 1
        modal = deck_modal_mass(x, shape, masses)
    over = np.flatnonzero(~(modal <= 1.0 + NORMALISATION_TOLERANCE))
    if over.size:
        k = int(over[0])
        raise _fail(
            path,
            f"mode {k + 1}: its shape gives the deck a generalized mass of {modal[k]:.4g} "
            f"(from the file's mass_per_length and mass_moment), more than the 1 of a "
            f"mass-normalised mode (phi^T M phi = 1): normalise the shapes to unit modal mass",
        )


def _shares(x: Array, shape: Array, share, mass, moment) -> Array:
    """Energy shares from the file, or from its station masses (trapezoid lumping), else NaN."""
    if share is not None:
        return np.asarray(share, dtype=np.float64)
    if mass is None or moment is None:
        return np.full((shape.shape[0], len(SHARES)), np.nan)
    tributary = tributary_lengths(x)
    lumped = np.stack([mass, mass, mass, moment], axis=1) * tributary[:, None]
    return energy_shares(lumped, shape)
