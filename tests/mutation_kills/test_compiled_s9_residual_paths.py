"""Kill tests (docs/mutation.md) for :meth:`CompiledCGMRES.residual_T`'s two paths: the
per-call path (float64 arrays of the documented shapes ``U`` (N NW,), ``x`` (NX,), copied into
the solver's fixed buffers, ``compiled.py``) and the checked entry point
(``CompiledProblem.residual_into``) for anything else the numpy reference accepts (lists, a
``U`` of shape (N, NW), integer values).  Each result is checked against the numpy reference
:meth:`CGMRES.residual_T` of the same settings (the same expressions by lambdify, checked
against closed forms in ``test_rhc_residual_closed_forms.py``), at a time ``t != 0`` (the time
enters the problem's ``f``).  The problem is ``test_rhc_clib_entries.py``'s (one compiled
library, built once per process)."""

import numpy as np
import pytest
from test_rhc_clib_entries import ST, X, _problem  # the shared problem, built once per process

from gncrepro.rhc import make_solver

T_H, TIME = 0.9, 0.7  # a horizon length and a time, both away from the settings' defaults


@pytest.fixture(scope="module")
def ocp():
    return _problem()


@pytest.fixture(scope="module")
def solvers(ocp):
    """The numpy reference and the compiled solver of the same settings."""
    return make_solver(ocp, ST, "numpy"), make_solver(ocp, ST, "compiled")


@pytest.fixture(scope="module")
def U(ocp):
    rng = np.random.default_rng(11)
    U = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), ST.N)
    return U + 0.05 * rng.normal(size=U.size)


def assert_reference(F, ref):
    # lambdify and C round differently: 1e-12 of the residual's size (as
    # test_rhc_clib_entries.py's residual_into test)
    assert F.shape == ref.shape == (ST.N * 4,)
    np.testing.assert_allclose(F, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


@pytest.fixture
def entry_calls(ocp, monkeypatch):
    """The calls of the checked entry point ``CompiledProblem.residual_into`` (spied)."""
    calls = []
    real = type(ocp.compiled).residual_into

    def spy(self, *args):
        calls.append(args)
        return real(self, *args)

    monkeypatch.setattr(type(ocp.compiled), "residual_into", spy)
    return calls


def test_common_call_takes_the_per_call_path(solvers, U, entry_calls):
    """float64 ``U`` (N NW,) and ``x`` (NX,): the per-call path (``compiled.py``: "the common
    call: copies into the buffers instead of four checked addresses"), not the checked entry
    point; the same residual as the reference."""
    a, b = solvers
    F = b.residual_T(U, X, T_H, TIME)
    assert entry_calls == []
    assert_reference(F, a.residual_T(U, X, T_H, TIME))


def test_common_call_returns_a_new_array(solvers, U):
    """The result is the caller's: a second call does not change the first's ``F``."""
    a, b = solvers
    F1 = b.residual_T(U, X, T_H, TIME)
    keep = F1.copy()
    b.residual_T(U + 0.1, X, T_H, TIME)
    np.testing.assert_array_equal(F1, keep)


OTHER_INPUTS = {  # (U, x) of the reference's accepted forms that are not the common call
    "both lists": lambda U, x: (list(U), list(x)),
    "U list": lambda U, x: (list(U), x.copy()),
    "x list": lambda U, x: (U.copy(), list(x)),
    "U (N, NW)": lambda U, x: (U.reshape(ST.N, -1), x.copy()),
    "U (N, NW), x list": lambda U, x: (U.reshape(ST.N, -1), list(x)),
}


@pytest.mark.parametrize("kind", list(OTHER_INPUTS))
def test_other_inputs_take_the_checked_entry_point(solvers, U, entry_calls, kind):
    """What the reference accepts (``np.asarray(U, dtype=float).reshape(N, nw)``, ``xs[0] =
    x``) and the per-call path does not (a list, another shape): the checked entry point, once,
    with the same residual as the reference at the given time and horizon length."""
    a, b = solvers
    Ui, xi = OTHER_INPUTS[kind](U, X)
    F = b.residual_T(Ui, xi, T_H, TIME)
    assert len(entry_calls) == 1
    assert_reference(F, a.residual_T(U, X, T_H, TIME))


def test_other_inputs_at_the_default_time_zero(solvers, U):
    """``t`` defaults to 0 on the checked path too (the signature); it differs from ``TIME``
    (the time enters ``f``)."""
    a, b = solvers
    F = b.residual_T(list(U), list(X), T_H)
    ref = a.residual_T(U, X, T_H, 0.0)
    assert_reference(F, ref)
    assert np.abs(ref - a.residual_T(U, X, T_H, TIME)).max() > 1e-3


def test_other_inputs_use_the_given_horizon_length(solvers, U):
    """The horizon length reaches the checked path: two lengths, two residuals."""
    a, b = solvers
    for T in (0.3, 1.7):
        assert_reference(b.residual_T(list(U), list(X), T, TIME), a.residual_T(U, X, T, TIME))


def test_integer_values_are_read_as_floats(solvers, ocp):
    """Integer-valued ``U`` and ``x`` (lists, or an int ``x`` array with a list ``U``) are
    converted to float64, as the reference does (``dtype=float``); the same doubles reach C,
    so the same bits as the float call."""
    a, b = solvers
    Ui = [int(v) for v in np.round(np.tile(ocp.step_unknowns(np.array([1.0, -1.0])), ST.N))]
    xi = np.array([1, 0, -1])
    want = b.residual_T(np.array(Ui, dtype=float), xi.astype(float), T_H, TIME)
    assert_reference(want, a.residual_T(Ui, xi, T_H, TIME))
    np.testing.assert_array_equal(b.residual_T(Ui, list(xi), T_H, TIME), want)
    np.testing.assert_array_equal(b.residual_T(Ui, xi, T_H, TIME), want)
    np.testing.assert_array_equal(b.residual_T(np.array(Ui), xi, T_H, TIME), want)


@pytest.mark.parametrize("dU, dx", [(-1, 0), (1, 0), (0, -1), (0, 1), (2, 1)])
def test_wrong_lengths_are_refused_as_the_reference_refuses_them(solvers, U, dU, dx):
    """A ``U`` or ``x`` one value short or long (an array, so not the common call) is refused
    with ``ValueError`` naming both sizes, as the reference refuses it (``reshape(N, nw)``,
    ``xs[0] = x``), instead of a residual of the first ``N NW`` and ``NX`` values (the fix)."""
    a, b = solvers
    Ui = np.resize(U, U.size + dU)
    xi = np.resize(X, X.size + dx)
    with pytest.raises(ValueError):
        a.residual_T(Ui, xi, T_H, TIME)
    msg = f"^U and x must hold {U.size} and {X.size} values, they hold {Ui.size} and {xi.size}$"
    with pytest.raises(ValueError, match=msg):
        b.residual_T(Ui, xi, T_H, TIME)
    with pytest.raises(ValueError, match=msg):
        b.residual_T(list(Ui), list(xi), T_H, TIME)
