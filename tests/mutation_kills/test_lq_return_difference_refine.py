"""The refined minimum of the return difference against a closed form, on user grids that make
the refinement matter (mutation kills of margins.return_difference_minimum).

For one input ``I + K (sI - A)^-1 B = det(sI - A + B K) / det(sI - A)``, so ``sigma_min`` on
the axis is ``|p_cl(jw) / p_ol(jw)|`` of the two characteristic polynomials: evaluated here with
``numpy.polyval`` and minimised by a dense scan plus scipy's bounded search, independently of
the function's resolvent solves. The plant has two modes (1 and 4 rad/s, zeta 0.5) and ``K``
takes damping away from both: two dips, the lower one (0.1768 near 1.099 rad/s) sampled badly
by the coarse grids below.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from gncrepro.lq.loop_margins import frequency_grid
from gncrepro.lq.margins import return_difference_minimum

A = np.zeros((4, 4))
for _i, (_w, _z) in enumerate([(1.0, 0.5), (4.0, 0.5)]):
    A[2 * _i, 2 * _i + 1] = 1.0
    A[2 * _i + 1, 2 * _i] = -(_w**2)
    A[2 * _i + 1, 2 * _i + 1] = -2 * _z * _w
B = np.array([[0.0], [1.0], [0.0], [1.0]])
K = np.array([[0.0, -0.8, 0.0, -3.0]])
P_OL, P_CL = np.poly(A), np.poly(A - B @ K)


def _sigma(w):
    return np.abs(np.polyval(P_CL, 1j * w) / np.polyval(P_OL, 1j * w))


def _true_minimum():
    w = np.linspace(0.01, 10.0, 20001)
    j = int(np.argmin(_sigma(w)))
    res = minimize_scalar(
        _sigma, bounds=(w[j - 1], w[j + 1]), method="bounded", options={"xatol": 1e-12}
    )
    return res.fun, res.x


SIGMA, W_MIN = _true_minimum()


# the dip at 1.099 seen only at 0.8 and 1.6 (0.542, 0.464), the one at 3.63 (true 0.226) at
# four points below those: only refining the two lowest *local minima* finds the deeper dip
COARSE = np.array([0.0, 0.3, 0.8, 1.6, 2.5, 3.1, 3.4, 3.9, 4.3, 6.0, 9.0])


@pytest.mark.parametrize(
    ("grid", "n_refine"),
    [
        (COARSE, 2),
        (np.array([0.0, 1.2, 2.0, 9.0]), 1),  # the minimum next to w = 0, and below 1.2
        (np.array([0.3, 1.2, 2.0]), 1),  # the middle of three points
        # a repeated grid point (a tie) on either side of the minimum: the refinement must
        # start from the copy whose neighbours bracket it
        (np.array([0.3, 1.05, 1.05, 1.3]), 3),
        (np.array([0.3, 1.2, 1.2, 2.0]), 3),
    ],
)
def test_refined_minimum_is_the_true_one(grid, n_refine):
    sigma, w, omega, curve = return_difference_minimum(A, B, K, grid, n_refine=n_refine)
    np.testing.assert_array_equal(omega, grid)
    # the curve: resolvent solves against polynomial ratios of a well-conditioned plant
    np.testing.assert_allclose(curve, _sigma(grid), rtol=1e-12)
    # both minimisers stop at xatol 1e-10 .. 1e-12 in (log) w at a smooth minimum, where the
    # value is flat to second order: 1e-9 on sigma, 1e-4 on w
    np.testing.assert_allclose(sigma, SIGMA, rtol=1e-9)
    np.testing.assert_allclose(w, W_MIN, rtol=1e-4)


def test_minimum_on_a_grid_without_an_interior_minimum():
    grid = np.array([0.3, 0.6, 0.9])  # sigma decreasing over it: nothing to refine
    sigma, w, _, curve = return_difference_minimum(A, B, K, grid)
    assert sigma == curve.min() == curve[-1] and w == 0.9


def test_default_grid_is_that_of_the_open_and_closed_loop_eigenvalues():
    _, _, omega, _ = return_difference_minimum(A, B, K)
    ref = frequency_grid(np.linalg.eigvals(A), np.linalg.eigvals(A - B @ K))
    np.testing.assert_array_equal(omega, ref)
    assert omega[0] == 0.0


@pytest.mark.parametrize(
    ("diag", "zero_kept"),
    [
        # the singularity test is |lambda|_min <= 1e-12 max(1, max |A_ij|) (the code's
        # tolerance), checked at its boundary and on both sides of the max(1, .)
        ([-1e-12, -1.0], False),
        ([-1e-12, -10.0], False),
        ([-1.5e-12, -1.0], True),
        ([-1.5e-12, -0.5], True),
    ],
)
def test_zero_left_out_of_the_default_grid_only_for_a_singular_A(diag, zero_kept):
    Ad = np.diag(diag)
    Bd, Kd = np.ones((2, 1)), np.array([[0.5, 0.5]])
    _, _, omega, _ = return_difference_minimum(Ad, Bd, Kd)
    assert (0.0 in omega) == zero_kept


def test_a_longdouble_grid_is_the_double_one():
    grid = COARSE[1:]
    got = return_difference_minimum(A, B, K, grid.astype(np.longdouble), n_refine=2)
    ref = return_difference_minimum(A, B, K, grid, n_refine=2)
    assert got[2].dtype == np.float64
    assert got[:2] == ref[:2]
    np.testing.assert_array_equal(got[3], ref[3])
