"""The cases of a study: the base scenario with `[set]`, a grid point's keys and a seed.

Every case is validated as any scenario before anything runs: a bad grid value is a ScenarioError
(exit 2) naming the grid point and the scenario key. Cases are named by their keys and seed, without
spaces (docs/reference.md, "Study file"): `wind.mean_speed=8.0,seed=2`.
"""

from __future__ import annotations

import copy
import itertools
import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from wvb.errors import ScenarioError
from wvb.scenario import Scenario, locate, read_toml, set_dotted, validate
from wvb.scenario.study import Scalar, StudyFile, load_study_file

Point = tuple[tuple[str, Scalar], ...]  # (key, value) pairs in the grid's key order
UNSAFE = re.compile(r"[^A-Za-z0-9._+\-]")


@dataclass(frozen=True, slots=True)
class Case:
    """One run of a study."""

    name: str  # folder name under DIR/cases
    point: Point  # the grid keys' values (with the searched wind speed for `wvb critical`)
    seed: int
    scenario: Scenario  # validated, seed replaced


@dataclass(frozen=True, slots=True)
class StudyPlan:
    """A validated study with its base scenario read, ready to expand into cases."""

    study: StudyFile
    path: Path  # the study file
    text: str  # the study file's text (kept in sweep.nc)
    base_data: dict[str, Any]  # the base scenario's TOML data with [set] applied
    base_dir: Path  # where the base scenario's relative paths resolve from
    base: Scenario  # the base scenario with [set] applied, validated

    @property
    def seeds(self) -> tuple[int, ...]:
        """Seeds 1..N (common random numbers: the same at every grid point)."""
        return tuple(range(1, self.study.seeds + 1))


def format_value(value: Scalar) -> str:
    """A grid value as it appears in a case name (no spaces, no path separators)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return UNSAFE.sub("_", str(value))


WIND_FREE_KEYS = (
    "spectrum_u", "spectrum_w", "u_star", "roughness_length", "length_scale_u", "length_scale_w",
    "coherence_decay", "cutoff_frequency", "frequency_step", "station_spacing", "car_averaging",
    "air_density", "ramp_length", "deck_width", "deck_coefficients", "deck_coefficients_loaded",
    "self_excited", "flutter_derivatives", "rational_lags", "admittance", "member_drag",
    "height", "deck_coefficients_both", "mean_profile", "tower_wake",
)  # fmt: skip
"""The `[wind]` keys that do not act without wind (`wind.mean_speed = 0`: no wind loads at all)."""


def result_key(scenario: Scenario) -> str:
    """What decides a case's results: its scenario, less what cannot act on them.

    Without wind (`wind.mean_speed = 0`) neither the cars' aerodynamic model (`train.aero`) nor
    the wind's spectra, coefficients and damping act; cases that differ only in those give the
    same results and are run once (tests/unit/study/test_equivalent_cases.py shows it).
    """
    data = scenario.model_dump(mode="json")
    if scenario.wind.mean_speed == 0.0:
        for train in [data["train"], *(data.get("trains") or [])]:
            train.pop("aero", None)
        for key in WIND_FREE_KEYS:
            data["wind"].pop(key, None)
    return json.dumps(data, sort_keys=True)


def equal_groups(cases: Sequence[Case]) -> list[list[Case]]:
    """The cases in groups of the same `result_key`, in the order of their first case."""
    groups: dict[str, list[Case]] = {}
    for case in cases:
        groups.setdefault(result_key(case.scenario), []).append(case)
    return list(groups.values())


def wind_share_key(scenario: Scenario) -> str:
    """What decides a case's wind record apart from its trains: the wind and bridge sections and
    the seed. Cases equal in these share one record (`wvb.solve.plan.RunPlan.wind_field`: the
    longest serves the others)."""
    parts = [scenario.wind.model_dump(mode="json"), scenario.bridge.model_dump(mode="json"),
             scenario.seed]  # fmt: skip
    return json.dumps(parts, sort_keys=True)


def worker_lanes(scenarios: Sequence[Scenario], n_workers: int) -> list[tuple[int, int]]:
    """An order of running the scenarios on `n_workers` workers: (scenario index, worker), in
    the order each worker is to run its own.

    Scenarios that share a wind record (`wind_share_key`) run one after another on one worker,
    the slowest train first (the longest record, which then serves the faster trains), so the
    record is simulated once; the sets of them are dealt out in their order of first appearance
    to the worker with the fewest scenarios so far.
    """
    sets: dict[str, list[int]] = {}
    for i, scenario in enumerate(scenarios):
        sets.setdefault(wind_share_key(scenario), []).append(i)
    load = [0] * max(n_workers, 1)
    lanes: list[list[int]] = [[] for _ in load]
    for members in sets.values():
        members.sort(key=lambda i: min(t.speed_kmh for t in scenarios[i].all_trains))
        worker = load.index(min(load))
        lanes[worker].extend(members)
        load[worker] += len(members)
    return [(i, w) for w, lane in enumerate(lanes) for i in lane]


def point_label(point: Point) -> str:
    """A grid point as 'key=value,key=value' (empty for the single point of an empty grid)."""
    return ",".join(f"{k}={format_value(v)}" for k, v in point)


def case_name(point: Point, seed: int) -> str:
    """The case's folder name, e.g. 'wind.mean_speed=8.0,train.speed_kmh=90.0,seed=2'."""
    return ",".join([*(f"{k}={format_value(v)}" for k, v in point), f"seed={seed}"])


