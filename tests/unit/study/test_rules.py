"""`wvb rules`: the wind-warning table against one computed by hand, and end to end."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ndtr

from wvb.study.rules import log_profile_factor, rules_table

BETA = 0.1
WINDS = np.linspace(10.0, 60.0, 26)


def _row(speed: float, median: float, criterion: str = "offload_factor") -> dict:
    """A critical.json row whose counts are a million crossings' expected counts of a known
    lognormal curve: the refit is the curve itself and its intervals are narrow."""
    n = 10**6
    k = np.round(n * ndtr(np.log(WINDS / median) / BETA)).astype(int)
    return {
        "criterion": criterion, "train.speed_kmh": speed, "bracket": "inside",
        "wind_range": [10.0, 60.0], "fragility": {"median": median, "beta": BETA},
        "evaluations": [{"wind_speed": float(u), "seeds": n, "exceeded": int(x)}
                        for u, x in zip(WINDS, k, strict=True)],
    }  # fmt: skip


def test_the_table_is_the_one_computed_by_hand():
    """U(5 %) = median exp(-1.645 beta) = 0.8483 median: 33.93, 27.15 and 22.06 m/s at 100,
    200 and 300 km/h. Bands up to 20 m/s permit 300 km/h, up to 25 200 km/h, up to 30 100 km/h,
    and up to 35 nothing (33.9 < 35)."""
    rows = [_row(100.0, 40.0), _row(200.0, 32.0), _row(300.0, 26.0)]
    rules = rules_table(rows, 0.05, [0.0, 15.0, 20.0, 25.0, 30.0, 35.0], 0.9)
    assert [b["max_train_speed_kmh"] for b in rules["rows"]] == [300.0, 300.0, 200.0, 100.0, None]
    by_hand = [m * np.exp(BETA * -1.6448536269514722) for m in (40.0, 32.0, 26.0)]
    got = [s["wind_speed"] for s in rules["speeds"]]
    assert got == pytest.approx(by_hand, rel=1e-3)
    assert all(s["allowed"] <= s["wind_speed"] for s in rules["speeds"])
    assert rules["wind"] == "10-min mean at deck level"


def test_a_slower_speed_that_is_worse_bounds_the_faster_ones_and_the_worst_criterion_governs():
    rows = [_row(100.0, 40.0), _row(200.0, 26.0), _row(300.0, 32.0),
            _row(100.0, 36.0, "derailment_factor")]  # fmt: skip
    rules = rules_table(rows, 0.05, [0.0, 20.0, 25.0, 30.0], 0.9)
    assert [b["max_train_speed_kmh"] for b in rules["rows"]] == [300.0, 100.0, 100.0]
    assert rules["speeds"][0]["governing_criterion"] == "derailment_factor"  # 30.5 < 33.9


def test_the_anemometer_bands_follow_the_log_profile():
    rules = rules_table([_row(100.0, 40.0)], 0.05, [0.0, 20.0], 0.9, anemometer=(10.0, 60.0, 0.05))
    factor = np.log(10.0 / 0.05) / np.log(60.0 / 0.05)
    assert rules["rows"][0]["anemometer_to"] == pytest.approx(20.0 * factor)
    assert log_profile_factor(60.0, 60.0, 0.05) == 1.0


def test_wvb_rules_needs_a_probability_study(write_toml, wvb_cli, tmp_path):
    write_toml('[bridge]\nmodel = "rigid"\nlength = 300.0\n', "b.toml")
    study = write_toml('scenario = "b.toml"\n[grid]\n"train.speed_kmh" = [100.0]\n', "s.toml")
    result = wvb_cli("rules", study, "-o", tmp_path / "o")
    assert result.exit_code == 2 and "critical.statistic: `wvb rules` needs 'probability'" in \
        result.stderr  # fmt: skip


def test_a_criterion_never_exceeded_allows_the_range_and_a_failed_search_is_named():
    from wvb.errors import ScenarioError

    above = {"criterion": "offload_factor", "train.speed_kmh": 300.0, "bracket": "above",
             "wind_range": [10.0, 60.0], "evaluations": []}  # fmt: skip
    below = {**above, "train.speed_kmh": 400.0, "bracket": "below"}
    rules = rules_table([_row(100.0, 40.0), above, below], 0.05, [0.0, 30.0, 60.0, 70.0], 0.9)
    # 100 km/h allows 33.9 m/s, 300 km/h the range's top (60), 400 km/h nothing
    assert [b["max_train_speed_kmh"] for b in rules["rows"]] == [300.0, None, None]
    failed = {**above, "bracket": "failed", "error": {"case": "c1", "message": "diverged"}}
    with pytest.raises(ScenarioError, match="failed .c1.; no rule can be drawn"):
        rules_table([failed], 0.05, [0.0, 30.0], 0.9)
