"""The run's figures (PNG, units on the axes): deck, car bodies, wheel forces, spectra, mode shapes.

Figures are built on `matplotlib.figure.Figure` (the Agg canvas, no pyplot state), so they can be
drawn from any thread or worker. Long histories are thinned to a min/max envelope per pixel column
before they are drawn, which keeps every peak and the drawing time short.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from matplotlib.figure import Figure
from numpy.typing import NDArray
from scipy import signal

from wvb.assess import evaluate as ev
from wvb.assess.indices import derailment_factor, offload_factor
from wvb.assess.summary import (
    NO_BODY,
    NO_LATERAL,
    SPERLING_WINDOW,
    axle_trains,
    on_bridge,
    scenario_data,
    trains_on_bridge,
)
from wvb.files import atomic_write

MAX_POINTS = 3000  # points per line after thinning (about two per pixel column)
# fixed margins: constrained layout would cost about as much as drawing the figure again
MARGINS = {"left": 0.1, "right": 0.98, "bottom": 0.09, "top": 0.92, "hspace": 0.12}
BRIDGE_SHADE = {"color": "0.9", "zorder": 0}


def thin(x: NDArray[np.float64], y: NDArray[np.float64], n_max: int = MAX_POINTS):
    """A min/max envelope of y(x) in n_max/2 buckets (x, y unchanged when already short).

    Parameters
    ----------
    x, y : ndarray, shape (n,)
        Abscissa (rising) and values.
    n_max : int
        [-] Points to keep at most.
    """
    n = x.size
    if n <= n_max:
        return x, y
    buckets = n_max // 2
    edges = np.linspace(0, n, buckets + 1).astype(int)
    lo = np.minimum.reduceat(y, edges[:-1])
    hi = np.maximum.reduceat(y, edges[:-1])
    xs = x[edges[:-1]]
    return np.repeat(xs, 2), np.column_stack([lo, hi]).ravel()


def _limit(summary: dict[str, Any] | None, criterion: str) -> float | None:
    for check in (summary or {}).get("checks", []):
        if check["criterion"] == criterion:
            return float(check["limit"])
    return None


def _train_interval(ds: xr.Dataset) -> tuple[float, float] | None:
    x = ds["wheelset_x"].transpose("time", "wheelset").values
    on = trains_on_bridge(x, axle_trains(ds), float(ds.attrs["bridge_length"]))
    t = ds["time"].values[on]
    return (float(t[0]), float(t[-1])) if t.size else None


def midspan_monitor(ds: xr.Dataset) -> int:
    """Index of the monitor point nearest the middle of the bridge."""
    x = ds["monitor_x"].values
    return int(np.argmin(np.abs(x - 0.5 * float(ds.attrs["bridge_length"]))))


def deck_figure(ds: xr.Dataset, variable: str) -> Figure:
    """Mid-span deck displacement (`deck_disp`) or acceleration (`deck_accel`) against time."""
    i = midspan_monitor(ds)
    x_m = float(ds["monitor_x"].values[i])
    accel = variable == "deck_accel"
    units = {"lateral": "m", "vertical": "m", "torsion": "rad"}
    if accel:
        units = {"lateral": "m/s²", "vertical": "m/s²", "torsion": "rad/s²"}
    fig = Figure(figsize=(9, 6.5))
    fig.subplots_adjust(**MARGINS)
    axes = fig.subplots(3, 1, sharex=True)
    t = ds["time"].values
    interval = _train_interval(ds)
    for ax, component in zip(axes, ("vertical", "lateral", "torsion"), strict=True):
        if component == "torsion":
            name = "deck_torsion_accel" if accel else "deck_torsion"
            y = ds[name].isel(monitor=i).values
        else:
            y = ds[variable].isel(monitor=i).sel(component=component).values
        ax.plot(*thin(t, y), lw=0.8)
        if interval:
            ax.axvspan(*interval, **BRIDGE_SHADE)
        ax.set_ylabel(f"{component} [{units[component]}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    what = "acceleration" if accel else "displacement"
    fig.suptitle(f"Deck {what} at x = {x_m:g} m (shaded: the train on the bridge)")
    return fig


def body_figure(ds: xr.Dataset, summary: dict[str, Any] | None = None) -> Figure:
    """Car-body vertical and lateral accelerations against time, one line per car."""
    fig = Figure(figsize=(9, 5.5))
    fig.subplots_adjust(**MARGINS)
    axes = fig.subplots(2, 1, sharex=True)
    t = ds["time"].values
    interval = _train_interval(ds)
    limits = {"vertical": _limit(summary, "body_vertical_accel")}
    limits["lateral"] = _limit(summary, "body_lateral_accel")
    for ax, component in zip(axes, ("vertical", "lateral"), strict=True):
        for v in range(ds.sizes["vehicle"]):
            y = ds["body_accel"].isel(vehicle=v).sel(body_component=component).values
            ax.plot(*thin(t, y), lw=0.7, label=f"car {v + 1}")
        if limits[component] is not None:
            for sign in (1, -1):
                ax.axhline(sign * limits[component], color="C3", ls="--", lw=1)
        if interval:
            ax.axvspan(*interval, **BRIDGE_SHADE)
        ax.set_ylabel(f"{component} [m/s²]")
        ax.grid(alpha=0.3)
    if ds.sizes["vehicle"] <= 8:
        axes[0].legend(fontsize=7, ncols=4)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Car-body accelerations (dashed: limit; shaded: the train on the bridge)")
    return fig


def _car_indices(ds: xr.Dataset, v: int, fs: float) -> tuple[NDArray, NDArray]:
    """Per instant, the largest filtered Q/P and dP/P over the car's wheels."""
    ws = np.flatnonzero(ds["wheelset_vehicle"].values == v + 1)  # cars numbered from 1
    P = ds["wheel_vertical_force"].transpose("time", "wheelset", "side").values[:, ws]
    Q = ds["wheel_lateral_force"].transpose("time", "wheelset", "side").values[:, ws]
    forces = ev.filter_forces(P, Q, fs, ev.FORCE_CUTOFF)
    n_t = P.shape[0]
    qp = np.fmax.reduce(derailment_factor(forces.P, forces.Q).reshape(n_t, -1), axis=1)
    dp = offload_factor(forces.P).reshape(n_t, -1).max(axis=1)
    return qp, dp


