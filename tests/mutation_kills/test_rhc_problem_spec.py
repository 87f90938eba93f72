"""Kill tests (docs/mutation.md) for the problem in canonical symbols,
``ocp_spec.canonical_spec`` and the argument checks ``ocp_spec.checked_problem``.

The stationarity rows are compared with the Hamiltonian written out by hand from the
documented conventions (``gncrepro.rhc.ocp``'s and ``gncrepro.rhc.constraints``' module
docstrings): ``H = l + lam^T f``, Fischer-Burmeister rows ``mu + g - sqrt(mu^2 + g^2 + eps^2)``
for a bound (``H_u`` gains ``-mu_lo + mu_hi``), ``H += nu C`` and the row ``C`` for an
equality, ``H += mu g`` and the row ``mu - g - sqrt(mu^2 + g^2 + eps^2)`` for an inequality;
the unknowns of a step are the inputs, two per bounded input, then one per equality, then
one per inequality.
"""

import math

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc.cexpr import check_printable
from gncrepro.rhc.ocp import OCP
from gncrepro.rhc.ocp_numeric import numeric_functions
from gncrepro.rhc.ocp_spec import canonical_spec, checked_problem

q, v, u, r, s3, a, tt = sp.symbols("q v u r s3 a tt")
F_USER = [v, -q + a * u]
L_USER = (q**2 + v**2 + u**2) / 2 + sp.Abs(a * q) + sp.Abs(u - sp.Rational(3, 10))
PHI_USER = 5 * (q**2 + v**2)

# sums of a few products of numbers of order 1, evaluated in another order: rounding only
TOL = dict(rtol=1e-13, atol=1e-13)


def _fb(mu, g, eps):
    return mu + g - math.sqrt(mu**2 + g**2 + eps**2)


@pytest.fixture(scope="module")
def bounded_fb():
    """Two inputs, both bounded by "fb" with their own smoothing; a parameter inside Abs."""
    ocp = OCP.from_sympy([q, v], [u, r], [v, -q + a * u + r], L_USER + r**2, PHI_USER,
                         u_bounds=[(-1, 2), (None, 3)], params={a: 2.0},
                         fb_eps=[1e-3, 0.5])  # fmt: skip
    return _lambdified(ocp)


def _lambdified(ocp):  # the functions made in the set-up (sympy takes seconds the first time)
    ocp.hu(np.zeros(ocp.nx), np.zeros(ocp.nw), np.zeros(ocp.nx))
    numeric_functions(ocp.spec, sp.lambdify)
    return ocp


@pytest.fixture(scope="module")
def constrained():
    ocp = OCP.from_sympy([q, v], [u], F_USER, L_USER, PHI_USER, params={a: 2.0},
                         eq=[q + u - 1, v * u], ineq=[u - 2 * q], ineq_eps=0.25)  # fmt: skip
    return _lambdified(ocp)


@pytest.fixture(scope="module")
def unprintable():
    return OCP.from_sympy([q, v], [u], [v, -q + sp.zeta(q) * u], L_USER, PHI_USER,
                          params={a: 2.0})  # fmt: skip


@pytest.fixture(scope="module")
def one_bound():
    return OCP.from_sympy([q, v], [u], F_USER, L_USER, PHI_USER, u_bounds=[(-1, 2)],
                          params={a: 2.0})  # fmt: skip


def test_rows_of_two_fb_bounds_with_their_own_smoothing(bounded_fb):
    ocp = bounded_fb
    assert (ocp.nx, ocp.nu, ocp.nw) == (2, 2, 6)
    assert ocp.u_bounds == [(-1.0, 2.0), (None, 3.0)]  # a one-sided bound stays bounded
    x, lam = np.array([0.4, -0.7]), np.array([1.3, 0.6])
    uu, rr = 0.9, 0.25
    w = np.array([uu, rr, 0.2, 0.1, 0.3, 0.4])  # u, r, mu_lo(u), mu_hi(u), mu_lo(r), mu_hi(r)
    a_ = 2.0
    hu = [uu + np.sign(uu - 0.3) + lam[1] * a_ - w[2] + w[3],  # l_u + lam f_u - mu_lo + mu_hi
          2 * rr + lam[1] + w[5],  # r: no lower side, its multiplier not in H
          _fb(w[2], uu + 1, 1e-3), _fb(w[3], 2 - uu, 1e-3),  # u's own eps
          w[4],  # the side without a bound: its unknown held at zero
          _fb(w[5], 3 - rr, 0.5)]  # fmt: skip
    np.testing.assert_allclose(ocp.hu(x, w, lam), hu, **TOL)
    # H_x: d/dq of |a q| is a sign(a q), for real symbols (no re/im derivatives)
    hx = [x[0] + a_ * np.sign(a_ * x[0]) - lam[1], x[1] + lam[0]]
    np.testing.assert_allclose(ocp.hx(x, w, lam), hx, **TOL)
    # the rows print in C: the derivative of |a q| for real a is a sign(a q) (for a symbol
    # of unknown sign, sympy writes it with re(a) and im(a), which C has not)
    check_printable(ocp.spec)
    # every canonical symbol is real (the solver computes in doubles): the costates' too
    spec = ocp.spec
    assert all(s.is_real for s in (*spec.x, *spec.w, *spec.lam, *spec.p, spec.t))
    # no dummy input with "fb": v is zero for each bounded input (its cost is zero)
    vs = numeric_functions(ocp.spec, sp.lambdify)["v"]([uu, rr], ocp.p)
    assert [float(s) for s in vs] == [0.0, 0.0]


