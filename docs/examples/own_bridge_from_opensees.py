"""Your own bridge from OpenSeesPy: its modes, then an ICE3 crossing it in a 20 m/s cross wind.

The bridge is `models/three_span_girder.py` beside this file: a 3 x 40 m continuous box girder
written as any OpenSeesPy model (nodes, masses, elastic beams, supports). The scenario points at it
with `bridge.model = "opensees"` and lists the deck's spine nodes; wvb runs the script, calls
`ops.eigen` and keeps the first 20 modes (Rayleigh damping 0.5 % at 0.3 and 2 Hz by default). The
script prints the modes, and beside the first one the closed form of a continuous beam of equal
spans (its first mode is each span's simple-beam mode: f = pi / (2 L^2) sqrt(EI / m)).

Then a 2-car ICE3 crosses at 200 km/h on the windward track (2.5 m off the axis, rails 1.5 m above
it) in a 20 m/s mean cross wind with turbulence, on German low-disturbance irregularities, and the
script prints the derailment and offload factors from the summary against their limits. The wind
loads the cars only: the deck takes wind load only from `wind.deck_coefficients`, which a section
model test of the real deck would give.

Run: .venv/bin/python docs/examples/own_bridge_from_opensees.py
"""

import tempfile
from pathlib import Path

import numpy as np

import wvb

MODEL = Path(__file__).resolve().parent / "models" / "three_span_girder.py"
SPAN, EI_VERTICAL, MASS = 40.0, 3.45e10 * 5.4, 2.0e4  # m, N m^2, kg/m: as in the model

SCENARIO = f"""
title = "ICE3 at 200 km/h on a 3 x 40 m continuous girder in a 20 m/s cross wind"
seed = 1
[bridge]
model = "opensees"
script = "{MODEL.as_posix()}"
deck_nodes = {list(range(1, 50))}
n_modes = 20
track_offset = -2.5
rail_height = 1.5
[train]
vehicle = "ICE3"
cars = 2
speed_kmh = 200.0
[track]
spectrum = "german-low"
[wind]
mean_speed = 20.0
height = 15.0
"""


def print_modes(modes) -> None:
    """The frequency table of `wvb.modal_basis` (the content of modes.nc)."""
    print(" mode  frequency [Hz]  type")
    for i in range(10):
        f, kind = float(modes["frequency"][i]), str(modes["mode_type"].values[i])
        print(f"{i + 1:5d}  {f:14.6f}  {kind}")
    closed = np.pi / (2 * SPAN**2) * np.sqrt(EI_VERTICAL / MASS)
    print(f"first vertical mode, continuous beam of equal spans: {closed:.6f} Hz")


def print_safety(summary: dict) -> None:
    """The derailment and offload factors of the summary's code checks."""
    for check in summary["checks"]:
        if check["criterion"] in ("derailment_factor", "offload_factor"):
            verdict = "pass" if check["pass"] else "FAIL"
            print(
                f"{check['criterion']}: {check['value']:.4f} (limit {check['limit']}, "
                f"{check['code']}) {verdict} at {check['where']}"
            )


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "girder.toml"
        path.write_text(SCENARIO, encoding="utf-8")
        scenario = wvb.load_scenario(path)
    print_modes(wvb.modal_basis(scenario))
    summary = wvb.summarize(wvb.simulate(scenario))
    print(
        f"deck: largest vertical displacement {summary['bridge']['max_vertical_disp'] * 1e3:.3f} mm"
    )
    print_safety(summary)


if __name__ == "__main__":
    main()