def wheel_force_figure(ds: xr.Dataset, summary: dict[str, Any] | None = None) -> Figure:
    """Filtered Q/P and dP/P (largest over each car's wheels) against the car's position."""
    fig = Figure(figsize=(9, 5.5))
    fig.subplots_adjust(**MARGINS)
    axes = fig.subplots(2, 1, sharex=True)
    t = ds["time"].values
    fs = 1.0 / float(np.median(np.diff(t)))
    length = float(ds.attrs["bridge_length"])
    kinds = [str(k) for k in ds["vehicle_kind"].values]
    for v, kind in enumerate(kinds):
        if kind in NO_LATERAL:
            continue
        qp, dp = _car_indices(ds, v, fs)
        x = ds["vehicle_x"].isel(vehicle=v).values
        axes[0].plot(*thin(x, np.nan_to_num(qp, nan=0.0)), lw=0.7, label=f"car {v + 1}")
        axes[1].plot(*thin(x, dp), lw=0.7, label=f"car {v + 1}")
    for ax, criterion, label in (
        (axes[0], "derailment_factor", "Q/P [-]"),
        (axes[1], "offload_factor", "dP/P [-]"),
    ):
        limit = _limit(summary, criterion)
        if limit is not None:
            ax.axhline(limit, color="C3", ls="--", lw=1)
        ax.axvspan(0.0, length, **BRIDGE_SHADE)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    if all(kind in NO_LATERAL for kind in kinds):
        axes[0].text(0.5, 0.5, "not modelled for this vehicle kind", transform=axes[0].transAxes)
    elif axes[0].lines:
        n = len(axes[0].get_legend_handles_labels()[0])
        axes[0].legend(fontsize=7, ncols=min(n, 6), loc="upper left")
    axes[-1].set_xlabel("position of the car's centre along the bridge [m]")
    fig.suptitle("Wheel forces after the 20 Hz zero-phase low-pass (shaded: the bridge)")
    return fig


