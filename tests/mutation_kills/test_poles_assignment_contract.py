"""Every documented field of lqr_pole_assignment's result, recomputed independently: the gain
from scipy's solve_continuous_are of the returned Q (K = R^-1 B^T P), the achieved poles from
numpy's eigenvalues of A - B K in the targets' order, Q >= 0 by eigvalsh, the norms, the
method and criterion reported, on each path (step-wise, spectral factor, Newton, zero weight,
a touching request) and with a general R."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are
from scipy.optimize import linear_sum_assignment

from gncrepro.lq import lqr
from gncrepro.lq.poles import (
    PoleAssignmentNotFound,
    VerificationError,
    lqr_pole_assignment,
)
from gncrepro.models import modal_model
from gncrepro.papers.pole_assignment.examples import modal_targets

A4 = np.array([[0, 1, 0, 0], [2, 0, -1, 0], [0, 0, 0, 1], [-1, 0, 1, 0.0]])
B4 = np.array([[0, 0], [1, 0], [0, 0], [0, 1.0]])
STRUCT = modal_model([1.0, 5.0], [0.005] * 2, [[1, 0.2], [0.5, 1]])
R2 = np.array([[2.0, 0.3], [0.3, 0.5]])


def _reference(A, B, Q, R, targets):
    """K, the achieved poles in the targets' order, their relative errors (independent)."""
    P = solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    lam = np.linalg.eigvals(A - B @ K)
    t = np.asarray(targets, dtype=complex)
    C = np.abs(lam[:, None] - t[None, :]) / np.maximum(1.0, np.abs(t))[None, :]
    i, j = linear_sum_assignment(C)
    ach = np.empty_like(t)
    ach[j] = lam[i]
    return K, ach, C[i, j].max()


def _contract(A, B, targets, R, Q, K, info, method):
    R = np.eye(B.shape[1]) if R is None else np.asarray(R, dtype=float)
    w = np.linalg.eigvalsh(Q)
    assert np.array_equal(Q, Q.T)  # symmetric exactly (symmetrised on return)
    assert w.min() >= -1e-12 * max(abs(w).max(), 1e-300)  # Q >= 0 to rounding
    Kref, ach, err = _reference(A, B, Q, R, targets)
    # the gain is an LQR gain of Q: scipy's CARE, to the conditioning of these small problems
    np.testing.assert_allclose(K, Kref, rtol=1e-8, atol=1e-10 * max(1.0, np.abs(Kref).max()))
    assert info.method == method
    assert info.criterion == ("least_gain" if B.shape[1] > 1 else None)
    assert info.min_eig_q == w.min()
    assert info.gain_norm == pytest.approx(np.linalg.norm(K), rel=1e-14)  # ||K||_F
    # the poles in the targets' order, each within pole_tol 1e-8 relative of its target
    t = np.asarray(targets, dtype=complex)
    order_t = np.sort_complex(t)
    np.testing.assert_allclose(
        np.sort_complex(info.poles), order_t, atol=1e-8 * max(1, abs(t).max())
    )
    np.testing.assert_allclose(info.poles, ach, atol=1e-9 * max(1.0, abs(t).max()))
    assert info.pole_error <= 1e-8 and info.pole_error == pytest.approx(err, abs=1e-10)
    assert 0 < info.rounding_level < 1e-8  # well-conditioned closed loops here
    assert info.return_difference is not None and info.return_difference.ok


def test_stepwise_path_reports_its_steps_and_gain_mismatch():
    tg = [-1.0, -1.5, -2.0, -3.0]
    Q, K, info = lqr_pole_assignment(A4, B4, tg, criterion=None)
    R = np.eye(2)
    Kref, _, _ = _reference(A4, B4, Q, R, tg)
    assert info.method == "stepwise"
    assert info.criterion is None  # criterion=None asked: the first weight, unrefined
    assert info.stepwise_failure is None and info.tried == [] and info.refinement == {}
    assert len(info.steps) == 4 and all(min(s["eig_q_step"]) >= -1e-12 for s in info.steps)
    assert info.gain_norm == info.gain_norm_first == pytest.approx(np.linalg.norm(Kref), rel=1e-9)
    assert 0 <= info.gain_mismatch < 1e-10
    assert info.constraints == []


def test_least_gain_refinement_keeps_the_contract_and_lowers_the_gain():
    tg = [-1.0, -1.5, -2.0, -3.0]
    Q, K, info = lqr_pole_assignment(A4, B4, tg, R2)
    _contract(A4, B4, tg, R2, Q, K, info, "stepwise")
    Q0, K0, info0 = lqr_pole_assignment(A4, B4, tg, R2, criterion=None)
    assert info.gain_norm_first == pytest.approx(info0.gain_norm, rel=1e-12)
    assert info.gain_norm < info.gain_norm_first
    assert info.refinement["steps"] >= 1 and info.gain_mismatch is None  # the refined weight
    assert info.refinement["gain_norm"] == pytest.approx(info.gain_norm, rel=1e-9)


