"""Kill tests (docs/mutation.md) for the public Riccati entry points (``care``, ``lqr``,
``kalman`` in lq/riccati/solve.py): full (non-diagonal) weights against scipy's solver, each
tolerance refused by name, and the name in the messages."""

import numpy as np
import pytest
import scipy.linalg as sl

from gncrepro.lq.riccati.solve import RiccatiError, care, kalman, lqr

RNG = np.random.default_rng(3)
A = RNG.standard_normal((4, 4))
B = RNG.standard_normal((4, 2))
M = RNG.standard_normal((2, 2))
R_FULL = M @ M.T + 0.5 * np.eye(2)  # symmetric > 0, far from diagonal


def test_lqr_with_a_full_input_weight_matches_scipy():
    """``K = R^-1 B^T P`` with a full ``R`` (the gain's triangular solves with the Cholesky
    factor of ``R`` in the right orientation) against ``scipy.linalg.solve_continuous_are``
    and an explicit solve (``rtol=1e-10``: both are backward stable on this well-conditioned
    problem, and the residual bound is 1e-10)."""
    K, P = lqr(A, B, np.eye(4), R_FULL)[:2]
    P_ref = sl.solve_continuous_are(A, B, np.eye(4), R_FULL)
    np.testing.assert_allclose(P, P_ref, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(K, np.linalg.solve(R_FULL, B.T @ P_ref), rtol=1e-10, atol=1e-12)


def test_kalman_with_a_full_sensor_noise_matches_the_dual_lqr():
    """``L = S C^T V^-1`` with ``S`` the dual Riccati solution (``A^T, C^T``), full ``V``,
    against scipy (``rtol=1e-10``, as above)."""
    C = RNG.standard_normal((2, 4))
    L, S = kalman(A, np.eye(4), C, np.eye(4), R_FULL)[:2]
    S_ref = sl.solve_continuous_are(A.T, C.T, np.eye(4), R_FULL)
    np.testing.assert_allclose(S, S_ref, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(L, S_ref @ C.T @ np.linalg.inv(R_FULL), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("solver", ["care", "lqr", "kalman"])
@pytest.mark.parametrize("tol", ["residual_tol", "correction_tol", "error_tol"])
def test_each_tolerance_is_refused_by_name_before_any_work(solver, tol):
    args = {
        "care": (care, (A, B, np.eye(4), R_FULL)),
        "lqr": (lqr, (A, B, np.eye(4), R_FULL)),
        "kalman": (kalman, (A, np.eye(4), B.T, np.eye(4), R_FULL)),
    }
    fun, a = args[solver]
    for bad in (0.0, -1e-3, float("nan")):
        with pytest.raises(ValueError, match=rf"^{tol} must be a finite number > 0"):
            fun(*a, **{tol: bad})


def test_the_messages_name_lqr_by_default_and_the_caller_given_name():
    """An unstabilisable pair (an unstable mode ``B`` cannot reach): ``care`` names "lqr" in
    its error by default (its documented default ``name``), and the name given otherwise."""
    A_u = np.diag([1.0, -1.0])
    B_u = np.array([[0.0], [1.0]])
    with pytest.raises(RiccatiError, match=r"^lqr"):
        care(A_u, B_u, np.eye(2), 1.0)
    with pytest.raises(RiccatiError, match=r"^kalman"):
        care(A_u, B_u, np.eye(2), 1.0, name="kalman")
    with pytest.raises(RiccatiError, match=r"^lqr"):
        lqr(A_u, B_u, np.eye(2), 1.0)
