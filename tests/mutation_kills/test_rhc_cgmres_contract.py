"""Kill tests (docs/mutation.md) for the rest of the C/GMRES numpy reference (``CGMRES``'s
start, its horizon continuation, its Jacobian, its residual's conversions and its divergence
bound), against what the docstrings promise."""

import dataclasses

import numpy as np
import pytest
import sympy as sp

from gncrepro.papers.tether.rhc_lq import mode_ocp
from gncrepro.rhc import CGMRES, OCP, CGMRESDiverged, CGMRESSettings

MODE = dict(omega=1.0, zeta=0.01, b=1.0, q=[1.0, 1.0], r=1.0, s=[10.0, 10.0])
X = np.array([1.0, -0.3])
ST = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0)


@pytest.fixture(scope="module")
def mode():
    return mode_ocp(**MODE)[0]


class Calls:
    """A residual that records its ``(x, T, t)`` arguments."""

    def __init__(self, fun):
        self.fun, self.args = fun, []

    def __call__(self, U, x, T, t=0.0):
        self.args.append((None if x is None else tuple(np.asarray(x, dtype=float)), T, t))
        return self.fun(np.asarray(U, dtype=float), T)


def test_a_new_solver_starts_from_zero_inputs_and_zero_rates(mode):
    s = CGMRES(mode, ST)
    for v in (s.U, s.Udot):
        assert isinstance(v, np.ndarray) and v.shape == (4,)
        np.testing.assert_array_equal(v, 0.0)


def test_the_continuation_starts_by_newton_at_zero_horizon_and_leaves_the_rates_at_zero(mode):
    """``continuation_in_horizon`` first solves the decoupled conditions at ``T = 0`` (here
    ``1e-12``) at the given state, then marches ``T``; afterwards ``Udot`` is zero (an array of
    ``U``'s shape).  Its defaults are the documented ``steps=200``, ``inner=60``: the same
    residuals in the same order as with them given."""
    s = CGMRES(mode, ST)
    s.residual_T = calls = Calls(lambda U, T: U**3 + U - (1.0 + T))
    nf = s.continuation_in_horizon(X, 1.0, [0.5])
    assert nf < 1e-4  # 200 explicit Euler steps in T: a first-order march
    assert calls.args[0] == (tuple(X), 1e-12, 0.0)
    assert {a[0] for a in calls.args} == {tuple(X)}
    assert s.Udot.shape == (4,) and s.Udot.dtype == np.float64 and not s.Udot.any()
    default = list(calls.args)
    s.residual_T = calls = Calls(lambda U, T: U**3 + U - (1.0 + T))
    assert s.continuation_in_horizon(X, 1.0, [0.5], steps=200, inner=60) == nf
    assert calls.args == default


def test_the_continuation_caps_gmres_at_inner_iterations():
    """With 61 unknowns (``N = 61``) each step's GMRES runs ``min(61, inner)`` products: on
    ``F = P U - (1 + T) e_1`` with ``P`` the cyclic shift (no breakdown before the 61st
    product, since ``P`` maps each Krylov vector to a new unit vector) ``inner=60``, the
    default, gives one product fewer in a step than ``inner=61``."""
    n = 61
    P = np.roll(np.eye(n), 1, axis=0)
    e1 = np.eye(n)[0]
    s = CGMRES(mode_ocp(**MODE)[0], dataclasses.replace(ST, N=n))
    counts = {}
    for inner in (None, 61):
        s.residual_T = calls = Calls(lambda U, T: P @ U - (1.0 + T) * e1)
        kw = {} if inner is None else {"inner": inner}
        s.continuation_in_horizon(X, 1.0, [0.5], steps=1, **kw)
        counts[inner] = len(calls.args)
    assert counts[61] - counts[None] == 1  # one product more in the step


def test_the_jacobians_defaults_are_a_central_difference_of_1e_7_at_time_0(mode):
    """``jacobian_T`` without ``h``, ``t`` or ``F``: central differences of step 1e-7 at
    ``t = 0``, identical to giving them; for ``F = U**3 - t`` that is ``3 U**2 + h**2`` on the
    diagonal (``rtol=1e-6``: the differences' rounding, ``eps |F| / h``)."""
    s = CGMRES(mode, ST)
    s.residual_T = calls = Calls(lambda U, T: U**3 - T)
    U = np.array([0.5, 1.0, -2.0, 3.0])
    J = s.jacobian_T(U, X, 0.7)
    assert {a[1:] for a in calls.args} == {(0.7, 0.0)}
    np.testing.assert_array_equal(J, s.jacobian_T(U, X, 0.7, h=1e-7, F=None, t=0.0))
    np.testing.assert_allclose(J, np.diag(3 * U**2 + 1e-14), rtol=1e-6, atol=1e-6)


def test_integer_inputs_are_computed_in_floating_point():
    """``residual_T`` and ``predicted`` convert ``U`` to floats: with ``f = u**3`` and
    ``l = u**4 / 4`` an integer ``u = 3e6`` would overflow int64 in ``u**3`` (2.7e19 > 9.2e18);
    given as Python integers the results equal those for the same floats (exactly)."""
    x, u = sp.symbols("x u", real=True)
    ocp = OCP.from_sympy([x], [u], [u**3], x**2 / 2 + u**4 / 4, x**2 / 2)
    s = CGMRES(ocp, dataclasses.replace(ST, N=2))
    U_int = [3_000_000, -2_000_000]
    U_flt = np.array(U_int, dtype=float)
    x0 = np.array([0.25])
    np.testing.assert_array_equal(s.predicted(U_int, x0, 1e-9), s.predicted(U_flt, x0, 1e-9))
    np.testing.assert_array_equal(s.residual_T(U_int, x0, 1e-9), s.residual_T(U_flt, x0, 1e-9))


def test_a_residual_equal_to_the_bound_is_not_a_divergence(mode):
    """``update`` raises when ``||F||`` is NaN or *above* ``f_bound``: a residual exactly at
    the bound passes, one just above (the next double) raises, naming the time."""
    s = CGMRES(mode, ST)
    nf = float(np.linalg.norm(s.residual(s.U, X, 0.0)))
    assert nf > 0
    ok = CGMRES(mode, dataclasses.replace(ST, f_bound=nf))
    u, got = ok.update(X, 0.0, 0.01)
    assert got == nf
    low = CGMRES(mode, dataclasses.replace(ST, f_bound=float(np.nextafter(nf, 0.0))))
    with pytest.raises(CGMRESDiverged, match="t = 0.0000"):
        low.update(X, 0.0, 0.01)


def test_the_continuation_refuses_a_guess_that_is_not_one_steps_real_unknowns(mode):
    """``w_guess`` is one step's unknowns (``nw`` real numbers), refused by name before any
    work otherwise: a complex guess (numpy would drop the imaginary part with a warning) and a
    guess of the wrong length or shape (it would fail deep in the residual's reshape)."""
    s = CGMRES(mode, ST)
    with pytest.raises(ValueError, match="w_guess must be real"):
        s.continuation_in_horizon(X, 1.0, [0.5j])
    with pytest.raises(ValueError, match="w_guess must hold one step's 1 unknowns, got 2"):
        s.continuation_in_horizon(X, 1.0, [0.5, 0.1])
    with pytest.raises(ValueError, match="w_guess must be 1-D"):
        s.continuation_in_horizon(X, 1.0, [[0.5]])
    np.testing.assert_array_equal(s.U, np.zeros(4))  # nothing done
