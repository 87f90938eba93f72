"""Kill tests (docs/mutation.md) for the edges of the direct LAPACK calls
(lq/riccati/lapack_calls.py): non-finite input refused as numpy and scipy refuse it, a singular
triangle refused, the orders above the direct-call limits through numpy (the same values),
and the triangle that ``eigvalsh`` reads.
"""

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.riccati import lapack_calls as lc


def _bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_input_is_refused_as_numpy_and_scipy_refuse_it(bad):
    M = np.eye(3)
    M[1, 2] = bad
    with pytest.raises(np.linalg.LinAlgError):
        np.linalg.eigvals(M)
    with pytest.raises(np.linalg.LinAlgError):
        lc.eigvals_real(M)
    S = np.eye(3)
    S[1, 1] = bad
    with pytest.raises(np.linalg.LinAlgError):
        lc.eigvalsh(S)
    with pytest.raises(ValueError, match="must not contain infs or NaNs"):
        lc.solve_triangular(np.triu(np.ones((3, 3))), M[:, 1:], lower=False)
    with pytest.raises(ValueError, match="must not contain infs or NaNs"):
        lc.solve_triangular(np.where(np.isfinite(M), np.triu(M) + np.eye(3), bad), np.ones((3, 1)),
                            lower=False)  # fmt: skip


@pytest.mark.parametrize("order", ["C", "F"])
@pytest.mark.parametrize("lower", [True, False])
def test_a_singular_triangle_is_refused(order, lower):
    a = np.array(np.tril(np.ones((3, 3))) if lower else np.triu(np.ones((3, 3))), order=order)
    a[1, 1] = 0.0
    with pytest.raises(np.linalg.LinAlgError, match="singular matrix"):
        lc.solve_triangular(a, np.ones((3, 2)), lower=lower)
    with pytest.raises(np.linalg.LinAlgError):
        sla.solve_triangular(a, np.ones((3, 2)), lower=lower)


def test_orders_above_the_direct_limits_are_numpys():
    rng = np.random.default_rng(2)
    for n in (lc.EIG_DIRECT_MAX, lc.EIG_DIRECT_MAX + 1):
        M = rng.standard_normal((n, n))
        assert _bits(lc.eigvals_real(M), np.linalg.eigvals(M).real)
    for n in (lc.EIGH_DIRECT_MAX, lc.EIGH_DIRECT_MAX + 1):
        S = rng.standard_normal((n, n))
        S = S + S.T
        assert _bits(lc.eigvalsh(S), np.linalg.eigvalsh(S))


def test_eigvalsh_reads_the_lower_triangle_and_sorts_ascending():
    """By hand: the lower triangle of ``[[2, 99], [1, 2]]`` is ``[[2, 1], [1, 2]]``,
    eigenvalues 1 and 3 (``abs = 1e-15``: order-1 rounding)."""
    w = lc.eigvalsh(np.array([[2.0, 99.0], [1.0, 2.0]]))
    np.testing.assert_allclose(w, [1.0, 3.0], rtol=0, atol=1e-15)


def test_norms_by_hand():
    """``[[1, -2], [3, 4]]``: Frobenius ``sqrt 30``, 1-norm ``max(1 + 3, 2 + 4) = 6``; a
    non-contiguous view is read in its own order."""
    x = np.array([[1.0, -2.0], [3.0, 4.0]])
    assert lc.fro_norm(x) == np.sqrt(30.0)
    assert lc.norm_1(x) == 6.0
    big = np.arange(16.0).reshape(4, 4)
    assert lc.fro_norm(big[::2, ::2]) == np.linalg.norm(big[::2, ::2])
    assert lc.fro_norm(x.T) == np.sqrt(30.0)
