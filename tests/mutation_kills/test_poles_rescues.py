"""The rescues of a weight that misses its check (gncrepro.lq.poles.rescue.rescued_weight), in
the documented order (polish, Newton for one input or with touching directions, Newton without
them, the least-residual weight, Newton from the placement gain), with an independent accept:
the poles of scipy's solve_continuous_are of the candidate within pole_tol of the targets."""

import numpy as np
import pytest
import scipy.signal  # noqa: F401 (loaded at collection: the placement rescue imports it lazily)
from _rescue_systems import lqr_system, touching_system
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles.rescue import PerPoleProblem, _polish, needs_zero_weight, rescued_weight
from gncrepro.lq.poles.special import acceptor, newton_or_rescue, refined_or_first, zero_weight

TOL = 1e-8


def _places(A, B, Q, tg, tol=TOL):
    w = np.linalg.eigvalsh(Q)
    if w.min() < -1e-12 * max(abs(w).max(), 1e-300):
        return False
    P = solve_continuous_are(A, B, Q, np.eye(B.shape[1]))
    lam = np.linalg.eigvals(A - B @ B.T @ P)
    err = np.abs(lam[:, None] - tg[None, :]) / np.maximum(1, abs(tg))[None, :]
    return bool(err.min(axis=0).max() <= tol and err.min(axis=1).max() <= tol)


class Accept:
    """The independent check, refusing the first ``refuse`` candidates (records each)."""

    def __init__(self, A, B, tg, refuse=0):
        self.A, self.B, self.tg, self.refuse, self.seen = A, B, tg, refuse, []

    def __call__(self, Q):
        self.seen.append(Q)
        if len(self.seen) <= self.refuse:
            return False
        return _places(self.A, self.B, Q, self.tg)


def _labels(tried):
    return [t["start"] for t in tried if "iterations" not in t]


def test_polish_takes_a_nearby_weight_to_the_targets():
    A, B, Q0, tg = lqr_system()
    Qoff = Q0 * (1 + 1e-5)  # misses the targets by ~1e-6
    assert not _places(A, B, Qoff, tg)
    Qp = _polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Qoff, TOL)
    assert _places(A, B, Qp, tg, 1e-9)
    acc = Accept(A, B, tg)
    Q, label, tried = rescued_weight(
        A, B, np.eye(2), tg, np.zeros((4, 0)), Qoff, acc, pole_tol=TOL, tried_before=[{"x": 1}]
    )
    assert label == "polish" and _places(A, B, Q, tg)
    assert tried[0] == {"x": 1} and tried[-1] == {"start": "polish", "converged": True}


def test_rescues_run_in_the_documented_order_until_one_passes():
    A, B, Q0, tg = lqr_system(2)
    X = np.zeros((4, 0))
    Qoff = Q0 * (1 + 1e-5)
    # refuse the polish; one input is not the case, X is empty: next is the least-residual
    # weight, as is (refused too) and polished
    acc = Accept(A, B, tg, refuse=2)
    Q, label, tried = rescued_weight(
        A, B, np.eye(2), tg, X, Qoff, acc, pole_tol=TOL, best_first=Qoff
    )
    assert label == "least-residual Newton weight" and _places(A, B, Q, tg)
    assert _labels(tried) == ["polish", "least-residual Newton weight"]
    assert [t["converged"] for t in tried if "iterations" not in t] == [False, True]
    # single input: the Newton method from the first weight comes after the polish
    A1, B1, Q1, tg1 = lqr_system(3, m=1)
    acc = Accept(A1, B1, tg1, refuse=1)
    Q, label, tried = rescued_weight(
        A1, B1, np.eye(1), tg1, np.zeros((4, 0)), Q1 * (1 + 1e-5), acc, pole_tol=TOL,
        single_input=True,
    )  # fmt: skip
    assert label == "newton" and _places(A1, B1, Q, tg1)
    assert _labels(tried)[0] == "polish" and tried[-1] == {"start": "newton", "converged": True}
    assert any("iterations" in t for t in tried)  # the Newton starts are reported


