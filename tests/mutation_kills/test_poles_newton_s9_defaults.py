"""Documented defaults of the Newton method's calls (gncrepro.lq.poles.newton and .rescue):

* ``newton_weight(max_iter=None)`` gives each start at most 400 iterations (its docstring:
  "default ``400``"); a given ``max_iter`` is handed on as it is;
* the placement rescue of ``rescued_weight`` restarts the Newton method from ``K^T R K`` with
  no seeded random starts (``n_random=0``): they are drawn from
  ``numpy.random.default_rng(0)``, the same ``L`` for the same problem, so (without touching
  directions) they would only repeat the starts of the Newton run that already failed.

The solvers are replaced by stand-ins that record what they are given.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal  # noqa: F401 (loaded at collection: the placement rescue imports it lazily)
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles import newton as nw
from gncrepro.lq.poles import rescue as rs


@pytest.fixture(scope="module")
def system():
    rng = np.random.default_rng(1)
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    C = rng.normal(size=(4, 4))
    P = solve_continuous_are(A, B, C @ C.T, np.eye(2))
    return A, B, np.linalg.eigvals(A - B @ B.T @ P)


@pytest.mark.parametrize(("given", "expected"), [(None, 400), (7, 7)])
def test_newton_weight_hands_each_start_the_documented_iteration_limit(
    system, monkeypatch, given, expected
):
    A, B, tg = system
    limits = []

    def converges_at_once(prob, M, max_iter, trace=None, **kwargs):
        limits.append(max_iter)
        return M, True, 0, 0.0

    monkeypatch.setattr(nw, "levenberg_marquardt", converges_at_once)
    res = nw.newton_weight(A, B, np.eye(2), tg, max_iter=given)
    assert limits == [expected]  # the first start "converges": one call
    assert res.iterations == 0 and res.Q.shape == (4, 4)


def test_the_placement_rescue_adds_no_random_starts(system, monkeypatch):
    A, B, tg = system
    calls = []

    def fails(*args, **kwargs):
        calls.append(kwargs)
        exc = PoleAssignmentNotFound("stand-in", [])
        exc.best_Q = None
        raise exc

    monkeypatch.setattr(rs, "newton_weight", fails)
    none = np.zeros((4, 0))
    with pytest.raises(PoleAssignmentNotFound):
        # no first weight, no directions, no least-residual weight: only the placement start
        rs.rescued_weight(A, B, np.eye(2), tg, none, None, lambda Q: False, pole_tol=1e-8)
    assert len(calls) == 1
    assert calls[0]["n_random"] == 0
    Qp = calls[0]["start_Q"]  # the start is K^T R K of a placement gain: PSD, rank <= m = 2
    w = np.linalg.eigvalsh(Qp)
    assert w.min() >= -1e-10 * w.max() and np.sum(w > 1e-10 * w.max()) <= 2
