"""Kill tests (docs/mutation.md) for the Hager/Higham 1-norm estimator of the error bound
(``norm1_estimate`` in lq/riccati/bound.py), on operators whose norm is known exactly.

The operators are explicit matrices ``C`` acting on ``vec(X)`` (numpy's row-major ``ravel``);
the estimator sees only ``X -> C vec(X)`` and ``S -> C^T vec(S)``.  Its domain is the symmetric
matrices, so the norm it estimates is ``max ||C u||_1`` over the symmetric unit vectors
``u = (e_ij + e_ji) / 2`` (the extreme points of the symmetric unit ball), computed here by
brute force.  Every estimate the iteration forms is ``||C X||_1 / ||X||_1`` of a symmetric
``X``, so it is never above that norm; on the operators below it reaches it.  Every test turns
warnings into errors: the estimator must not divide by zero on the way.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from gncrepro.lq.riccati.bound import norm1_estimate

# Small integer operators (n = 3: 9 x 9, n = 2: 4 x 4) on which the estimator attains the
# exact norm.  They were chosen among random integer matrices as ones whose iteration passes
# through the steps a wrong sign convention (``sign(0) = +1``, LAPACK dlacn2's ``X(I) .GE.
# ZERO``), a wrong stopping test or a non-symmetric unit vector would change.
OPERATORS = {
    "dense3": [
        [-1, 1, 1, -1, 0, 2, 2, 2, -1],
        [1, 2, 1, 2, 1, 1, -1, 2, -2],
        [0, 1, 2, 0, -1, -1, 0, 0, 1],
        [2, -2, 2, 0, -1, 1, 0, -1, -1],
        [1, 0, 0, -1, 1, -1, -1, 2, -1],
        [-1, 1, 1, -2, -2, -1, 2, 0, 1],
        [-1, -1, 1, 2, -2, -2, 1, -1, 0],
        [-2, 2, 0, 2, 1, 1, -1, 1, -2],
        [0, 0, 2, -2, 2, -2, 1, 0, 2],
    ],
    "sparse3a": [
        [1, -2, 0, 0, -1, 0, 0, 0, 0],
        [0, 0, 0, -1, 0, 0, 0, 0, -2],
        [-2, 1, 0, 0, 0, 0, 0, 0, -1],
        [0, 1, -1, 0, 0, -1, -2, -1, 0],
        [0, -2, 1, 0, 1, 0, 0, 0, 0],
        [0, 0, 0, 0, 0, 0, -2, 0, 0],
        [0, 1, 2, 0, 1, 1, -1, -2, 1],
        [0, 0, 0, 1, 0, 0, 0, 1, 2],
        [0, -2, 0, 0, 1, 0, 2, 0, 0],
    ],
    "sparse3b": [
        [0, 1, 1, 1, -2, 0, -2, 0, 0],
        [0, 1, 0, -2, 0, 0, 0, 0, 0],
        [0, 0, -1, 0, 0, 0, 0, 0, -1],
        [2, 2, 0, 0, 0, 2, 0, -1, 0],
        [-1, 1, -2, 0, 1, -2, 0, -1, 0],
        [2, 0, -2, 0, 0, 0, 0, 0, -2],
        [0, 0, 0, -2, -2, 0, -2, 0, 0],
        [0, -2, 0, 1, 0, -2, 0, -1, -1],
        [0, 1, 0, 1, 0, 0, -2, 1, 0],
    ],
    "two_a": [[-1, 1, -1, 0], [-1, 0, 1, 1], [1, -2, -2, -1], [2, -2, 1, -1]],
    "two_b": [[1, 1, 2, -1], [0, -1, -2, 1], [0, 0, 0, -2], [1, -2, -2, 1]],
    "two_c": [[0, 2, 0, 1], [-1, 0, 0, 0], [0, -2, 2, 0], [0, 0, 0, 0]],
    "two_d": [[-2, 1, 1, 1], [0, 1, -2, 0], [1, 2, 1, 2], [0, 1, -2, 1]],
    "two_e": [[0, 0, 0, 0], [-1, -1, -2, 0], [-1, -1, 1, 1], [-2, -2, 1, -1]],
}


def _ops(C):
    C = np.asarray(C, dtype=float)
    n = int(round(C.shape[0] ** 0.5))
    return (
        lambda X: (C @ X.ravel()).reshape(n, n),
        lambda S: (C.T @ S.ravel()).reshape(n, n),
        n,
    )


def _symmetric_norm(C):
    """``max ||C u||_1`` over ``u = (e_ij + e_ji) / 2``, by brute force."""
    C = np.asarray(C, dtype=float)
    n = int(round(C.shape[0] ** 0.5))
    best = 0.0
    for i in range(n):
        for j in range(i, n):
            u = np.zeros((n, n))
            u[i, j] += 0.5
            u[j, i] += 0.5
            best = max(best, float(np.abs(C @ u.ravel()).sum()))
    return best


def _estimate(apply, apply_t, n, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return norm1_estimate(apply, apply_t, n, **kw)


@pytest.mark.parametrize("name", sorted(OPERATORS))
def test_the_estimate_is_the_exact_norm_of_these_operators(name):
    """``rel = 1e-14``: small integer sums, exact in floating point up to the ``1/n^2`` start."""
    apply, apply_t, n = _ops(OPERATORS[name])
    assert _estimate(apply, apply_t, n) == pytest.approx(
        _symmetric_norm(OPERATORS[name]), rel=1e-14, abs=0
    )


def test_an_operator_that_reads_one_triangle_is_not_overestimated():
    """``C X = X_01 E`` on symmetric ``X``: its norm is ``||E||_1 / 2`` (``u_01`` has ``X_01 =
    1/2``).  The unit vector ``e_01`` alone (not symmetric) would give ``||E||_1``: the
    estimate must stay at the norm (``rel = 1e-15``)."""
    E = np.array([[2.0, 1.0], [1.0, -3.0]])

    def apply(X):
        return X[0, 1] * E

    def apply_t(S):
        Z = np.zeros((2, 2))
        Z[0, 1] = float((E * S).sum())
        return Z

    assert _estimate(apply, apply_t, 2) == pytest.approx(3.5, rel=1e-15)


def test_the_alternative_vector_gives_its_ratio():
    """``C X = f(X) E`` with ``f(X) = X_11 - (X_01 + X_10) / 2`` and ``E = diag(1, -1)``: ``f``
    vanishes on the all-ones start and on ``e_00``, and ``C^T`` of a constant sign matrix is 0
    (``sum E = 0``), so the power iteration ends at 0 and only the alternative vector sees
    ``C``.  By hand: ``x = [[1, -4/3], [5/3, -2]]`` (``(-1)^k (1 + k/3)``), symmetrised
    ``[[1, 1/6], [1/6, -2]]``, ``||x||_1 = 10/3``, ``f(x) = -13/6``, ``||C x||_1 = 13/3``: the
    estimate is the ratio ``13/10`` (a lower bound of the norm 2, attained at ``u_11``), as in
    LAPACK dlacn2, whose ``2 ||C x||_1 / (3 N)`` is this ratio for its ``||x||_1 = 3 N / 2``.
    ``rel = 1e-15``: a few roundings of sixths."""
    E = np.array([[1.0, 0.0], [0.0, -1.0]])
    F = np.array([[0.0, -0.5], [-0.5, 1.0]])  # f(X) = sum(F * X)

    def apply(X):
        return float((F * X).sum()) * E

    def apply_t(S):
        return float((E * S).sum()) * F

    assert _estimate(apply, apply_t, 2) == pytest.approx(1.3, rel=1e-15)
    C = np.outer(E.ravel(), F.ravel())
    assert _symmetric_norm(C) == 2.0


def test_one_by_one_is_the_entry():
    """``n = 1``: the operator is a number; its absolute value, without the alternative
    vector (whose ``k / (n^2 - 1)`` would be ``0 / 0``)."""
    assert _estimate(lambda X: -4.0 * X, lambda X: -4.0 * X, 1) == 4.0


# A chain of unit vectors: the operator maps the diagonal entry ``x_kk`` to
# ``r^k diag(s_k)``, ``s_k`` the ones vector with its first ``k`` entries negated (k < 8, n =
# 12), plus a term reading the off-diagonal sum (only the all-ones start has one) that makes
# the first sign vector all ones.  From ``e_kk`` the sign vector is ``s_k``, and ``C^T s_k``
# is largest at ``k + 1`` (``r (n - 2) > n`` for ``r = 1.22``, and ``r^(d-1) (n - 2d) < n - 2``
# for every other step ``d``), so each iteration moves one column on: after ``t`` iterations
# the estimate is ``n r^t``, the norm ``n r^7`` after seven.
_N, _R, _BETA = 12, 1.22, 0.5
_M = np.zeros((_N, _N))
for _k in range(8):
    _M[:, _k] = _R**_k * np.where(np.arange(_N) < _k, -1.0, 1.0)
_OFF = ~np.eye(_N, dtype=bool)


def _chain_apply(X):
    return np.diag(_M @ np.diag(X) + _BETA * X[_OFF].sum())


def _chain_apply_t(S):
    Z = np.full((_N, _N), _BETA * S.diagonal().sum())
    np.fill_diagonal(Z, _M.T @ S.diagonal())
    return Z


def test_the_chain_operator_is_what_the_comment_says():
    """Its adjoint is the transpose (``1e-12``: sums of 144 products of order 1) and its norm
    on symmetric unit vectors is ``n r^7`` (column 7): ``u_kk`` gives ``n r^k`` (``k < 8``) or
    0, and every off-diagonal ``u_ij`` the same ``diag(beta)``, of norm ``n beta = 6`` (the
    operator reads only the off-diagonal sum, 1 for each)."""
    rng = np.random.default_rng(0)
    X, S = rng.standard_normal((2, _N, _N))
    lhs = float((_chain_apply(X) * S).sum())
    assert lhs == pytest.approx(float((X * _chain_apply_t(S)).sum()), abs=1e-12)
    norms = [float(np.abs(_chain_apply(np.diag(np.eye(_N)[k]))).sum()) for k in range(_N)]
    np.testing.assert_allclose(norms, [_N * _R**k for k in range(8)] + [0.0] * 4, rtol=1e-15)
    u = np.zeros((_N, _N))
    u[3, 5] = u[5, 3] = 0.5
    assert float(np.abs(_chain_apply(u)).sum()) == _N * _BETA


@pytest.mark.parametrize("iters", [1, 2, 3, 5, 6, 7, 9])
def test_each_iteration_moves_one_column_along_the_chain(iters):
    """``n r^min(t, 7)`` after ``t`` iterations (``rel = 1e-14``: a power of ``r`` and a sum of
    twelve equal magnitudes)."""
    got = _estimate(_chain_apply, _chain_apply_t, _N, max_iter=iters)
    assert got == pytest.approx(_N * _R ** min(iters, 7), rel=1e-14)


def test_the_default_is_five_iterations():
    """``max_iter = 5`` (LAPACK dlacn2's ``ITMAX``): ``n r^5`` on the chain, not its norm."""
    assert _estimate(_chain_apply, _chain_apply_t, _N) == pytest.approx(_N * _R**5, rel=1e-14)


def test_the_iteration_stops_where_no_entry_of_z_beats_the_current_one():
    """Hager's (and dlacn2's) stop: ``||z||_inf <= z^T x``.  ``X -> diag(M diag(X))`` with
    ``M = [[1, -2, 0], [-2, 1, 0], [-1, 0, 2]]``: from the start the signs ``(-1, -1, 1)``
    give ``z = (0, 1, 2)``, so ``x = e_22`` and the estimate 2 (column 2); its signs are all
    ``+1``, ``z = M^T 1 = (-2, -1, 2)``, whose largest magnitude 2 equals ``z^T x = z_22``:
    the iteration stops there, a local maximum below the norm 4 (column 0), which dlacn2
    (``X(JLAST) = |X(J)|``) does not look for either.  The alternative vector gives
    ``5.5 / 13.5`` (by hand), so the estimate is 2 (exact in floating point)."""
    M = np.array([[1.0, -2.0, 0.0], [-2.0, 1.0, 0.0], [-1.0, 0.0, 2.0]])
    est = _estimate(lambda X: np.diag(M @ np.diag(X)), lambda S: np.diag(M.T @ np.diag(S)), 3)
    assert est == 2.0
