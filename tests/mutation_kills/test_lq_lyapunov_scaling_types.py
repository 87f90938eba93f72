"""``gncrepro.lq.lyapunov``: ``dtrsyl``'s scale factor, its refusals and the result types
(mutation kills).

- ``dtrsyl`` solves ``T1 X + X T2^T = scale F`` with ``scale <= 1`` chosen to avoid overflow;
  the solution is ``X / scale``.  A solution near the top of the float range (``1e285`` over
  ``2e-10``) makes ``scale = 1e-285``: checked against the closed form ``c / (2 m)`` of the 1x1
  (and diagonal) equation.  (Not against ``scipy.linalg.solve_continuous_lyapunov``: scipy 1.17
  multiplies by ``scale`` there and returns ``5e-276`` for ``5e294``.)
- a scale of 0 (an infinite right-hand side: ``dtrsyl`` cannot represent the solution) is a
  ``LinAlgError``, not a NaN result;
- the results are float64 whatever the input type: the empty system (scipy's ``schur`` keeps
  float32 for an empty float32 matrix) and a longdouble or object ``C`` at a size where the
  recursive stage forms products with ``C`` itself.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.linalg import lapack

from gncrepro.lq.lyapunov import SchurLyapunov, _sylvester_quasi_triangular, solve_lyapunov


def test_overflow_avoiding_scale_is_undone_1x1():
    m, c = -1e-10, -1e285
    # the path taken: dtrsyl scales the right-hand side by 1e-285 (to 1e-15 relative)
    _, scale, _ = lapack.dtrsyl(np.array([[m]]), np.array([[m]]), np.array([[c]]), tranb="T")
    assert scale == pytest.approx(1e-285, rel=1e-15)
    X = solve_lyapunov(np.array([[m]]), np.array([[c]]))
    # closed form 2 m x = c: x = 5e294 (a few roundings: 1e-15 relative)
    assert X[0, 0] == pytest.approx(c / (2 * m), rel=1e-15)


def test_overflow_avoiding_scale_is_undone_diagonal():
    m = np.array([-1e-10, -2e-10, -4e-10])
    c = np.array([-1e285, -1e285, -3e284])
    X = SchurLyapunov(np.diag(m)).solve(np.diag(c))
    # decoupled: x_ii = c_i / (2 m_i), x_ij = 0 (a few roundings: 1e-15 relative)
    np.testing.assert_allclose(np.diag(X), c / (2 * m), rtol=1e-15, atol=0)
    assert np.all(X[~np.eye(3, dtype=bool)] == 0.0)


def test_zero_scale_is_refused():
    T = np.array([[-0.25]])
    F = np.array([[np.inf]])
    # dtrsyl cannot represent this solution: scale 0 (and a NaN "solution")
    _, scale, _ = lapack.dtrsyl(T, T, F, tranb="T")
    assert scale == 0.0
    with pytest.raises(np.linalg.LinAlgError, match="dtrsyl failed"):
        _sylvester_quasi_triangular(T, T, F)
    # the same through the (unvalidated) solver class
    with pytest.raises(np.linalg.LinAlgError, match="dtrsyl failed"):
        SchurLyapunov(T).solve(F)


@pytest.mark.parametrize("dtype", [np.float32, bool, np.longdouble])
def test_empty_system_is_float64(dtype):
    lyap = SchurLyapunov(np.zeros((0, 0), dtype=dtype))
    # float64 as for every non-empty M (dgees computes in float64): no dtype from the input
    assert lyap.T.dtype == np.float64 and lyap.Z.dtype == np.float64
    assert lyap.eigenvalues_real_part.dtype == np.float64
    assert lyap.eigenvalues_real_part.shape == (0,)


def _stable(n, seed):
    rng = np.random.default_rng(seed)
    return rng.standard_normal((n, n)) - 6.0 * np.eye(n)


@pytest.mark.parametrize("kind", ["longdouble", "object"])
@pytest.mark.parametrize("n", [3, 34])
def test_rhs_of_another_type_is_solved_in_float64(kind, n):
    M = _stable(n, n)
    G = np.random.default_rng(n + 1).standard_normal((n, n))
    C = G @ G.T
    if kind == "longdouble":
        Cx = C.astype(np.longdouble)
    else:  # exact rationals of the same values (a real array_like)
        Cx = np.array([[Fraction(float(v)) for v in row] for row in C], dtype=object)
    X = SchurLyapunov(M).solve(Cx)
    # float64 at every size (at n <= 32 dtrsyl's float64 output, above it the recursion)
    assert X.dtype == np.float64
    ref = sla.solve_continuous_lyapunov(M, C)
    # well-conditioned (M + M^T well inside the left half plane): 1e-12 relative
    assert np.linalg.norm(X - ref) <= 1e-12 * np.linalg.norm(ref)