def test_touching_directions_first_then_without_them():
    # targets of a weight that annihilates X (Q0 X = 0): the Newton method with X built in
    # places them; refusing its two candidates (polished and as is) moves on to the Newton
    # method without X
    A, B, _, X, tg = touching_system(np.random.default_rng(4))
    acc = Accept(A, B, tg)
    Q, label, tried = rescued_weight(A, B, np.eye(2), tg, X, None, acc, pole_tol=TOL)
    assert label == "newton" and _places(A, B, Q, tg)
    assert np.linalg.norm(Q @ X) <= 1e-10 * np.linalg.norm(Q) * np.linalg.norm(X)
    acc = Accept(A, B, tg, refuse=2)
    Q, label, tried = rescued_weight(A, B, np.eye(2), tg, X, None, acc, pole_tol=TOL)
    assert label == "newton without the touching directions" and _places(A, B, Q, tg)
    assert _labels(tried) == ["newton", label]


def test_placement_gain_start_is_the_last_rescue_and_then_the_refusal():
    A, B, Q0, tg = lqr_system(5)
    X = np.zeros((4, 0))
    acc = Accept(A, B, tg)
    # no first weight, no touching directions (the caller's Newton run failed): straight to
    # the placement-gain start
    Q, label, tried = rescued_weight(A, B, np.eye(2), tg, X, None, acc, pole_tol=TOL)
    assert label == "newton from the placement gain" and _places(A, B, Q, tg)
    assert _labels(tried) == [label]
    # nothing accepted: PoleAssignmentNotFound listing what was tried
    never = Accept(A, B, tg, refuse=10**9)
    with pytest.raises(PoleAssignmentNotFound, match="no weight passed the independent check") as e:
        rescued_weight(A, B, np.eye(2), tg, X, Q0 * (1 + 1e-5), never, pole_tol=TOL,
                       best_first=Q0 * (1 + 1e-5))  # fmt: skip
    msg = str(e.value)
    newton = [t for t in e.value.tried if "iterations" in t]
    assert f"{len(newton)} Newton starts" in msg and len(newton) > 0
    best = min(t["residual"] for t in newton)
    assert f"least max|r| {best:.2e}" in msg
    assert "then polish, least-residual Newton weight, newton from the placement gain;" in msg
    assert msg.endswith("no certificate of infeasibility is known for these poles")
    assert _labels(e.value.tried) == [
        "polish", "least-residual Newton weight", "newton from the placement gain"
    ]  # fmt: skip
    assert all(not t["converged"] for t in e.value.tried if "iterations" not in t)


def test_per_pole_floor_uses_the_nearest_eigenvalue_and_the_cap():
    from gncrepro.lq.poles.newton import scaled_problem, unknowns_from

    A, B, Q0, tg = lqr_system(6)
    prob, D, _ = scaled_problem(A, B, np.eye(2), tg)
    tight = PerPoleProblem(prob.A, prob.B, prob.t)
    M = unknowns_from(tight, D, Q0)
    r, J, floor, state = tight.evaluate(M)
    lam, W = np.linalg.eig(state["Acl"])
    kappa = np.linalg.norm(W, axis=0) * np.linalg.norm(np.linalg.inv(W), axis=1)
    t = tight.t[tight.sel]
    near = [np.argmin(np.abs(lam - z)) for z in t]
    ref = 10 * np.finfo(float).eps * kappa[near] * np.linalg.norm(state["Acl"], 2)
    np.testing.assert_allclose(floor, ref / np.maximum(1, abs(t)), rtol=1e-6)
    tight.cap = 0.5 * floor.min()
    assert np.all(tight.complete(state)[1] == tight.cap)
    # its Riccati solutions are the verified solver's: scipy's to 1e-10
    L = tight.N @ M
    P = solve_continuous_are(tight.A, tight.B, L @ L.T, np.eye(2))
    np.testing.assert_allclose(tight.riccati(L @ L.T), P, rtol=1e-9, atol=1e-10 * abs(P).max())
    # a weight the verified solver refuses (no stabilizing solution, or NaN): None, no raise
    assert tight.riccati(-1e3 * np.eye(4)) is None
    assert tight.riccati(np.full((4, 4), np.nan)) is None


def test_zero_weight_test_and_its_fallback():
    A = np.array([[1.0, 2.0], [0.0, -3.0]])
    none = np.zeros((2, 0))
    assert needs_zero_weight(A, np.array([-1.0, -3.0]), none, 1e-8)
    assert not needs_zero_weight(A, np.array([-1.0, -3.5]), none, 1e-8)
    assert not needs_zero_weight(
        np.array([[0.0, 1.0], [-1.0, 0.0]]), np.array([1j, -1j]), none, 1e-8
    )
    # touching directions spanning every state force Q = 0
    assert needs_zero_weight(A, np.array([-5.0, -6.0]), np.eye(2), 1e-8)
    acc_no = lambda Q: False  # noqa: E731
    Q, X, where, dropped = zero_weight(
        A, np.array([-5.0, -6.0]), np.eye(2), ["w = 0"], 1e-8, acc_no
    )
    assert Q is None and X.shape == (2, 0) and where == [] and dropped == ["w = 0"]
    Q, X, where, dropped = zero_weight(A, np.array([-1.0, -3.0]), none, [], 1e-8, lambda Q: True)
    assert np.array_equal(Q, np.zeros((2, 2))) and dropped == []
    Q, X, where, dropped = zero_weight(A, np.array([-1.0, -3.0]), none, [], 1e-8, acc_no)
    assert Q is None and dropped == []


