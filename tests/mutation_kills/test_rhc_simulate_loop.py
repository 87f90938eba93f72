"""Kill tests (docs/mutation.md) for the closed loop ``simulate.simulate``, its start
``simulate.start_solver`` and the compiled loop's slicing ``simulate._compiled_slices``.

The solver is a stand-in with the protocol ``simulate`` uses (``make_solver`` replaced): its
``update`` returns a known law and residual norm, its kernel loop ``closed_loop`` fills the
record with another known law, and its ``residual`` a known function of the unknowns, the
state and the time.  So every number of the run is known in closed form: the plant is the
problem's own ``f``, ``x' = u + t`` (RK4 is exact for it: Simpson's rule integrates a
polynomial of degree 3 exactly, ``x + dt u + ((t + dt)^2 - t^2) / 2``).
"""

import importlib
import time
import types

import numpy as np
import pytest

from gncrepro.rhc.cgmres import CGMRESDiverged
from gncrepro.rhc.closed_loop import InputPlant

sim = importlib.import_module("gncrepro.rhc.simulate")  # the package exports the function
DT, T_FINAL, N = 0.1, 1.0, 10
# the same few operations as the loop's in another order: rounding of numbers of order 1
TOL = dict(rtol=0, atol=1e-13)


def _f(x, w, t=0.0):
    return np.array([np.asarray(w, float)[0] + t])


def _ocp():
    # what simulate and start_solver read of a problem (one state, one unbounded input)
    def step_unknowns(u):
        return np.atleast_1d(np.asarray(u, float))

    return types.SimpleNamespace(nx=1, nu=1, nw=1, u_bounds=[None], f=_f,
                                 step_unknowns=step_unknowns)  # fmt: skip


def law(x, t):
    return 0.5 - 0.3 * x[0] + t


def norm_at(x, t):  # the stand-in's residual norm after an update at (x, t)
    return 1e-6 * (1.0 + abs(x[0]) + t)


class Solver:
    """The solver protocol simulate uses; ``diverge_at``: the update that raises."""

    def __init__(self, ocp, horizon=1.0, diverge_at=None, sleep=0.0, newton_norm=0.0):
        self.problem, self.N = ocp, 3
        self.U, self.Udot = np.zeros(3), np.zeros(3)
        self._h, self.diverge_at, self.sleep = horizon, diverge_at, sleep
        self.newton_norm, self.newton_calls, self.updates, self.slices = newton_norm, [], [], []

    def horizon(self, t):
        return self._h

    def residual(self, U, x, t):
        return np.array([U.sum(), x[0], t])

    def update(self, x, t, dt):
        self.updates.append(t)
        if self.diverge_at is not None and np.isclose(t, self.diverge_at * dt):
            raise CGMRESDiverged("stand-in divergence")
        if self.sleep:
            time.sleep(self.sleep)
        return np.array([law(x, t)]), norm_at(x, t)

    def closed_loop(self, X, Uc, NF, k, kk, dt, lim, method):
        self.slices.append((k, kk))
        for j in range(k, kk):
            if self.diverge_at == j:
                NF[j] = 1e9
                return j
            Uc[j, 0] = -law(X[j], j * dt)  # another law than update's
            NF[j] = 2e-6
            X[j + 1] = X[j] - dt
        return -1

    def newton_dense(self, x0, T, U, iters=30, tol=1e-10):
        self.newton_calls.append(dict(T=T, iters=iters, tol=tol))
        return {"U": U + 1.0, "norm_F": self.newton_norm}


@pytest.fixture(scope="module", autouse=True)
def _warm():  # the first run's one-off costs (imports, numpy's first calls) in the set-up
    with pytest.MonkeyPatch.context() as mp:
        ocp = _ocp()
        mp.setattr(sim, "make_solver", lambda o, s, b: Solver(ocp))
        sim.simulate(ocp, [0.2], T_FINAL, DT, None, u0=[0.4], backend="numpy",
                     plant=InputPlant(gain=2.0), progress=lambda m: None)  # fmt: skip


