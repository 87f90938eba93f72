"""Problem._refined (gncrepro.lq.poles.problem): the Kleinman refinement of the Schur
solution on stiff problems, checked against its documented contract and an independent
Newton-Kleinman iteration written here with scipy's Lyapunov solver.

The contract (its docstring and RICCATI_REFINE's): on a problem that is not stiff the solution
is returned as it is; on a stiff one (targets spread over more than STIFF_SPREAD) Kleinman
steps are taken while the relative residual ``||A^T P + P A + Q - P G P|| / (||P|| (2 ||A|| +
||G|| ||P||) + ||Q||)`` exceeds RICCATI_REFINE (1e-11); a step that fails (a singular
Lyapunov equation) raises FloatingPointError.  The targets only decide stiffness here, so any
small system serves.
"""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are, solve_continuous_lyapunov

from gncrepro.lq.poles.problem import RICCATI_REFINE, Problem

STIFF = np.array([-1.0, -2e6])  # spread 2e6 > STIFF_SPREAD = 1e5
MILD = np.array([-1.0, -2.0])


def _relres(A, G, Q, P):
    """The documented relative Riccati residual (Frobenius norms)."""
    res = A.T @ P + P @ A + Q - P @ G @ P
    f = np.linalg.norm
    return f(res) / (f(P) * (2 * f(A) + f(G) * f(P)) + f(Q))


def _kleinman(A, G, Q, P):
    """One Newton-Kleinman step: (A - G P)^T P+ + P+ (A - G P) = -(Q + P G P)."""
    Acl = A - G @ P
    Pn = solve_continuous_lyapunov(Acl.T, -(Q + P @ G @ P))
    return 0.5 * (Pn + Pn.T)


def _perturbed(A, G, Q, P, E, ratio):
    """P + d E with the relative residual equal to ``ratio`` to 1e-3 (the windows below are
    3 %): the residual is affine in d to first order (the d^2 term is 1e-11 of it here); d E
    (~2e-11) is rounded in P + d E to ~1e-5 of itself."""
    d = 1e-10
    for _ in range(3):
        d *= ratio / _relres(A, G, Q, P + d * E)
    assert abs(_relres(A, G, Q, P + d * E) / ratio - 1) < 1e-3
    return P + d * E


# two systems: norms of A, G ||P|| and Q of the same order and not 1 (so each term of the
# scale matters), and a tiny one whose scale is far below 1
A1 = np.array([[0.0, 3.0], [-2.0, -0.5]])
B1 = np.array([[0.0], [1.6]])
Q1 = np.array([[2.0, 0.4], [0.4, 1.5]])
A2 = np.array([[-0.1, 0.05], [0.0, -0.2]])
B2 = np.eye(2)
Q2 = 1e-6 * np.array([[1.0, 0.2], [0.2, 0.5]])
E = np.array([[1.0, 0.3], [0.3, -0.7]])


@pytest.mark.parametrize("A,B,Q", [(A1, B1, Q1), (A2, B2, Q2)], ids=["unit", "tiny"])
def test_refinement_starts_exactly_above_the_documented_threshold(A, B, Q):
    G = B @ B.T
    Pstar = solve_continuous_are(A, B, Q, np.eye(B.shape[1]))
    prob = Problem(A, B, STIFF)
    assert prob.stiff
    # the ARE solution itself: its residual is rounding (~1e-16 relative), kept as it is
    assert _relres(A, G, Q, Pstar) < 1e-3 * RICCATI_REFINE
    assert prob._refined(Q, Pstar) is Pstar
    # 3 % below / above the threshold (placed to 1e-3 of it)
    below = _perturbed(A, G, Q, Pstar, E, 0.97 * RICCATI_REFINE)
    above = _perturbed(A, G, Q, Pstar, E, 1.03 * RICCATI_REFINE)
    assert prob._refined(Q, below) is below
    out = prob._refined(Q, above)
    assert out is not above
    # one Kleinman step from 1e-11 lands on the solution (quadratic convergence): error at
    # the rounding level of P (1e-13 relative leaves room for the conditioning of the step)
    np.testing.assert_allclose(out, Pstar, rtol=0, atol=1e-13 * np.abs(Pstar).max())
    assert _relres(A, G, Q, out) <= RICCATI_REFINE
    # the same perturbed solution on a problem that is not stiff: used as it is
    assert not Problem(A, B, MILD).stiff
    assert Problem(A, B, MILD)._refined(Q, above) is above


def test_at_most_four_kleinman_steps_from_a_far_start():
    A, B, Q = A1, B1, Q1
    G = B @ B.T
    Pstar = solve_continuous_are(A, B, Q, np.eye(1))
    P0 = Pstar + 40.0 * np.abs(Pstar).max() * np.eye(2)  # stabilizing, far from the solution
    steps = [P0]
    for _ in range(5):
        steps.append(_kleinman(A, G, Q, steps[-1]))
    rel = [_relres(A, G, Q, P) for P in steps]
    # from this start the fourth step is still above the threshold, the fifth moves on
    assert rel[4] > RICCATI_REFINE and np.abs(steps[5] - steps[4]).max() > 1e-6
    out = Problem(A, B, STIFF)._refined(Q, P0)
    # four steps taken: the independent iteration's fourth iterate (the two Lyapunov solvers
    # agree to ~1e-13 relative per step; the fifth differs by > 1e-6)
    np.testing.assert_allclose(out, steps[4], rtol=1e-9)


def test_a_singular_kleinman_step_is_a_floating_point_error():
    # P = 0: A - G P = A has eigenvalues +-1, so lambda_i + lambda_j = 0 in the Lyapunov
    # equation of the step (LAPACK's trsyl perturbs and warns: refused)
    A = np.array([[0.0, 1.0], [1.0, 0.0]])
    prob = Problem(A, np.eye(2), STIFF)
    with pytest.raises(FloatingPointError, match="Riccati refinement failed"):
        prob._refined(np.eye(2), np.zeros((2, 2)))