def test_acceptor_is_false_only_for_the_named_error():
    class Boom(Exception):
        pass

    def check(Q):
        if Q is None:
            raise Boom
        if isinstance(Q, str):
            raise KeyError(Q)
        return Q

    acc = acceptor(check, lambda c: c > 1, Boom)
    assert acc(2) is True and acc(0) is False and acc(None) is False
    with pytest.raises(KeyError):
        acc("other")


def test_refined_or_first_skips_and_keeps_the_first_when_the_refinement_misses():
    A, B, Q0, tg = lqr_system(7)
    X = np.zeros((4, 0))
    first = {"ok": True}
    Q, chk, info = refined_or_first(
        A, B, np.eye(2), tg, Q0, X, first, None, None, skip="zero weight"
    )
    assert (
        Q is Q0
        and chk is first
        and info == {"steps": 0, "stopped": "zero weight (the only one): not refined"}
    )
    Q, chk, info = refined_or_first(A, B, np.eye(2), tg, Q0, X, first, None, None, skip=True)
    assert info["stopped"] == "repeated targets: not refined"
    # the refined weight misses (the check says so) while the first passed: the first is kept
    check = lambda Q: {"ok": False}  # noqa: E731
    within = lambda c: c["ok"]  # noqa: E731
    Q, chk, info = refined_or_first(A, B, np.eye(2), tg, Q0, X, first, check, within)
    assert (
        Q is Q0
        and chk is first
        and info["stopped"] == "refined weight missed the targets (not used)"
    )
    # ... unless the first missed too: then the refined one
    Q, chk, info = refined_or_first(A, B, np.eye(2), tg, Q0, X, {"ok": False}, check, within)
    assert Q is not Q0 and chk == {"ok": False} and _places(A, B, Q, tg, 1e-7)


def test_newton_or_rescue_reports_the_method():
    A, B, Q0, tg = lqr_system(8)
    acc = Accept(A, B, tg)
    Q, info = newton_or_rescue(A, B, np.eye(2), tg, np.zeros((4, 0)), [], acc, TOL)
    assert info["method"] == "newton" and info["tried"] and _places(A, B, Q, tg)


def test_a_failed_newton_runs_least_residual_weight_is_tried_and_polished(monkeypatch):
    # the Newton method of a plan fails (PoleAssignmentNotFound carrying its least-residual
    # weight, 1e-5 off): that weight is tried as is (refused by the independent check) and
    # polished (accepted); the failed run's starts are kept in ``tried``
    from gncrepro.lq.poles import rescue

    A, B, Q0, tg = lqr_system(9, m=1)
    near = Q0 * (1 + 1e-5)
    fake_tried = [{"start": "fake (LM)", "iterations": 7, "residual": 3e-6, "converged": False}]
    calls = []

    def failing_newton(A_, B_, Rinv_, t_, *, X=None, start_Q=None, **kw):
        calls.append((X, start_Q))
        exc = PoleAssignmentNotFound("no weight", list(fake_tried))
        exc.best_Q = near
        raise exc

    monkeypatch.setattr(rescue, "newton_weight", failing_newton)
    acc = Accept(A, B, tg, refuse=1)  # the polish of the first weight is refused
    Q, label, tried = rescued_weight(
        A, B, np.eye(1), tg, np.zeros((4, 0)), near, acc, pole_tol=TOL, single_input=True,
        tried_before=[{"start": "before"}],
    )  # fmt: skip
    assert label == "newton" and _places(A, B, Q, tg)
    assert calls and calls[0][1] is near and calls[0][0].shape == (4, 0)
    assert tried[0] == {"start": "before"} and fake_tried[0] in tried
    assert _labels(tried) == ["before", "polish", "newton"]
    assert not _places(A, B, acc.seen[1], tg)  # the least-residual weight as it is: refused
    assert acc.seen[1] is near and _places(A, B, acc.seen[2], tg)  # then polished
