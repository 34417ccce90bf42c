"""A wind record is the first samples of a longer one of the same field: the cases of a study at
several train speeds share one record per seed and mean wind."""

from __future__ import annotations

import numpy as np

from wvb.scenario import load_scenario
from wvb.solve.plan import SharedParts, plan_run
from wvb.wind.field import build_wind_field, record_prefix

BASE = "hongyancun-ice3"


def test_the_shorter_record_is_the_longer_ones_prefix_bit_for_bit():
    wind = load_scenario(BASE, {"wind.mean_speed": 20.0}).wind
    short = build_wind_field(wind, 3, 200.0, 60.0, 7.3, lead=2.0)
    long = build_wind_field(wind, 3, 200.0, 60.0, 19.1, lead=2.0)
    cut = record_prefix(long, 7.3)
    assert np.array_equal(cut.time, short.time)
    assert np.array_equal(cut.u, short.u) and np.array_equal(cut.w, short.w)
    assert record_prefix(short, 7.3) is short


def test_plans_at_two_train_speeds_share_one_record(monkeypatch):
    """The slower train's longer record is built once; the faster train's case takes its prefix,
    equal to its own record built alone."""
    from wvb.wind import field as field_module

    built = []
    real = field_module.build_wind_field

    def counting(*args, **kwargs):
        built.append(args[4])
        return real(*args, **kwargs)

    monkeypatch.setattr(field_module, "build_wind_field", counting)
    keys = {"wind.mean_speed": 20.0, "bridge.model": "rigid", "bridge.length": 300.0}
    parts = SharedParts()
    slow = plan_run(load_scenario(BASE, {**keys, "train.speed_kmh": 90.0}), parts).wind_field
    fast = plan_run(load_scenario(BASE, {**keys, "train.speed_kmh": 120.0}), parts).wind_field
    alone = plan_run(load_scenario(BASE, {**keys, "train.speed_kmh": 120.0})).wind_field
    assert len(built) == 2  # the slow one, and the fast one built alone
    assert fast.time.size < slow.time.size
    assert np.array_equal(fast.u, alone.u) and np.array_equal(fast.time, alone.time)
