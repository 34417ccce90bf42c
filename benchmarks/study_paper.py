"""Benchmark: the paper's study (`hongyancun-paper`) as `wvb sweep`, with 1 and with 2 workers.

Prints the wall time of the whole command (cluster start, every case, sweep.nc, plots, report),
the cases per minute, the mean set-up and time-loop seconds of a case, and the speed-up of two
workers. Each run starts from an empty output folder. One case runs first in this process to fill
numba's cache, and is not counted.

    .venv/bin/python benchmarks/study_paper.py [--seeds N] [--workers 1 2]
"""

from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

import xarray as xr
from rich.console import Console

from wvb.commands.sweep import sweep_command
from wvb.scenario.study import builtin_study_dir
from wvb.study.cases import load_plan, sweep_cases
from wvb.study.execute import run_case

STUDY = builtin_study_dir() / "hongyancun-paper.toml"


def study_text(seeds: int | None) -> str:
    """The paper's study, with fewer seeds if asked."""
    lines = []
    for line in STUDY.read_text(encoding="utf-8").splitlines():
        if seeds is not None and line.startswith("seeds ="):
            line = f"seeds = {seeds}"
        lines.append(line)
    return "\n".join(lines) + "\n"


def warm_up(path: Path) -> None:
    """Run the first case here (numba's cache and the bridge's modal cache)."""
    case = sweep_cases(load_plan(path))[0]
    outcome = run_case(case.scenario)
    if "error" in outcome:
        raise SystemExit(f"the study's first case fails: {outcome['error']['message']}")


def measure(path: Path, workers: int) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        quiet = Console(file=io.StringIO())
        start = time.perf_counter()
        sweep_command(path, out, None, workers, quiet, quiet)
        wall = time.perf_counter() - start
        with xr.open_dataset(out / "sweep.nc") as ds:
            return {
                "wall": wall,
                "cases": ds.attrs["cases"],
                "failed": ds.attrs["cases_failed"],
                "setup": float(ds["run.setup_s"].mean()),
                "loop": float(ds["run.wall_s"].mean()),
            }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=None, help="seeds (default: the study's)")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "study.toml"
        path.write_text(study_text(args.seeds), encoding="utf-8")
        warm_up(path)
        print("the paper's study (Hongyancun bridge, coupled solver)")
        first = None
        for workers in args.workers:
            m = measure(path, workers)
            first = first or m["wall"]
            print(
                f"{workers} worker(s): {m['cases']} cases ({m['failed']} failed) in "
                f"{m['wall']:.1f} s = {60 * m['cases'] / m['wall']:.1f} cases/min; per case "
                f"set-up {m['setup']:.2f} s, time loop {m['loop']:.2f} s; "
                f"speed-up {first / m['wall']:.2f}"
            )


if __name__ == "__main__":
    main()
