"""Kill tests (docs/mutation.md) for the probes of the minimum checks (``verify._interior``,
``verify._scale``, ``verify._minimum_checks``): the documented contracts of the two helpers on
one problem of every kind of bound, the count of inputs at a bound at its exact edges (a margin
of ``1e-6`` of the bound interval), the Hessian left out where it is not smooth, and the
adjoint check's relative error against a solver whose gradient is deliberately wrong by a known
factor.  Numpy reference solver only."""

import functools

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the bounded check: here, at collection)
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, verify
from gncrepro.rhc.verify import _interior, _minimum_checks, _scale

BOUNDS = [None, (-1.0, 1.0), (None, 2.0), (-1.0, None)]
ST = CGMRESSettings(N=2, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0)


def _args(nu, t=None):
    x, u = sp.Symbol("x"), sp.symbols(f"u0:{nu}")
    f = [-x + sum(u) + (0 if t is None else sp.sin(3 * t))]
    return [x], list(u), f, (x**2 + sum(v**2 for v in u)) / 2, 5 * x**2


@functools.cache
def _problems():
    t = sp.Symbol("t")
    fb = OCP.from_sympy(*_args(4, t), u_bounds=BOUNDS, bound="fb", t=t)
    dummy = OCP.from_sympy(*_args(2), u_bounds=[None, (-1.0, 1.0)], bound="dummy",
                           dummy_weight=0.01)  # fmt: skip
    for p in (fb, dummy):
        p.condensed_cost(np.zeros(p.nu), [0.0], 1.0)
        p.hu(np.zeros(1), np.zeros(p.nw), np.zeros(1))
    return fb, dummy


@pytest.fixture(scope="module")
def problems():
    return _problems()


def test_interior_and_scale(problems):
    """``_interior``: only two-sided bounds, clipped to ``[low + frac span, high - frac span]``
    (integers read as floats); ``_scale``: the interval, 1 for an unbounded or one-sided
    input."""
    fb, _ = problems
    useq = np.array([[3, -1, 5, -4], [-7, 1, -5, 4], [0, 0, 0, 0]])
    out = _interior(fb, useq, 0.25)
    np.testing.assert_array_equal(out, [[3.0, -0.5, 5.0, -4.0], [-7.0, 0.5, -5.0, 4.0],
                                        [0.0, 0.0, 0.0, 0.0]])  # fmt: skip
    assert out.dtype == np.float64
    np.testing.assert_array_equal(useq[0], [3, -1, 5, -4])  # a copy
    np.testing.assert_array_equal(_scale(fb), [1.0, 2.0, 1.0, 1.0])


def crafted_ustar():
    """Step 0: u1 1.5e-6 above its low (inside the margin 2e-6: at the bound), u2 0.5e-6 below
    its high (margin 1e-6: at it), u3 exactly ``low + margin`` (at it: strictly inside is
    needed); step 1: u1 exactly ``high - margin`` (at it), the others inside: 4 at a bound."""
    return np.array([[0.3, -1.0 + 1.5e-6, 2.0 - 0.5e-6, -1.0 + 1e-6 * 1.0],
                     [0.0, 1.0 - 1e-6 * 2.0, 0.0, 5.0]])  # fmt: skip


def test_active_steps_at_the_margins_edges(problems):
    fb, _ = problems
    s = CGMRES(fb, ST)
    ustar = crafted_ustar()
    U = verify.on_manifold(fb, ustar)
    out = _minimum_checks(s, np.array([0.5]), 1.0, U, ustar, 0.0)
    assert out["active_steps"] == 4
    assert out["hessian_min_ratio"] > 0 and "bounded_cost_excess" in out


def inside_ustar():
    return np.array([[0.3, 0.2, 0.5, 0.1], [0.0, -0.4, 1.0, 2.0]])


def test_the_time_defaults_to_zero(problems):
    """Inside the bounds (no L-BFGS-B): the same dict, bit for bit, as at ``t = 0``; at ``t = 1``
    (the time enters the dynamics) the probes' rounding differs."""
    fb, _ = problems
    s = CGMRES(fb, ST)
    ustar = inside_ustar()
    U = verify.on_manifold(fb, ustar)
    out = _minimum_checks(s, np.array([0.5]), 1.0, U, ustar, 0.0)
    assert out["active_steps"] == 0
    assert _minimum_checks(s, np.array([0.5]), 1.0, U, ustar) == out
    assert _minimum_checks(s, np.array([0.5]), 1.0, U, ustar, 1.0) != out


def test_no_hessian_where_a_dummy_input_is_at_its_bound(problems):
    """``"dummy"`` with an input at its bound: the condensed cost is not smooth there, so no
    Hessian (``None``, the key present) and no L-BFGS-B check."""
    _, dummy = problems
    s = CGMRES(dummy, ST)
    ustar = np.array([[0.3, -1.0 + 1.5e-6], [0.0, 0.2]])
    U = verify.on_manifold(dummy, ustar)
    out = _minimum_checks(s, np.array([0.5]), 1.0, U, ustar, 0.0)
    assert out["hessian_min_ratio"] is None and out["active_steps"] == 1
    assert "bounded_cost_excess" not in out
    # the adjoint check's probe stays inside the bounds (moved 5 % in, then by 1 %): finite
    assert out["adjoint_rel_error"] < 1e-5


class DoubledGradient(CGMRES):
    """A solver whose residual is twice the true one: the same roots and Jacobian direction,
    but ``dtau H_u`` twice the condensed cost's gradient."""

    def residual_T(self, U, x, T, t=0.0):
        return 2.0 * super().residual_T(U, x, T, t)


def test_the_adjoint_error_is_relative_to_the_differences(problems):
    """With the gradient doubled, ``||2 g - g|| / ||g|| = 1`` (to the differences' error,
    1e-6); the Hessian's eigenvalue ratio is unchanged by the factor."""
    fb, _ = problems
    ustar = inside_ustar()
    U = verify.on_manifold(fb, ustar)
    bad = _minimum_checks(DoubledGradient(fb, ST), np.array([0.5]), 1.0, U, ustar, 0.0)
    good = _minimum_checks(CGMRES(fb, ST), np.array([0.5]), 1.0, U, ustar, 0.0)
    assert bad["adjoint_rel_error"] == pytest.approx(1.0, abs=1e-6)
    assert good["adjoint_rel_error"] < 1e-6
    assert bad["hessian_min_ratio"] == pytest.approx(good["hessian_min_ratio"], rel=1e-6)
