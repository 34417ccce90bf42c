"""In-process fuzzing of modal files: 1000 Datasets made from a valid `modes.nc` by generated
changes (values, missing variables, renamed labels, repeated or zero modes) go through the
modal file's checks and give a modal basis or an input error naming `bridge.path`, never another
exception."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import wvb
from wvb.bridge.modal_file import modal_file_from_dataset
from wvb.errors import ScenarioError

BEAM = {
    "bridge": {"model": "simple-beam", "span": 30.0, "EI": 8.5e10, "mass_per_length": 2303.0,
               "n_modes": 4},
}  # fmt: skip


@pytest.fixture(scope="module")
def modes():
    from wvb.scenario.load import validate

    return wvb.modal_basis(validate(BEAM, None))


VARIABLES = ["frequency", "damping_ratio", "shape", "slope", "station_x", "energy_share",
             "mass_per_length", "mass_moment"]  # fmt: skip
NUMBERS = st.sampled_from([np.nan, np.inf, -np.inf, 0.0, -1.0, 1e-300, 1e300, 5.0, 0.5])


def _apply(ds, change):
    kind, name, value, index = change
    if name not in ds.variables:
        return ds
    if kind == "drop":
        return ds.drop_vars(name) if name not in ds.dims else ds
    if kind == "set":
        if ds[name].size == 0 or ds[name].dtype.kind not in "fiu":
            return ds
        arr = np.array(ds[name].values, dtype=np.float64, copy=True)
        arr.flat[index % arr.size] = value
        return ds.assign({name: (ds[name].dims, arr)}) if name not in ds.dims else \
            ds.assign_coords({name: arr})  # fmt: skip
    if kind == "fill":
        arr = np.full(ds[name].shape, value)
        return ds.assign({name: (ds[name].dims, arr)}) if name not in ds.dims else \
            ds.assign_coords({name: arr})  # fmt: skip
    if kind == "repeat":
        k = index % ds.sizes["mode"]
        return ds.isel(mode=sorted(list(range(ds.sizes["mode"])) + [k]))
    if kind == "relabel":
        return ds.assign_coords(component=["lateral", "lateral", "tors"][: ds.sizes["component"]])
    if kind == "text":
        return ds.assign({name: (ds[name].dims, np.full(ds[name].shape, "x"))}) \
            if name not in ds.dims else ds  # fmt: skip
    if kind == "truncate":
        return ds.isel(station=slice(0, index % 3))
    return ds


CHANGES = st.lists(
    st.tuples(
        st.sampled_from(["drop", "set", "fill", "repeat", "relabel", "text", "truncate"]),
        st.sampled_from(VARIABLES),
        NUMBERS,
        st.integers(0, 10**6),
    ),
    min_size=1,
    max_size=3,
)


@settings(
    max_examples=1000,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(CHANGES)
def test_generated_modal_files_validate_or_name_the_file(modes, changes):
    ds = modes.copy(deep=True)
    for change in changes:
        ds = _apply(ds, change)
    try:
        data = modal_file_from_dataset(ds, Path("fuzz.nc"))
    except ScenarioError as exc:
        assert str(exc).startswith("bridge.path: fuzz.nc ") and "\n" not in str(exc)
    else:
        assert np.all(np.isfinite(data.frequency)) and np.all(data.frequency > 0)
        assert np.all(np.isfinite(data.node_shape))
        if data.damping_ratio is not None:
            assert np.all((data.damping_ratio >= 0) & (data.damping_ratio < 1))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("fill", "shape", 0.0, 0), "mode 1: its shape is zero at every station"),
        (("repeat", "frequency", 0.0, 2), "modes 3 and 4 are the same mode"),
        (("set", "slope", np.nan, 7), "has slopes that are not finite"),
        (("set", "station_x", np.nan, 3), "stations"),
        (("set", "damping_ratio", 5.0, 0), "damping ratios"),
        (("relabel", "shape", 0.0, 0), "component"),
        (("fill", "energy_share", 2.0, 0), "energy shares"),
    ],
)
def test_each_fault_of_a_modal_file_is_named(modes, change, message):
    with pytest.raises(ScenarioError, match="^bridge.path: fuzz.nc ") as info:
        modal_file_from_dataset(_apply(modes.copy(deep=True), change), Path("fuzz.nc"))
    assert message in str(info.value)


def test_the_unchanged_file_passes_and_a_repeated_frequency_with_its_own_shape_too(modes):
    """Repeated eigenvalues are physical (symmetric structures): equal frequencies with
    different shapes are two modes."""
    assert modal_file_from_dataset(modes, Path("fuzz.nc")).frequency.size == 4
    twin = modes.copy(deep=True)
    f = twin["frequency"].values.copy()
    f[1] = f[0]
    assert modal_file_from_dataset(twin.assign(frequency=("mode", f)), Path("f.nc")).frequency[1] \
        == f[0]  # fmt: skip