@pytest.fixture
def run_with(monkeypatch):
    """``simulate`` on the stand-in; returns ``(run, solver)``."""

    def go(solver_kw=None, **kw):
        ocp = _ocp()
        solver = Solver(ocp, **(solver_kw or {}))
        monkeypatch.setattr(sim, "make_solver", lambda o, s, b: solver)
        args = dict(u0=[0.4], backend="numpy")
        args.update(kw)
        settings = types.SimpleNamespace(f_bound=1e3)
        return sim.simulate(ocp, [0.2], T_FINAL, DT, settings, **args), solver

    return go


def closed_form(received=lambda u: u):
    X, U, NF = [0.2], [], []
    for k in range(N):
        t = k * DT
        U.append(law([X[-1]], t))
        NF.append(norm_at([X[-1]], t))
        w = received(U[-1])
        X.append(X[-1] + DT * w + ((t + DT) ** 2 - t**2) / 2)  # RK4 of x' = w + t: exact
    return np.array(X), np.array(U), np.array(NF)


def test_python_loop_integrates_the_problem_at_each_updates_time(run_with):
    msgs = []
    run, solver = run_with(progress=msgs.append, chunks=5)
    X, U, NF = closed_form()
    np.testing.assert_allclose(run.x[:, 0], X, **TOL)
    np.testing.assert_allclose(run.u[:, 0], U, **TOL)
    np.testing.assert_allclose(run.residual_norm, NF, rtol=1e-15, atol=0)  # the same formula
    np.testing.assert_allclose(solver.updates, DT * np.arange(N), **TOL)
    np.testing.assert_allclose(run.t, DT * np.arange(N + 1), **TOL)
    # the start: ||F|| of the given unknowns at t = 0 (0.4 in each of 3 steps, x0 = 0.2)
    assert run.start_residual_norm == pytest.approx(np.hypot(1.2, 0.2), rel=1e-15)
    # a message at the end of each of the 5 pieces: the time, the run's end, the last ||F||
    assert msgs == [f"t = {k * DT:.4g} of {N * DT:.4g}, ||F|| = {NF[k - 1]:.2e}"
                    for k in (2, 4, 6, 8, 10)]  # fmt: skip


def test_ten_progress_messages_by_default(run_with):
    msgs = []
    run_with(progress=msgs.append)
    assert len(msgs) == 10 and msgs[0].startswith("t = 0.1 of 1, ")


def test_an_input_plants_gain_and_limits_are_applied(run_with):
    run, _ = run_with(plant=InputPlant(gain=2.0, low=-1.0, high=1.1))

    def received(u):  # clip(gain u, low, high): InputPlant's docstring
        return min(max(2.0 * u, -1.0), 1.1)

    X, U, _ = closed_form(received)
    np.testing.assert_allclose(run.x[:, 0], X, **TOL)
    np.testing.assert_allclose(run.u_applied[:, 0], [received(u) for u in U], **TOL)
    assert (run.u_applied[:, 0] != run.u[:, 0]).all()


def test_the_start_perturbation_scales_the_starting_unknowns(run_with):
    run, _ = run_with(start_perturbation=0.25, snapshot_steps=[0])
    (k, x, U), = run.snapshots  # fmt: skip
    assert k == 0 and x.tolist() == [0.2]
    np.testing.assert_allclose(U, [0.5, 0.5, 0.5], rtol=1e-15)  # 0.4 (1 + 0.25)


def test_a_python_loop_divergence_reports_its_time_and_residual(run_with):
    with pytest.raises(CGMRESDiverged) as exc:
        run_with(solver_kw=dict(diverge_at=7), chunks=5)  # in the fourth piece, 6 .. 7
    X, _, _ = closed_form()
    assert exc.value.t == pytest.approx(7 * DT, rel=1e-15)
    # ||residual(U, x_7, 7 dt)|| of the stand-in: U after the start (0.4 in each step)
    assert exc.value.norm_F == pytest.approx(np.linalg.norm([1.2, X[7], 7 * DT]), rel=1e-14)


def test_the_compiled_loop_runs_in_the_kernel_and_reports_its_divergence(run_with):
    run, solver = run_with(backend="compiled", chunks=2)
    assert solver.updates == []  # never update by update
    assert solver.slices == [(0, 5), (5, 10)]  # one slice per piece: 5 < 16 steps
    np.testing.assert_allclose(run.x[:, 0], 0.2 - DT * np.arange(N + 1), **TOL)
    assert (run.residual_norm == 2e-6).all()
    with pytest.raises(CGMRESDiverged) as exc:
        run_with(solver_kw=dict(diverge_at=7), backend="compiled")
    assert exc.value.t == pytest.approx(7 * DT, rel=1e-15) and exc.value.norm_F == 1e9


