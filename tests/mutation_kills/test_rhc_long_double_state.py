"""Kill tests (docs/mutation.md): the numpy solvers that convert the measured state to float64
(the condensed-bounds and multiple-shooting updates, and the replay of ``time_updates``) give a
long-double state the update of its float64 value, as the compiled kernels (whose state is a
C double) do.  The state is ``x + 0.4 ulp(x)`` in long double, a value that rounds to ``x`` but
moves ``x + h f(x)`` across a rounding boundary often enough that an unconverted state changes
the update (by about 1e-11 here)."""

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings
from gncrepro.rhc.condensed_bounds import CondensedBoundsCGMRES
from gncrepro.rhc.multiple_shooting import MultipleShootingCGMRES
from gncrepro.rhc.simulate import start_solver
from gncrepro.rhc.solvers import make_solver
from gncrepro.rhc.update_timing import time_updates

S = CGMRESSettings(N=3, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0)
X64 = np.array([[0.3, -0.2], [0.29, -0.17], [0.27, -0.15]])


def _long(x):
    return x.astype(np.longdouble) + np.longdouble(0.4) * np.spacing(x).astype(np.longdouble)


@pytest.fixture(scope="module")
def pendulum():
    """A damped pendulum ``q'' = -sin q + u``, ``|u| <= 1`` (Fischer-Burmeister)."""
    q, v, u = sp.symbols("q v u")
    ocp = OCP.from_sympy([q, v], [u], [v, -sp.sin(q) + u], (q**2 + v**2 + u**2) / 2,
                         q**2 + v**2, u_bounds=[(-1.0, 1.0)])  # fmt: skip
    w = ocp.step_unknowns(np.array([0.1]))
    ocp.f(X64[0], w), ocp.hu(X64[0], w, X64[0]), ocp.hx(X64[0], w, X64[0]), ocp.phix(X64[0])
    return ocp


CASES = {
    "condensed": (CondensedBoundsCGMRES, S.replace(condense_bounds=True)),
    "multiple": (MultipleShootingCGMRES, S.replace(shooting="multiple")),
}


@pytest.fixture(scope="module")
def solvers(pendulum):
    """Two fresh solvers of each kind (built here: the condensed one lambdifies its blocks)
    and the float64 replay's commands of the plain numpy solver from ``u0 = 0.1``."""
    out = {}
    for key, (cls, settings) in CASES.items():
        pair = [cls(pendulum, settings) for _ in range(2)]
        for s in pair:
            s.U = np.tile(pendulum.step_unknowns(np.array([0.1])), settings.N)
        out[key] = pair
    solver = make_solver(pendulum, S, "numpy")
    start_solver(solver, X64[0], np.array([0.1]), "given")
    out["commands"] = np.array([solver.update(x, k * 0.01, 0.01)[0] for k, x in enumerate(X64)])
    return out


def _run(s, states):
    out = [s.update(x, 0.01 * k, 0.01) for k, x in enumerate(states)]
    return s.U, [u for u, _ in out], [nf for _, nf in out]


@pytest.mark.parametrize("key", list(CASES))
def test_a_long_double_state_is_updated_as_its_float64_value(solvers, key):
    s64, sld = solvers[key]
    U64, u64, nf64 = _run(s64, X64)
    Uld, uld, nfld = _run(sld, _long(X64))
    np.testing.assert_array_equal(Uld, U64)
    np.testing.assert_array_equal(uld, u64)
    assert nfld == nf64


def test_time_updates_replays_long_double_states_as_float64(pendulum, solvers):
    """The replay's commands against the float64 replay of the same states by the numpy
    solver (``start="given"``): equal, so ``max_command_diff`` is 0."""
    r = time_updates(pendulum, S, X64[0], _long(X64), solvers["commands"], 0.01,
                     backend="numpy", u0=np.array([0.1]), passes=1)  # fmt: skip
    assert r["updates"] == 3 and r["max_command_diff"] == 0.0