def spectrum_figure(ds: xr.Dataset) -> Figure:
    """Welch PSD of each car's body accelerations over its time on the bridge (5 s segments)."""
    fig = Figure(figsize=(9, 4.5))
    fig.subplots_adjust(**{**MARGINS, "bottom": 0.12, "top": 0.86, "wspace": 0.28})
    axes = fig.subplots(1, 2)
    t = ds["time"].values
    fs = 1.0 / float(np.median(np.diff(t)))
    length = float(ds.attrs["bridge_length"])
    for v in range(ds.sizes["vehicle"]):
        ws = np.flatnonzero(ds["wheelset_vehicle"].values == v + 1)  # cars numbered from 1
        x = ds["wheelset_x"].transpose("time", "wheelset").values[:, ws]
        on = on_bridge(x, length) if ws.size else np.ones(t.size, dtype=bool)
        for ax, component in zip(axes, ("vertical", "lateral"), strict=True):
            a = ds["body_accel"].isel(vehicle=v).sel(body_component=component).values[on]
            if a.size < 16 or not np.any(a):
                continue
            f, G = signal.welch(a, fs=fs, nperseg=min(a.size, int(SPERLING_WINDOW * fs)))
            ax.plot(f[1:], G[1:], lw=0.8, label=f"car {v + 1}")
    for ax, component in zip(axes, ("vertical", "lateral"), strict=True):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(0.2, min(50.0, fs / 2))
        ax.set_xlabel("frequency [Hz]")
        ax.set_title(component)
        ax.set_ylabel("PSD [(m/s²)²/Hz]")
        ax.grid(alpha=0.3)
        if not ax.lines:
            ax.text(0.5, 0.5, "no motion", transform=ax.transAxes, ha="center")
        else:  # eight decades below the peak: below lies only rounding
            peak = max(float(np.max(line.get_ydata())) for line in ax.lines)
            ax.set_ylim(bottom=peak * 1e-8)
    fig.suptitle("Car-body acceleration spectrum on the bridge")
    return fig


def mode_figure(modes: xr.Dataset, n_modes: int = 6) -> Figure:
    """The first mode shapes along the deck (mass-normalised), from a modes Dataset."""
    n = min(n_modes, modes.sizes["mode"])
    fig = Figure(figsize=(9, 1.9 * n + 0.6))
    fig.subplots_adjust(**{**MARGINS, "top": 0.96, "bottom": 0.06, "hspace": 0.45})
    axes = np.atleast_1d(fig.subplots(n, 1, sharex=True))
    x = modes["station_x"].values
    for i, ax in enumerate(axes):
        for component in ("lateral", "vertical"):
            shape = modes["shape"].isel(mode=i).sel(component=component).values
            ax.plot(x, shape, lw=1, label=component)
        twist = ax.twinx()  # torsion in rad: its own axis, or it is a flat line beside metres
        torsion = modes["shape"].isel(mode=i).sel(component="torsion").values
        twist.plot(x, torsion, lw=1, color="C2", ls="--", label="torsion (right axis)")
        twist.set_ylabel("torsion [rad/√kg]", fontsize=8, color="C2")
        twist.tick_params(axis="y", labelsize=7, colors="C2")
        kind = str(modes["mode_type"].values[i]) if "mode_type" in modes else ""
        f = float(modes["frequency"].values[i])
        ax.set_title(f"mode {i + 1}: {f:.3f} Hz {kind}", fontsize=9)
        ax.set_ylabel("shape [m/√kg]", fontsize=8)
        ax.grid(alpha=0.3)
        if i == 0:
            lines = ax.get_lines() + twist.get_lines()
            ax.legend(lines, [line.get_label() for line in lines], fontsize=7, ncols=3)
    axes[-1].set_xlabel("x along the deck [m]")
    return fig