def test_seconds_per_update_is_the_loops_time_over_all_pieces(run_with):
    wall = time.perf_counter()
    run, _ = run_with(solver_kw=dict(sleep=0.002), chunks=5)
    wall = time.perf_counter() - wall
    # each update sleeps 2 ms: at least that per update, at most the call's wall time over N
    assert 0.002 <= run.seconds_per_update <= wall / N


@pytest.mark.parametrize(("x0", "u0", "match"), [
    ([], None, r"^x0 must have shape \(1,\), got \(0,\)"),
    ([np.nan], None, r"^x0 must be finite"),
    ([0.2], [np.nan], r"^u0 must be finite"),
])  # fmt: skip
def test_bad_x0_or_u0_refused_by_name(x0, u0, match):
    with pytest.raises(ValueError, match=match):
        sim.simulate(_ocp(), x0, T_FINAL, DT, None, u0=u0, backend="numpy")


# ---- start_solver ----------------------------------------------------------------------


def test_start_given_by_default_returns_the_residual_at_time_zero():
    s = Solver(_ocp())
    nf = sim.start_solver(s, [0.2], [0.4])
    np.testing.assert_array_equal(s.U, [0.4, 0.4, 0.4])
    np.testing.assert_array_equal(s.Udot, np.zeros(3))
    assert s.newton_calls == []
    assert nf == pytest.approx(np.hypot(1.2, 0.2), rel=1e-15)  # t = 0: no third entry


@pytest.mark.parametrize(("horizon", "T"), [(0.0, 1e-12), (0.5, 0.5)])
def test_start_newton_at_the_horizon_or_1e_12(horizon, T):
    s = Solver(_ocp(), horizon=horizon, newton_norm=1e-9)
    sim.start_solver(s, [0.2], [0.4], start="newton")
    assert [c["T"] for c in s.newton_calls] == [T]  # the docstring: 1e-12 if T(0) is zero
    np.testing.assert_array_equal(s.U, [1.4, 1.4, 1.4])  # Newton's unknowns are kept


@pytest.mark.parametrize("nf", [1e-8, 0.5])
def test_start_newton_left_at_or_above_1e_8_is_refused(nf):
    s = Solver(_ocp(), newton_norm=nf)
    with pytest.raises(CGMRESDiverged) as exc:
        sim.start_solver(s, [0.2], [0.4], start="newton")
    assert exc.value.norm_F == nf


# ---- _compiled_slices: the slice lengths adapt to the measured time per step -------------


class Clock:
    """A stand-in for ``perf_counter``: each kernel step takes ``per_step`` seconds."""

    def __init__(self, per_step):  # powers of two: the differences of the clock are exact
        self.now, self.per_step = 1024.0, per_step

    def __call__(self):
        return self.now


def _slices(monkeypatch, per_step, k0, k1):
    clock = Clock(per_step)
    monkeypatch.setattr(sim, "perf_counter", clock)
    seen = []

    class Kernel:
        def closed_loop(self, X, Uc, NF, k, kk, dt, lim, method):
            seen.append(kk - k)
            clock.now += per_step * (kk - k)
            return -1

    assert sim._compiled_slices(Kernel(), None, None, None, k0, k1, DT, None, "rk4") == -1
    return seen


@pytest.mark.parametrize(("per_step", "k0", "k1", "lengths"), [
    # no measurable time: each slice 4x the last, from 16 (the last one cut at k1)
    (0.0, 0, 700, [16, 64, 256, 364]),
    (0.0, 3, 1000, [16, 64, 256, 661]),
    # 2^-13 s a step: SLICE_SECONDS (0.1 s) is 819.2 steps, reached by the 4x growth
    (2**-13, 0, 2000, [16, 64, 256, 819, 819, 26]),
    # 2^-8 s a step: 25 steps a slice after the first
    (2**-8, 10, 86, [16, 25, 25, 10]),
    # 1 s a step: at least one step a slice
    (1.0, 0, 19, [16, 1, 1, 1]),
])  # fmt: skip
def test_slice_lengths(monkeypatch, per_step, k0, k1, lengths):
    assert _slices(monkeypatch, per_step, k0, k1) == lengths
