"""Kill tests (docs/mutation.md) for the compiled horizon continuation
(``CompiledCGMRES.continuation_in_horizon``, ``CompiledProblem.continuation``): against the numpy
reference's ``CGMRES.continuation_in_horizon`` on the same residual and settings (the same
algorithm: Newton at ``T = 0``, then the stabilised march in ``T``), in C when the Krylov
dimension fits the compiled memory (``inner <= kcap``) and in numpy above; the entry point's
arrays refused by name when too short.  The problem is ``test_rhc_clib_entries.py``'s."""

import inspect

import numpy as np
import pytest
from test_rhc_clib_entries import ST, X, _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRES, make_solver

T_TARGET = 0.9
U0 = np.array([0.2, -0.1])  # the inputs; one step's unknowns from them (step_unknowns)


@pytest.fixture(scope="module")
def ocp():
    return _problem()


@pytest.fixture(scope="module")
def w0(ocp):
    return ocp.step_unknowns(U0)


def solve_both(ocp, x, w0, steps, inner):
    """The reference's march (``CGMRES.continuation_in_horizon``, checked against closed forms
    in ``test_rhc_residual_closed_forms.py``) run on a compiled solver's residual, and the
    compiled solver's own (the C kernel)."""
    a, b = make_solver(ocp, ST, "compiled"), make_solver(ocp, ST, "compiled")
    nf_a = CGMRES.continuation_in_horizon(a, x, T_TARGET, w0, steps=steps, inner=inner)
    nf_b = b.continuation_in_horizon(x, T_TARGET, w0, steps=steps, inner=inner)
    return a, b, nf_a, nf_b


def test_compiled_continuation_is_the_references(ocp, w0):
    a, b, nf_a, nf_b = solve_both(ocp, X, w0, steps=2, inner=3)
    # the same arithmetic in another order (C's GMRES and numpy's); the march's forward
    # differences (step h ~ 1e-8) amplify the rounding to about 1e-8 of U's size
    np.testing.assert_allclose(b.U, a.U, rtol=0, atol=1e-6 * np.abs(a.U).max())
    # ||F|| after 2 steps is the march's Euler error (order 0.1 here), the same in both
    assert nf_b == pytest.approx(nf_a, rel=1e-6)
    assert nf_b == pytest.approx(np.linalg.norm(b.residual_T(b.U, X, T_TARGET)), rel=1e-12)
    assert b.Udot.shape == b.U.shape == a.U.shape and not b.Udot.any()  # zero rates


def test_compiled_continuation_takes_an_integer_state_as_floats(ocp, w0):
    """As numpy does: the same doubles reach C, so the same result, exactly."""
    b = make_solver(ocp, ST, "compiled")
    xi = np.array([1, 0, 0])
    nf_i = b.continuation_in_horizon(xi, T_TARGET, w0, steps=2, inner=3)
    U_i = b.U.copy()
    nf_f = b.continuation_in_horizon(xi.astype(float), T_TARGET, w0, steps=2, inner=3)
    assert nf_i == nf_f and np.array_equal(U_i, b.U)  # exact: the same computation


def test_compiled_continuation_runs_in_c_up_to_kcap(ocp, w0, monkeypatch):
    """``inner <= kcap`` runs the C kernel once; ``inner = kcap + 1`` the numpy march on the
    compiled residual (C's memory could not hold its basis), with the same result (both
    ``min(N NW, inner) = N NW`` GMRES iterations per step)."""
    calls = []
    real = type(ocp.compiled).continuation

    def spy(self, *args):
        calls.append(args[4:])  # T_target, steps, inner
        return real(self, *args)

    monkeypatch.setattr(type(ocp.compiled), "continuation", spy)
    b = make_solver(ocp, ST, "compiled")
    kcap = b.kcap
    assert kcap >= b.U.size  # so that both runs below make the same number of iterations
    out = []
    for inner, in_c in ((kcap, True), (kcap + 1, False)):
        calls.clear()
        nf = b.continuation_in_horizon(X, T_TARGET, w0, steps=2, inner=inner)
        assert calls == ([(T_TARGET, 2, inner)] if in_c else [])
        assert nf == pytest.approx(np.linalg.norm(b.residual_T(b.U, X, T_TARGET)), rel=1e-12)
        assert b.Udot.shape == b.U.shape and not b.Udot.any()
        out.append((b.U.copy(), nf))
    # the same arithmetic in C and in numpy: rounding, amplified as in the test above
    np.testing.assert_allclose(out[1][0], out[0][0], rtol=0, atol=1e-6 * np.abs(out[0][0]).max())
    assert out[1][1] == pytest.approx(out[0][1], rel=1e-6)


def test_compiled_continuation_defaults_are_the_references(ocp, w0, monkeypatch):
    """Called without ``steps`` and ``inner``: the C kernel with the reference's defaults
    (``CGMRES.continuation_in_horizon``'s signature; the compiled method shares its
    docstring)."""
    base = inspect.signature(CGMRES.continuation_in_horizon).parameters
    calls = []
    real = type(ocp.compiled).continuation

    def spy(self, *args):
        calls.append(args[4:])  # T_target, steps, inner
        return real(self, *args)

    monkeypatch.setattr(type(ocp.compiled), "continuation", spy)
    b = make_solver(ocp, ST, "compiled")
    b.continuation_in_horizon(X, T_TARGET, w0)
    assert calls == [(T_TARGET, base["steps"].default, base["inner"].default)]


def test_continuation_entry_refuses_short_arrays_by_name(ocp):
    b = make_solver(ocp, ST, "compiled")
    U = np.ascontiguousarray(b.U.copy())
    n = U.size
    with pytest.raises(ValueError, match=f"^U must hold at least {n} values"):
        ocp.compiled.continuation(b.mem, b.VA, U[:-1].copy(), X.copy(), T_TARGET, 4, 6)
    with pytest.raises(ValueError, match="^x must hold at least 3 values"):
        ocp.compiled.continuation(b.mem, b.VA, U, X[:2].copy(), T_TARGET, 4, 6)
    with pytest.raises(TypeError, match="^U must be a C-contiguous float64"):
        ocp.compiled.continuation(b.mem, b.VA, np.zeros(n, dtype=int), X.copy(), T_TARGET, 4, 6)
