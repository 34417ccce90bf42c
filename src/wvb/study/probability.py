"""`wvb critical` with `statistic = "probability"`: the probability that a crossing's maximum
exceeds the limit, against the mean wind, with its fragility curve and the wind speeds at the
target probabilities (docs/studies.md, "Probability of exceedance").

The search is a pure function of what is known so far (`probability_step`), like the bisection's:
it names the wind speeds and seed counts it needs next, or gives the answer, so that a resumed
study asks for the same cases and finds them done. It evaluates the bracketing scan (the bounds of
`wind_range` and the grid's wind speeds between them) with the study's `seeds`, fits the
lognormal fragility to every count (`wvb.study.fragility`), and, while a target's confidence
interval is wider than `tolerance`, doubles the seeds (at least `seeds` more) at the fitted wind
speed of that target, rounded to a lattice of tolerance / 2, or at both lattice neighbours once
that wind speed has `max_seeds`. A target stops, its interval wider than asked (`converged`
false), once the wind speeds within `tolerance` of its estimate hold `max_seeds` seeds between
them: the budget of one wind speed, spent where the target is.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from wvb.study.fragility import BETA_MAX, Fragility, clopper_pearson, fit_fragility


@dataclass(frozen=True, slots=True)
class Counts:
    """A criterion at one wind speed over its seeds: how many crossings exceed the limit."""

    exceeded: int
    seeds: int
    values: tuple[float, ...] = ()  # one per seed (inf: unbounded, an overturned car)
    limit: float | None = None
    error: dict[str, Any] | None = None


@dataclass(frozen=True, slots=True)
class Target:
    """The wind speed at which the fitted probability of exceedance reaches `probability`."""

    probability: float
    wind_speed: float  # [m/s]
    interval: tuple[float, float]  # [m/s]
    converged: bool  # the interval is no wider than the tolerance


@dataclass(frozen=True, slots=True)
class ProbabilityResult:
    """The answer of one probability search."""

    bracket: str  # "inside" (a curve is fitted), "above", "below" or "failed"
    fragility: Fragility | None
    targets: tuple[Target, ...] = ()
    error: dict[str, Any] | None = None
    notes: tuple[str, ...] = field(default=())


def lattice(wind: float, step: float, wind_range: tuple[float, float]) -> float:
    """[m/s] The wind speed rounded to the search's lattice (multiples of `step`), in range."""
    lo, hi = wind_range
    snapped = round(round(wind / step) * step, 9)
    return float(min(max(snapped, lo), hi))


