"""The study file of `wvb sweep` and `wvb critical`: a base scenario, seeds, overrides and a grid.

Validated at the edge like a scenario (frozen, unknown keys refused, one-line errors naming the
dotted key). What needs the base scenario (that every grid point gives a valid scenario) is judged
by `wvb.study.cases` before anything runs, with the same messages.
"""

from __future__ import annotations

import math
import re
from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import Field, ValidationError, ValidationInfo, field_validator, model_validator

from wvb.errors import ScenarioError
from wvb.scenario.base import Section, key_error
from wvb.scenario.criteria import CRITERIA
from wvb.scenario.load import builtin_names, format_validation_error, read_toml
from wvb.scenario.paths import MISSING, expand, file_problem, user_path

BUILTIN_STUDIES = "wvb.studies"
WIND_KEY = "wind.mean_speed"
SEED_KEY = "seed"
PROBABILITY = "probability"  # the statistic of `wvb critical` that fits a fragility curve
QUANTILE = re.compile(r"p(\d+(?:\.\d+)?)")
Scalar = bool | int | float | str


def builtin_study_dir() -> Path:
    """The folder of the shipped studies (package data)."""
    return Path(str(resources.files(BUILTIN_STUDIES)))


def builtin_study_names() -> list[str]:
    """Names of the shipped studies, sorted."""
    return sorted(p.stem for p in builtin_study_dir().glob("*.toml"))


