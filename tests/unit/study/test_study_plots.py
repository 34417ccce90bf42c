"""The sweep's figures: a criterion's axis stays readable when one value is unbounded (Q/P of a
wheel about to lift off)."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wvb.study.plots import OFF_SCALE, _panel


def _sweep(values: np.ndarray) -> xr.Dataset:
    """A sweep.nc with 3 winds x 2 seeds of one criterion and its limit 0.8."""
    dims = ("wind.mean_speed", "seed")
    coords = {"wind.mean_speed": [0.0, 20.0, 40.0], "seed": [1, 2]}
    return xr.Dataset(
        {
            "vehicles.max_derailment_factor": (dims, values, {"units": "1"}),
            "checks.derailment_factor.limit": (dims, np.full((3, 2), 0.8)),
        },
        coords=coords,
    )


def _axis(values):
    ax = Figure().subplots()
    _panel(ax, _sweep(np.asarray(values)), "vehicles.max_derailment_factor", "wind.mean_speed")
    return ax


def test_an_unbounded_value_ends_the_axis_at_a_multiple_of_the_limit_and_is_labelled():
    ax = _axis([[0.1, 0.1], [0.3, 0.4], [0.5, 480.0]])
    assert ax.get_ylim()[1] == OFF_SCALE * 0.8
    labels = [t.get_text() for t in ax.texts]
    assert labels == [f"{(0.5 + 480.0) / 2:.3g}"]  # the mean over the seeds, off the scale


def test_values_within_the_scale_leave_the_axis_alone():
    ax = _axis([[0.1, 0.1], [0.3, 0.4], [0.5, 0.9]])
    assert 0.9 < ax.get_ylim()[1] < OFF_SCALE * 0.8
    assert not ax.texts
