"""The compiled search of the deck's envelope: the largest |value| of each row and its instant."""

from __future__ import annotations

import numba


@numba.njit(cache=True)
def raise_envelope(block, mask, time, best, when):  # pragma: no cover - compiled
    """Raise the envelope by one block of samples.

    Parameters
    ----------
    block : ndarray, shape (n_point, n_block)
        Values of each point at the block's instants (a matrix product's rows).
    mask : ndarray of bool, shape (n_block,)
        Which instants count (the train on the bridge).
    time : ndarray, shape (n_block,)
        [s] The block's instants.
    best, when : ndarray, shape (n_point,)
        The envelope so far and the instant of each value, updated in place: a value counts when
        it exceeds the envelope, so the instant is the first at which the largest occurs.
    """
    for p in range(block.shape[0]):
        top, at = best[p], when[p]
        for k in range(block.shape[1]):
            if mask[k]:
                value = abs(block[p, k])
                if value > top:
                    top, at = value, time[k]
        best[p], when[p] = top, at
