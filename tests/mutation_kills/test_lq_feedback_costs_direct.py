"""``feedback_performance`` (the LQ cost of a given gain and its closed-loop damping) against
scipy's Lyapunov solver and eigenvalues, and its refusals by name (mutation kills)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.feedback_costs import feedback_performance

# two modes, two inputs: a scalar R means R I (2x2), a full R is used as given
A = np.array(
    [[0.0, 1.0, 0.0, 0.0], [-4.0, -0.08, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -9.0, -0.3]]
)
B = np.array([[0.0, 0.0], [1.0, 0.3], [0.0, 0.0], [-0.4, 1.2]])
K = np.array([[0.5, 0.9, 0.1, 0.2], [-0.2, 0.1, 0.3, 0.7]])
Q = np.diag([1.0, 0.5, 2.0, 0.25])
X0 = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, 0.0], [0.0, -1.0]])


def _reference(R):
    Acl = A - B @ K
    P = sla.solve_continuous_lyapunov(Acl.T, -(Q + K.T @ R @ K))
    lam = np.linalg.eigvals(Acl)
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(lam.imag)]
    return np.trace(X0.T @ P @ X0), -lam.real / np.abs(lam)


@pytest.mark.parametrize(
    ("R", "R_full"),
    [
        (2.5, 2.5 * np.eye(2)),
        ([[2.5]], 2.5 * np.eye(2)),
        (np.array([[2.0, 0.6], [0.6, 1.0]]), np.array([[2.0, 0.6], [0.6, 1.0]])),
    ],
    ids=["scalar", "1x1", "full"],
)
def test_cost_and_damping_against_scipy(R, R_full):
    cost, zeta = feedback_performance(A, B, Q, R, K, X0)
    ref_cost, ref_zeta = _reference(R_full)
    # 4x4 Lyapunov solves and eigenvalues of a well-damped closed loop: rounding level; 1e-10
    assert cost == pytest.approx(ref_cost, rel=1e-10)
    np.testing.assert_allclose(zeta, ref_zeta, rtol=1e-10)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((np.ones((4, 3)), B, Q, 1.0, K, X0), r"^A must be square"),
        ((A, B[:3], Q, 1.0, K, X0), r"^B must have 4 rows"),
        ((A, B, Q, 1.0, K[:1], X0), r"^K must have 2 rows"),
        ((A, B, Q, 1.0, K[:, :3], X0), r"^K must have 4 columns"),
        ((A, B, Q[:3], 1.0, K, X0), r"^Q must have 4 rows"),
        ((A, B, Q[:, :3], 1.0, K, X0), r"^Q must have 4 columns"),
        ((A, B, Q, 1.0, K, X0[:3]), r"^X0 must have 4 rows"),
    ],
)
def test_feedback_performance_names_the_bad_argument(args, message):
    with pytest.raises(ValueError, match=message):
        feedback_performance(*args)


def test_a_closed_loop_eigenvalue_on_the_axis_is_refused():
    """An integrator without feedback: eigenvalue exactly 0, the cost is infinite."""
    with pytest.raises(ValueError, match=r"not asymptotically stable"):
        feedback_performance([[0.0]], [[1.0]], [[1.0]], 1.0, [[0.0]], [[1.0]])
