"""Kill tests (docs/mutation.md) for what a compiled problem computes where the generated code's
symbols matter, on one problem built once for the module: the values the forward step stores
for the costate step (``q_j``) and the time's table (``tq_j``) are real numbers (sympy's
Heaviside at 0 is 1/2 for them, as the numpy reference evaluates it; ``sqrt(q**2)`` is ``|q|``),
the projected dummy input reported (``CompiledProblem.PROJECT``), and ``update`` through the
checked entry point with a Krylov basis that fills ``VA`` up to its two scratch rows (``kmax =
N NW``), against the numpy reference."""

import math

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings, make_solver

a, b, u, k, k2, t = sp.symbols("a b u k k2 t")
ST = CGMRESSettings(N=3, horizon=1.0, alpha=1.0, kmax=9, zeta=50.0)  # N NW = 9 = kmax
DTAU = ST.horizon / ST.N


@pytest.fixture(scope="module")
def ocp(tmp_path_factory):
    """Two states, one input bounded by a projected dummy input; ``sin(a)`` shared by the
    forward and the costate step (inside ``Heaviside(sin(a))``, the derivative of
    ``Max(sin(a), 0)``), ``floor(t/100)`` a value of the time's table (inside
    ``Heaviside(a - floor(t/100))``), and ``loggamma(k2)`` shared (inside ``sqrt(loggamma(k2)**2)``;
    ``loggamma`` of a real number is not real for sympy, so only the stored value's being real
    makes it ``|q|``)."""
    g = sp.loggamma(k2) / 10**300
    f = [b, -k * sp.sin(a) + u + g * b]
    l = ((a**2 + b**2 + u**2) / 2 + (1 + b) * sp.Max(sp.sin(a), 0)  # noqa: E741
         + sp.Max(a, sp.floor(t / 100)) + a * sp.sqrt(g**2))  # fmt: skip
    problem = OCP.from_sympy([a, b], [u], f, l, a**2 + b**2, u_bounds=[(-1, 1)], bound="dummy",
                             project_dummy=True, params={k: 1.0, k2: 1.0}, t=t,
                             cache_dir=tmp_path_factory.mktemp("cache"))  # fmt: skip
    # lambdified first: a mutant that breaks the numpy reference fails here, before the compile
    # (about 1.3 s of the set-up on the 2-core VM)
    make_solver(problem, ST, "numpy").residual_T(np.zeros(9), np.zeros(2), 1.0)
    problem.compiled  # noqa: B018  (built once, in the fixture's setup)
    return problem


def rest(ocp):
    """The unknowns of u = 0 at every step (the state x = 0 then stays at 0: a stationary
    prediction, ``sin(a) = 0`` and ``a - floor(t/100) = 0`` at every step of it)."""
    return np.tile(ocp.step_unknowns(np.array([0.0])), ST.N)


def test_the_projected_dummy_input_is_reported(ocp):
    """``PROJECT`` is the library's own flag (``gnc_sizes``): True for a problem built with
    ``project_dummy=True``, as its spec says."""
    assert ocp.spec.project and ocp.compiled.PROJECT is True
    assert (ocp.compiled.NX, ocp.compiled.NU, ocp.compiled.NW) == (2, 1, 3)


def test_heaviside_at_zero_of_a_stored_value_is_one_half(ocp):
    """At rest, lam_3 = phi_x = 0, lam_2[0] = dtau (H(sin 0) + H(0 - floor(0)) + |g|) with
    H(0) = 1/2 (sympy's Heaviside, numpy.heaviside(0, 1/2) in the reference) and g =
    loggamma(1) = 0, lam_1[1] = dtau lam_2[0], and F[0]'s first row H_u = u + lam_1[1] =
    dtau**2; the whole F equals the numpy reference's (lambdify, rounding only)."""
    mod, U, x = ocp.compiled, rest(ocp), np.zeros(2)
    s = make_solver(ocp, ST, "compiled")
    F = np.full(U.size, np.nan)
    mod.residual_into(s.mem, U, x, ST.horizon, F, 0.0)
    assert F[0] == pytest.approx(DTAU**2, rel=1e-12)
    ref = make_solver(ocp, ST, "numpy").residual_T(U, x, ST.horizon, 0.0)
    assert ref[0] == pytest.approx(DTAU**2, rel=1e-12)  # the reference agrees with the closed form
    np.testing.assert_allclose(F, ref, rtol=0, atol=1e-12)


def test_sqrt_of_the_square_of_a_stored_value_is_its_magnitude(ocp):
    """With k2 = 1e300, q = loggamma(k2) = 6.9e302 (math.lgamma): q**2 overflows a double but
    sqrt(q**2) = |q| for the real number q, so the costate step's term a sqrt(g**2) has
    H_x = |q| / 1e300 and F[0] = dtau**2 (1/2 + 1/2 + lgamma(1e300) / 1e300), finite (the
    prediction stays at rest: the term g b of f is 0 at b = 0)."""
    big = ocp.with_params(k2=1e300)  # the same library (with_params shares it)
    s = make_solver(big, ST, "compiled")
    F = np.full(9, np.nan)
    big.compiled.residual_into(s.mem, rest(big), np.zeros(2), ST.horizon, F, 0.0)
    c = math.lgamma(1e300) / 1e300
    assert 689 < c < 690  # ln(1e300) - 1 = 689.8 (Stirling)
    assert F[0] == pytest.approx(DTAU**2 * (1.0 + c), rel=1e-12)


def test_update_with_a_full_krylov_basis_is_the_references(ocp):
    """``update`` through ``CompiledProblem.update`` (the checked entry point, given ``VA``'s
    row count) with kmax = N NW = 9: the basis takes rows 0..9 of ``VA`` (12 rows), the scratch
    the last two; three updates equal the numpy reference's (lambdify and C round differently:
    about 1e-8 relative after the forward differences of step 1e-6)."""
    x = np.array([0.3, -0.2])
    a_, b_ = make_solver(ocp, ST, "numpy"), make_solver(ocp, ST, "compiled")
    rng = np.random.default_rng(3)
    U = np.tile(ocp.step_unknowns(np.array([0.2])), ST.N) + 0.01 * rng.normal(size=9)
    a_.U, b_.U = U.copy(), U.copy()
    assert b_.VA.shape == (12, 9)
    for j in range(3):
        _, nf_a = a_.update(x, 0.1 * j, 0.01)
        nf_b = ocp.compiled.update(b_.mem, b_.VA, x.copy(), 0.1 * j, 0.01)
        assert nf_b == pytest.approx(nf_a, rel=1e-9)
        np.testing.assert_allclose(b_.U, a_.U, rtol=0, atol=1e-6 * np.abs(a_.U).max())
        np.testing.assert_allclose(b_.Udot, a_.Udot, rtol=0, atol=2e-5 * np.abs(a_.Udot).max())
