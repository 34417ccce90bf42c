"""Benchmark: a study's throughput, this tree against a baseline revision side by side.

Runs the same `wvb sweep` (by default 12 Hongyancun cases: 2 seeds, mean wind 10, 20 and 30 m/s,
90 and 120 km/h) from an empty output folder with 1 and 2 workers, in this tree and, with
`--baseline REV`, in a worktree of REV run from its source on this environment's packages. Prints
each run's wall time, cases a minute, and the time outside the cases' time loops (the wall time
less the loops' sum over the workers). Each tree first runs one case to fill numba's cache.

    .venv/bin/python benchmarks/study_throughput.py [--baseline REV] [--workers 1 2]
        [--scenario hongyancun-ice3-paper] [--baseline-scenario hongyancun-ice3]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STUDY = 'scenario = "{scenario}"\nseeds = 2\n[grid]\n"wind.mean_speed" = [10.0, 20.0, 30.0]\n' \
    '"train.speed_kmh" = [90.0, 120.0]\n'  # fmt: skip


def _wvb(src: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(src)}
    code = "import sys; from wvb.cli import main; sys.exit(main())"
    return subprocess.run([sys.executable, "-c", code, *args], env=env, capture_output=True,
                          text=True, check=False)  # fmt: skip


def measure(src: Path, scenario: str, workers: int, tmp: Path) -> dict[str, float]:
    """One sweep's wall time, cases and loop seconds (a fresh output folder)."""
    study = tmp / f"study-{workers}.toml"
    study.write_text(STUDY.format(scenario=scenario), encoding="utf-8")
    out = tmp / f"out-{src.parent.name}-{workers}"
    start = time.perf_counter()
    run = _wvb(src, "sweep", str(study), "-o", str(out), "--workers", str(workers))
    wall = time.perf_counter() - start
    if run.returncode != 0:
        raise SystemExit(f"the sweep failed in {src}: {run.stderr[-500:]}")
    runs = [
        json.loads(Path(f).read_text())["run"] for f in glob.glob(f"{out}/cases/*/summary.json")
    ]
    loops = sum(r.get("loop_s", r["wall_s"]) for r in runs)
    return {"wall": wall, "cases": len(runs), "outside": wall - loops / workers}


def report(label: str, m: dict[str, float], workers: int) -> None:
    print(f"  {label:9s} {workers} worker(s): {m['cases']} cases in {m['wall']:.1f} s = "
          f"{60 * m['cases'] / m['wall']:.1f} cases/min; outside the loops "
          f"{m['outside']:.1f} s")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default=None, help="a git revision to compare with")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--scenario", default="hongyancun-ice3-paper")
    parser.add_argument("--baseline-scenario", default=None, help="its name at the baseline")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        trees = [("this tree", ROOT / "src", args.scenario)]
        if args.baseline:
            tree = tmp / "baseline"
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q",
                            str(tree), args.baseline], check=True)  # fmt: skip
            trees.append((args.baseline, tree / "src", args.baseline_scenario or args.scenario))
        try:
            for _, src, scenario in trees:  # fill numba's and the modal cache
                _wvb(src, "run", scenario, "--set", "wind.mean_speed=5.0", "-o", str(tmp / "w"))
            print(f"a study of 12 cases ({args.scenario}), wall time from an empty folder")
            for workers in args.workers:
                got = {label: measure(src, sc, workers, tmp) for label, src, sc in trees}
                for label, m in got.items():
                    report(label, m, workers)
                if args.baseline:
                    now, then = got["this tree"], got[args.baseline]
                    print(f"  {workers} worker(s): {then['wall'] / now['wall']:.2f}x faster; "
                          f"outside the loops {now['outside'] / then['outside']:.2f} of the "
                          "baseline's")  # fmt: skip
        finally:
            if args.baseline:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                                str(tmp / "baseline")], check=False)  # fmt: skip


if __name__ == "__main__":
    main()
