"""The branches of gncrepro.lq.poles.special and the zero-weight test: the Newton method's
failure handed to the rescues (or re-raised), the verification of the first weight and its
rescue, and needs_zero_weight against the mirrored eigenvalues (the LQR poles of Q = 0)."""

import numpy as np
import pytest

from gncrepro.lq.poles import PoleAssignmentNotFound, VerificationError, special
from gncrepro.lq.poles.rescue import needs_zero_weight

NONE = np.zeros((2, 0))


def _failing_newton(best_Q):
    def newton(*args, **kwargs):
        exc = PoleAssignmentNotFound("no weight", [{"start": "s (LM)", "iterations": 3}])
        exc.best_Q = best_Q
        raise exc

    return newton


def test_newton_failure_goes_to_the_rescues_or_is_raised(monkeypatch):
    A, B, Rinv, tg = np.eye(2), np.eye(2), np.eye(2), np.array([-1.0, -2.0])
    seen = {}

    def fake_rescue(A_, B_, Rinv_, t_, X_, Q_first, accept, *, pole_tol, best_first, tried_before):
        seen.update(X=X_, Q_first=Q_first, pole_tol=pole_tol, best=best_first, before=tried_before)
        return "Q*", "polish", tried_before + [{"start": "polish", "converged": True}]

    monkeypatch.setattr(special, "rescued_weight", fake_rescue)
    best = np.diag([1.0, 2.0])
    monkeypatch.setattr(special, "newton_weight", _failing_newton(best))
    acc = lambda Q: True  # noqa: E731
    Q, info = special.newton_or_rescue(A, B, Rinv, tg, NONE, [], acc, 1e-7)
    assert Q == "Q*" and info["method"] == "newton (polish)"
    assert info["tried"] == [
        {"start": "s (LM)", "iterations": 3},
        {"start": "polish", "converged": True},
    ]
    assert seen["Q_first"] is None and seen["best"] is best and seen["pole_tol"] == 1e-7
    assert seen["X"] is NONE
    # touching directions but no least-residual weight: still rescued (without them)
    monkeypatch.setattr(special, "newton_weight", _failing_newton(None))
    X = np.ones((2, 1))
    Q, info = special.newton_or_rescue(A, B, Rinv, tg, X, ["w = 0"], acc, 1e-7)
    assert Q == "Q*" and seen["X"] is X and seen["best"] is None
    # neither: the Newton method's own error
    with pytest.raises(PoleAssignmentNotFound, match="no weight"):
        special.newton_or_rescue(A, B, Rinv, tg, NONE, [], acc, 1e-7)


def test_first_weight_verified_or_rescued(monkeypatch):
    A, B, Rinv, tg = np.eye(2), np.eye(2)[:, :1], np.eye(1), np.array([-1.0, -2.0])
    seen = {}

    def fake_rescue(A_, B_, Rinv_, t_, X_, Q_first, accept, *, pole_tol, single_input,
                    tried_before):  # fmt: skip
        seen.update(Q_first=Q_first, single=single_input, before=tried_before, tol=pole_tol)
        return "good", "polish", [{"start": "polish"}]

    monkeypatch.setattr(special, "rescued_weight", fake_rescue)
    check = lambda Q: {"ok": Q == "good"}  # noqa: E731
    within = lambda c: c["ok"]  # noqa: E731
    # a weight that passes: returned with its check, no rescue
    info = {"method": "newton", "tried": [1]}
    Q, c = special.verified_or_rescued(
        A, B, Rinv, tg, NONE, "good", info, check, None, within, 1e-8
    )
    assert Q == "good" and c == {"ok": True} and not seen and info["method"] == "newton"
    # one that misses: rescued, info updated, the rescued weight's check returned
    for method in ("newton", "spectral factor"):
        info = {"method": method, "tried": [1]}
        Q, c = special.verified_or_rescued(
            A, B, Rinv, tg, NONE, "bad", info, check, None, within, 1e-8
        )
        assert Q == "good" and c == {"ok": True}
        assert info == {"method": f"{method} (polish)", "tried": [{"start": "polish"}]}
        assert seen == {"Q_first": "bad", "single": True, "before": [1], "tol": 1e-8}
    # the step-wise weight is not rescued here: returned with its (failed) check
    seen.clear()
    info = {"method": "stepwise"}
    Q, c = special.verified_or_rescued(A, B, Rinv, tg, NONE, "bad", info, check, None, within, 1e-8)
    assert Q == "bad" and c == {"ok": False} and not seen

    # a check that raises: re-raised unless the weight is rescuable
    def raising(Q):
        if Q == "good":
            return {"ok": True}
        raise VerificationError("no")

    info = {"method": "zero weight"}
    with pytest.raises(VerificationError):
        special.verified_or_rescued(A, B, Rinv, tg, NONE, "bad", info, raising, None, within, 1e-8)
    info = {"method": "newton"}
    Q, c = special.verified_or_rescued(
        A, B, Rinv, tg, NONE, "bad", info, raising, None, within, 1e-8
    )
    assert Q == "good" and seen["Q_first"] == "bad"


def test_zero_weight_test_uses_mirrored_complex_eigenvalues_and_a_relative_rank():
    # eigenvalues 1 +- 2j (unstable): the LQR of Q = 0 has -1 +- 2j
    A = np.array([[1.0, 2.0], [-2.0, 1.0]])
    assert needs_zero_weight(A, np.array([-1 + 2j, -1 - 2j]), NONE, 1e-8)
    assert not needs_zero_weight(A, np.array([-1 + 4j, -1 - 4j]), NONE, 1e-8)
    # the error is relative to max(1, |t|): 1.5e-8 off a target of size 0.5 is refused at
    # pole_tol 1e-8, 0.9e-8 off one of size 100 (relative 9e-11) accepted at 1e-10
    A1 = np.diag([0.5, -3.0])
    assert not needs_zero_weight(A1, np.array([-0.5 - 1.5e-8, -3.0]), NONE, 1e-8)
    assert needs_zero_weight(A1, np.array([-0.5 - 0.9e-8, -3.0]), NONE, 1e-8)
    A2 = np.diag([100.0, -3.0])
    assert needs_zero_weight(A2, np.array([-100.0 - 0.9e-8, -3.0]), NONE, 1e-10)
    assert not needs_zero_weight(A2, np.array([-100.0 - 2e-8, -3.0]), NONE, 1e-10)
    # directions of full rank (relative 1e-10 of ||X||) force Q = 0; a direction below it is
    # not counted
    far = np.array([-5.0, -6.0])
    assert needs_zero_weight(A1, far, np.diag([1e3, 1e-6]), 1e-8)
    assert not needs_zero_weight(A1, far, np.diag([1e3, 1e-8]), 1e-8)
    assert not needs_zero_weight(A1, far, np.diag([1.0, 1e-12]), 1e-8)
