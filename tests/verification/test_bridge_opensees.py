"""wvb's FE against OpenSeesPy on the same small 3D cable-stayed model, and the OpenSeesPy import.

Same idealisation in both programs: lumped nodal masses only, elastic beams, linear truss cables
(no sag, no pretension stiffness), rigid links from the spine to the cable anchors, an equal-DOF
bearing of the deck on the tower. OpenSeesPy is an independent implementation of the same
matrices, so the frequencies must agree to round-off; the test allows 0.5 % (the issue's figure).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from wvb.bridge.fe.modal import solve_modes
from wvb.bridge.fe.model import BeamSection, FrameBuilder

ops = pytest.importorskip("openseespy.opensees")

DECK = dict(E=2.06e11, G=7.9e10, A=1.2, Iy=8.0, Iz=60.0, J=10.0)
TOWER = dict(E=3.45e10, G=1.44e10, A=20.0, Iy=100.0, Iz=60.0, J=80.0)
CABLE_E, CABLE_A = 1.95e11, 0.008
DECK_MASS, DECK_INERTIA, TOWER_MASS, TINY = 1.5e5, 6.0e6, 5.2e5, 1.0
DECK_X = np.arange(0.0, 241.0, 10.0)
TOWER_Z = np.arange(-40.0, 61.0, 10.0)
ANCHORS = [(x, z) for x, z in zip((100, 80, 60, 40, 20), (20, 30, 40, 50, 60), strict=True)]
ANCHORS += [(240 - x, z) for x, z in ANCHORS]


def _layout():
    """Nodes (tag -> xyz), beams, cables, rigid links, masses: one description for both codes."""
    nodes, beams, cables, links, masses = {}, [], [], [], {}
    for i, x in enumerate(DECK_X):
        nodes[1 + i] = (x, 0.0, 0.0)
        masses[1 + i] = (DECK_MASS,) * 3 + (DECK_INERTIA, TINY, TINY)
    beams += [(1 + i, 2 + i, DECK, (0.0, 0.0, 1.0)) for i in range(len(DECK_X) - 1)]
    for k, z in enumerate(TOWER_Z):
        nodes[100 + k] = (120.0, 0.0, z)
        if k:
            masses[100 + k] = (TOWER_MASS,) * 3 + (TINY,) * 3
    beams += [(100 + k, 101 + k, TOWER, (1.0, 0.0, 0.0)) for k in range(len(TOWER_Z) - 1)]
    tag = 200
    for x, z in ANCHORS:
        deck, tower = 1 + int(round(x / 10)), 100 + int(round((z + 40) / 10))
        for y in (-6.0, 6.0):
            nodes[tag], nodes[tag + 1] = (x, y, 0.0), (120.0, y / 4.0, z)
            links += [(deck, tag), (tower, tag + 1)]
            cables.append((tag, tag + 1))
            tag += 2
    return nodes, beams, cables, links, masses


BEARING = (13, 104)  # deck node at x = 120 m and the tower node at z = 0: uy, uz shared


def _wvb_frequencies(n: int) -> np.ndarray:
    nodes, beams, cables, links, masses = _layout()
    b = FrameBuilder()
    index = {tag: b.node(*xyz) for tag, xyz in nodes.items()}
    for i, j, s, v in beams:
        b.beam(index[i], index[j], BeamSection(**s, mass=0.0, inertia=0.0), v)
    for i, j in cables:
        b.truss(index[i], index[j], CABLE_E, CABLE_A, 0.0)
    for master, slave in links:
        b.rigid_link(index[master], index[slave])
    for tag, m in masses.items():
        b.mass(index[tag], m)
    b.couple(index[BEARING[0]], index[BEARING[1]], (1, 2))
    b.fix(index[1], (0, 1, 2, 3))
    b.fix(index[len(DECK_X)], (1, 2, 3))
    b.fix(index[100])
    model = b.build([index[1 + i] for i in range(len(DECK_X))])
    return solve_modes(model, n_modes=n).frequency


def _opensees_frequencies(n: int) -> np.ndarray:
    nodes, beams, cables, links, masses = _layout()
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    for tag, xyz in nodes.items():
        ops.node(tag, *xyz)
    for tag, m in masses.items():
        ops.mass(tag, *m)
    ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
    ops.geomTransf("Linear", 2, 1.0, 0.0, 0.0)
    for k, (i, j, s, v) in enumerate(beams):
        transf = 1 if v == (0.0, 0.0, 1.0) else 2
        args = (s["A"], s["E"], s["G"], s["J"], s["Iy"], s["Iz"], transf)
        ops.element("elasticBeamColumn", 1 + k, i, j, *args)
    ops.uniaxialMaterial("Elastic", 1, CABLE_E)
    for k, (i, j) in enumerate(cables):
        ops.element("Truss", 1000 + k, i, j, CABLE_A, 1)
    for master, slave in links:
        ops.rigidLink("beam", master, slave)
    ops.equalDOF(BEARING[0], BEARING[1], 2, 3)
    ops.fix(1, 1, 1, 1, 1, 0, 0)
    ops.fix(len(DECK_X), 0, 1, 1, 1, 0, 0)
    ops.fix(100, 1, 1, 1, 1, 1, 1)
    ops.constraints("Transformation")
    return np.sqrt(np.array(ops.eigen("-fullGenLapack", n))) / (2 * np.pi)


def test_fe_against_opensees_on_a_small_cable_stayed_model():
    """First ten frequencies of the same model in wvb and in OpenSeesPy."""
    ours, theirs = _wvb_frequencies(10), _opensees_frequencies(10)
    # tol 0.5 % (the issue's); the same matrices agree to about 1e-9
    np.testing.assert_allclose(ours, theirs, rtol=5e-3)
    assert np.abs(ours / theirs - 1).max() < 1e-6


SCRIPT = """
import openseespy.opensees as ops
ops.wipe()
ops.model("basic", "-ndm", 3, "-ndf", 6)
for i in range(41):
    ops.node(i + 1, 2.0 * i, 0.0, 0.0)
    ops.mass(i + 1, 4000.0, 4000.0, 4000.0, 2.0e4, 0.0, 0.0)
ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
for i in range(40):
    ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, 0.8, 2.1e11, 8.1e10, 0.9, 0.25, 2.0, 1)