ENVELOPE_PANELS = (
    ("envelope_disp", "vertical", "vertical [mm]", 1e3),
    ("envelope_disp", "lateral", "lateral [mm]", 1e3),
    ("envelope_torsion", None, "torsion [mrad]", 1e3),
    ("envelope_accel", "vertical", "vertical [m/s$^2$]", 1.0),
    ("envelope_accel", "lateral", "lateral [m/s$^2$]", 1.0),
)


def envelope_figure(ds: xr.Dataset) -> Figure:
    """The deck's envelope along x: the largest displacement and acceleration at every spine
    node and monitor point while the train is on the bridge; the monitor points marked."""
    fig = Figure(figsize=(9, 7.5))
    fig.subplots_adjust(**{**MARGINS, "hspace": 0.15})
    axes = fig.subplots(len(ENVELOPE_PANELS), 1, sharex=True)
    x = ds["deck_x"].values
    monitors = ds["monitor_x"].values
    for ax, (name, component, label, scale) in zip(axes, ENVELOPE_PANELS, strict=True):
        pick = {} if component is None else {"component": component}
        y = ds[name].sel(pick).values * scale
        ax.plot(x, y, lw=1.0, color="C0")
        ax.plot(monitors, np.interp(monitors, x, y), "o", ms=3, color="C1")
        i = int(np.argmax(y))
        ax.plot(x[i], y[i], "v", color="C3", ms=6)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_title("largest |value| (line; monitor points o; the maximum v); first three: "
                      "displacement, last two: acceleration", fontsize=9)  # fmt: skip
    axes[-1].set_xlabel("position along the deck [m]")
    fig.suptitle("The deck's envelope while the train is on the bridge")
    return fig


def bridge_figure(ds: xr.Dataset, modes: xr.Dataset) -> Figure:
    """A schematic of the bridge as the run models it: plan (track lines, the train's, the
    monitor points, the wind) and elevation (the deck spine at its height, the monitor points)."""
    scenario = scenario_data(ds)
    length = float(ds.attrs["bridge_length"])
    monitors = ds["monitor_x"].values
    fig = Figure(figsize=(9, 5.2))
    fig.subplots_adjust(**{**MARGINS, "hspace": 0.45, "top": 0.86})
    plan, elevation = fig.subplots(2, 1, sharex=True)
    has_lines = "track_line" in modes and "track_offset" in modes
    names = [str(n) for n in np.atleast_1d(modes["track_line"].values)] if has_lines else []
    offsets = np.atleast_1d(modes["track_offset"].values) if has_lines else np.zeros(0)
    trains = scenario.get("trains") or [scenario.get("train", {})]
    used = {t.get("track", "windward") for t in trains}
    if names == ["axis"]:
        used = {"axis"}
    for k, name in enumerate(names):
        e = float(offsets[k])
        train = name in used
        whose = ", the train" if len(trains) == 1 else ", a train"
        label = f"track {name} (e = {e:+.2f} m)" + (whose if train else "")
        plan.plot([0.0, length], [e, e], lw=2.5 if train else 1.2,
                  color="C3" if train else "0.5", label=label)  # fmt: skip
    plan.plot([0.0, length], [0.0, 0.0], color="k", lw=0.8, ls="--", label="deck spine")
    plan.plot(monitors, np.zeros_like(monitors), "o", color="C1", ms=5, label="monitor points")
    span = max([3.0, *(abs(float(e)) for e in offsets)])
    plan.annotate("", (0.01 * length, 1.8 * span), (0.01 * length, -1.8 * span),
                  arrowprops={"arrowstyle": "->", "color": "C0"})  # fmt: skip
    plan.text(0.02 * length, -1.8 * span, "wind (+y)", color="C0", fontsize=8)
    plan.set_ylim(-2.2 * span, 2.2 * span)
    plan.set_ylabel("y [m]")
    plan.set_title("plan", fontsize=9)
    plan.legend(fontsize=7, loc="lower right", ncols=2)
    plan.grid(alpha=0.3)
    height = float(modes.attrs.get("deck_height", 0.0))
    elevation.plot([0.0, length], [height, height], color="k", lw=2, label="deck spine")
    elevation.plot(monitors, np.full_like(monitors, height), "o", color="C1", ms=5)
    for x in monitors:
        elevation.annotate(f"{x:g} m", (x, height), textcoords="offset points", xytext=(0, 6),
                           ha="center", fontsize=7)  # fmt: skip
    elevation.axhline(0.0, color="C0", lw=0.8)
    elevation.set_ylim(-0.15 * max(height, 10.0), 1.4 * max(height, 10.0))
    elevation.set_ylabel("z above ground or water [m]")
    elevation.set_xlabel("x along the bridge [m]")
    elevation.set_title(f"elevation ({scenario.get('bridge', {}).get('model', '')}; deck height "
                        f"{height:g} m)", fontsize=9)  # fmt: skip
    elevation.grid(alpha=0.3)
    fig.suptitle("The bridge as modelled")
    return fig