def load_plan(path_or_name: str | Path) -> StudyPlan:
    """Read a study, its base scenario, and validate the base scenario with `[set]` applied."""
    study, path = load_study_file(path_or_name)
    scenario_path = locate(study.scenario)
    data = read_toml(scenario_path)
    for key, value in study.set_.items():
        set_dotted(data, key, value)
    try:
        base = validate(copy.deepcopy(data), scenario_path.parent)
    except ScenarioError as exc:
        raise ScenarioError(f"scenario {study.scenario} with [set]: {exc}") from None
    _check_names(study)
    return StudyPlan(
        study=study,
        path=path,
        text=path.read_text(encoding="utf-8"),
        base_data=data,
        base_dir=scenario_path.parent,
        base=base,
    )


def _check_names(study: StudyFile) -> None:
    for key, values in study.grid.items():
        seen: dict[str, Scalar] = {}
        for value in values:
            shown = format_value(value)
            if shown in seen:
                raise ScenarioError(
                    f"grid.{key}: {seen[shown]!r} and {value!r} give the same case name {shown!r}"
                )
            seen[shown] = value


def grid_points(axes: dict[str, tuple[Scalar, ...]]) -> list[Point]:
    """Every point of the product of the axes, the first axis varying slowest."""
    keys = list(axes)
    return [tuple(zip(keys, values, strict=True)) for values in itertools.product(*axes.values())]


def point_scenario(plan: StudyPlan, point: Point) -> Scenario:
    """The base scenario with `[set]` and the point's keys applied, validated (seed 1).

    Raises
    ------
    ScenarioError
        Naming the grid point and the scenario key that fails.
    """
    data = copy.deepcopy(plan.base_data)
    for key, value in point:
        set_dotted(data, key, value)
    try:
        return validate(data, plan.base_dir)
    except ScenarioError as exc:
        raise ScenarioError(f"grid point {point_label(point)}: {exc}") from None


def point_cases(
    plan: StudyPlan, point: Point, scenario: Scenario | None = None, n_seeds: int | None = None
) -> list[Case]:
    """The cases of one point, one per seed 1..n_seeds (the study's `seeds` by default; the
    point's scenario validated once)."""
    scenario = scenario or point_scenario(plan, point)
    seeds = plan.seeds if n_seeds is None else range(1, n_seeds + 1)
    return [
        Case(case_name(point, seed), point, seed, scenario.model_copy(update={"seed": seed}))
        for seed in seeds
    ]


def sweep_cases(plan: StudyPlan) -> list[Case]:
    """Every case of `wvb sweep`: the grid's product times the seeds, all validated."""
    return [case for point in grid_points(plan.study.grid) for case in point_cases(plan, point)]
