"""Kill tests (docs/mutation.md) for the forward-error bound's pieces (lq/riccati/bound.py)
against independent computations: the inverse Lyapunov operator from ``numpy.kron``
(``Omega(X) = M X + X M^T`` is ``I (x) M + M (x) I`` on column-major ``vec``), the residual
weight written out from the module docstring's formula, and the 1-norm estimator on operators
whose norm is known exactly.
"""

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.riccati.bound import (
    KRONECKER_MAX,
    error_bound,
    kronecker_bounds,
    norm1_estimate,
    residual_weight,
    solution_bound,
)

_EPS = np.finfo(float).eps


def _exact(M, W, dd, p_max):
    """``max_ij (dd o (|Omega^-1| W))_ij / p_max`` from ``numpy.kron`` (independent of the
    module's written-out layout)."""
    n = M.shape[0]
    eye = np.eye(n)
    Linv = np.linalg.inv(np.kron(eye, M) + np.kron(M, eye))
    v = np.abs(Linv) @ W.reshape(-1, order="F")
    return float((dd.reshape(-1, order="F") * v).max() / p_max)


def _problem(seed, n):
    rng = np.random.default_rng(seed)
    M = rng.standard_normal((n, n)) - 3.0 * np.eye(n)  # stable: Omega invertible
    T, Z = sla.schur(M)
    W = np.abs(rng.standard_normal((n, n)))
    W = W + W.T
    d = 2.0 ** rng.integers(-3, 4, n)
    return M, T, Z, W, np.outer(d, d)


@pytest.mark.parametrize("n", [1, 2, 3, KRONECKER_MAX])
def test_kronecker_bound_is_the_norm_from_numpy_kron(n):
    """``rtol = 1e-12``: the same inverse formed two ways, of a well-conditioned operator
    (eigenvalues of ``M`` near -3)."""
    M, T, Z, W, dd = _problem(n, n)
    want = _exact(M, W, dd, 2.5)
    got = kronecker_bounds(T[None], Z[None], W[None], dd[None], np.array([2.5]))
    assert got.shape == (1,)
    assert got[0] == pytest.approx(want, rel=1e-12, abs=0)
    assert error_bound(T, Z, W, dd, 2.5) == pytest.approx(want, rel=1e-12, abs=0)


def test_kronecker_bounds_of_a_stack_are_each_problems_own():
    """A stack of three problems: each entry is that problem's bound (``rtol = 1e-12``)."""
    probs = [_problem(s, 3) for s in (10, 11, 12)]
    T, Z, W, dd = (np.stack([p[i] for p in probs]) for i in (1, 2, 3, 4))
    p_max = np.array([1.0, 0.5, 4.0])
    got = kronecker_bounds(T, Z, W, dd, p_max)
    for i, p in enumerate(probs):
        assert got[i] == pytest.approx(_exact(p[0], p[3], p[4], p_max[i]), rel=1e-12, abs=0)


def test_a_singular_operator_gives_an_infinite_bound():
    """``M = diag(1, -1)``: ``Omega`` maps ``e1 e2^T`` to 0 (eigenvalues ``1 + (-1)``), so no
    bound can be formed: ``inf`` (``error_bound``), ``LinAlgError`` from the stacked form."""
    T = np.diag([1.0, -1.0])
    Z = np.eye(2)
    W = np.ones((2, 2))
    assert error_bound(T, Z, W, np.ones((2, 2)), 1.0) == np.inf
    with pytest.raises(np.linalg.LinAlgError):
        kronecker_bounds(T[None], Z[None], W[None], np.ones((1, 2, 2)), np.array([1.0]))


def test_a_zero_or_overflowing_scale_gives_inf_not_nan():
    """``p_max = 0`` divides by the smallest normal number: the bound overflows to ``inf``."""
    M, T, Z, W, dd = _problem(3, 2)
    assert error_bound(T, Z, W, dd, 0.0) == np.inf
    assert error_bound(T, Z, 1e300 * W, dd, 1e-300) == np.inf


@pytest.mark.parametrize("seed", [0, 3, 4, 5])
def test_the_estimator_attains_the_exact_norm_on_these_problems(seed):
    """Ten states (above ``KRONECKER_MAX``: the Hager/Higham estimator on the Schur form):
    on these four problems the estimate is the exact norm from ``numpy.kron`` (``rtol = 1e-12``;
    the estimator found the maximising column)."""
    n = KRONECKER_MAX + 2
    M, T, Z, W, dd = _problem(seed, n)
    assert error_bound(T, Z, W, dd, 2.0) == pytest.approx(_exact(M, W, dd, 2.0), rel=1e-12)


@pytest.mark.parametrize("seed", [1, 2, 6, 7])
def test_the_estimate_is_a_lower_bound_within_a_factor_of_three(seed):
    """Where it is not exact it is a lower bound (every iterate is a feasible vector) and,
    as documented, within a factor 3 of the norm (``1e-12``: rounding of the comparison)."""
    n = KRONECKER_MAX + 2
    M, T, Z, W, dd = _problem(seed, n)
    want = _exact(M, W, dd, 2.0)
    got = error_bound(T, Z, W, dd, 2.0)
    assert want / 3.0 <= got <= want * (1.0 + 1e-12)