def figure_builders(
    ds: xr.Dataset, summary: dict[str, Any] | None = None, modes: xr.Dataset | None = None
) -> dict[str, Callable[[], Figure]]:
    """Every figure of a run by file stem, as a function that draws it (deck figures only for a
    flexible bridge)."""
    kinds = {str(k) for k in ds["vehicle_kind"].values}
    out: dict[str, Callable[[], Figure]] = {}
    rigid = scenario_data(ds).get("bridge", {}).get("model") == "rigid"
    if not rigid and ds.sizes.get("monitor", 0):
        out["deck_displacement"] = lambda: deck_figure(ds, "deck_disp")
        out["deck_acceleration"] = lambda: deck_figure(ds, "deck_accel")
    if not rigid and "envelope_disp" in ds:
        out["deck_envelope"] = lambda: envelope_figure(ds)
    if kinds - set(NO_BODY):
        out["body_acceleration"] = lambda: body_figure(ds, summary)
        out["body_spectrum"] = lambda: spectrum_figure(ds)
    out["wheel_forces"] = lambda: wheel_force_figure(ds, summary)
    if modes is not None and modes.sizes.get("mode", 0):
        out["bridge"] = lambda: bridge_figure(ds, modes)
        out["mode_shapes"] = lambda: mode_figure(modes)
    return out


def figures(
    ds: xr.Dataset, summary: dict[str, Any] | None = None, modes: xr.Dataset | None = None
) -> dict[str, Figure]:
    """Every figure of a run, by file stem (`figure_builders`)."""
    return {name: build() for name, build in figure_builders(ds, summary, modes).items()}


def write_plots(
    ds: xr.Dataset,
    out_dir: Path,
    summary: dict[str, Any] | None = None,
    modes: xr.Dataset | None = None,
    figure_format: str = "png",
    names: Collection[str] | None = None,
) -> dict[str, Path]:
    """Write every figure of a run (or those of `names` among them) as `out_dir/<name>.png`
    (atomically), and as `<name>.svg` or `.pdf` too when `figure_format` asks; returns the PNG
    paths (the report's) in the order of `figure_builders`."""
    paths = {}
    for name, build in figure_builders(ds, summary, modes).items():
        if names is not None and name not in names:
            continue
        fig = build()
        for fmt in dict.fromkeys(("png", figure_format)):
            path = Path(out_dir) / f"{name}.{fmt}"
            atomic_write(path, lambda tmp, fig=fig, fmt=fmt: fig.savefig(tmp, format=fmt, dpi=110))
        paths[name] = Path(out_dir) / f"{name}.png"
    return paths
