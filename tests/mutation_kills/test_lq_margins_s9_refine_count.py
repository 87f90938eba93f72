"""``return_difference_minimum``'s ``n_refine`` (gncrepro.lq.margins): "how many of the lowest
local minima on the grid are refined", by default 3. Four lightly damped modes (1 to 4 rad/s)
under destabilising velocity feedback give four dips of ``|1 + L(jw)|``; on the given grid the
deepest dip (4 rad/s, ``0.2464``) is sampled far from its bottom, so it is the *fourth*
lowest grid minimum: the default refines the three others (least ``0.4993`` at 1 rad/s), four
refinements find it. Both values are checked against a dense brute-force grid.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401 (imported by the refinement: here at collection, not in a test)

from gncrepro.lq.margins import return_difference_minimum


def _plant():
    zeta, n = 0.05, 8
    A = np.zeros((n, n))
    for i, w in enumerate([1.0, 2.0, 3.0, 4.0]):
        A[2 * i : 2 * i + 2, 2 * i : 2 * i + 2] = [[0.0, 1.0], [-w * w, -2 * zeta * w]]
    B = np.zeros((n, 1))
    B[1::2, 0] = 1.0
    K = np.zeros((1, n))
    K[0, 1::2] = [-0.05, -0.05, -0.05, -0.3]
    return A, B, K


def _dense_minimum(A, B, K, lo, hi):
    """Brute force: ``min |1 + K (jwI - A)^-1 B|`` on 20001 points of ``[lo, hi]``."""
    w = np.linspace(lo, hi, 20001)
    S = 1j * w[:, None, None] * np.eye(A.shape[0]) - A
    L = (K @ np.linalg.solve(S, np.broadcast_to(B, (w.size, *B.shape))))[:, 0, 0]
    return np.abs(1 + L).min()


@pytest.fixture(scope="module")
def case():
    A, B, K = _plant()
    # three dips sampled at their bottoms (1.0014, 2.0022, 3.0084), the fourth at 3.6 only
    om = np.array([0.5, 0.8, 1.0014, 1.3, 1.7, 2.0022, 2.4, 2.7, 3.0084, 3.3, 3.45, 3.6, 4.6, 5])
    return A, B, K, om


def test_the_default_refines_the_three_lowest_grid_minima(case):
    A, B, K, om = case
    sigma, w, _, curve = return_difference_minimum(A, B, K, om)
    interior = [j for j in range(1, om.size - 1) if curve[j] <= min(curve[j - 1], curve[j + 1])]
    assert len(interior) == 4 and np.argmax(curve[interior]) == 3  # the 4 rad/s dip: 4th
    # the best of the three refined dips: the one at 1 rad/s (brute force, 2e-5 spacing: the
    # dip's curvature leaves the sampled minimum within 1e-6 of the true one)
    assert sigma == pytest.approx(_dense_minimum(A, B, K, 0.8, 1.3), abs=1e-6)
    assert w == pytest.approx(1.0014, abs=1e-3)


def test_four_refinements_find_the_deepest_dip(case):
    A, B, K, om = case
    sigma, w, _, _ = return_difference_minimum(A, B, K, om, n_refine=4)
    assert sigma == pytest.approx(_dense_minimum(A, B, K, 3.6, 4.6), abs=1e-6)
    assert sigma < 0.3 and w == pytest.approx(3.99, abs=1e-2)
