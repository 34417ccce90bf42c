"""The fragility fit, its intervals and the adaptive seeding against known probabilities."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ndtr

from wvb.study.fragility import clopper_pearson, fit_fragility
from wvb.study.probability import Counts, ProbabilityResult, probability_step

MEDIAN, BETA = 30.0, 0.15
WINDS = np.array([20.0, 24.0, 27.0, 30.0, 33.0, 36.0, 42.0])


def test_the_fit_recovers_median_and_beta_within_their_intervals_at_the_nominal_rate():
    """300 repetitions of 20 crossings at each of 7 wind speeds from a known lognormal fragility:
    the 95 % profile-likelihood intervals hold the true median and beta in 95 % of them. With
    300 repetitions the rate's standard error is 1.3 %: accepted from 91 % to 98.5 %."""
    rng = np.random.default_rng(2026)
    p = ndtr(np.log(WINDS / MEDIAN) / BETA)
    held_median = held_beta = 0
    medians = []
    reps = 300
    for _ in range(reps):
        n = np.full(WINDS.size, 20)
        fit = fit_fragility(WINDS, rng.binomial(n, p), n, confidence=0.95)
        lo, hi = fit.wind_interval(0.5)
        held_median += lo <= MEDIAN <= hi
        b_lo, b_hi = fit.beta_interval()
        held_beta += b_lo <= BETA <= b_hi
        medians.append(fit.median)
    assert 0.91 <= held_median / reps <= 0.985
    assert 0.91 <= held_beta / reps <= 0.985
    assert np.median(medians) == pytest.approx(MEDIAN, rel=0.01)  # no bias beyond 1 %


def test_clopper_pearson_covers_at_least_its_nominal_rate():
    """The exact interval is conservative: for every n and p tried, the probability (summed over
    the binomial distribution, not sampled) that it holds p is at least 90 %."""
    from scipy import stats

    for n in (5, 10, 30, 100):
        intervals = [clopper_pearson(k, n, 0.9) for k in range(n + 1)]
        for p in (0.01, 0.05, 0.2, 0.5, 0.8, 0.97):
            pmf = stats.binom.pmf(np.arange(n + 1), n, p)
            cover = sum(w for w, (lo, hi) in zip(pmf, intervals, strict=True) if lo <= p <= hi)
            assert cover >= 0.9 - 1e-12
    assert clopper_pearson(0, 10, 0.9) == (0.0, pytest.approx(1 - 0.05 ** (1 / 10)))


def test_a_step_in_the_data_is_a_steep_curve_between_its_winds():
    """All crossings below 25 m/s hold and all above exceed: beta at its lower bound and the
    median between the two winds, its interval within them."""
    fit = fit_fragility(np.array([20.0, 25.0, 30.0]), np.array([0, 0, 10]), np.full(3, 10))
    assert fit.beta == pytest.approx(0.01) and 25.0 < fit.median < 30.0
    lo, hi = fit.wind_interval(0.5)
    assert 24.0 < lo < hi < 31.0
    assert fit_fragility(np.array([20.0, 30.0]), np.array([0, 0]), np.full(2, 10)) is None
    with pytest.raises(ValueError, match="zero wind"):
        fit_fragility(np.array([0.0, 30.0]), np.array([1, 5]), np.full(2, 10))


@pytest.mark.parametrize(("max_seeds", "tolerance"), [(20, 0.5), (60, 0.5), (60, 2.0), (200, 2.0)])
def test_adaptive_seeding_stops_when_narrow_and_never_passes_max_seeds(max_seeds, tolerance):
    """The search run to its end on Bernoulli draws of a known fragility: it ends within a
    bounded number of rounds, with no wind speed above max_seeds, and each target either no
    wider than the tolerance or with max_seeds seeds within the tolerance of it."""
    rng = np.random.default_rng(int(max_seeds + 10 * tolerance))
    thresholds = MEDIAN * np.exp(BETA * rng.standard_normal(max_seeds))  # seed by seed
    known: dict[float, Counts] = {}
    for _ in range(500):
        step = probability_step((10.0, 60.0), tolerance, (0.05, 0.5), 10, max_seeds, 0.9, known)
        if isinstance(step, ProbabilityResult):
            break
        for wind, seeds in step.items():
            assert seeds <= max_seeds and seeds > (known[wind].seeds if wind in known else 0)
            known[wind] = Counts(int((thresholds[:seeds] < wind).sum()), seeds)
    else:
        pytest.fail("the search did not end in 500 rounds")
    assert step.bracket == "inside"
    assert max(c.seeds for c in known.values()) <= max_seeds
    for target in step.targets:
        width = target.interval[1] - target.interval[0]
        if target.converged:
            assert width <= tolerance
        else:
            near = [c.seeds for u, c in known.items()
                    if abs(u - target.wind_speed) <= tolerance + 1e-9]  # fmt: skip
            assert sum(near) >= max_seeds


def test_edge_counts_end_in_an_answer_not_an_error():
    """Cases a review found: zero wind safe and every other wind exceeded (a bisection towards
    zero, then `below`); counts that fall with the wind (`failed`, said so); intervals that
    hold their estimate however far it lies; beta's interval where the median lies far outside
    the data."""
    known = {0.0: Counts(0, 10), 10.0: Counts(10, 10), 60.0: Counts(10, 10)}
    step = probability_step([0.0, 10.0, 60.0], 0.5, [0.5], 10, 100, 0.9, known)
    assert step == {5.0: 10}
    falling = probability_step([10.0, 60.0], 0.5, (0.05,), 10, 10, 0.9,
                               {10.0: Counts(9, 10), 60.0: Counts(8, 10)})  # fmt: skip
    assert falling.bracket == "failed" and "do not rise with the wind" in falling.error["message"]
    fit = fit_fragility(np.array([9.0, 34.0]), np.array([11, 24]), np.array([20, 40]))
    for p in (0.001, 0.5, 0.999):
        lo, hi = fit.wind_interval(p)
        assert lo <= fit.wind_at(p) * (1 + 1e-9) and fit.wind_at(p) <= hi * (1 + 1e-9)
    far = fit_fragility(np.array([28.0, 29.0]), np.array([37, 18]), np.array([40, 20]))
    lo, hi = far.beta_interval()
    assert lo <= far.beta <= hi
