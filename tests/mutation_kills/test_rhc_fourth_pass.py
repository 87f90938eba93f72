"""Kill tests (docs/mutation.md) for two edges found by kill-checking: the open-loop cache
reads the guess by value (an integer guess ``[1]`` is the float guess ``[1.0]``: one solve), and
the mobile robot's check needs a strictly positive clearance (a run that touches an obstacle
is not outside it)."""

import functools
import types

import numpy as np
import pytest

from gncrepro.papers.tether.rhc_lq import mode_ocp
from gncrepro.rhc import CGMRES, CGMRESSettings, examples
from gncrepro.rhc import open_loop as ol

ST = CGMRESSettings(N=4, horizon=0.5, alpha=0.0, kmax=4, zeta=10.0)


@functools.cache
def _built():
    ocp, _ = mode_ocp(omega=1.0, zeta=0.01, b=1.0, q=[1.0, 1.0], r=1.0, s=[10.0, 10.0])
    CGMRES(ocp, ST).residual_T(np.zeros(4), np.zeros(2), 0.5)  # lambdified in the setup
    return ocp, examples.mobilerobot()


@pytest.fixture(scope="module")
def built():
    return _built()


def test_the_cache_reads_the_guess_by_value(built):
    ocp, _ = built
    saved = ol._OPTIMA.copy()
    ol._OPTIMA.clear()
    try:
        s = CGMRES(ocp, ST)
        ol.open_loop_optimum(s, [1.0, 0.0], 0.5, [1], steps=5)
        ol.open_loop_optimum(s, [1.0, 0.0], 0.5, [1.0], steps=5)
        assert len(ol._OPTIMA) == 1
    finally:
        ol._OPTIMA.clear()
        ol._OPTIMA.update(saved)


def test_touching_an_obstacle_is_not_outside_it(built):
    _, ex = built
    t = np.linspace(0, 10, 11)
    x = np.zeros((t.size, 3))
    x[:, 0], x[:, 1] = 0.4 * t, 1.0
    x[-1, :2] = [4.0, 0.0]
    assert ex.check(types.SimpleNamespace(t=t, x=x))["success"] is True
    x[5, :2] = [1.0, 0.75]  # 0.5 from the first centre (1, 0.25): on its edge
    out = ex.check(types.SimpleNamespace(t=t, x=x))
    assert out["min_clearance"] == 0.0 and out["success"] is False
