"""A modal basis from an OpenSeesPy model: wvb runs the user's script, then the eigen-analysis.

The script builds a 3D model (ndm 3, ndf 6) in OpenSeesPy's domain; `deck_nodes` names the deck
spine's nodes in order along the global X axis. wvb calls `ops.eigen` as a user would (the default
solver), reads each mode's translations and rotations at the deck nodes, and normalises the modes
with OpenSees' own mass matrix (extracted with the `GimmeMCK` integrator, which holds nodal and
element masses alike). The deck's lumped masses for the energy shares are the deck nodes' nodal
masses, or, where the deck carries none, the row sums of that mass matrix at the deck nodes.
"""

from __future__ import annotations

import contextlib
import os
import runpy
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from wvb.bridge.energy import energy_shares
from wvb.errors import ScenarioError

Array = NDArray[np.float64]
MASS_MATRIX_LIMIT = 6000  # equations up to which OpenSees' dense mass matrix is formed


@dataclass(frozen=True, slots=True)
class OpenSeesModes:
    """The modes of an OpenSeesPy model along its deck."""

    frequency: Array  # (n_mode,) Hz
    node_x: Array  # (n_node,) m from the first deck node
    node_shape: Array  # (n_mode, n_node, 6), mass-normalised
    energy_share: Array  # (n_mode, 4)


@contextlib.contextmanager
def _captured_output() -> Iterator[list[str]]:
    """Send what OpenSees prints (C++ streams on fds 1 and 2) to a buffer, returned at the end."""
    out: list[str] = []
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        sys.stdout.flush()
        sys.stderr.flush()
        try:
            os.dup2(tmp.fileno(), 1)
            os.dup2(tmp.fileno(), 2)
            yield out
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            tmp.seek(0)
            out.append(tmp.read().decode("utf-8", "replace"))


