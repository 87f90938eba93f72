"""Kill tests (docs/mutation.md) for the paths of the error bound (lq/riccati/bound.py): the
exact Kronecker norm up to ``KRONECKER_MAX`` states inclusive (checked where the estimator
would fall short of it), and the estimator's ``inf`` for a weight that is not finite or
arguments from which no bound can be formed, without a floating-point warning on the way.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.lyapunov import SchurLyapunov
from gncrepro.lq.riccati.bound import KRONECKER_MAX, error_bound, norm1_estimate, solution_bound


def _problem(seed, n):
    rng = np.random.default_rng(seed)
    M = rng.standard_normal((n, n)) - 3.0 * np.eye(n)  # stable: Omega invertible
    T, Z = sla.schur(M)
    W = np.abs(rng.standard_normal((n, n)))
    W = W + W.T
    d = 2.0 ** rng.integers(-3, 4, n)
    return M, T, Z, W, np.outer(d, d)


def _kron_norm(M, W, dd):
    """``max_ij (dd o (|Omega^-1| W))_ij`` from ``numpy.kron`` (column-major ``vec``)."""
    n = M.shape[0]
    eye = np.eye(n)
    Linv = np.linalg.inv(np.kron(eye, M) + np.kron(M, eye))
    return float((dd.reshape(-1, order="F") * (np.abs(Linv) @ W.reshape(-1, order="F"))).max())


def test_at_kronecker_max_states_the_norm_is_exact_where_the_estimate_is_not():
    """``n = KRONECKER_MAX``: the bound is the exact norm (``rtol = 1e-12``, the same inverse
    formed two ways), on a problem where the Hager/Higham estimate of the same operator is
    more than 10 % below it (so the estimator is not what ran)."""
    n = KRONECKER_MAX
    M, T, Z, W, dd = _problem(30, n)
    want = _kron_norm(M, W, dd) / 2.0
    assert error_bound(T, Z, W, dd, 2.0) == pytest.approx(want, rel=1e-12)

    def omega_inv(F):  # M X + X M^T = F, X symmetric for symmetric F
        return sla.solve_continuous_lyapunov(M, F)

    def omega_inv_t(F):  # M^T X + X M = F
        return sla.solve_continuous_lyapunov(M.T, F)

    est = norm1_estimate(lambda X: W * omega_inv_t(dd * X), lambda X: dd * omega_inv(W * X), n)
    assert est / 2.0 < 0.9 * want


@pytest.mark.parametrize("bad", [np.inf, np.nan])
def test_a_non_finite_weight_above_kronecker_max_gives_inf_silently(bad):
    """Ten states (the estimator's path): a weight with an infinite entry makes a Lyapunov
    solve fail (``dtrsyl`` on a non-finite right-hand side), one with a NaN a NaN estimate;
    either way the bound is ``inf``, and the estimator's ``inf * 0`` arithmetic warns
    nothing (it runs under ``errstate(all="ignore")``)."""
    n = KRONECKER_MAX + 2
    M, T, Z, W, dd = _problem(4, n)
    W = W.copy()
    W[0, 1] = W[1, 0] = bad
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert error_bound(T, Z, W, dd, 1.0) == np.inf


def test_an_error_bound_that_cannot_be_formed_is_inf():
    """Ten states, a ``dd`` of another size: the estimator's operator cannot be applied
    (numpy refuses the broadcast), and the bound is ``inf``, not an exception."""
    M, T, Z, W, dd = _problem(4, KRONECKER_MAX + 2)
    assert error_bound(T, Z, W, np.ones((3, 3)), 1.0) == np.inf


def test_a_solution_bound_that_cannot_be_formed_is_inf():
    """Arguments whose shapes do not conform (a 3 x 3 residual for a 2-state problem): the
    residual weight cannot be formed, and the bound is ``inf``, not an exception."""
    A = np.array([[0.0, 1.0], [-2.0, -0.5]])
    Bs = np.array([[0.0], [1.0]])
    P = sla.solve_continuous_are(A, Bs, np.eye(2), np.eye(1))
    got = solution_bound(A, Bs, np.eye(2), P, np.zeros((3, 3)), None, np.ones((2, 2)), 1.0)
    assert got == np.inf


def test_without_a_schur_form_the_closed_loop_at_p_is_used():
    """``lyap = None``: the bound is the one with the Schur form of ``(A - Bs Bs^T P)^T``
    passed in (the same computation, the same bits), which differs from that of the
    open loop's or ``A + Bs Bs^T P``'s (the premise)."""
    A = np.array([[0.0, 1.0], [-2.0, -0.5]])
    Bs = np.array([[0.0], [1.0]])
    P = sla.solve_continuous_are(A, Bs, np.eye(2), np.eye(1))
    res = A.T @ P + P @ A + np.eye(2) - P @ Bs @ Bs.T @ P
    args = (A, Bs, np.eye(2), P, res)
    tail = (np.ones((2, 2)), float(np.abs(P).max()))
    want = solution_bound(*args, SchurLyapunov((A - Bs @ (Bs.T @ P)).T), *tail)
    assert solution_bound(*args, None, *tail) == want
    assert solution_bound(*args, SchurLyapunov((A + Bs @ (Bs.T @ P)).T), *tail) != want
