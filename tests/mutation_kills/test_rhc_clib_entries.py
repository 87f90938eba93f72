"""Kill tests (docs/mutation.md) for the checked ctypes entry points of a compiled problem
(``CompiledProblem.residual_into``, ``update``, ``ms_update``, ``cb_update``), which the solvers
bypass on their per-call path: each called directly on a solver's memory against the numpy
reference solver of the same settings (the same generated expressions by lambdify), and each
array's size check refused by the array's name.  One compiled problem for the module."""

import functools

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X = np.array([0.4, -0.2, 0.3])
TIME, DT = 0.7, 0.01


@functools.cache
def _problem():
    """Three states, two inputs, the first bounded below (one multiplier pair), the time in the
    dynamics (so that the time argument reaches the kernel)."""
    x, u, k, t = sp.symbols("a b c"), sp.symbols("u v"), sp.Symbol("k"), sp.Symbol("t")
    f = [x[1], -k * sp.sin(x[0]) + u[0], -x[2] + u[1] * x[0] + sp.sin(3 * t)]
    l = (x[0] ** 2 + x[1] ** 2 + x[2] ** 2 + u[0] ** 2 + 2 * u[1] ** 2) / 2  # noqa: E741
    phi = 5 * (x[0] ** 2 + x[1] ** 2 + x[2] ** 2)
    ocp = OCP.from_sympy(list(x), list(u), f, l, phi, u_bounds=[(-0.5, None), None],
                         params={k: 2.0}, t=t)  # fmt: skip
    ocp.compiled  # noqa: B018  (built once, in the fixture's setup)
    ocp.hu(np.zeros(3), np.zeros(ocp.nw), np.zeros(3))  # and the numpy functions lambdified
    return ocp


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def start(ocp):
    rng = np.random.default_rng(5)
    U = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), ST.N)
    return U + 0.01 * rng.normal(size=U.size)


def pair(ocp, settings):
    a, b = make_solver(ocp, settings, "numpy"), make_solver(ocp, settings, "compiled")
    U = start(ocp)
    a.U, b.U = U.copy(), U.copy()
    return a, b


def assert_same_update(a, b, nf_a, nf_b):
    # the same expressions evaluated by lambdify and by C: rounding, amplified to about 1e-8
    # relative by the forward differences of step 1e-6 in dU/dt (the lock-step tests of
    # test_rhc_condensed_bounds.py and test_rhc_multiple_shooting.py measure up to 2e-6)
    assert nf_b == pytest.approx(nf_a, rel=1e-9)
    np.testing.assert_allclose(b.U, a.U, rtol=0, atol=1e-6 * np.abs(a.U).max())
    np.testing.assert_allclose(b.Udot, a.Udot, rtol=0, atol=2e-5 * np.abs(a.Udot).max())


def test_residual_into_fills_f_with_the_references_residual(ocp):
    """``F`` of the compiled residual equals the numpy reference's (``atol`` 1e-12 of its
    size: lambdify and C round differently), at the given time and at the default time 0
    (the time enters ``f``: the two differ); integer-valued ``U`` is refused (float64 only),
    as is each array that is too short, by its name."""
    a, b = pair(ocp, ST)
    mod, U, n = ocp.compiled, start(ocp), ST.N * ocp.nw
    for t in (TIME, None):
        F = np.full(n, np.nan)
        if t is None:
            mod.residual_into(b.mem, U, X, 0.9, F)
            ref = a.residual_T(U, X, 0.9, 0.0)
        else:
            mod.residual_into(b.mem, U, X, 0.9, F, t)
            ref = a.residual_T(U, X, 0.9, t)
        np.testing.assert_allclose(F, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    assert np.abs(a.residual_T(U, X, 0.9, TIME) - a.residual_T(U, X, 0.9, 0.0)).max() > 1e-3
    F = np.zeros(n)
    for bad, name in (((U[:-1], X, F), "U"), ((U, X[:-1], F), "x"), ((U, X, F[:-1]), "F")):
        with pytest.raises(ValueError, match=f"^{name} must hold at least"):
            mod.residual_into(b.mem, bad[0], bad[1], 0.9, bad[2], TIME)
    with pytest.raises(TypeError, match="^U must be a C-contiguous float64"):
        mod.residual_into(b.mem, np.round(U).astype(int), X, 0.9, F, TIME)


def test_update_is_the_references_update(ocp):
    """Three updates through ``CompiledProblem.update`` on the compiled solver's memory, each
    equal to the numpy reference's update (the norm returned is ``||F||`` before it); a short
    state is refused by its name."""
    a, b = pair(ocp, ST)
    for k in range(3):
        _, nf_a = a.update(X, TIME + k * DT, DT)
        nf_b = ocp.compiled.update(b.mem, b.VA, X.copy(), TIME + k * DT, DT)
        assert_same_update(a, b, nf_a, nf_b)
    with pytest.raises(ValueError, match="^x must hold at least 3"):
        ocp.compiled.update(b.mem, b.VA, X[:2].copy(), TIME, DT)


def test_ms_update_is_the_references_multiple_shooting_update(ocp):
    """The same through ``ms_update`` with the multiple-shooting states and costates ``XL``
    (made consistent first, as the solver does); short arrays refused by name."""
    st = ST.replace(shooting="multiple")
    a, b = pair(ocp, st)
    a.consistent(X, TIME)
    b.consistent(X, TIME)
    for k in range(3):
        _, nf_a = a.update(X, TIME + k * DT, DT)
        nf_b = ocp.compiled.ms_update(b.mem, b.VA, b.XL, X.copy(), TIME + k * DT, DT)
        assert_same_update(a, b, nf_a, nf_b)
        np.testing.assert_allclose(b.X, a.X, rtol=0, atol=1e-5 * np.abs(a.X).max())
    with pytest.raises(ValueError, match="^x must hold at least 3"):
        ocp.compiled.ms_update(b.mem, b.VA, b.XL, X[:2].copy(), TIME, DT)
    with pytest.raises(ValueError, match="^XL must hold at least"):
        ocp.compiled.ms_update(b.mem, b.VA, b.XL[:-1], X.copy(), TIME, DT)


def test_cb_update_is_the_references_condensed_bounds_update(ocp):
    """The same through ``cb_update`` with the condensed bounds' array ``CB``; short arrays
    refused by name (``CB`` must hold ``cb_size(N)`` floats: the steps' count, ``mem[7]``)."""
    st = ST.replace(condense_bounds=True)
    a, b = pair(ocp, st)
    for k in range(3):
        _, nf_a = a.update(X, TIME + k * DT, DT)
        nf_b = ocp.compiled.cb_update(b.mem, b.VA, b.CB, X.copy(), TIME + k * DT, DT)
        assert_same_update(a, b, nf_a, nf_b)
    size, nb = ocp.compiled.cb_size(ST.N)
    assert nb == 1 and b.CB.size == size
    with pytest.raises(ValueError, match="^x must hold at least 3"):
        ocp.compiled.cb_update(b.mem, b.VA, b.CB, X[:2].copy(), TIME, DT)
    with pytest.raises(ValueError, match=f"^CB must hold at least {size} values"):
        ocp.compiled.cb_update(b.mem, b.VA, b.CB[:-1], X.copy(), TIME, DT)