def _one_line(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return lines[-1] if lines else ""


def _openseespy():
    """The `openseespy.opensees` module, or an input error naming the extra that installs it."""
    try:
        import openseespy.opensees as ops
    except ImportError as exc:
        raise ScenarioError(
            "bridge.model = 'opensees' needs OpenSeesPy, an optional extra: pip install "
            f"'wvb[opensees]' (it also needs the system's BLAS and LAPACK) ({exc})"
        ) from None
    return ops


class _ScriptExit(Exception):
    """The script called os._exit, which would end the process at once, unexplained."""


@contextlib.contextmanager
def _exit_refused() -> Iterator[None]:
    """While a script runs, `os._exit` raises instead of ending the process."""
    real_exit = os._exit

    def refuse_exit(code: int = 0) -> None:
        raise _ScriptExit(f"the script called os._exit({code})")

    os._exit = refuse_exit  # type: ignore[assignment]
    try:
        yield
    finally:
        os._exit = real_exit  # type: ignore[assignment]


def run_script(script: Path):
    """Build the model of `script` in a fresh OpenSeesPy domain; returns the `ops` module.

    The script is Python run in this process: wvb runs it in a process of its own with a time
    limit and a cap on what it writes (`wvb.bridge.opensees_process`, docs/security.md).
    """
    ops = _openseespy()

    ops.wipe()
    error = None
    with _captured_output() as printed:
        try:
            with _exit_refused():
                runpy.run_path(str(script), run_name="__wvb_opensees__")
        except BaseException as exc:  # the script's own failure, whatever it is
            error = f"{type(exc).__name__}: {exc}"
    if error is not None:
        said, detail = _one_line(printed[0]) if printed else "", _one_line(error)
        if said and "See stderr output" in detail:  # OpenSeesPy's own error: say what it said
            detail = detail.replace("See stderr output", said)
        elif said and said not in detail:
            detail += f" (it printed: {said})"
        raise ScenarioError(f"bridge.script: {script.name} failed: {detail}")
    return ops


def deck_geometry(ops, deck_nodes: list[int]) -> Array:
    """[m] Positions of the deck nodes along X from the first one; checks they form the deck."""
    tags = set(ops.getNodeTags())
    missing = [n for n in deck_nodes if n not in tags]
    if missing:
        raise ScenarioError(
            f"bridge.deck_nodes: node {missing[0]} does not exist in the OpenSeesPy model"
            + (f" ({len(missing)} missing)" if len(missing) > 1 else "")
        )
    if ops.getNDM()[0] != 3 or any(ops.getNDF(n)[0] != 6 for n in deck_nodes[:1]):
        raise ScenarioError("bridge.script: the OpenSeesPy model must be 3D with 6 DOFs per node")
    xyz = np.array([ops.nodeCoord(n) for n in deck_nodes], dtype=np.float64)
    x = xyz[:, 0] - xyz[0, 0]
    if np.any(np.diff(x) <= 0):
        raise ScenarioError("bridge.deck_nodes: the nodes must rise along X, in order")
    off = np.abs(xyz[:, 1:] - xyz[0, 1:]).max()
    if off > 1e-6 * max(x[-1], 1.0):
        raise ScenarioError(
            "bridge.deck_nodes: the nodes must lie on one line along X "
            f"(Y and Z vary by {off:.3g} m)"
        )
    return x


def guard_band(k: int) -> int:
    """Modes to ask OpenSees' default (ARPACK) solver for, to get the first k of them right.

    Asked for exactly k, it can drop a member of a repeated eigenvalue at the end of its window
    (three equal spans' torsion modes: `ops.eigen(10)` returns two of the three, 15 all three).
    """
    return k + max(5, k // 2)


def _solve(ops, k: int) -> tuple[Array, str]:
    """The first k eigenvalues, asked with the guard band, else (a small model) exactly k."""
    error = ""
    for ask in (guard_band(k), k):
        ops.wipeAnalysis()  # a second ops.eigen on the same analysis fails ("no EigenSOE")
        with _captured_output() as printed:
            try:
                lam = np.asarray(ops.eigen(ask), dtype=np.float64)[:k]
            except Exception as exc:  # OpenSeesPy raises its own error type
                lam, error = np.zeros(0), str(exc)
        if lam.size == k and np.all(np.isfinite(lam)) and np.all(lam > 0):
            return lam, ""
        error = error or _one_line(printed[0])
    return lam, error


def _eigen(ops, n_modes: int | None, max_frequency: float | None) -> Array:
    """[rad^2/s^2] OpenSees' eigenvalues: the first n_modes, or enough to pass max_frequency."""
    k = n_modes if n_modes is not None else 20
    while True:
        lam, error = _solve(ops, k)
        if error:
            raise ScenarioError(f"bridge.script: OpenSeesPy's eigen-analysis failed ({error})")
        if n_modes is not None or np.sqrt(lam[-1]) / (2 * np.pi) > max_frequency:
            return lam
        k *= 2


def _mass_matrix(ops) -> tuple[Array, dict[int, list[int]]] | None:
    """OpenSees' assembled mass matrix and each node's equation numbers (None if too large)."""
    ops.wipeAnalysis()
    ops.constraints("Transformation")
    ops.numberer("Plain")
    ops.system("FullGeneral")
    ops.algorithm("Linear")
    ops.integrator("GimmeMCK", 1.0, 0.0, 0.0)
    ops.analysis("Transient")
    with _captured_output():
        ops.analyze(1, 0.0)
    n = ops.systemSize()
    if n > MASS_MATRIX_LIMIT:
        return None
    M = np.array(ops.printA("-ret"), dtype=np.float64).reshape(n, n)
    return M, {tag: list(ops.nodeDOFs(tag)) for tag in ops.getNodeTags()}


def modes_in_this_process(
    script: Path, deck_nodes: list[int], n_modes: int | None, max_frequency: float | None
) -> OpenSeesModes:
    """Run the script and its eigen-analysis here; the mass-normalised modes along the deck.

    wvb calls it in a process of its own (`wvb.bridge.opensees_process.opensees_modes`).
    """
    ops = run_script(script)
    x = deck_geometry(ops, deck_nodes)
    lam = _eigen(ops, n_modes, max_frequency)
    if n_modes is None:
        lam = lam[lam <= (2 * np.pi * max_frequency) ** 2]
    tags = list(ops.getNodeTags())
    vectors = [
        {t: np.asarray(ops.nodeEigenvector(t, r + 1)) for t in tags} for r in range(lam.size)
    ]
    nodal_mass = np.array([ops.nodeMass(t)[:4] for t in deck_nodes], dtype=np.float64)
    system = _mass_matrix(ops)
    shape = np.array([[v[t][:6] for t in deck_nodes] for v in vectors]).reshape(-1, len(x), 6)
    if system is not None:
        M, eqs = system
        for r, v in enumerate(vectors):
            phi = np.zeros(M.shape[0])
            for t in tags:
                for d, eq in enumerate(eqs[t][:6]):
                    if eq >= 0:
                        phi[eq] = v[t][d]
            shape[r] /= np.sqrt(phi @ M @ phi)
        if not nodal_mass.any():
            nodal_mass = _lumped_rows(M, eqs, deck_nodes)
    return OpenSeesModes(
        frequency=np.sqrt(lam) / (2 * np.pi),
        node_x=x,
        node_shape=shape,
        energy_share=energy_shares(nodal_mass, shape),
    )


def _lumped_rows(M: Array, eqs: dict[int, list[int]], deck_nodes: list[int]) -> Array:
    """Row sums of M over the same component's equations, at the deck nodes' ux, uy, uz, rx."""
    component = np.full(M.shape[0], -1)
    for dofs in eqs.values():
        for d, eq in enumerate(dofs[:6]):
            if eq >= 0 and component[eq] < 0:
                component[eq] = d
    out = np.zeros((len(deck_nodes), 4))
    for k, tag in enumerate(deck_nodes):
        for d in range(4):
            eq = eqs[tag][d]
            if eq >= 0:
                out[k, d] = M[eq, component == d].sum()
    return out
