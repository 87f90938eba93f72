"""Contracts of the pole assignment's errors and small helpers: the attributes the errors
document, the repeated-target refusal, and the placement-gain start of the last rescue
(checked against scipy.signal.place_poles and the closed-loop eigenvalues)."""

import numpy as np
import pytest
from scipy.signal import place_poles

from gncrepro.lq.poles import (
    InfeasiblePolesError,
    PoleAssignmentNotFound,
    VerificationError,
    lqr_pole_assignment,
)
from gncrepro.lq.poles.rescue import _placement_weight, min_separation
from gncrepro.lq.poles.special import repeated_not_found


def test_errors_keep_their_message_and_default_to_empty_evidence():
    # documented attributes: ``certificate`` a dict, ``tried`` a list (empty when not given)
    e = InfeasiblePolesError("no Q")
    assert str(e) == "no Q" and e.certificate == {} and isinstance(e.certificate, dict)
    c = {"kind": "unstable target"}
    assert InfeasiblePolesError("x", c).certificate is c
    for cls in (PoleAssignmentNotFound, VerificationError):
        e = cls("not found")
        assert str(e) == "not found" and e.tried == [] and isinstance(e.tried, list)
        t = [{"start": "stepwise"}]
        assert cls("y", t).tried is t


def test_repeated_targets_the_stepwise_method_cannot_place_are_refused_by_name():
    # A = diag(-1, -3), B = I, targets -2.5 twice: the step-wise method pairs -3 with -2.5,
    # which a real step cannot reach (mu <= -|lam| fails), and the Newton residuals need
    # distinct targets: PoleAssignmentNotFound (documented), saying both
    A, B = np.diag([-1.0, -3.0]), np.eye(2)
    with pytest.raises(PoleAssignmentNotFound, match="repeated targets") as exc:
        lqr_pole_assignment(A, B, [-2.5, -2.5])
    assert not isinstance(exc.value, VerificationError)
    assert "and the Newton method needs distinct targets" in str(exc.value)
    (entry,) = exc.value.tried
    assert entry["start"] == "stepwise" and "mu <= -|lam|" in entry["failure"]
    e = repeated_not_found("why")
    assert isinstance(e, PoleAssignmentNotFound) and "failed (why) and the Newton method" in str(e)
    assert e.tried == [{"start": "stepwise", "failure": "why"}]


def test_min_separation_is_the_smallest_pairwise_distance():
    # fewer than two targets: no pair, the minimum of an empty set (inf); integer input too
    assert min_separation([-1.0]) == np.inf and min_separation([]) == np.inf
    assert min_separation([-1, -3, -6]) == 2.0
    assert min_separation([-1.0, -1 + 1j, -1 - 1j, -4.0]) == pytest.approx(1.0, rel=1e-15)


def test_placement_weight_is_kt_r_k_of_scipys_placement_gain():
    rng = np.random.default_rng(4)
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    tg = np.array([-1.0, -2.0, -1.5 + 1j, -1.5 - 1j])
    R = np.array([[2.0, 0.4], [0.4, 0.5]])
    Q = _placement_weight(A, B, np.linalg.inv(R), tg)
    K = place_poles(A, B, tg).gain_matrix  # the independent placement gain
    # the same numbers up to the rounding of inv(inv(R)) (cond(R) ~ 5): 1e-12 relative
    np.testing.assert_allclose(Q, K.T @ R @ K, rtol=1e-12, atol=1e-12 * np.abs(Q).max())
    assert np.array_equal(Q, Q.T)  # symmetrised exactly
    # K places the targets (the reason for the start): place_poles' own accuracy, 1e-9
    ach = np.sort_complex(np.linalg.eigvals(A - B @ K))
    np.testing.assert_allclose(ach, np.sort_complex(tg), atol=1e-9)


def test_placement_weight_is_none_where_placement_fails():
    # a target of multiplicity 3 > rank(B) = 2: place_poles refuses (ValueError)
    A, B = np.diag([1.0, 2.0, 3.0]), np.eye(3)[:, :2]
    assert _placement_weight(A, B, np.eye(2), np.array([-1.0, -1.0, -1.0])) is None
    # a gain that places the targets but whose K^T R K overflows (R = 1e300, K ~ 2e8): None
    A, B = np.array([[0.0, 1.0], [-1.0, 0.0]]), np.array([[0.0], [1.0]])
    with np.errstate(over="ignore"):
        assert _placement_weight(A, B, np.array([[1e-300]]), np.array([-1e4, -2e4])) is None
