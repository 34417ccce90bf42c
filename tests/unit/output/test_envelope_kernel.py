"""The compiled envelope search against numpy's masked |max| and first argmax."""

from __future__ import annotations

import numpy as np

from wvb.output.envelope_kernel import raise_envelope


def _numpy_envelope(blocks, masks, times):
    best = np.zeros(blocks[0].shape[0])
    when = np.zeros_like(best)
    for block, mask, time in zip(blocks, masks, times, strict=True):
        values = np.where(mask[None, :], np.abs(block), 0.0)
        i = values.argmax(axis=1)
        value = values[np.arange(values.shape[0]), i]
        better = value > best
        best[better], when[better] = value[better], time[i[better]]
    return best, when


def test_blocks_give_numpy_masked_maxima_and_their_first_instants_bit_for_bit():
    rng = np.random.default_rng(7)
    blocks = [rng.standard_normal((40, 300)) for _ in range(4)]
    blocks[2][5, 10] = blocks[2][5, 20] = 9.0  # a tie: the first instant
    blocks[3][6] = -20.0  # the largest magnitude negative, in a block where it is masked out
    masks = [rng.random(300) > 0.3 for _ in range(4)]
    masks[2][[10, 20]] = True
    masks[3][:] = False
    times = [np.arange(300) * 0.01 + 3.0 * b for b in range(4)]
    best, when = np.zeros(40), np.zeros(40)
    for block, mask, time in zip(blocks, masks, times, strict=True):
        raise_envelope(block, mask, time, best, when)
    ref_best, ref_when = _numpy_envelope(blocks, masks, times)
    assert np.array_equal(best, ref_best) and np.array_equal(when, ref_when)
    assert best[5] == 9.0 and when[5] == times[2][10]


def test_a_fully_masked_history_leaves_the_envelope_at_zero():
    best, when = np.zeros(3), np.zeros(3)
    raise_envelope(np.ones((3, 5)), np.zeros(5, dtype=bool), np.arange(5.0), best, when)
    assert np.array_equal(best, np.zeros(3)) and np.array_equal(when, np.zeros(3))
