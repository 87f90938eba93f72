"""Kill tests (docs/mutation.md) for ``rhc.condensed_bounds`` against its docstrings and
independent computations: the 2 x 2 solve against numpy's, the step layout of the bounds'
unknowns (``nu + 2 i``, ``nu + 2 i + 1`` for the ``i``-th bounded input) for a problem with a
second bounded input and an equality multiplier after them, the six derivatives against central
differences of the problem's own stationarity rows, the documented refusal of bound rows that
involve other symbols, a long-double ``U`` read as its float64 values, the inclusive
``f_bound``, and a problem without bounds, for which the condensed update is plain C/GMRES's."""

import types

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings
from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.condensed_bounds import (
    CondensedBoundsCGMRES,
    _solve2,
    bound_blocks,
    free_indices,
)

SETTINGS = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=8, zeta=10.0, condense_bounds=True)


X0 = np.array([0.3, -0.2])


def _warm(ocp):
    """Evaluate the problem's lazily built numeric functions once (here in the fixture, not in
    a test's duration: docs/mutation.md)."""
    x, w, lam = np.zeros(ocp.nx), np.full(ocp.nw, 0.5), np.zeros(ocp.nx)
    ocp.f(x, w), ocp.hu(x, w, lam), ocp.hx(x, w, lam), ocp.phix(x), ocp.project(np.tile(w, 2))
    return ocp


@pytest.fixture(scope="module")
def problems():
    """``ocp3``: three inputs, the first and the third bounded (Fischer-Burmeister), one
    equality ``u1 = x``: a step's unknowns are ``u0 u1 u2 | mu0 mu0' | mu2 mu2' | nu``.
    ``free``: one unbounded input."""
    x, y, u0, u1, u2 = sp.symbols("x y u0 u1 u2")
    ocp3 = OCP.from_sympy(
        [x, y], [u0, u1, u2], [-x + u0 + u1, -y + u2],
        (x**2 + y**2 + u0**2 + u1**2 + u2**2) / 2, x**2 / 2,
        u_bounds=[(-1.0, 2.0), None, (-0.5, 0.5)], eq=[u1 - x],
    )  # fmt: skip
    free = OCP.from_sympy([x], [u0], [-x + u0], (x**2 + u0**2) / 2, x**2 / 2)
    bound_blocks(ocp3.spec)  # sympy's first derivatives of these rows take seconds: here, once
    return {"ocp3": _warm(ocp3), "free": _warm(free)}


@pytest.fixture(scope="module")
def solvers(problems):
    """Condensed solvers of ``ocp3`` at one ``U``: with the default ``f_bound``, with
    ``f_bound`` equal to ``||F||`` there, and one float64 step below it."""
    ocp3 = problems["ocp3"]
    U = np.tile([0.5, 0.3, 0.1, 0.2, 0.2, 0.3, 0.3, 0.0], SETTINGS.N)
    sol = CondensedBoundsCGMRES(ocp3, SETTINGS)
    nf = float(np.linalg.norm(sol.residual(U, X0, 0.0)))
    out = {"sol": sol, "nf": nf}
    for key, bound in (("at", nf), ("below", float(np.nextafter(nf, 0)))):
        out[key] = CondensedBoundsCGMRES(ocp3, SETTINGS.replace(f_bound=bound))
        out[key].U = U
    return out


pytestmark = pytest.mark.usefixtures("problems")


