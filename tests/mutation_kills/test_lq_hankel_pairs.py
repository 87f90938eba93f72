"""``pair_hankel_values``: exact Hankel singular values paired with the modes by rank of their
Eq. 15 values (mutation kills; the documented contract, worked by hand)."""

from __future__ import annotations

import numpy as np

from gncrepro.lq.gramians import pair_hankel_values


def test_pairs_by_rank_of_eq15():
    # descending exact: 7, 6 | 3.25, 2.75 | 1, 0.5 -> means 6.5, 3.0, 0.75, given to the modes
    # in descending order of Eq. 15 (mode 1, mode 2, mode 0)
    got = pair_hankel_values([1.0, 0.5, 3.25, 7.0, 2.75, 6.0], [0.7, 6.4, 3.1])
    assert got.tolist() == [0.75, 6.5, 3.0]  # sums and halves of these numbers are exact


def test_single_precision_values_are_averaged_in_double():
    # 2**24 + 1 is not a float32: the mean of the pair (2**24, 1) is 8388608.5 in float64
    exact = np.array([2.0**24, 1.0, 0.5, 0.25], dtype=np.float32)
    assert pair_hankel_values(exact, [2.0, 1.0]).tolist() == [8388608.5, 0.375]
