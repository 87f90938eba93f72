"""The LAPACK kernels of the pole assignment (gncrepro.lq.poles.kernels) against their
documented contract: the same calls as ``scipy.linalg.eig``, ``scipy.linalg.schur(...,
sort="lhp")`` and ``scipy.linalg.solve_continuous_lyapunov``, with the same workspace sizes
(queried once per order and kept), so the results are scipy's bit for bit; the input is not
overwritten; the refusals and the warning are scipy's.

Each test starts from empty workspace caches: in the mutation run the caches are already
filled by the tests before (mutmut forks every mutant from a process that ran them), so only
a test that empties them reaches the query.  The orders are chosen where the workspace
matters: ``?geev`` back-transforms the eigenvectors in blocks (``?trevc3``) only with the
optimal workspace (order 12 differs in the last bits with the minimal one), ``?gees`` reduces
to Hessenberg form in blocks from order 128 on (order 140)."""

import warnings

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.poles import kernels


@pytest.fixture
def empty_caches(monkeypatch):
    monkeypatch.setattr(kernels, "_LWORK_GEEV", {})
    monkeypatch.setattr(kernels, "_LWORK_GEES", {})


def _rand(n, seed):
    return np.random.default_rng(seed).standard_normal((n, n))


def test_eig_right_is_scipys_and_keeps_one_workspace_per_order(empty_caches):
    for n, seed in [(2, 0), (12, 1), (2, 2)]:
        a = _rand(n, seed)
        w, v = kernels.eig_right(a)
        w0, v0 = sla.eig(a, check_finite=False)
        # bit for bit: the same LAPACK call with the same workspace (the documented contract)
        assert np.array_equal(w, w0) and np.array_equal(v, v0)
    cache = kernels._LWORK_GEEV
    assert sorted(cache) == [2, 12]  # one entry per order, the later order-2 call reused it
    # an integer workspace of at least LAPACK's minimum 4 n (dgeev with right vectors)
    assert all(isinstance(lw, int) and lw >= 4 * n for n, lw in cache.items())


def test_schur_lhp_is_scipys_and_keeps_one_workspace_per_order(empty_caches):
    for n, seed in [(3, 3), (140, 4), (3, 5)]:
        a = _rand(n, seed)
        T, Z, sdim = kernels.schur_lhp(a)
        T0, Z0, sdim0 = sla.schur(a, sort="lhp", check_finite=False)
        assert np.array_equal(T, T0) and np.array_equal(Z, Z0) and sdim == sdim0  # bit for bit
    cache = kernels._LWORK_GEES
    assert sorted(cache) == [3, 140]
    # an integer workspace of at least LAPACK's minimum 3 n (dgees)
    assert all(isinstance(lw, (int, np.integer)) and lw >= 3 * n for n, lw in cache.items())


def test_lyapunov_is_scipys_without_a_warning_on_a_regular_equation(empty_caches):
    a, q = _rand(4, 6) - 3 * np.eye(4), _rand(4, 7)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning: the equation is regular
        x = kernels.lyapunov(a, q)
    assert np.array_equal(x, sla.solve_continuous_lyapunov(a, q))  # bit for bit
    # and it solves the equation (1e-12 of the terms' size: a well-conditioned 4x4 equation)
    assert np.abs(a @ x + x @ a.T - q).max() <= 1e-12 * np.abs(a).max() * np.abs(x).max() * 8


def test_lyapunov_scaled_solution_and_warning_are_scipys(empty_caches):
    # a = diag(1e-300, 2e-300), q = 1e300 I: ?trsyl scales the right-hand side by 1e-300 to
    # avoid overflow and reports the near-singular pair (info = 1): scipy warns and returns
    # the scaled solution, and so must the kernel
    a, q = np.diag([1e-300, 2e-300]), 1e300 * np.eye(2)
    with pytest.warns(RuntimeWarning, match="eigenvalue pair"):
        x = kernels.lyapunov(a, q)
    with pytest.warns(RuntimeWarning, match="eigenvalue pair"):
        x0 = sla.solve_continuous_lyapunov(a, q)
    assert np.array_equal(x, x0) and np.isfinite(x).all()


@pytest.mark.parametrize(
    "a, q",
    [(np.ones((2, 3)), np.ones((2, 3))), (np.eye(2), np.eye(3)), (np.ones(3), np.ones(3))],
    ids=["not square", "shapes differ", "one-dimensional"],
)
def test_lyapunov_refuses_bad_shapes_by_name(a, q):
    with pytest.raises(ValueError, match="square and of the same shape"):
        kernels.lyapunov(a, q)


def test_schur_lhp_leaves_its_argument_unchanged():
    # a Fortran-ordered float64 array is the one LAPACK could overwrite in place
    a = np.asfortranarray(_rand(5, 8))
    a0 = a.copy()
    kernels.schur_lhp(a)
    assert np.array_equal(a, a0)


def test_schur_lhp_refuses_an_empty_matrix():
    for shape in [(0, 0), (0, 2)]:
        with pytest.raises(ValueError, match="nonempty square"):
            kernels.schur_lhp(np.zeros(shape))