def test_solve2_is_the_2x2_solve():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(5, 3, 4))
    J[..., 1] += 2.0  # J1 != J2: the off-diagonal entries are told apart
    r0, r1 = rng.normal(size=(2, 5, 3))
    d0, d1 = _solve2(J, r0, r1)
    M = J.reshape(5, 3, 2, 2)
    ref = np.linalg.solve(M, np.stack([r0, r1], axis=-1)[..., None])[..., 0]
    # random well-conditioned 2 x 2 systems: both solves are backward stable (~1e-15)
    np.testing.assert_allclose(d0, ref[..., 0], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(d1, ref[..., 1], rtol=1e-10, atol=1e-12)


def test_each_bound_owns_its_two_unknowns(problems):
    ocp3 = problems["ocp3"]
    spec = ocp3.spec
    assert ocp3.nw == 8
    assert [b[:2] for b in bound_blocks(spec)] == [(0, 3), (2, 5)]
    assert free_indices(spec) == [0, 1, 2, 7]


def test_block_derivatives_are_those_of_the_stationarity_rows(problems, solvers):
    """At a random point, ``[dr0/da1, dr0/da2, dr1/da1, dr1/da2, dr0/du, dr1/du]`` equal central
    differences of the rows ``k``, ``k + 1`` of the problem's ``hu``."""
    ocp3, sol = problems["ocp3"], solvers["sol"]
    rng = np.random.default_rng(0)
    U = rng.uniform(0.2, 0.9, sol.N * ocp3.nw)
    J = sol.local_jacobians(U)
    assert J.shape == (sol.N, 2, 6)
    x, lam, h = np.array([0.3, -0.2]), np.array([0.1, 0.4]), 1e-6
    for i, w in enumerate(U.reshape(sol.N, -1)):
        for b, (j, k) in enumerate([(0, 3), (2, 5)]):
            fd = []
            for row in (k, k + 1):
                for v in (k, k + 1, j):
                    e = np.zeros_like(w)
                    e[v] = h
                    up, down = ocp3.hu(x, w + e, lam, 0.0), ocp3.hu(x, w - e, lam, 0.0)
                    fd.append((up[row] - down[row]) / (2 * h))
            fd = [fd[0], fd[1], fd[3], fd[4], fd[2], fd[5]]
            # central differences: truncation ~h^2 |r'''| ~ 1e-12, rounding ~1e-16 / h = 1e-10
            np.testing.assert_allclose(J[i, b], fd, rtol=1e-7, atol=1e-8)


def test_rows_involving_other_symbols_are_refused():
    u, a1, a2, e, x = sp.symbols("u a1 a2 e x")
    for r0, r1 in ((a1 - e, a2 + x * u), (a1 + x, a2 - u)):
        spec = types.SimpleNamespace(w=(u, a1, a2), p=(e,), nu=1, bounded=(0,),
                                     hw=(u + a1, r0, r1))  # fmt: skip
        with pytest.raises(ValueError, match=r"^the bound rows of input 0 involve \['x'\]"):
            bound_blocks(spec)
    ok = types.SimpleNamespace(w=(u, a1, a2), p=(e,), nu=1, bounded=(0,),
                               hw=(u + a1, a1 * e - u, a2 * u))  # fmt: skip
    ((j, k, d),) = bound_blocks(ok)
    assert (j, k) == (0, 1) and d == [e, 0, 0, u, -1, a2]


def test_a_long_double_U_is_read_as_its_float64_values(solvers):
    sol = solvers["sol"]
    U = np.random.default_rng(1).uniform(0.2, 0.9, sol.U.size).astype(np.longdouble)
    U = U * (1 + np.longdouble(2) ** -60)  # bits a float64 does not hold
    np.testing.assert_array_equal(sol.local_jacobians(U), sol.local_jacobians(U.astype(float)))


def test_f_bound_is_inclusive(solvers):
    """``||F||`` equal to ``f_bound`` is not above it; one float64 step above it is."""
    assert solvers["at"].update(X0, 0.0, 0.01)[1] == solvers["nf"]
    with pytest.raises(CGMRESDiverged):
        solvers["below"].update(X0, 0.0, 0.01)


def test_without_bounds_the_condensed_update_is_plain_cgmres(problems):
    """Nothing to condense: ``g`` is every unknown, ``adot_0 = 0`` and ``E v = v``, so the
    update is C/GMRES's (the module docstring's formulas reduce to the class docstring's)."""
    x = np.array([1.0])
    free = problems["free"]
    plain, cond = CGMRES(free, SETTINGS), CondensedBoundsCGMRES(free, SETTINGS)
    assert cond.local_jacobians(cond.U).shape == (SETTINGS.N, 0, 6)
    for k in range(3):
        u_p, nf_p = plain.update(x, 0.01 * k, 0.01)
        u_c, nf_c = cond.update(x, 0.01 * k, 0.01)
        # the same operations in the same order: equal to rounding (a few ulps at most)
        np.testing.assert_allclose(u_c, u_p, rtol=1e-12, atol=1e-15)
        assert nf_c == pytest.approx(nf_p, rel=1e-12)
        np.testing.assert_allclose(cond.U, plain.U, rtol=1e-12, atol=1e-15)
