"""``gncrepro.lq.lyapunov`` checked against scipy (mutation kills).

- ``real_schur`` against ``scipy.linalg.schur`` (documented: the same LAPACK routine with the
  same workspace, so the same bits), with and without the ``lhp`` ordering, and the caller's
  matrix left alone unless ``overwrite`` is asked for;
- the recursive triangular stage (sizes above the ``_LEAF`` of 32, with the split falling inside
  a 2x2 block and between blocks) against ``scipy.linalg.solve_continuous_lyapunov`` and against
  the residual of the equation itself;
- ``SchurLyapunov``'s eigenvalue real parts against ``numpy.linalg.eigvals``, and the empty
  system.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.linalg import lapack

from gncrepro.lq.lyapunov import SchurLyapunov, real_schur, solve_lyapunov


def _pairs_matrix(n, seed, real_tail=0):
    """Stable ``M`` (n, n) with complex pairs (and ``real_tail`` real eigenvalues), rotated."""
    rng = np.random.default_rng(seed)
    D = np.zeros((n, n))
    npairs = (n - real_tail) // 2
    for i in range(npairs):
        s, w = -rng.uniform(0.1, 2.0), rng.uniform(0.5, 5.0)
        D[2 * i : 2 * i + 2, 2 * i : 2 * i + 2] = [[s, w], [-w, s]]
    for i in range(2 * npairs, n):
        D[i, i] = -rng.uniform(0.1, 2.0)
    D += np.triu(0.3 * rng.standard_normal((n, n)), 2)
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    return Q @ D @ Q.T


def _unsorted_matrix(n, seed):
    """Eigenvalues on both sides of the axis (so the ``lhp`` ordering moves some)."""
    rng = np.random.default_rng(seed)
    return rng.standard_normal((n, n))


@pytest.mark.parametrize("n", [1, 3, 6, 35])
def test_real_schur_is_scipys_schur(n):
    M = _unsorted_matrix(n, n)
    for sort_lhp, sort in ((False, None), (True, "lhp")):
        for _ in range(2):  # the second call takes the cached workspace size
            Mc = np.asfortranarray(M.copy())
            T, Z, sdim = real_schur(Mc, sort_lhp=sort_lhp)
            # documented: the same routine and workspace as scipy.linalg.schur, so the same bits
            ref = sla.schur(M, sort=sort, check_finite=False)
            Tr, Zr = ref[:2]
            assert np.array_equal(T, Tr) and np.array_equal(Z, Zr)
            if sort_lhp:
                assert sdim == ref[2] == int(np.sum(np.linalg.eigvals(M).real < 0))
            else:
                assert sdim == 0
            # the decomposition itself (rounding of n-term products: 1e-12 relative)
            assert np.allclose(Z @ T @ Z.T, M, rtol=0, atol=1e-12 * max(1.0, np.abs(M).max()) * n)
            assert np.allclose(Z.T @ Z, np.eye(n), rtol=0, atol=1e-13 * n)
            # overwrite=False (the default): the caller's matrix is not touched
            assert np.array_equal(Mc, M)


def test_real_schur_defaults_to_unsorted_and_queries_the_workspace_once_per_size():
    from gncrepro.lq import lyapunov

    n = 29  # a size whose workspace is queried here (the entry is removed first)
    M = _unsorted_matrix(n, 2)
    lyapunov._GEES_LWORK.pop(n, None)
    T, Z, sdim = real_schur(np.asfortranarray(M))  # defaults: unsorted, not overwritten
    Tr, Zr = sla.schur(M, check_finite=False)
    assert sdim == 0 and np.array_equal(T, Tr) and np.array_equal(Z, Zr)
    # the cached size is dgees' own workspace query (module comment: asked once per size)
    query = lapack.dgees(lambda wr, wi: None, M, lwork=-1)[-2][0].real
    assert lyapunov._GEES_LWORK[n] == int(query)
    T2, Z2, _ = real_schur(np.asfortranarray(M))  # from the cache: the same bits
    assert np.array_equal(T2, Tr) and np.array_equal(Z2, Zr)


def test_real_schur_sorted_puts_the_stable_eigenvalues_first():
    M = _unsorted_matrix(7, 11)
    T, Z, sdim = real_schur(np.asfortranarray(M), sort_lhp=True)
    d = np.diag(T)
    assert 0 < sdim < 7
    assert np.all(d[:sdim] < 0) and np.all(d[sdim:] >= 0)


@pytest.mark.parametrize(
    ("n", "real_tail"),
    [
        (5, 1),  # the leaf: one dtrsyl call
        (34, 0),  # k = 17 falls inside the pair (16, 17): moved to 18
        (36, 0),  # k = 18 falls between pairs
        (69, 3),  # two levels of splitting, real eigenvalues at the end
    ],
)
def test_solve_lyapunov_matches_scipy(n, real_tail):
    M = _pairs_matrix(n, n, real_tail)
    rng = np.random.default_rng(n + 1)
    G = rng.standard_normal((n, n))
    C = -(G @ G.T)
    X = solve_lyapunov(M, C)
    ref = sla.solve_continuous_lyapunov(M, C)
    # both backward stable on a well-conditioned equation (stable M, eigenvalues well apart
    # from the axis): agree to 1e-10 relative
    assert np.linalg.norm(X - ref) <= 1e-10 * np.linalg.norm(ref)
    assert np.array_equal(X, X.T)  # symmetrised
    R = M @ X + X @ M.T - C
    assert np.linalg.norm(R) <= 1e-12 * np.linalg.norm(M) * np.linalg.norm(X) * n
    # the same solver, one right-hand side after another
    lyap = SchurLyapunov(M)
    C2 = -np.diag(np.arange(1.0, n + 1))
    X2 = lyap.solve(C2)
    ref2 = sla.solve_continuous_lyapunov(M, C2)
    assert np.linalg.norm(X2 - ref2) <= 1e-10 * np.linalg.norm(ref2)


def test_triangular_stage_on_a_non_symmetric_split():
    """The off-diagonal blocks: a right-hand side with a single nonzero entry in the corner."""
    n = 40
    M = _pairs_matrix(n, 3)
    C = np.zeros((n, n))
    C[0, n - 1] = C[n - 1, 0] = 1.0
    X = SchurLyapunov(M).solve(C)
    ref = sla.solve_continuous_lyapunov(M, C)
    # well-conditioned (as above): 1e-10 relative
    assert np.linalg.norm(X - ref) <= 1e-10 * np.linalg.norm(ref)


@pytest.mark.parametrize("n", [2, 5, 36])
def test_eigenvalues_real_part(n):
    M = _pairs_matrix(n, 5 + n, n % 2)
    got = np.sort(SchurLyapunov(M).eigenvalues_real_part)
    ref = np.sort(np.linalg.eigvals(M).real)
    # eigenvalues of a normal-ish, well-separated matrix: 1e-10 absolute
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-10)


def test_the_empty_system_has_no_eigenvalues():
    lyap = SchurLyapunov(np.zeros((0, 0)))
    assert lyap.eigenvalues_real_part.shape == (0,)
    assert lyap.Z.shape == (0, 0)


def test_integer_input_is_converted():
    """``M`` and ``C`` of integers (documented array_like): the same as their float values."""
    M = np.array([[-2, 1], [0, -3]])
    C = np.array([[-1, 0], [0, -2]])
    X = SchurLyapunov(M).solve(C)
    ref = sla.solve_continuous_lyapunov(M.astype(float), C.astype(float))
    # 2x2, well-conditioned: 1e-13 relative
    np.testing.assert_allclose(X, ref, rtol=1e-13, atol=0)
