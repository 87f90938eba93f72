"""Kill test (docs/mutation.md) for the functions ``CondensedBoundsCGMRES.local_jacobians``
evaluates its blocks with (``__init__``'s lambdify): the problem's own numpy evaluation, one
point at a time, whose functions of a bound (``gamma``, ``erf``: Python's ``math``) are the
ones the residual rows use (``ocp_numeric``: ``["math", "numpy"]``), so that the condensed
blocks linearise the very numbers the solver's rows give.  ``scipy.special.gamma`` rounds
differently (checked below), so another module choice is seen bit for bit."""

import math

import numpy as np
import pytest
import scipy.special
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings, make_solver
from gncrepro.rhc.condensed_bounds import bound_blocks

K = 0.7  # a point where math.gamma and scipy.special.gamma differ in the last bit
ST = CGMRESSettings(N=4, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0, condense_bounds=True)


@pytest.fixture(scope="module")
def solver():
    a, b, u, k = sp.symbols("a b u k")
    # the lower bound gamma(k) - 2 and the upper bound erf(k) + 1: functions of a parameter
    ocp = OCP.from_sympy([a, b], [u], [b, -a + u], (a**2 + b**2 + u**2) / 2, a**2 + b**2,
                         u_bounds=[(sp.gamma(k) - 2, sp.erf(k) + 1)], params={k: K})  # fmt: skip
    return make_solver(ocp, ST, "numpy")


def test_blocks_use_the_rows_functions(solver):
    assert math.gamma(K) != scipy.special.gamma(K)  # so the module choice is visible
    s, ocp = solver, solver.problem
    assert type(s).__name__ == "CondensedBoundsCGMRES"
    rng = np.random.default_rng(3)
    U = np.tile(ocp.step_unknowns(np.array([0.1])), ST.N) + 0.2 * rng.normal(size=ST.N * ocp.nw)
    J = s.local_jacobians(U)
    spec = ocp.spec
    exprs = [e for blk in bound_blocks(spec) for e in blk[2]]
    rows = sp.lambdify((spec.w, spec.p), exprs, ["math", "numpy"])  # the rows' modules
    want = np.array([rows(w, np.asarray(ocp.p)) for w in U.reshape(ST.N, -1)], dtype=float)
    np.testing.assert_array_equal(J, want.reshape(ST.N, 1, 6))  # same expressions, functions
