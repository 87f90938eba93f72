"""``open_loop_optimum`` when the continuation's numbers overflow: the documented refusal
(``RuntimeError``, Newton left above 1e-8), with numpy's floating-point warnings of the
broken-down solve silenced (``np.errstate(all="ignore")``), not a ``RuntimeWarning``."""

import warnings

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import CGMRES, CGMRESSettings
from gncrepro.rhc import open_loop as ol
from gncrepro.rhc.ocp import OCP

ST = CGMRESSettings(N=3, horizon=0.5, alpha=0.0, kmax=3, zeta=10.0)


class Overflowing(CGMRES):
    """A continuation and a Newton whose arithmetic overflows (``1e308 * 10``)."""

    def continuation_in_horizon(self, x0, T, w_guess, steps=400):
        return float(np.float64(1e308) * 10.0)

    def newton(self, x, T, U0, iters=50, tol=1e-10, t=0.0):
        return np.asarray(U0, dtype=float), float(np.float64(1e308) * np.float64(1e308))


@pytest.fixture(scope="module")
def solver():
    p, u = sp.symbols("p u")
    ocp = OCP.from_sympy([p], [u], [u - p], (p**2 + u**2) / 2, p**2 / 2)
    return Overflowing(ocp, ST)


def test_an_overflowing_solve_is_refused_without_numpy_warnings(solver):
    saved = ol._OPTIMA.copy()
    ol._OPTIMA.clear()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            with (
                np.errstate(all="warn"),
                pytest.raises(RuntimeError, match=r"left \|\|F\|\| = inf"),
            ):
                ol.open_loop_optimum(solver, [1.0], 0.5, [0.0], steps=5)
    finally:
        ol._OPTIMA.clear()
        ol._OPTIMA.update(saved)
