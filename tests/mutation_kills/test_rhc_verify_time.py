"""Kill test (docs/mutation.md): the minimum checks pass the snapshot's time on to the bounded
check (``verify._minimum_checks`` -> ``_bounded_minimum_check``): with the time in the dynamics,
the L-BFGS-B excess at ``t = 1`` is the one of the bounded check called at ``t = 1`` itself (a
deterministic computation: equal), not the one at ``t = 0``."""

import functools

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the bounded check: here, at collection)
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, verify
from gncrepro.rhc.verify import _bounded_minimum_check, _minimum_checks


@functools.cache
def _problem():
    x, t, u = sp.Symbol("x"), sp.Symbol("t"), sp.symbols("u0:2")
    ocp = OCP.from_sympy([x], list(u), [-x + u[0] + u[1] + 3 * sp.sin(3 * t)],
                         (x**2 + u[0] ** 2 + u[1] ** 2) / 2, 5 * x**2,
                         u_bounds=[(-1.0, 1.0), (None, 2.0)], bound="fb", t=t)  # fmt: skip
    ocp.condensed_cost(np.zeros(2), [0.0], 1.0)
    ocp.hu(np.zeros(1), np.zeros(ocp.nw), np.zeros(1))
    return ocp


@pytest.fixture(scope="module")
def problem():
    return _problem()


def test_the_bounded_check_sees_the_snapshots_time(problem):
    s = CGMRES(problem, CGMRESSettings(N=2, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0))
    ustar = np.array([[-1.0 + 1e-7, 0.5], [0.2, 2.0 - 1e-7]])  # two inputs at a bound
    U = verify.on_manifold(problem, ustar)
    x = np.array([0.5])
    out = _minimum_checks(s, x, 1.0, U, ustar, 1.0)
    at_1 = _bounded_minimum_check(problem, x, 1.0, ustar, 1.0)
    at_0 = _bounded_minimum_check(problem, x, 1.0, ustar, 0.0)
    assert out["bounded_cost_excess"] == at_1["bounded_cost_excess"]
    assert at_1["bounded_cost_excess"] != at_0["bounded_cost_excess"]