def _flatten(table: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested tables as dotted keys, so that `solver.dt = 1e-3` and `"solver.dt" = 1e-3` agree."""
    out: dict[str, Any] = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            out.update(_flatten(value, f"{name}."))
        else:
            out[name] = value
    return out


def quantile_of(statistic: str) -> float | None:
    """[-] The quantile (0 to 1) of a statistic named 'pNN', None for 'max' and 'mean'."""
    match = QUANTILE.fullmatch(statistic)
    return float(match.group(1)) / 100.0 if match else None


class CriticalSection(Section):
    """`[critical]`: the search of the critical wind speed by bracketing and bisection."""

    wind_range: tuple[float, float] = Field(
        (0.0, 60.0), description="[m/s] Lowest and highest mean wind speed searched."
    )
    tolerance: float = Field(0.5, gt=0, description="[m/s] Width of the final bracket.")
    criteria: tuple[str, ...] = Field(
        ("offload_factor", "derailment_factor"),
        description="Criteria judged, each against its limit in the scenario's active set.",
    )
    statistic: str = Field(
        "max",
        description="Over the seeds: 'max', 'mean', a quantile 'pNN' (0 <= NN <= 100), or "
        "'probability' (the probability of exceedance and its fragility curve).",
    )
    targets: tuple[float, ...] = Field(
        (0.01, 0.05, 0.5),
        description="[-] Probabilities of exceedance whose wind speeds `probability` seeks.",
    )
    max_seeds: int = Field(
        200, ge=1, le=10_000, description="[-] Most seeds at one wind speed (`probability`)."
    )
    confidence: float = Field(
        0.9, gt=0.5, lt=1.0, description="[-] Confidence level of the intervals (`probability`)."
    )

    @field_validator("wind_range")
    @classmethod
    def _rising(cls, value: tuple[float, float]) -> tuple[float, float]:
        lo, hi = value
        if lo < 0:
            raise ValueError(f"the lower bound must be >= 0, got {lo}")
        if not hi > lo:
            raise ValueError(f"the upper bound must exceed the lower one, got [{lo}, {hi}]")
        return value

    @field_validator("criteria")
    @classmethod
    def _known(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        if not value:
            raise ValueError("needs at least one criterion")
        for i, name in enumerate(value):
            if name not in CRITERIA:
                raise ValueError(f"unknown criterion {name!r}; known: {', '.join(CRITERIA)}")
            if name in value[:i]:
                raise ValueError(f"{name!r} is given twice")
        return value

    @field_validator("statistic")
    @classmethod
    def _statistic(cls, value: str) -> str:
        q = quantile_of(value)
        if value in ("max", "mean", PROBABILITY) or (q is not None and 0.0 <= q <= 1.0):
            return value
        raise ValueError(
            f"must be 'max', 'mean', 'probability' or a quantile 'p0' to 'p100', got {value!r}"
        )

    @field_validator("targets")
    @classmethod
    def _probabilities(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if not value:
            raise ValueError("needs at least one probability")
        for i, p in enumerate(value):
            if not 0.0 < p < 1.0:
                raise ValueError(f"[{i}]: a probability strictly between 0 and 1, got {p}")
            if p in value[:i]:
                raise ValueError(f"[{i}]: {p} is given twice")
        return tuple(sorted(value))

    @model_validator(mode="after")
    def _tolerance_fits(self) -> CriticalSection:
        lo, hi = self.wind_range
        if self.tolerance >= hi - lo:
            raise key_error(
                "tolerance",
                f"must be below the width of wind_range ({hi - lo:g} m/s), got {self.tolerance:g}",
            )
        return self


class RulesSection(Section):
    """`[rules]`: the operator's wind-warning table that `wvb rules` draws from the fragility."""

    target: float = Field(
        0.05, gt=0, lt=1, description="[-] Probability of exceedance a permitted speed may reach."
    )
    wind_bands: tuple[float, ...] = Field(
        (0.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0),
        description="[m/s] Rising edges of the bands of 10-min mean wind at deck level.",
    )
    anemometer_height: float | None = Field(
        None, gt=0, le=1000, description="[m] Height of the anemometer the table is also given "
        "for (log profile with the scenario's roughness length); none: the deck's height only.",
    )  # fmt: skip

    @field_validator("wind_bands")
    @classmethod
    def _edges(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if len(value) < 2:
            raise ValueError("needs at least two edges (one band)")
        if value[0] < 0 or any(b <= a for a, b in zip(value, value[1:], strict=False)):
            raise ValueError(f"must rise from >= 0, got {list(value)}")
        if not all(math.isfinite(v) for v in value):
            raise ValueError("must be finite")
        return value


class StudyFile(Section):
    """A study: the cases are the base scenario with `[set]` and each grid point, per seed."""

    scenario: str = Field(
        description="The base case: a built-in scenario name or a TOML file (from the study's "
        "folder)."
    )
    seeds: int = Field(1, ge=1, le=10_000, description="[-] Seeds 1..N, the same at every point.")
    set_: dict[str, Any] = Field(
        default_factory=dict, alias="set", description="Dotted keys applied to every case."
    )
    grid: dict[str, tuple[Scalar, ...]] = Field(
        default_factory=dict, description="Dotted key to its values; the cases are the product."
    )
    critical: CriticalSection = Field(default_factory=CriticalSection)
    rules: RulesSection = Field(default_factory=RulesSection)

    @field_validator("scenario")
    @classmethod
    def _locate(cls, value: str, info: ValidationInfo) -> str:
        base = (info.context or {}).get("base_dir")
        path = expand(value)
        if not path.is_absolute() and base is not None:
            path = Path(base) / path
        if file_problem(path) is None:
            return str(path.resolve())
        if value in builtin_names():
            return value
        raise ValueError(
            f"neither a scenario file ({path}) nor a built-in scenario "
            f"(built-in: {', '.join(builtin_names())})"
        )

    @field_validator("set_", mode="before")
    @classmethod
    def _dotted(cls, value: Any) -> Any:
        return _flatten(value) if isinstance(value, dict) else value

    @field_validator("grid", mode="before")
    @classmethod
    def _scalar_axes(cls, value: Any) -> Any:
        if not isinstance(value, dict):
            return value
        value = _flatten(value)
        for key, values in value.items():
            if not isinstance(values, list):
                raise key_error(key, f"must be an array of values, got {values!r}")
            for i, v in enumerate(values):
                if not isinstance(v, Scalar):
                    raise key_error(
                        f"{key}[{i}]", f"must be a number, text or true/false, got {v!r}"
                    )
        return value

    @field_validator("grid")
    @classmethod
    def _axes(cls, value: dict[str, tuple[Scalar, ...]]) -> dict[str, tuple[Scalar, ...]]:
        for key, values in value.items():
            if key == SEED_KEY:
                raise key_error(key, "the seeds are given by the top-level key `seeds`")
            if not values:
                raise key_error(key, "needs at least one value")
            for i, v in enumerate(values):
                if isinstance(v, float) and not math.isfinite(v):
                    raise key_error(f"{key}[{i}]", f"must be finite, got {v}")
                if v in values[:i]:
                    raise key_error(f"{key}[{i}]", f"{v!r} is given twice")
        return value

    @model_validator(mode="after")
    def _set_or_grid(self) -> StudyFile:
        for key in self.grid:
            if key in self.set_:
                raise key_error(f"grid.{key}", "also given in [set]; give it in one place")
        if SEED_KEY in self.set_:
            raise key_error(f"set.{SEED_KEY}", "the seeds are given by the top-level key `seeds`")
        if self.critical.statistic == PROBABILITY and self.critical.max_seeds < self.seeds:
            raise key_error(
                "critical.max_seeds",
                f"must be at least `seeds` ({self.seeds}), got {self.critical.max_seeds}",
            )
        return self

    @property
    def other_axes(self) -> dict[str, tuple[Scalar, ...]]:
        """The grid without the wind axis: the points at which `wvb critical` searches."""
        return {k: v for k, v in self.grid.items() if k != WIND_KEY}


def locate_study(path_or_name: str | Path) -> Path:
    """The file of a study given by path or by the name of a shipped study."""
    path = user_path(path_or_name)
    problem = file_problem(path, "study file")
    if problem is None:
        return path.resolve()
    if str(path_or_name) in builtin_study_names():
        return builtin_study_dir() / f"{path_or_name}.toml"
    if not problem.startswith(MISSING):
        raise ScenarioError(f"{path}: {problem}")
    shipped = ", ".join(builtin_study_names())
    raise ScenarioError(f"{path}: no such study file (shipped studies: {shipped})")


def load_study_file(path_or_name: str | Path) -> tuple[StudyFile, Path]:
    """Read and validate a study file; returns the model and the file's resolved path.

    Raises
    ------
    ScenarioError
        On any bad input, with the dotted key and the reason in one line.
    """
    path = locate_study(path_or_name)
    data = read_toml(path, what="study")
    try:
        study = StudyFile.model_validate(data, context={"base_dir": path.parent})
    except ValidationError as exc:
        raise ScenarioError(format_validation_error(exc)) from None
    return study, path
