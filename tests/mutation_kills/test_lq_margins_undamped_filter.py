"""Which points leave the return-difference grid (gncrepro.lq.margins.return_difference_minimum,
its docstring): with ``s = max(1, max |eig A|)``, the frequencies of undamped modes (magnitude
above ``1e-12 s``, real part within ``1e-12 s`` of 0) and every point within ``1e-12 s`` of
them; a damped mode's frequency and the points near a zero eigenvalue stay.  The returned grid
is part of the result (the curve is evaluated on it)."""

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.margins import return_difference_minimum


def _pair(re, im):
    return np.array([[re, im], [-im, re]])  # eigenvalues re +- j im


def _loop(A):
    n = A.shape[0]
    B = np.zeros((n, 1))
    B[1::2, 0] = 1.0
    K = np.ones((1, n))
    return A, B, K


def test_a_mode_damped_by_1_5e_12_keeps_its_frequency_on_the_grid():
    # s = 1 (|eig| = 1): |Re| = 1.5e-12 > 1e-12 s, a damped mode: its frequency stays
    A, B, K = _loop(_pair(-1.5e-12, 1.0))
    w_mode = float(np.abs(np.linalg.eigvals(A).imag).max())
    _, _, grid, curve = return_difference_minimum(A, B, K, n_refine=0)
    assert np.any(grid == w_mode)
    assert np.all(np.isfinite(curve))


def test_an_undamped_mode_at_1000_rad_s_leaves_the_grid_with_its_neighbours():
    # s = 1000: |Re| = 5e-10 <= 1e-12 s = 1e-9, undamped; a user's points within 1e-9 of its
    # frequency leave, one 2e-9 away stays (a relative 1e-12 of s, not 1e-12 / s)
    A, B, K = _loop(_pair(-5e-10, 1000.0))
    w_mode = float(np.abs(np.linalg.eigvals(A).imag).max())
    near, far = w_mode + 5e-10, w_mode + 2e-9
    _, _, grid, _ = return_difference_minimum(A, B, K, omega=[1.0, w_mode, near, far], n_refine=0)
    assert list(grid) == [1.0, far]
    _, _, grid, _ = return_difference_minimum(A, B, K, n_refine=0)
    assert not np.any(np.abs(grid - w_mode) <= 1e-9)


def test_a_tiny_undamped_pair_counts_as_zero_and_the_low_grid_stays():
    # |eig| = 1e-10 <= 1e-12 s (s = 1000): the pair counts as a zero eigenvalue (w = 0 leaves,
    # A being singular to 1e-12 max |A_ij|), not as an undamped mode, so the default grid keeps
    # its points below 1e-9 (from min |eig| / 100 = 1e-12 on)
    A, B, K = _loop(sla.block_diag(_pair(0.0, 1e-10), _pair(-1.0, 1000.0)))
    _, _, grid, curve = return_difference_minimum(A, B, K, n_refine=0)
    assert grid.min() == pytest.approx(1e-12, rel=1e-9)
    assert np.count_nonzero(grid < 1e-9) > 100
    assert np.all(np.isfinite(curve))
