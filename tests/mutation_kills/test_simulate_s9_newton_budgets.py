"""Kill tests (docs/mutation.md) for the Newton budgets of the two start solves, as their
docstrings state them: ``start_solver(..., start="newton")``, dense Newton, at most 50
iterations, to ``||F|| < 1e-12``; ``open_loop_optimum``'s polish, ``solver.newton``, at most 40
iterations.  On the numpy reference solver (nothing compiled), with two one-input problems whose
stationarity row does not depend on the costates (``x' = -x``):

* ``H_u = u^2 + 1``: no root, so every iteration of the budget is made (each forms one
  Jacobian, counted) and the start is refused;
* ``H_u = u^3``: a triple root, where Newton converges linearly (``u`` times 2/3, ``||F||``
  times 8/27 per iteration): from ``u = 1000`` about 41 iterations to 1e-12, so a budget of 30
  would leave ``||F|| > 1e-8``, and a stop at 1e-11 would leave ``||F|| >= 8/27 1e-11``.
"""

import importlib

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings
from gncrepro.rhc import open_loop as ol
from gncrepro.rhc.cgmres import CGMRESDiverged

sim = importlib.import_module("gncrepro.rhc.simulate")  # the package exports the function

ST = CGMRESSettings(N=2, horizon=1.0, alpha=0.0, kmax=2, zeta=10.0)
X0 = np.array([0.5])


class Counting(CGMRES):
    """Counts the Jacobians; its continuation in the horizon only sets every step's unknowns
    to the guess (the polish then starts there)."""

    def jacobian_T(self, *args, **kw):
        self.jacobians += 1
        return super().jacobian_T(*args, **kw)

    def continuation_in_horizon(self, x, T_target, w_guess, steps=200, inner=60):
        self.U = np.tile(np.asarray(w_guess, dtype=float), self.N)
        return float(np.linalg.norm(self.residual_T(self.U, x, T_target)))


def _solver(stage):
    x, u = sp.symbols("x u")
    ocp = OCP.from_sympy([x], [u], [-x], stage + x**2 / 2, x**2 / 2)
    s = Counting(ocp, ST)
    s.residual_T(np.zeros(2), X0, 1.0)  # lambdified here
    return s


@pytest.fixture(scope="module")
def rootless():
    return _solver(sp.Symbol("u") ** 3 / 3 + sp.Symbol("u"))  # H_u = u^2 + 1


@pytest.fixture(scope="module")
def triple():
    return _solver(sp.Symbol("u") ** 4 / 4)  # H_u = u^3


def test_the_newton_start_makes_50_iterations_then_refuses(rootless):
    rootless.jacobians = 0
    with pytest.raises(CGMRESDiverged, match="initial Newton solve at t = 0 left"):
        sim.start_solver(rootless, X0, [1.0], start="newton")
    assert rootless.jacobians == 50


def test_the_newton_start_converges_to_1e_12_in_more_than_30_iterations(triple):
    """From ``u = 1000`` (``||F|| = sqrt(2) 1e9``) the start is accepted with ``||F|| <
    1e-12`` after more than 30 and at most 50 iterations, at ``u`` near the root 0."""
    triple.jacobians = 0
    nf = sim.start_solver(triple, X0, [1000.0], start="newton")
    assert nf < 1e-12
    assert nf >= 1e-12 * (8 / 27) ** 1.5  # linear convergence: no large overshoot
    assert 30 < triple.jacobians <= 50
    assert np.all(np.abs(triple.U) < 1e-4)  # |u|^3 < 1e-12


def test_the_polish_makes_40_iterations_then_refuses(rootless):
    rootless.jacobians = 0
    with pytest.raises(RuntimeError, match="Newton after the continuation in the horizon left"):
        ol.open_loop_optimum(rootless, X0, 1.0, [1.0], steps=3)
    assert rootless.jacobians == 40
