"""Kill tests (docs/mutation.md) for ``verify``'s adjoint-gradient check (``newton_checks``'s
``adjoint_rel_error``): it compares ``dtau H_u`` with central differences of the condensed cost
at inputs inside their bounds (moved 5 % of each interval inside, then probed by 1 % of it), so
that the dummy inputs ``v = sqrt(-(u - low)(u - high))`` exist there.  On bounds narrower than
1 (a probe sized by the interval, not by its inverse or by an unbounded ratio) the check stays
at the level of the differences' error."""

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, verify

ST = CGMRESSettings(N=2, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0)
CASES = [(ST, 0.3), (ST.replace(N=5), -0.3)]  # optima near the lower, then the upper bounds


@pytest.fixture(scope="module")
def narrow():
    """``x' = -x + u0 + u1`` with ``u0`` in ``[0, 0.02]`` and ``u1`` in ``[-0.01, 0.03]``
    (dummy inputs); for each case a solver and the optimum from ``x0`` by the dense Newton."""
    x, u = sp.Symbol("x"), sp.symbols("u0:2")
    ocp = OCP.from_sympy([x], list(u), [-x + u[0] + u[1]], (x**2 + u[0] ** 2 + u[1] ** 2) / 2,
                         x**2, u_bounds=[(0.0, 0.02), (-0.01, 0.03)], bound="dummy")  # fmt: skip
    out = []
    for st, x0 in CASES:
        s = CGMRES(ocp, st)
        W0 = np.tile(ocp.step_unknowns(np.array([0.01, 0.01])), st.N)
        out.append((s, x0, s.newton_dense(np.array([x0]), 1.0, W0)))
        ocp.condensed_cost(np.full(2 * st.N, 0.01), [x0], 1.0)  # lambdified in the setup
    return out


@pytest.mark.parametrize("case", range(len(CASES)))
def test_the_adjoint_check_probes_inside_narrow_bounds(narrow, case):
    s, x0, opt = narrow[case]
    assert opt["converged"]
    (row,) = verify.newton_checks(s, [(0, np.array([x0]), opt["U"])], 0.01)
    # central differences of step 1e-6 of a smooth cost of order 0.1: truncation ~1e-12 and
    # rounding ~1e-10 relative to a gradient of order 1e-2; NaN if a probe left a bound
    assert row["adjoint_rel_error"] < 1e-5