def test_single_input_uses_the_spectral_factor_with_r_scaled_out():
    # one input, R = 4: the fast path fails on a target pair less damped than it can move, so
    # the closed form is used; u = -K x with K = R^-1 b^T P
    m = modal_model([1.0, 3.0], [0.01, 0.01], [1.0, 0.7])
    tg = modal_targets(m.omega, m.zeta, 0.02, "damped_frequency")
    R = np.array([[4.0]])
    Q, K, info = lqr_pole_assignment(m.A, m.Bu, tg, R, method="newton")
    _contract(m.A, m.Bu, tg, R, Q, K, info, "spectral factor")
    assert info.tried == [] and info.trace == [] and info.steps == []


def test_newton_path_reports_its_starts_and_trace():
    tg = modal_targets(STRUCT.omega, STRUCT.zeta, 0.02, "damped_frequency")
    Q, K, info = lqr_pole_assignment(STRUCT.A, STRUCT.Bu, tg, R2, method="newton")
    _contract(STRUCT.A, STRUCT.Bu, tg, R2, Q, K, info, "newton")
    assert info.tried and info.tried[-1]["converged"] and info.trace
    assert info.stepwise_failure is None and info.steps == []
    assert info.trace[-1]["residual"] <= 1e-8


def test_touching_request_builds_its_direction_in():
    # natural frequencies kept: prod |p| = prod |lambda|, the ratio touches 1 at w = 0, so
    # Q A^-1 B = 0 is forced and reported
    tg = modal_targets(STRUCT.omega, STRUCT.zeta, 0.1, "natural_frequency")
    Q, K, info = lqr_pole_assignment(STRUCT.A, STRUCT.Bu, tg)
    assert info.constraints == ["w = 0"]
    X = np.linalg.solve(STRUCT.A, STRUCT.Bu)
    assert np.linalg.norm(Q @ X) <= 1e-9 * np.linalg.norm(Q) * np.linalg.norm(X)
    Kref, _, err = _reference(STRUCT.A, STRUCT.Bu, Q, np.eye(2), tg)
    assert err <= 1e-8


def test_zero_weight_when_the_targets_are_the_mirrored_open_loop_poles():
    A = np.array([[1.0, 2.0], [0.0, -3.0]])
    B = np.eye(2)
    Q, K, info = lqr_pole_assignment(A, B, [-1.0, -3.0], R2)
    assert info.method == "zero weight" and not Q.any()
    assert info.refinement["stopped"].startswith("zero weight")
    Kref, _, err = _reference(A, B, Q, R2, [-1.0, -3.0])
    np.testing.assert_allclose(K, Kref, rtol=1e-10, atol=1e-12)
    assert err <= 1e-12


def test_stepwise_only_refuses_with_what_it_tried():
    tg = modal_targets(STRUCT.omega, STRUCT.zeta, 0.02, "damped_frequency")
    with pytest.raises(PoleAssignmentNotFound, match="the step-wise method failed") as exc:
        lqr_pole_assignment(STRUCT.A, STRUCT.Bu, tg, method="stepwise")
    assert not isinstance(exc.value, VerificationError)
    (entry,) = exc.value.tried
    assert entry["start"] == "stepwise" and entry["failure"]
    # "auto" goes on to the complete method and reports why the fast path did not apply
    Q, K, info = lqr_pole_assignment(STRUCT.A, STRUCT.Bu, tg, criterion=None)
    assert info.stepwise_failure == entry["failure"] and info.method == "newton"
    _, _, err = _reference(STRUCT.A, STRUCT.Bu, Q, np.eye(2), tg)
    assert err <= 1e-8


@pytest.mark.parametrize("pole_tol", [0.0, -1e-8, float("nan")])
def test_pole_tol_must_be_positive(pole_tol):
    with pytest.raises(ValueError, match="pole_tol must be > 0"):
        lqr_pole_assignment(A4, B4, [-1.0, -1.5, -2.0, -3.0], pole_tol=pole_tol)


def test_a_loose_pole_tol_is_what_is_verified():
    # the same weight verified against a looser bound: the result holds it
    tg = [-1.0, -1.5, -2.0, -3.0]
    Q, K, info = lqr_pole_assignment(A4, B4, tg, pole_tol=1e-3, criterion=None)
    K2, _, _ = lqr(A4, B4, Q, np.eye(2))
    np.testing.assert_allclose(K, K2, rtol=1e-9, atol=1e-12)
    assert info.pole_error <= 1e-3
