"""Benchmark: the reference crossing (`hongyancun-ice3`), and the OpenSeesPy moving-force peer.

Prints the time loop's wall time (`run.wall_s`), steps per second, coupling iterations per step
(iterative and direct coupling, and Hertz contact), the set-up with a cold and a warm modal
cache, the process's peak memory, the whole `wvb run` command's time, and beside it the
extrapolated time of OpenSeesPy moving forces alone on a model of the same size
(`benchmarks/peers/opensees_moving_loads_3d.py`, the acceptance case of issue 10), as a ratio.
The first run fills numba's cache and is not counted.

    .venv/bin/python benchmarks/reference_crossing.py
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PEER = ROOT / "benchmarks" / "peers" / "opensees_moving_loads_3d.py"  # issue 10's peer


def simulate(coupling: str = "iterative", contact: str = "tight") -> dict:
    import wvb

    start = time.perf_counter()
    over = {"solver.coupling": coupling, "train.contact": contact}
    ds = wvb.simulate(wvb.load_scenario("hongyancun-ice3", over))
    return {**ds.attrs, "simulate_s": time.perf_counter() - start}


def whole_command(out: Path) -> float:
    start = time.perf_counter()
    subprocess.run([str(ROOT / ".venv" / "bin" / "wvb"), "run", "-o", str(out)], check=True,
                   capture_output=True)  # fmt: skip
    return time.perf_counter() - start


def peer() -> float | None:
    """The peer's extrapolated crossing time [s] (None if it printed none)."""
    run = subprocess.run([sys.executable, str(PEER), "300"], capture_output=True, text=True)
    line = next((x for x in run.stdout.splitlines() if "crossing_s" in x), None)
    return None if line is None else json.loads(line)["crossing_s_extrapolated"]


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["WVB_CACHE_DIR"] = tmp  # a cold modal cache
        cold = simulate()  # also fills numba's cache
        warm = simulate()
        direct = simulate("direct")
        hertz = simulate(contact="hertz")
        whole = whole_command(Path(tmp) / "out")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    steps, wall = warm["steps"], warm["wall_s"]
    print(f"reference crossing: {steps} steps of {warm['dt']:g} s, 8 ICE3 cars, "
          f"{int(round(warm['modal_cutoff_frequency']))} Hz modal cut-off")  # fmt: skip
    print(f"  time loop (iterative): {wall:.2f} s = {steps / wall:,.0f} steps/s, "
          f"{warm['iterations_mean']:.2f} iterations per step")  # fmt: skip
    print(f"  time loop (direct):    {direct['wall_s']:.2f} s, "
          f"{direct['iterations_mean']:.2f} solves per step")  # fmt: skip
    print(f"  time loop (iterative, Hertz contact): {hertz['wall_s']:.2f} s, "
          f"{hertz['iterations_mean']:.2f} iterations per step")  # fmt: skip
    print(f"  set-up: {cold['setup_s']:.2f} s with a cold modal cache (first run also compiles), "
          f"{warm['setup_s']:.2f} s warm")  # fmt: skip
    print(f"  peak memory of this process: {peak:.0f} MiB")
    print(f"  whole `wvb run` (results.nc, summary, plots, report): {whole:.1f} s")
    peer_s = peer()
    if peer_s is not None:
        print(f"  OpenSeesPy moving forces alone (extrapolated): {peer_s:.0f} s "
              f"= {peer_s / whole:.1f}x the whole `wvb run`")  # fmt: skip


if __name__ == "__main__":
    main()
