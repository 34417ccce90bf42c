"""A moving force on a simple beam: wvb's peak mid-span deflection beside Fryba's closed form.

The textbook check of any vehicle-bridge program: a constant 56.4 kN force crossing a 25 m simply
supported beam at 100 km/h (the beam of Yang & Yau 1997). wvb runs it as a scenario with
`train.vehicle = "moving-force"` on `bridge.model = "simple-beam"` (10 sine modes, no damping,
smooth track, no wind); Fryba (1972, eq. 1.29 without damping) gives the deflection as a series
over the beam's modes. The two peaks agree to a few thousandths of a percent.

Run: .venv/bin/python docs/examples/moving_force_simple_beam.py
"""

import tempfile
from pathlib import Path

import numpy as np

import wvb

SPAN, EI, MASS = 25.0, 2.87e9 * 2.9, 2303.0  # m, N m^2, kg/m
FORCE, SPEED_KMH = 56407.5, 100.0  # N, km/h

SCENARIO = f"""
title = "A moving force on a 25 m simple beam at {SPEED_KMH} km/h"
[bridge]
model = "simple-beam"
span = {SPAN}
EI = {EI}
mass_per_length = {MASS}
n_modes = 10
damping_ratio = 0.0
[train]
vehicle = "moving-force"
force = {FORCE}
speed_kmh = {SPEED_KMH}
approach_length = 5.0
[track]
spectrum = "none"
[output]
monitor_x = [{SPAN / 2}]
[solver]
dt = 5e-4
"""


def fryba_midspan(t: np.ndarray, n_terms: int = 400) -> np.ndarray:
    """[m] Mid-span deflection (down) of the undamped beam from rest, the force entering at t = 0.

    Sum over n of 2 F / (m L) sin(n pi / 2) [sin(n W t) - (n W / w_n) sin(w_n t)]
    / (w_n^2 - (n W)^2), with W = pi V / L and w_n the n-th circular frequency.
    """
    speed = SPEED_KMH / 3.6
    n = np.arange(1, n_terms + 1)[:, None]
    omega = (n * np.pi / SPAN) ** 2 * np.sqrt(EI / MASS)
    big = np.pi * speed / SPAN
    amp = 2 * FORCE / (MASS * SPAN) * np.sin(n * np.pi / 2) / (omega**2 - (n * big) ** 2)
    return (amp * (np.sin(n * big * t) - n * big / omega * np.sin(omega * t))).sum(axis=0)


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "beam.toml"
        path.write_text(SCENARIO, encoding="utf-8")
        results = wvb.simulate(wvb.load_scenario(path))
    x = results["vehicle_x"].values[:, 0]  # the force's position along the beam [m]
    on_beam = (x >= 0.0) & (x <= SPAN)
    deflection = results["deck_disp"].sel(component="vertical").values[on_beam, 0]
    peak = np.abs(deflection).max()
    reference = fryba_midspan(np.linspace(0.0, SPAN / (SPEED_KMH / 3.6), 20001)).max()
    static = FORCE * SPAN**3 / (48 * EI)
    print(f"static mid-span deflection F L^3 / 48 EI: {static * 1e3:.4f} mm")
    print(f"peak mid-span deflection, wvb:   {peak * 1e3:.4f} mm")
    print(f"peak mid-span deflection, Fryba: {reference * 1e3:.4f} mm")
    print(f"difference: {100 * (peak / reference - 1):+.4f} %")
    print(f"dynamic amplification: {peak / static:.4f}")


if __name__ == "__main__":
    main()
