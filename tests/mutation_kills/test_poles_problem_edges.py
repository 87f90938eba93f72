"""Edges of the complete method's residual map (gncrepro.lq.poles.problem.Problem) checked
against their contracts: the Weierstrass correction of a target that an eigenvalue hits
exactly is zero; a failed Riccati solve is a FloatingPointError; a target whose imaginary part
is within 1e-12 max(1, |t|) of zero gets one real row (so there are n rows); stiffness is a
spread of MORE than STIFF_SPREAD; the admissible subspace drops the directions of X above
1e-10 of its largest singular value; and the Jacobian of a problem with real closed-loop
eigenvalues matches central finite differences without a warning."""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles.problem import STIFF_SPREAD, Problem, scaled_problem


def test_an_exact_hit_has_a_zero_correction():
    # P = 0: A_cl = A = diag(-1, -2) exactly, and the target -1 is hit exactly; the correction
    # (t_0 - lam_0)(t_0 - lam_1) / (t_0 - t_1) is 0 (the code keeps it finite with 1e-300)
    prob = Problem(np.diag([-1.0, -2.0]), np.eye(2), np.array([-1.0, -3.0]))
    r, _ = prob._residual(np.zeros((2, 2)))
    assert abs(r[0]) < 1e-290  # 1e-300 times O(1) factors
    # the other: (-3 + 1)(-3 + 2) / (-3 + 1) / max(1, 3) = -1/3 (to rounding)
    assert r[1] == pytest.approx(-1.0 / 3.0, rel=1e-15)


def test_a_failed_riccati_solve_is_a_floating_point_error():
    # B = 0, Q = 0: the Hamiltonian's eigenvalues are A's +-i, none in the open left half-plane
    prob = Problem(np.array([[0.0, 1.0], [-1.0, 0.0]]), np.zeros((2, 1)), np.array([-1.0, -2.0]))
    assert prob.riccati(np.zeros((2, 2))) is None
    with pytest.raises(FloatingPointError, match="Riccati solve failed"):
        prob.evaluate(np.zeros((2, 2)))


@pytest.mark.parametrize(
    "t",
    [
        # |Im| equal to the tolerance 1e-12 max(1, |t|) = 1e-12 (|t| rounds to 1)
        np.array([-1.0 + 1e-12j, -1.0 - 1e-12j, -0.5]),
        np.array([-1e3 + 1e-10j, -1e3 - 1e-10j, -3.0]),  # 1e-10 <= 1e-12 * 1e3
    ],
)
def test_near_real_targets_get_one_real_row_each(t):
    prob = Problem(np.diag([-1.0, -2.0, -4.0]), np.eye(3), t)
    assert prob.sel.tolist() == [0, 1, 2] and prob.isim.tolist() == [False, False, False]


def test_a_spread_of_exactly_stiff_spread_is_not_stiff():
    A, B = np.diag([-1.0, -2.0]), np.eye(2)
    assert not Problem(A, B, np.array([-1.0, -STIFF_SPREAD])).stiff
    assert Problem(A, B, np.array([-1.0, -2.0 * STIFF_SPREAD])).stiff


def test_admissible_subspace_uses_the_relative_rank_threshold():
    # balanced A is diagonal (D = 1); X has singular values 1e3 and 1e-8 (1e-11 relative:
    # below 1e-10, a rounding direction): only the first is removed from L's column space
    A = np.diag([-1.0, -2.0, -3.0, -4.0])
    X = np.zeros((4, 2))
    X[0, 0], X[1, 1] = 1e3, 1e-8
    prob, D, _ = scaled_problem(A, np.eye(4)[:, :2], np.eye(2), np.array([-1.0, -2, -3, -4]), X)
    np.testing.assert_array_equal(D, np.ones(4))
    assert prob.N.shape == (4, 3) and prob.constrained
    np.testing.assert_allclose(prob.N.T @ np.eye(4)[:, 0], 0.0, atol=1e-15)  # orthonormal


def test_jacobian_with_real_eigenvalues_matches_finite_differences_without_warnings():
    A = np.array([[-1.0, 0.5, 0.0], [0.0, -2.0, 0.3], [0.2, 0.0, -4.0]])
    B = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, 0.2]])
    prob = Problem(A, B, np.array([-1.5, -3.0, -5.0]))
    M = 0.3 * np.eye(3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # e.g. a ComplexWarning of a real buffer
        r, J, floor, state = prob.evaluate(M)
    assert not np.iscomplexobj(state["W"])  # all closed-loop eigenvalues real: real vectors
    h = 1e-6
    Jfd = np.empty_like(J)
    for j in range(M.size):
        dM = np.zeros(M.size)
        dM[j] = h
        rp = prob.evaluate(M + dM.reshape(M.shape), jacobian=False)[0]
        rm = prob.evaluate(M - dM.reshape(M.shape), jacobian=False)[0]
        Jfd[:, j] = (rp - rm) / (2 * h)
    # central differences: truncation ~h^2 |r'''| ~ 1e-12, rounding ~eps/h ~ 1e-10
    np.testing.assert_allclose(J, Jfd, rtol=0, atol=1e-8)
