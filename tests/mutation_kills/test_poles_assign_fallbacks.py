"""lqr_pole_assignment (gncrepro.lq.poles.assign) when its first methods hand it a weight that
is wrong or none, against the documented contract:

- ``method="stepwise"``: a step-wise weight that misses the targets is a failure, raised as
  :class:`PoleAssignmentNotFound` saying "the step-wise method failed: the step-wise weight
  missed the targets" (and listed in ``tried``);
- ``method="newton"``: when the Newton method finds no weight, the rescue gets the caller's
  independent check and ``pole_tol`` and may accept the least-residual Newton weight
  (``info.method`` ``"newton (least-residual Newton weight)"``).

The first methods are replaced by stand-ins returning chosen weights; the weights that come
out are checked on the closed-loop poles of scipy's CARE."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal  # noqa: F401 (loaded at collection: the placement rescue imports it lazily)
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound, VerificationError, special
from gncrepro.lq.poles import assign as asg

A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -2.0, -3.0]])
B = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])


def _poles(Q):
    P = solve_continuous_are(A, B, Q, np.eye(2))
    return np.linalg.eigvals(A - B @ B.T @ P)


def _miss(ev, tg):
    d = np.abs(ev[:, None] - tg[None, :]) / np.maximum(1.0, np.abs(tg))[None, :]
    return max(d.min(axis=0).max(), d.min(axis=1).max())


@pytest.fixture(scope="module")
def placed():
    # a weight and its LQR poles (distinct, real or pairs): the targets of the requests below
    C = np.array([[1.0, 0.2, 0.0], [0.0, 2.0, 0.5], [0.3, 0.0, 1.5]])
    Q0 = C @ C.T
    return Q0, np.sort_complex(_poles(Q0))


def test_stepwise_weight_that_misses_is_a_stepwise_failure(placed, monkeypatch):
    Q0, tg = placed
    n = A.shape[0]
    # a "step-wise" weight that is not the targets' (Q = I): verified, it misses them
    assert _miss(_poles(np.eye(n)), tg) > 1e-3
    monkeypatch.setattr(asg, "stepwise_weight", lambda *a: (np.eye(n), np.zeros((n, n)), []))
    with pytest.raises(PoleAssignmentNotFound) as e:
        asg.lqr_pole_assignment(A, B, tg, method="stepwise")
    assert not isinstance(e.value, VerificationError)
    msg = "the step-wise method failed: the step-wise weight missed the targets"
    assert str(e.value).startswith(msg)
    failure = "the step-wise weight missed the targets"
    assert e.value.tried == [{"start": "stepwise", "failure": failure}]


def test_rescue_accepts_the_least_residual_newton_weight(placed, monkeypatch):
    Q0, tg = placed

    def no_weight(*args, **kw):
        exc = PoleAssignmentNotFound("stand-in: no start converged", [])
        exc.best_Q = Q0  # its least-residual weight is in fact the targets' weight
        raise exc

    monkeypatch.setattr(special, "newton_weight", no_weight)
    Q, K, info = asg.lqr_pole_assignment(A, B, tg, method="newton", criterion=None)
    assert info.method == "newton (least-residual Newton weight)"
    assert _miss(_poles(Q), tg) <= 1e-8  # the default pole_tol, on scipy's poles
    np.testing.assert_allclose(K, B.T @ solve_continuous_are(A, B, Q, np.eye(2)), rtol=1e-8)


def test_rescue_passes_over_a_weight_that_cannot_be_verified(monkeypatch):
    # A2 has the undamped mode +-1j: with Q = 0 no stabilizing Riccati solution exists, so the
    # check of that least-residual weight fails (VerificationError, an unverifiable weight is
    # not accepted) and the rescue goes on to the polish and the placement start
    A2 = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    B2 = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    Q0 = np.diag([1.0, 2.0, 0.5])
    P0 = solve_continuous_are(A2, B2, Q0, np.eye(2))
    tg = np.sort_complex(np.linalg.eigvals(A2 - B2 @ B2.T @ P0))

    def no_weight(*args, **kw):
        exc = PoleAssignmentNotFound("stand-in: no start converged", [])
        exc.best_Q = np.zeros((3, 3))
        raise exc

    monkeypatch.setattr(special, "newton_weight", no_weight)
    Q, K, info = asg.lqr_pole_assignment(A2, B2, tg, method="newton", criterion=None)
    assert info.method.startswith("newton (")
    assert {"start": "least-residual Newton weight", "converged": False} in info.tried
    P = solve_continuous_are(A2, B2, Q, np.eye(2))
    assert _miss(np.linalg.eigvals(A2 - B2 @ B2.T @ P), tg) <= 1e-8
