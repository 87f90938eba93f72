"""The polish and the rescues of gncrepro.lq.poles.rescue against their documented contract,
each weight checked independently (scipy's solve_continuous_are, numpy's eigenvalues):

* ``_polish`` returns the first converged weight, else the least-residual one when its
  ``max |r_k|`` is within the cap ``pole_tol / 10``, else None; with touching directions ``X``
  the weight it returns annihilates them (``Q X = 0``);
* ``rescued_weight`` keeps the touching directions in the polish and in the Newton method with
  them (tried after the polish when ``X`` has columns), records the placement-gain start's
  success as ``{"start": ..., "converged": True}``, and with no Newton start at all reports
  ``0 Newton starts (least max|r| inf)``;
* ``newton_or_rescue`` hands the rescue the caller's system, targets and ``accept``.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal  # noqa: F401 (loaded at collection: the placement rescue imports it lazily)
from _rescue_systems import canonical, lqr_system, pole_error, touching_system
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound, special
from gncrepro.lq.poles.rescue import _polish, rescued_weight


def _annihilates(Q, X):
    # 1e-10: the constrained weights are D^-1 N M M^T N^T D^-1 with N^T X = 0 to rounding
    # (1e-16 here); dropping the directions leaves Q X of the order of the polish's step (1e-4)
    return np.linalg.norm(Q @ X) <= 1e-10 * np.linalg.norm(Q) * np.linalg.norm(X)


def _psd(Q):
    w = np.linalg.eigvalsh(Q)
    return np.array_equal(Q, Q.T) and w.min() >= -1e-12 * abs(w).max()  # L L^T, to rounding


def test_polish_returns_the_least_residual_weight_only_within_the_cap():
    A, B, Q0, tg = lqr_system()
    Qoff = Q0 * 1.01  # poles 3e-3 off
    # one iteration per solver does not converge (quadratic: about 1e-5 left)
    Q1 = _polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Qoff, 10.0, max_iter=1)
    assert Q1 is not None and _psd(Q1)
    e1 = pole_error(A, B, Q1, tg)
    e0 = pole_error(A, B, Qoff, tg)
    # the least-residual weight is better than the start by far (a Newton step from 3e-3)
    assert e1 < 1e-2 * e0 and e1 > 1e-9
    # a cap of pole_tol / 10 below its residual: nothing is returned (the residual max|r_k|
    # is the pole error to first order, within a factor 2 here; the cap is e1 / 2)
    assert _polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Qoff, 5 * e1, max_iter=1) is None
    assert _polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Qoff, 1e-3 * e1, max_iter=1) is None


def test_polish_keeps_the_touching_directions():
    A, B, Q0, X, tg = touching_system(np.random.default_rng(4))
    Q = _polish(A, B, np.eye(2), tg, X, Q0 * 1.001, 1e-8, max_iter=3)
    assert Q is not None and _psd(Q) and _annihilates(Q, X)
    assert pole_error(A, B, Q, tg) <= 1e-9  # converged (to the per-pole floor, 1e-13 here)


class _Accept:
    """The caller's check: PSD, the targets within 1e-8, ``Q X = 0``; refuses the first
    ``refuse`` candidates (records each)."""

    def __init__(self, A, B, tg, X, refuse=0):
        self.A, self.B, self.tg, self.X, self.refuse, self.seen = A, B, tg, X, refuse, []

    def __call__(self, Q):
        self.seen.append(Q)
        if len(self.seen) <= self.refuse:
            return False
        if not (_psd(Q) and _annihilates(Q, self.X)):
            return False
        return pole_error(self.A, self.B, Q, self.tg) <= 1e-8


def _labels(tried):
    return [t["start"] for t in tried if "iterations" not in t]


def test_rescues_keep_the_touching_directions_of_the_first_weight():
    A, B, Q0, X, tg = touching_system(np.random.default_rng(4))
    Qoff = Q0 * 1.001
    # the polish of the first weight, with X
    acc = _Accept(A, B, tg, X)
    Q, label, tried = rescued_weight(A, B, np.eye(2), tg, X, Qoff, acc, pole_tol=1e-8)
    assert label == "polish" and acc(Q) and _labels(tried) == ["polish"]
    # the polish refused: with touching directions the Newton method with them comes next
    acc = _Accept(A, B, tg, X, refuse=1)
    Q, label, tried = rescued_weight(A, B, np.eye(2), tg, X, Qoff, acc, pole_tol=1e-8)
    assert label == "newton" and _annihilates(Q, X)
    assert _labels(tried) == ["polish", "newton"]
    assert tried[-1] == {"start": "newton", "converged": True}


def test_least_residual_weight_is_polished_with_the_touching_directions():
    A, B, Q0, X, tg = touching_system(np.random.default_rng(4))
    Qoff = Q0 * 1.001
    # no first weight: the Newton method with X (its polish and its weight), without X (the
    # same two), then the least-residual weight as is and polished: refuse the first five
    acc = _Accept(A, B, tg, X, refuse=5)
    Q, label, tried = rescued_weight(
        A, B, np.eye(2), tg, X, None, acc, pole_tol=1e-8, best_first=Qoff
    )
    assert len(acc.seen) == 6 and acc.seen[4] is Qoff
    assert label == "least-residual Newton weight" and _annihilates(Q, X)
    assert pole_error(A, B, Q, tg) <= 1e-8


def test_placement_start_success_is_recorded_and_names_its_given_weight():
    A, B, Q0, tg = lqr_system(5)
    acc = _Accept(A, B, tg, np.zeros((4, 0)))
    Q, label, tried = rescued_weight(
        A, B, np.eye(2), tg, np.zeros((4, 0)), None, acc, pole_tol=1e-8
    )
    assert label == "newton from the placement gain" and pole_error(A, B, Q, tg) <= 1e-8
    assert tried[-1] == {"start": "newton from the placement gain", "converged": True}
    # the Newton method started from the placement weight: its first start is that weight
    newton = [t for t in tried if "iterations" in t]
    assert newton[0]["start"].startswith("given weight")


def test_refusal_without_any_newton_start():
    # B = [b, b]: place_poles refuses a rank-deficient B, so no placement start; a first
    # weight and several inputs: only the polish is tried, and no Newton start ran
    rng = np.random.default_rng(7)
    A, b = rng.normal(size=(3, 3)), rng.normal(size=(3, 1))
    B = np.hstack([b, b])
    C = rng.normal(size=(3, 3))
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, np.eye(2))
    tg = canonical(np.linalg.eigvals(A - B @ B.T @ P0))
    never = lambda Q: False  # noqa: E731
    with pytest.raises(PoleAssignmentNotFound) as e:
        rescued_weight(A, B, np.eye(2), tg, np.zeros((3, 0)), Q0 * 1.001, never, pole_tol=1e-8)
    msg = str(e.value)
    assert "0 Newton starts (least max|r| inf), then polish;" in msg
    assert e.value.tried == [{"start": "polish", "converged": False}]


def test_newton_or_rescue_hands_the_rescue_the_callers_request(monkeypatch):
    A, B, Q0, tg = lqr_system(2)
    Qoff = Q0 * 1.001

    def failing_newton(*args, **kwargs):  # the Newton method failing with a near weight
        exc = PoleAssignmentNotFound("no weight", [{"start": "s (LM)", "iterations": 3}])
        exc.best_Q = Qoff
        raise exc

    monkeypatch.setattr(special, "newton_weight", failing_newton)
    acc = _Accept(A, B, tg, np.zeros((4, 0)))
    Q, info = special.newton_or_rescue(A, B, np.eye(2), tg, np.zeros((4, 0)), [], acc, 1e-8)
    # the least-residual weight refused as is (3e-4 off), accepted polished
    assert info["method"] == "newton (least-residual Newton weight)"
    assert len(acc.seen) == 2 and acc.seen[0] is Qoff
    assert pole_error(A, B, Q, tg) <= 1e-8