def test_norm1_estimate_of_an_entrywise_weight():
    """``X -> H o X`` with ``H >= 0`` symmetric: on symmetric unit vectors ``(e_ij + e_ji)/2``
    its 1-norm is ``max H`` (exact), which the estimator finds; ``n = 1``: the entry."""
    H = np.array([[1.0, 2.0, 0.5], [2.0, 3.0, 7.0], [0.5, 7.0, 1.0]])
    est = norm1_estimate(lambda X: H * X, lambda X: H * X, 3)
    assert est == pytest.approx(7.0, rel=1e-15)
    assert norm1_estimate(lambda X: 4.0 * X, lambda X: 4.0 * X, 1) == 4.0


def test_norm1_estimate_needs_the_alternative_vector():
    """An operator that cancels on every unit vector the power iteration visits but not on the
    alternating vector: ``X -> (sum_k s_k X_k) S`` for the alternating sign pattern ``S``
    (``s = vec S``).  Its 1-norm on symmetric ``e_ij`` is ``||S||_1 = n^2`` where the signs
    agree; the estimate must at least reach the alternative vector's value, here computed by
    hand: ``x_k = (-1)^k (1 + k / (n^2 - 1))``, symmetrised, gives ``2 |s . x| n^2 / (3 ||x||_1)``.
    """
    n = 3
    k = np.arange(n * n)
    S = ((-1.0) ** k).reshape(n, n)
    S = 0.5 * (S + S.T)

    def apply(X):
        return float((S * X).sum()) * S

    x = ((-1.0) ** k * (1.0 + k / (n * n - 1))).reshape(n, n)
    x = 0.5 * (x + x.T)
    alt = 2.0 * abs(float((S * x).sum())) * np.abs(S).sum() / (3.0 * np.abs(x).sum())
    est = norm1_estimate(apply, apply, n)
    exact = max(np.abs(S).sum() * abs(S[i, j] + S[j, i]) / 2 for i in range(n) for j in range(n))
    assert alt * (1 - 1e-14) <= est <= exact * (1 + 1e-14)


def test_residual_weight_is_the_documented_formula():
    """``W = |R| + gamma (|A^T||P| + |P||A| + |Q| + U|Y|^T + |Y|U^T + |Y||Y|^T)``,
    ``Y = P Bs``, ``U = |P||Bs|``, ``gamma = (n + m + 4) eps``, written out entry by entry in
    Python floats on signed data (``rtol = 1e-14``: sums of a few positive terms)."""
    rng = np.random.default_rng(5)
    n, m = 3, 2
    A, Bs, Q, P, R = (rng.standard_normal(s) for s in ((n, n), (n, m), (n, n), (n, n), (n, n)))
    g = (n + m + 4) * _EPS
    want = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            pa = sum(abs(P[i, k]) * abs(A[k, j]) for k in range(n))
            ap = sum(abs(A[k, i]) * abs(P[j, k]) for k in range(n))  # (|P||A|)^T = |A^T||P^T|
            U = lambda r, c: sum(abs(P[r, k]) * abs(Bs[k, c]) for k in range(n))  # noqa: E731
            Y = lambda r, c: abs(sum(P[r, k] * Bs[k, c] for k in range(n)))  # noqa: E731
            uy = sum(U(i, c) * Y(j, c) + Y(i, c) * U(j, c) + Y(i, c) * Y(j, c) for c in range(m))
            want[i, j] = abs(R[i, j]) + g * (pa + ap + abs(Q[i, j]) + uy)
    np.testing.assert_allclose(residual_weight(A, Bs, Q, P, R), want, rtol=1e-14)


def test_solution_bound_forms_the_schur_form_when_not_given_and_refuses_non_finite():
    """Without the refinement's Schur form it forms that of ``(A - Bs Bs^T P)^T`` itself (the
    bound of the Kronecker norm of that closed loop, ``rtol = 1e-12``); a non-finite weight
    gives ``inf``."""
    A = np.array([[0.0, 1.0], [-2.0, -0.5]])
    Bs = np.array([[0.0], [1.0]])
    Q = np.eye(2)
    P = sla.solve_continuous_are(A, Bs, Q, np.eye(1))
    res = A.T @ P + P @ A + Q - P @ Bs @ Bs.T @ P
    W = residual_weight(A, Bs, Q, P, res)
    M = (A - Bs @ Bs.T @ P).T
    want = _exact(M, W, np.ones((2, 2)), np.abs(P).max())
    got = solution_bound(A, Bs, Q, P, res, None, np.ones((2, 2)), np.abs(P).max())
    assert got == pytest.approx(want, rel=1e-12)
    bad = res.copy()
    bad[0, 0] = np.inf
    assert solution_bound(A, Bs, Q, P, bad, None, np.ones((2, 2)), 1.0) == np.inf
