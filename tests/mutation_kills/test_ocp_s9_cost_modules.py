"""Kill tests (docs/mutation.md) for the modules the costs are lambdified with
(``ocp_numeric._lambdified``): ``l``, ``phi`` and the dummy inputs' ``v`` read ``scipy`` before
``numpy`` (``numeric_functions``' docstring), where sympy's default order is ``numpy`` then
``scipy``.  The two differ where both name a function: ``expm1`` is ``scipy.special.expm1``
first, ``numpy.expm1`` second, and the two round differently in the last bit at some points
(checked in each test, so the test tells the orders apart).  Each cost is compared exactly with
the same formula evaluated with ``scipy.special.expm1``."""

import numpy as np
import pytest
import scipy.special as ss
import sympy as sp
from sympy.codegen.cfunctions import expm1

from gncrepro.rhc import OCP

x, u, a = sp.symbols("x u a")
XS = np.array([0.1, 0.3, 0.7, 0.05, 0.25])  # points where the two expm1 differ (some)
US = np.array([0.2, 0.15, 0.5])
A = 0.1


@pytest.fixture(scope="module")
def ocp():
    """``l = (x^2 + u^2) / 2 + expm1(x)``, ``phi = 3 expm1(x)``, ``expm1(a) <= u <= 2`` by the
    dummy input (``r_v = 0.01``)."""
    o = OCP.from_sympy([x], [u], [u], (x**2 + u**2) / 2 + expm1(x), 3 * expm1(x),
                       u_bounds=[(expm1(a), 2)], bound="dummy", params={a: A})  # fmt: skip
    o.stage_cost(np.zeros((1, 1)), np.zeros(1))  # lambdified here
    return o


def test_the_stage_cost_reads_scipy_first(ocp):
    """``l`` at ``u = 0``: ``x^2 / 2 + scipy.special.expm1(x)``, to the bit."""
    ref = XS**2 / 2 + ss.expm1(XS)
    assert np.any(ref != XS**2 / 2 + np.expm1(XS))  # numpy's expm1 would tell
    got = ocp.stage_cost(XS[:, None], np.zeros(XS.size))
    np.testing.assert_array_equal(got, ref)


def test_the_terminal_cost_reads_scipy_first(ocp):
    """``phi = 3 scipy.special.expm1(x)``, to the bit."""
    ref = [3 * float(ss.expm1(v)) for v in XS]
    assert ref != [3 * float(np.expm1(v)) for v in XS]
    assert [ocp.terminal_cost([v]) for v in XS] == ref


def test_the_dummy_inputs_read_scipy_first(ocp):
    """``dummy_cost = -r_v sqrt(-(u - expm1(a)) (u - 2))`` with scipy's ``expm1(a)``, to the
    bit."""

    def ref(e):
        return -0.01 * np.sqrt(-(US - e(A)) * (US - 2))

    assert np.any(ref(ss.expm1) != ref(np.expm1))
    np.testing.assert_array_equal(ocp.dummy_cost(US), ref(ss.expm1))