def test_equalities_then_inequalities_each_with_its_own_unknown(constrained):
    ocp = constrained
    assert ocp.nw == 4  # u, nu_1, nu_2, mu
    x, lam = np.array([0.4, -0.7]), np.array([1.3, 0.6])
    uu, n1, n2, mu = 0.9, 0.7, -1.1, 0.35
    w = np.array([uu, n1, n2, mu])
    g = uu - 2 * x[0]
    hu = [uu + np.sign(uu - 0.3) + 2.0 * lam[1] + n1 + n2 * x[1] + mu,  # H_u
          x[0] + uu - 1, x[1] * uu,  # the equalities themselves (H_nu = C)
          mu - g - math.sqrt(mu**2 + g**2 + 0.25**2)]  # fmt: skip
    np.testing.assert_allclose(ocp.hu(x, w, lam), hu, **TOL)
    hx = [x[0] + 2.0 * np.sign(2.0 * x[0]) - lam[1] + n1 - 2 * mu, x[1] + lam[0] + n2 * uu]
    np.testing.assert_allclose(ocp.hx(x, w, lam), hx, **TOL)


def _checked(u_bounds=None, bound="fb", **kw):
    return checked_problem([q, v], [u], F_USER, L_USER, PHI_USER, u_bounds, bound, {a: 2.0},
                           1e-8, 0.01, **kw)  # fmt: skip


def test_canonical_spec_without_constraints_is_the_problems_spec(one_bound):
    """``cons`` defaults to none: no equality or inequality unknowns, the same spec as
    ``from_sympy`` makes with no constraints."""
    spec, pnames, bcanon = canonical_spec(*_checked([(-1, 2)]), "fb", True)
    assert len(spec.w) == 3 and len(spec.hw) == 3  # u and the bound's two multipliers
    assert pnames == ["a", "_fb_eps", "_dummy_weight"]
    ocp = one_bound
    assert spec == ocp.spec
    assert ocp.params == {"a": 2.0, "_fb_eps": 1e-8, "_dummy_weight": 0.01}
    assert bcanon == [(-1, 2)]


def test_user_symbols_map_the_canonical_symbols_back(unprintable):
    spec, _, _ = canonical_spec(*_checked(), "fb", True)
    back = dict(spec.user_symbols)
    assert [e.xreplace(back) for e in spec.f] == F_USER
    assert spec.stage.xreplace(back) == L_USER and spec.phi.xreplace(back) == PHI_USER
    # the C check names a row in the user's symbols
    with pytest.raises(ValueError, match=r"^f\[1\] = -q \+ u\*zeta\(q\) cannot be compiled"):
        check_printable(unprintable.spec)


def test_canonical_spec_refuses_an_f_that_is_not_one_row_per_state():
    xs, us, fl, l_, phi_, params, bexprs = _checked()
    with pytest.raises(ValueError):  # zip(..., strict=True) of the costates and the rows
        canonical_spec(xs, us, [*fl, q], l_, phi_, params, bexprs, "fb", True)


def test_bounds_without_a_side_and_one_sided_bounds():
    *_, bexprs = checked_problem(
        [q],
        [u, r, s3],
        [u + r + s3],
        u**2 + r**2 + s3**2,
        q**2,
        [(None, None), (None, 2), (-1, None)],
        "fb",
        {},
        1e-8,
        0.01,
    )
    assert bexprs == [None, (None, 2), (-1, None)]


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        (dict(u=[]), r"^u must be a non-empty list of sympy symbols \(the inputs\)$"),
        (dict(u=[q + 1]), r"^u must hold sympy symbols \(the inputs\), got q \+ 1$"),
        (dict(x=[]), r"^x must be a non-empty list of sympy symbols \(the states\)$"),
        (dict(x=[q, 2]), r"^x must hold sympy symbols \(the states\), got 2$"),
        (dict(params={u: 1.0}), r"^params: u is also a state, an input or the time$"),
        (dict(params={q: 1.0}), r"^params: q is also a state, an input or the time$"),
        (dict(f=5), r"^f must be a list of sympy expressions, one per state, got 5$"),
        (dict(f="v"), r"^f must be a list of sympy expressions, one per state, got 'v'$"),
        (dict(f=[v, -q + r]), r"^f uses symbols that are neither states, inputs, params nor"),
        (dict(phi=q**2 + r, t=tt), r"^phi may depend on the states, params and the time t "
                                   r"only, it uses \['r'\]$"),
        (dict(phi=q**2 + r), r"^phi may depend on the states and params only"),
        (dict(dummy_weight=0), r"^dummy_weight must be a number > 0, got 0$"),
    ],
)  # fmt: skip
def test_bad_arguments_are_refused_by_name(kw, match):
    args = dict(x=[q, v], u=[u], f=F_USER, l=L_USER, phi=PHI_USER, u_bounds=None, bound="fb",
                params={a: 2.0}, fb_eps=1e-8, dummy_weight=0.01)  # fmt: skip
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        checked_problem(**args)


def test_zero_smoothing_is_admitted():
    # fb_eps >= 0 (from_sympy's docstring): the semismooth Fischer-Burmeister function
    *_, bexprs = checked_problem([q, v], [u], F_USER, L_USER, PHI_USER, [(-1, 1)], "fb",
                                 {a: 2.0}, 0.0, 0.01)  # fmt: skip
    assert bexprs == [(-1, 1)]
