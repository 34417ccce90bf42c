"""The OpenSeesPy import's eigen-analysis against OpenSees' dense solver: a repeated eigenvalue
inside `n_modes`, and `max_frequency` beyond the first 20 modes.

Reference: `ops.eigen("-fullGenLapack", n)`, the same matrices solved densely. A three-span
continuous girder of equal spans, each held in torsion at its supports, has each span's torsion
mode at one frequency: a triple eigenvalue (modes 7-9 here). Asked for exactly 10 (or 11), the
default ARPACK solver returns two of its members and goes on to the next mode (asked for 9 or 15,
all three); wvb asks with a guard band. With max_frequency, a second `ops.eigen` on the same
analysis failed before wvb wiped the analysis between calls.
Tolerance 1e-9 relative: the two solvers agree to round-off.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from wvb.bridge.opensees_process import opensees_modes

ops = pytest.importorskip("openseespy.opensees")

GIRDER = """
import openseespy.opensees as ops
ops.model("basic", "-ndm", 3, "-ndf", 6)
h, n = 2.5, 48
for i in range(n + 1):
    share = 0.5 if i in (0, n) else 1.0
    ops.node(i + 1, i * h, 0.0, 0.0)
    ops.mass(i + 1, *(share * 2.0e4 * h,) * 3, share * 2.6e5 * h, 0.0, 0.0)
ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
for i in range(n):
    ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, 7.0, 3.45e10, 1.44e10, 10.0, 5.4, 30.0, 1)
ops.fix(1, 1, 1, 1, 1, 0, 0)
for k in (17, 33, 49):
    ops.fix(k, 0, 1, 1, 1, 0, 0)
"""
DECK = list(range(1, 50))


def _dense(n: int) -> np.ndarray:
    """[Hz] The first n frequencies by OpenSees' dense solver."""
    ops.wipe()
    exec(GIRDER, {})
    return np.sqrt(np.array(ops.eigen("-fullGenLapack", n))) / (2 * np.pi)


@pytest.fixture()
def script(tmp_path: Path) -> Path:
    path = tmp_path / "girder.py"
    path.write_text(GIRDER, encoding="utf-8")
    return path


def test_a_repeated_eigenvalue_is_not_skipped(script):
    dense = _dense(10)
    assert dense[6] == pytest.approx(dense[8], rel=1e-9)  # the triple the test is about
    imported = opensees_modes(script, DECK, n_modes=10, max_frequency=None)
    np.testing.assert_allclose(imported.frequency, dense, rtol=1e-9)


def test_max_frequency_beyond_the_first_20_modes(script):
    dense = _dense(40)
    limit = 0.5 * (dense[29] + dense[30])  # 30 modes below it: two rounds of the search
    imported = opensees_modes(script, DECK, n_modes=None, max_frequency=limit)
    np.testing.assert_allclose(imported.frequency, dense[:30], rtol=1e-9)
