"""The starts of newton_weight (gncrepro.lq.poles.newton) against its documented order, and
its result's fields.

The starts (module docstring and comments): the caller's weight, a ``c_inf``-sized ``I`` with
two random companions when ``c0 / base^2`` lies outside ``[1e-5, 1e3]`` (``c_inf = sum Re t^2
- sum Re lambda(A)^2``, the high-frequency identity; ``c0 = c_inf / ||Bs||_F^2``; ``base =
max(1, max|t|) / sqrt(||Bs Bs^T||_2)``), ``c I`` for ``c = 1, 1e-2, 1e2, 1e-4``, then
``n_random`` (6) seeded random ones, each run by Levenberg-Marquardt then Gauss-Newton.  On the
rotation ``A = [[0, w], [-w, 0]]`` (already balanced: ``D = I``), ``b = (0, beta)`` and targets
``-0.5 +- 0.5j`` (``sum Re t^2 = 0``, ``max(1, |t|) = 1``): ``c_inf = 2 w^2``, ``c0 = 2 w^2 /
beta^2``, ``base = 1 / beta``, so ``c0 / base^2 = 2 w^2`` whatever ``beta``.  ``max_iter=0``
evaluates each start without a step, so every start is listed (none converges)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles.newton import newton_weight

FIXED = ["1 x", "0.01 x", "100 x", "0.0001 x"]


def _labels(c_inf_start, n_random=6):
    starts = ["c_inf-sized I", "c_inf-sized random 0", "c_inf-sized random 1"]
    starts = starts if c_inf_start else []
    starts += [f"{c} (scale^2/||G||) I" for c in FIXED]
    starts += [f"random {j}" for j in range(n_random)]
    return [f"{s} ({name})" for s in starts for name in ("LM", "GN")]


def _tried(A, B, tg, **kw):
    with pytest.raises(PoleAssignmentNotFound) as e:
        newton_weight(A, B, np.eye(B.shape[1]), np.asarray(tg, dtype=complex), max_iter=0, **kw)
    return e.value


@pytest.mark.parametrize(
    ("w", "beta", "c_inf_start"),
    [
        (np.sqrt(0.5), 1.0, False),  # c0 / base^2 = 1
        (np.sqrt(0.5), 1e-3, False),  # the same ratio with base = 1e3, ||Bs||_F^2 = 1e-6
        (np.sqrt(0.5), 1e4, False),  # the same ratio with base = 1e-4
        (np.sqrt(500.25), 1.0, True),  # 1000.5 > 1e3
        (1e-3, 1.0, True),  # 2e-6 < 1e-5
    ],
)
def test_c_inf_sized_start_only_outside_the_fixed_starts_range(w, beta, c_inf_start):
    A = np.array([[0.0, w], [-w, 0.0]])
    B = np.array([[0.0], [beta]])
    exc = _tried(A, B, [-0.5 + 0.5j, -0.5 - 0.5j])
    assert [t["start"] for t in exc.tried] == _labels(c_inf_start)
    assert all(t["iterations"] == 0 and not t["converged"] for t in exc.tried)
    # the least-residual start's weight is handed on (L L^T: symmetric, >= 0)
    Q = exc.best_Q
    assert Q is not None and np.array_equal(Q, Q.T) and np.linalg.eigvalsh(Q).min() >= 0


def test_no_c_inf_start_when_c_inf_is_zero():
    # eigenvalues +-1j (exact), targets -0.75 +- 1.25j: sum Re t^2 = 2 (0.5625 - 1.5625) = -2
    # = sum Re lambda^2, all exact in binary: c_inf = 0, not a start of its own
    A = np.array([[0.0, 1.0], [-1.0, 0.0]])
    exc = _tried(A, np.array([[0.0], [1.0]]), [-0.75 + 1.25j, -0.75 - 1.25j], n_random=2)
    assert [t["start"] for t in exc.tried] == _labels(False, n_random=2)


def test_no_weight_when_no_start_can_be_evaluated():
    # an unstable mode that B does not reach: no stabilizing Riccati solution for any weight,
    # so every start's residual is infinite and there is no least-residual weight
    exc = _tried(np.diag([1.0, -1.0]), np.array([[0.0], [1.0]]), [-1.0, -2.0])
    assert all(t["residual"] == np.inf for t in exc.tried)
    assert exc.best_Q is None


def test_result_copies_the_constraints_and_traces_the_weights_eigenvalues():
    # a matrix that balancing scales (D != I), so the trace's L must be taken back by D^-1
    A = np.array([[0.0, 64.0], [-1.0 / 32.0, -0.3]])
    B = np.array([[0.0], [1.0]])
    where = ("a description",)
    res = newton_weight(A, B, np.eye(1), np.array([-1.0, -2.0], dtype=complex), constraints=where)
    assert res.constraints == ["a description"]
    P = solve_continuous_are(A, B, res.Q, np.eye(1))
    lam = np.sort(np.linalg.eigvals(A - B @ B.T @ P).real)
    np.testing.assert_allclose(lam, [-2.0, -1.0], rtol=1e-9)  # the poles, to the floor
    # the trace's last entry is the returned weight: its eigenvalues (the weight's scale
    # times rounding: eigvalsh of the same matrix formed two ways)
    w = np.linalg.eigvalsh(res.Q)
    np.testing.assert_allclose(res.trace[-1]["eig_q"], w, rtol=1e-12, atol=1e-12 * abs(w).max())
    assert len(res.trace) == res.iterations + 1
