"""Kill tests (docs/mutation.md) for survivors of the full run with the first kill files:
the compiled multiple-shooting and condensed-bound loops' default integrator and the time at
which a stale multiple-shooting solver is made consistent, ``OCP.with_params`` re-evaluating
parameter-dependent bounds, ``summarise_checks`` of no rows, and ``_upright``'s window and
strict tolerance at their edges (binary fractions: exact)."""

import types

import numpy as np
import pytest
import sympy as sp
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import OCP, CGMRESSettings, make_solver, verify
from gncrepro.rhc.examples import _upright

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X0 = np.array([0.4, -0.2, 0.3])
DT = 0.01
LIMITS = np.array([1.0, -np.inf, np.inf, -np.inf, np.inf])


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def solver(ocp, **kw):
    s = make_solver(ocp, ST.replace(**kw), "compiled")
    s.U = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), ST.N)
    return s


def loop(s, k0, k1, **kw):
    X = np.zeros((k1 + 1, 3))
    X[k0] = X0
    U, NF = np.zeros((k1, 2)), np.zeros(k1)
    assert s.closed_loop(X, U, NF, k0, k1, DT, LIMITS, **kw) == -1
    return X, U, NF


@pytest.mark.parametrize("kw", [{"shooting": "multiple"}, {"condense_bounds": True}])
def test_the_compiled_loops_integrate_by_rk4_by_default(ocp, kw):
    a, b = solver(ocp, **kw), solver(ocp, **kw)
    for ra, rb in zip(loop(a, 0, 3), loop(b, 0, 3, method="rk4"), strict=True):
        np.testing.assert_array_equal(ra, rb)


def test_a_stale_multiple_shooting_loop_starts_consistent_at_k0_dt(ocp):
    """Started at ``k0 = 2`` with ``U`` just set, the loop first makes the states and costates
    consistent at ``x_k0`` and the time ``k0 dt`` (the time enters ``f``): the same run, bit
    for bit, as a solver made consistent there by hand."""
    a, b = solver(ocp, shooting="multiple"), solver(ocp, shooting="multiple")
    b.consistent(X0, 2 * DT)
    for ra, rb in zip(loop(a, 2, 4), loop(b, 2, 4), strict=True):
        np.testing.assert_array_equal(ra, rb)
    c = solver(ocp, shooting="multiple")
    c.consistent(X0, 2 / DT)  # another time: another run
    assert np.abs(loop(c, 2, 4)[1] - loop(solver(ocp, shooting="multiple"), 2, 4)[1]).max() > 0


def test_with_params_re_evaluates_the_bounds():
    x, u, a = sp.Symbol("x"), sp.Symbol("u"), sp.Symbol("a")
    ocp = OCP.from_sympy([x], [u], [u - x], (x**2 + u**2) / 2, x**2, u_bounds=[(-a, 2 * a)],
                         params={a: 0.5})  # fmt: skip
    assert ocp.u_bounds == [(-0.5, 1.0)]
    assert ocp.with_params(a=2.0).u_bounds == [(-2.0, 4.0)]
    assert ocp.u_bounds == [(-0.5, 1.0)]


def test_summarise_checks_of_no_rows_has_no_worst_case():
    """No samples: there is no largest ``||F||`` (``max`` of nothing), not an index error."""
    with pytest.raises(ValueError, match="empty"):
        verify.summarise_checks([])


def test_upright_window_edge_and_strict_angle_tolerance():
    """The instant exactly one second before the end is in the window and alone holds the worst
    angle error; an angle error equal to the tolerance fails even with the others inside."""
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    x = np.array([[9.0, 9.0], [8.0, 8.0], [3.5, 0.0], [3.25, 0.125], [3.125, 0.0]])
    run = types.SimpleNamespace(t=t, x=x)
    out = _upright(run, 0, 3.25, (1,), 0.5)
    assert out == {"angle_error": 0.25, "other_error": 0.125, "success": True}
    assert _upright(run, 0, 3.25, (1,), 0.25)["success"] is False