def probability_step(
    scan: Sequence[float],
    tolerance: float,
    targets: Sequence[float],
    batch: int,
    max_seeds: int,
    confidence: float,
    known: Mapping[float, Counts],
) -> dict[float, int] | ProbabilityResult:
    """The wind speeds and seed counts the search needs next, or its answer.

    Parameters
    ----------
    scan : sequence of float
        [m/s] Rising wind speeds of the first evaluation, the bounds of the range first and last.
    tolerance : float
        [m/s] A target is found when its confidence interval is no wider.
    targets : sequence of float
        [-] Probabilities of exceedance.
    batch, max_seeds : int
        Seeds added at a time; the most at one wind speed.
    confidence : float
        [-] Of the intervals.
    known : mapping of float to Counts
        [m/s] What has been evaluated so far.

    Returns
    -------
    dict of float to int, or ProbabilityResult
        [m/s] -> seeds: the wind speeds to evaluate with that many seeds in all (1..n), or the
        answer.
    """
    missing = {s: batch for s in scan if s not in known}
    if missing:
        return missing
    failed = next((c for c in known.values() if c.error is not None), None)
    if failed is not None:
        return ProbabilityResult("failed", None, error=failed.error)
    winds = sorted(known)
    k = np.array([known[u].exceeded for u in winds])
    n = np.array([known[u].seeds for u in winds])
    if k.sum() == 0:
        return ProbabilityResult("above", None)
    if known[winds[0]].exceeded == known[winds[0]].seeds and k.sum() == n.sum():
        return ProbabilityResult("below", None)
    wind_range = (float(scan[0]), float(scan[-1]))
    step = tolerance / 2.0
    middle = _bisection(known, step, wind_range)
    if middle is not None:
        return {middle: batch}
    try:
        fit = fit_fragility(np.array(winds), k, n, confidence)
    except ValueError as exc:  # exceeded at zero wind
        return ProbabilityResult("failed", None, error={"case": "-", "message": str(exc)})
    if fit is None:  # every crossing at a positive wind exceeds: no lower wind to look at
        return ProbabilityResult("below", None)
    if fit.beta >= BETA_MAX * (1.0 - 1e-6):
        message = (
            "the exceedances do not rise with the wind (the lognormal fit ends at beta = "
            f"{BETA_MAX:g}): no fragility curve describes them"
        )
        return ProbabilityResult("failed", None, error={"case": "-", "message": message})
    needed: dict[float, int] = {}
    found = []
    for p in targets:
        wind, (lo, hi) = fit.wind_at(p), fit.wind_interval(p)
        narrow = hi - lo <= tolerance and wind_range[0] <= wind <= wind_range[1]
        found.append(Target(p, wind, (lo, hi), narrow))
        if narrow:
            continue
        near = sum(c.seeds for u, c in known.items() if abs(u - wind) <= tolerance + 1e-9)
        if near >= max_seeds:  # its neighbourhood's seeds are spent
            continue
        centre = lattice(wind, step, wind_range)
        for ring in ((centre,), (centre - step, centre + step)):
            more = {}
            for candidate in (lattice(c, step, wind_range) for c in ring):
                have = max(known[candidate].seeds if candidate in known else 0,
                           needed.get(candidate, 0))  # fmt: skip
                if have < max_seeds:
                    more[candidate] = min(max(2 * have, have + batch), max_seeds)
            if more:
                needed.update(more)
                break
    if needed:
        return needed
    return ProbabilityResult("inside", fit, tuple(found))


def _bisection(
    known: Mapping[float, Counts], step: float, wind_range: tuple[float, float]
) -> float | None:
    """While no wind speed has both outcomes and the step between the highest wind speed where
    none exceeds and the lowest where one does is wider than the lattice, its middle: the
    likelihood is flat over that step and gives no better place to look."""
    if any(0 < c.exceeded < c.seeds for c in known.values()):
        return None
    safe = [u for u, c in known.items() if c.exceeded == 0]
    over = [u for u, c in known.items() if c.exceeded > 0]
    if not safe or not over or max(safe) > min(over):
        return None
    middle = lattice(0.5 * (max(safe) + min(over)), step, wind_range)
    return None if middle in known else middle


def count(values: Sequence[float], limit: float | None) -> int:
    """Crossings whose value exceeds the limit (a check fails when value > limit)."""
    return sum(1 for v in values if limit is not None and v > limit)


def evaluation_rows(known: Mapping[float, Counts], confidence: float) -> list[dict[str, Any]]:
    """`critical.json`'s `evaluations` of a probability search: each wind speed's counts, the
    estimate k / n and its Clopper-Pearson interval."""
    rows = []
    for speed, c in sorted(known.items()):
        row: dict[str, Any] = {"wind_speed": speed, "seeds": c.seeds}
        if c.error is not None:
            row["error"] = c.error["message"]
        else:
            lo, hi = clopper_pearson(c.exceeded, c.seeds, confidence)
            row.update(
                exceeded=c.exceeded,
                probability=c.exceeded / c.seeds,
                probability_interval=[lo, hi],
                values=[v if math.isfinite(v) else None for v in c.values],
                overturned=sum(not math.isfinite(v) for v in c.values),
            )
        rows.append(row)
    return rows
