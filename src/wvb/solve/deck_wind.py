"""The deck's wind loads in modal coordinates: the projection of the per-length forces on the modes.

`wvb.wind.deck_forces` gives drag (+y), lift (+z) and moment (+rx) per unit length at the wind
stations. Between stations the load is taken linear (the stations' hat functions), and the modal
force of mode r is the work-conjugate integral over the deck

    F_r(t) = integral of (v_r f_y + w_r f_z + rx_r m_x) dx

with the spine shapes v, w, rx of the bridge's own sampling (`wvb.bridge.sample_spine`). The
integrand is piecewise polynomial (a cubic shape times a linear hat) between the union of spine
nodes and stations, so 3-point Gauss-Legendre on each piece (exact to degree 5) integrates it
exactly. The same quadrature gives the modal aerodynamic damping and stiffness matrices
integral of phi^T C_ae phi dx of the self-excited forces (`wvb.solve.self_excited`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from wvb.bridge import ModalBasis, sample_spine

Array = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class DeckQuadrature:
    """Quadrature points along the deck: positions, weights, spine shapes, station hat values."""

    x: Array  # (n_pt,) m
    weight: Array  # (n_pt,) m
    shape: Array  # (n_mode, n_pt, 3) spine v, w, rx per unit modal coordinate
    hat: Array  # (n_pt, n_s) the stations' linear interpolation weights


def deck_quadrature(basis: ModalBasis, station_x: Array) -> DeckQuadrature:
    """3-point Gauss-Legendre on every piece between spine nodes and stations."""
    breaks = np.unique(np.concatenate([basis.node_x, station_x]))
    breaks = breaks[(breaks >= 0.0) & (breaks <= basis.length)]
    g, gw = np.polynomial.legendre.leggauss(3)
    lo, hi = breaks[:-1, None], breaks[1:, None]
    x = (0.5 * (lo + hi) + 0.5 * (hi - lo) * g[None, :]).ravel()
    weight = (0.5 * (hi - lo) * gw[None, :]).ravel()
    n_s = station_x.size
    hat = np.zeros((x.size, n_s))
    k = np.clip(np.searchsorted(station_x, x, side="right") - 1, 0, n_s - 2)
    b = (x - station_x[k]) / (station_x[k + 1] - station_x[k])
    rows = np.arange(x.size)
    hat[rows, k] = 1.0 - b
    hat[rows, k + 1] = b
    return DeckQuadrature(x, weight, sample_spine(basis, x), hat)


def projection(quad: DeckQuadrature) -> Array:
    """W (n_mode, n_s, 3): modal force of mode r = sum over stations s and components c of
    W[r, s, c] f[s, c], for station loads f (n_s, 3) per unit length, linear between stations.

    W[r, s, c] = sum over points p of weight_p shape[r, p, c] hat[p, s] (one matrix product per
    mode)."""
    weighted = quad.shape * quad.weight[None, :, None]  # (n_mode, n_pt, 3)
    return np.ascontiguousarray((weighted.transpose(0, 2, 1) @ quad.hat).transpose(0, 2, 1))


def modal_loads(W: Array, forces: Array) -> Array:
    """[N sqrt(kg)^-1 ...] Modal forces (n_t, n_mode) of station loads (n_t, n_s, 3)."""
    return forces.reshape(forces.shape[0], -1) @ W.reshape(W.shape[0], -1).T


def modal_matrix(quad: DeckQuadrature, per_length: Array) -> Array:
    """integral of phi^T A phi dx (n_mode, n_mode) for a per-length matrix A (3, 3) on
    (lateral, vertical, torsion): sum over points p and components c, d of weight_p
    phi[r, p, c] A[c, d] phi[s, p, d]."""
    phi = quad.shape  # (n_mode, n_pt, 3)
    left = (phi * quad.weight[None, :, None]).reshape(phi.shape[0], -1)
    right = (phi @ np.asarray(per_length).T).reshape(phi.shape[0], -1)  # A phi at every point
    return left @ right.T
