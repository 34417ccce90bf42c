"""The critical wind speed of an ICE3 at 160 km/h on a rigid track, from the offload factor.

The wind speed above which the train must slow down or stop: the lowest mean cross-wind speed at
which the offload factor (wheel unloading dP/P, GB limit 0.6) of its worst seed exceeds the limit.
The search is the one `wvb critical` makes (`wvb.study.search`): a scan of 0 and 60 m/s, then
bisection to 0.5 m/s; each speed runs three seeds (three track irregularities and turbulent wind
fields), each a full `wvb.simulate` and `wvb.summarize` of one car on 300 m of rigid track with
German low-disturbance irregularities, in this process (`wvb critical` runs the same cases on
Dask). The script prints every evaluated speed, then the critical and the safe wind speed.

Run: .venv/bin/python docs/examples/critical_wind_rigid_track.py
"""

import tempfile
import warnings
from pathlib import Path

import wvb
from wvb.study.search import Judgement, SearchResult, scan_speeds, search_step, statistic

WIND_RANGE, TOLERANCE = (0.0, 60.0), 0.5  # m/s
SEEDS, STATISTIC, CRITERION = (1, 2, 3), "max", "offload_factor"

SCENARIO = """
title = "ICE3 at 160 km/h on a rigid track in cross wind"
[bridge]
model = "rigid"
length = 300.0
[train]
vehicle = "ICE3"
cars = 1
speed_kmh = 160.0
[track]
spectrum = "german-low"
[criteria]
code = "GB"
"""


def judge(path: Path, wind_speed: float) -> Judgement:
    """The criterion's statistic over the seeds at one mean wind speed [m/s], against its limit."""
    values, limit = [], 0.0
    for seed in SEEDS:
        scenario = wvb.load_scenario(path, {"wind.mean_speed": wind_speed, "seed": seed})
        with warnings.catch_warnings():  # a wheel held on its rail in tension: the offload
            warnings.simplefilter("ignore")  # factor is then 1, and summary.json says so too
            summary = wvb.summarize(wvb.simulate(scenario))
        check = next(c for c in summary["checks"] if c["criterion"] == CRITERION)
        values.append(check["value"])
        limit = check["limit"]
    return Judgement(statistic(values, STATISTIC), limit, tuple(values))


def search(path: Path) -> SearchResult:
    """Bracketing on the scan, then bisection, until the search gives its answer."""
    known: dict[float, Judgement] = {}
    scan = scan_speeds(WIND_RANGE)
    while not isinstance(step := search_step(scan, TOLERANCE, known), SearchResult):
        for speed in step:
            known[speed] = judge(path, speed)
            verdict = "exceeded" if known[speed].exceeded else "holds"
            seeds = ", ".join(f"{v:.3f}" for v in known[speed].values)
            print(
                f"wind {speed:7.3f} m/s: {CRITERION} {known[speed].value:.4f} ({seeds}) {verdict}"
            )
    return step


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "rigid.toml"
        path.write_text(SCENARIO, encoding="utf-8")
        result = search(path)
    print(f"bracket: {result.bracket}")
    print(
        f"critical wind speed: {result.critical_wind_speed} m/s ({STATISTIC} of {len(SEEDS)} seeds)"
    )
    print(f"safe wind speed: {result.safe_wind_speed} m/s")


if __name__ == "__main__":
    main()
