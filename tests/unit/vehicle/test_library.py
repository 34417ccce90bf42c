"""The vehicle library: every entry loads, with a unit and a source for every parameter."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from wvb.vehicle import assembly, planar
from wvb.vehicle.library import vehicle_names
from wvb.vehicle.modes import body_bogie_modes
from wvb.vehicle.parameters import PARAMETERS, load_vehicle

NAMES = vehicle_names()
# a source cites a reference key ([P], [STD], [I1998], ...) or says it is an estimate or assumption
SOURCED = re.compile(r"\[[A-Z][\w-]*\]|estimate|assum", re.IGNORECASE)


def test_the_library_has_the_issues_vehicles():
    assert {"ICE3", "ICE3-trailer", "locomotive", "passenger-coach", "manchester-benchmark"} <= set(
        NAMES
    )


@pytest.mark.parametrize("name", NAMES)
def test_every_entry_loads_with_units_sources_and_positive_frequencies(name):
    p = load_vehicle(name)
    assert set(p.values) == set(PARAMETERS)
    assert all(p.units[k] == PARAMETERS[k][0] for k in PARAMETERS)
    unsourced = [k for k in PARAMETERS if not SOURCED.search(p.sources[k])]
    assert not unsourced, f"{name}: no reference key and not marked an estimate: {unsourced}"
    assert p.aero.statement and p.aero.side_area.value > 0
    modes = body_bogie_modes(p)
    f = [m["frequency"] for m in modes]
    assert len(f) == 15 and min(f) > 0 and f == sorted(f)


@pytest.mark.parametrize("name", NAMES)
def test_matrices_are_symmetric_and_the_mass_positive_definite(name):
    p = load_vehicle(name)
    for M, C, K in (assembly.full_3d(p), planar.planar(p)):
        for A in (M, C, K):
            np.testing.assert_allclose(A, A.T, atol=1e-9 * np.abs(A).max())
        assert np.linalg.eigvalsh(M).min() > 0


def test_ice3_is_the_papers_table_2():
    p = load_vehicle("ICE3")
    table2 = {"body_mass": 48000, "bogie_mass": 3200, "wheelset_mass": 2400,
              "body_pitch_inertia": 2.3e6, "bogie_pitch_inertia": 7200,
              "primary_vertical_stiffness": 1.04e6, "secondary_vertical_stiffness": 0.4e6,
              "primary_vertical_damping": 30000, "secondary_vertical_damping": 45000,
              "half_wheelbase": 1.25, "half_bogie_distance": 8.6875,
              "car_length": 24.775}  # fmt: skip
    assert all(p.values[k] == v for k, v in table2.items())


def test_wvb_vehicle_writes_the_contracts_vehicle_json(wvb_cli, tmp_path):
    result = wvb_cli("vehicle", "ICE3", "-o", tmp_path)
    assert result.exit_code == 0, result.stderr
    data = json.loads((tmp_path / "vehicle.json").read_text())
    assert data["name"] == "ICE3" and data["dof"] == 23
    assert [m["type"] for m in data["modes"]].count("body-bounce") == 1
    assert data["critical_speed_kmh"] > 330.0
    assert "body-bounce" in result.stdout
