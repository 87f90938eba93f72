"""``simulate``'s default progress points and ``start_solver``'s zero starting rates, on the
stand-in solver of ``test_rhc_simulate_loop.py`` (its problem ``x' = u + t``)."""

import importlib
import types

import numpy as np
import pytest
from test_rhc_simulate_loop import Solver, _ocp

sim = importlib.import_module("gncrepro.rhc.simulate")  # the package exports the function


def test_twenty_updates_report_at_ten_evenly_spaced_points(monkeypatch):
    # chunks = 10 (the documented default): "a message at chunks evenly spaced points", every
    # second update of 20 (11 points would fall at 1, 3, 5, 7, 9, 10, ...)
    ocp = _ocp()
    solver = Solver(ocp)
    monkeypatch.setattr(sim, "make_solver", lambda o, s, b: solver)
    msgs = []
    settings = types.SimpleNamespace(f_bound=1e3)
    sim.simulate(ocp, [0.2], 2.0, 0.1, settings, u0=[0.4], backend="numpy", progress=msgs.append)
    assert [m.split(" of ")[0] for m in msgs] == [f"t = {0.2 * k:g}" for k in range(1, 11)]


def test_start_solver_sets_zero_rates_of_the_unknowns_shape():
    # the first update continues from rest: Udot = 0 for every unknown of the horizon
    solver = Solver(_ocp())
    solver.Udot = None
    sim.start_solver(solver, [0.2], [0.4])
    np.testing.assert_array_equal(solver.U, [0.4, 0.4, 0.4])
    assert isinstance(solver.Udot, np.ndarray) and solver.Udot.dtype == np.float64
    assert solver.Udot.shape == (3,) and not solver.Udot.any()


@pytest.mark.parametrize("x0", [[0.2], (0.2,), np.array([0.2], np.longdouble)])
def test_start_solver_takes_the_state_as_float64(x0):
    # the start's ||F|| is the solver's residual at the float64 state (the stand-in records it)
    solver = Solver(_ocp())
    seen = []
    solver.residual = lambda U, x, t: seen.append(np.asarray(x)) or np.zeros(3)
    sim.start_solver(solver, x0, [0.4])
    assert seen and all(x.dtype == np.float64 for x in seen)