ops.fix(1, 1, 1, 1, 1, 0, 0)
ops.fix(41, 0, 1, 1, 1, 0, 0)
"""


def test_opensees_import_path(tmp_path: Path):
    """The OpenSeesPy source on a model of its own: frequencies, shapes, their normalisation."""
    from wvb.bridge.opensees_process import opensees_modes

    script = tmp_path / "beam.py"
    script.write_text(SCRIPT, encoding="utf-8")
    deck = list(range(1, 42))
    imported = opensees_modes(script, deck, n_modes=8, max_frequency=None)
    ns: dict = {}
    exec(SCRIPT, ns)  # the same model, analysed directly
    direct = np.sqrt(np.array(ops.eigen(8))) / (2 * np.pi)
    np.testing.assert_allclose(imported.frequency, direct, rtol=1e-10)
    # shapes equal OpenSees' own to a sign, and phi^T M phi = 1 with the nodal masses
    for r in range(8):
        own = np.array([ops.nodeEigenvector(n, r + 1) for n in deck])
        sign = np.sign(np.vdot(own, imported.node_shape[r]))
        scale = np.sqrt(np.sum(4000.0 * own[:, :3] ** 2) + np.sum(2.0e4 * own[:, 3] ** 2))
        np.testing.assert_allclose(imported.node_shape[r], sign * own / scale, atol=1e-12)
        m = imported.node_shape[r]
        assert np.sum(4000.0 * m[:, :3] ** 2) + np.sum(2.0e4 * m[:, 3] ** 2) == pytest.approx(1.0)
    # a simply supported beam: node_x from the first deck node, the deck's length 80 m
    assert imported.node_x[0] == 0.0 and imported.node_x[-1] == pytest.approx(80.0)
    assert np.allclose(imported.energy_share.sum(axis=1), 1.0)
