"""The compiled tether C/GMRES against the generic numpy solver, the independent checks of the
real-time solution (dense Newton, solve_bvp) and the divergence handling (issue 5)."""

import numpy as np
import pytest

from gncrepro.rhc.baselines import open_loop_optimum_bvp
from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.tether_jit import TetherCGMRES, simulate
from gncrepro.rhc.tether_ocp import TetherOCP
from gncrepro.studies.tether import fixed_final_time_study, simulate_cgmres, tether_case

OCP = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[10.0] * 4, Q=[1.0] * 4, R=1.0)
KW = dict(N=20, Tf=2.0, mode="receding", alpha=1.0, zeta=100.0, h=1e-6, kmax=5)


def test_compiled_residual_equals_numpy_residual():
    rng = np.random.default_rng(3)
    a, b = CGMRES(OCP, **KW), TetherCGMRES(OCP, **KW)
    for _ in range(5):
        U = rng.normal(size=60) + 1.0
        x = np.array([rng.uniform(0.2, 2), rng.normal(0, 0.3), rng.normal(0, 0.1), 0.0])
        Fa, Fb = a.residual_T(U, x, 1.3), b.residual_T(U, x, 1.3)
        # same arithmetic in another order: rounding only
        np.testing.assert_allclose(Fb, Fa, rtol=0, atol=1e-12 * np.abs(Fa).max())


def test_compiled_update_equals_numpy_update():
    rng = np.random.default_rng(4)
    a, b = CGMRES(OCP, **KW), TetherCGMRES(OCP, **KW)
    U = rng.normal(size=60) + 1.0
    x = np.array([0.5, 0.1, 0.05, -0.02])
    a.U, b.U = U.copy(), U.copy()
    for k in range(5):
        ua, fa = a.update(x, 1.0 + 0.01 * k, 0.01)
        ub, fb = b.update(x, 1.0 + 0.01 * k, 0.01)
        # U after an update: dt times the dU/dt difference below
        np.testing.assert_allclose(ub, ua, rtol=1e-6, atol=1e-8 * np.abs(ua).max())
        assert fb == pytest.approx(fa, rel=1e-6)
        # forward differences of step 1e-6 amplify the residuals' rounding (1e-14) to ~1e-8
        # relative in dU/dt (measured 4e-8 at most)
        assert np.abs(a.Udot - b.Udot).max() < 1e-6 * np.abs(a.Udot).max()


def test_compiled_run_matches_numpy_run():
    x0 = np.array([0.2, 0.0, 0.0, 0.0])
    args = (x0, 1.5, 0.01, 20, 2.0, 1.0, 5, 100.0)
    ra = simulate_cgmres(OCP, *args, backend="numpy")
    rb = simulate_cgmres(OCP, *args, backend="numba")
    # Fischer-Burmeister bound: the closed loop is stable to rounding (measured 9e-12 in state
    # over three orbits), so the two implementations agree to near rounding
    np.testing.assert_allclose(rb["x"], ra["x"], atol=1e-9)
    assert rb["summary"]["closed_loop_cost"] == pytest.approx(
        ra["summary"]["closed_loop_cost"], rel=1e-10
    )


def test_dummy_input_runs_agree_only_roughly():
    # With the dummy input (singular where the bound is active, projected onto v, mu >= 0) the
    # update recursion amplifies rounding during the start-up: the implementations drift apart
    # by a few 1e-2 in state (measured 0.034 over three orbits) but both reach the target.
    ocp = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[10.0] * 4, Q=[1.0] * 4, bound="dummy")
    x0 = np.array([0.2, 0.0, 0.0, 0.0])
    args = (x0, 3 * 2 * np.pi, 0.01, 20, 2.0, 1.0, 5, 100.0)
    ra = simulate_cgmres(ocp, *args, backend="numpy")
    rb = simulate_cgmres(ocp, *args, backend="numba")
    np.testing.assert_allclose(rb["x"], ra["x"], atol=0.1)
    for r in (ra, rb):
        assert r["summary"]["final_length_error"] < 2e-3  # measured 7.6e-4 (the dummy bias)


def test_divergence_names_the_time_and_the_case(tether_cfg):
    s = TetherCGMRES(OCP, **{**KW, "f_bound": 1e-30})
    with pytest.raises(CGMRESDiverged, match="t = 0"):
        s.update(np.array([0.5, 0, 0, 0]), 0.0, 0.01)
    s = TetherCGMRES(OCP, **{**KW, "f_bound": 1e-30})
    with pytest.raises(CGMRESDiverged, match=r"at t = 0\.0000 \(0\.000 orbits"):
        simulate(s, np.array([0.5, 0, 0, 0]), 1.0, 0.01)
    with pytest.raises(CGMRESDiverged, match=r"'deviation deployment 0.2 -> 1' diverged.*at t ="):
        tether_case({"start": 0.2, "target": 1.0}, "deviation", {**tether_cfg, "f_bound": 1e-30})


def test_dense_newton_confirms_the_realtime_iterate(tether_cfg):
    t = tether_case({"start": 0.2, "target": 1.0}, "deviation", tether_cfg)
    rows = t["newton_check"]
    assert len(rows) >= 5
    for r in rows:
        assert r["converged"] and r["norm_F_newton"] < 1e-10
        # first-order bound ||U - U*|| <= ||J^-1|| ||F||; measured ratios <= 0.45
        assert r["bound_ratio"] < 1.0
    assert t["newton_check_summary"]["max_bound_ratio"] == max(r["bound_ratio"] for r in rows)


def test_fischer_burmeister_equations_encode_complementarity():
    ocp = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[1.0] * 4, Q=[0.0] * 4, bound="fb")
    lam = np.zeros(4)
    x = np.array([1.0, 0, 0, 0])
    # active lower bound with a positive multiplier, and an interior tension: both satisfied
    # (to the smoothing eps = 1e-8); a negative tension or multiplier is not
    assert np.abs(ocp.hu(x, [0.0, 1.0, 0.0], lam)[1:]).max() < 1e-15
    assert np.abs(ocp.hu(x, [2.0, 0.0, 0.0], lam)[1:]).max() < 1e-15
    assert ocp.hu(x, [-0.5, 0.0, 0.0], lam)[1] == pytest.approx(-1.0)
    assert ocp.hu(x, [1.0, -0.5, 0.0], lam)[1] == pytest.approx(0.5 - np.sqrt(1.25))
    np.testing.assert_allclose(ocp.optimal_tension([-10.0, 0.0, 40.0]), [0.0, 3.0, 10.0])
    assert ocp.dummy_cost(2.0) == 0.0


def test_dummy_input_stays_on_the_minimising_branch():
    ocp = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[10.0] * 4, Q=[1.0] * 4, bound="dummy")
    for cls in (CGMRES, TetherCGMRES):
        s = cls(ocp, **KW)
        x = np.array([0.2, 0.0, 0.0, 0.0])
        s.initialise(x, 0.0, ocp.initial_guess(0.6))
        s.U[1::3] *= -1.0  # the other branch
        s.U[2::3] *= -1.0
        s.update(x, 0.01, 0.01)
        assert np.all(s.U[1::3] >= 0) and np.all(s.U[2::3] >= 0), cls


def test_optimal_tension_solves_the_stationarity_condition():
    ocp = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[1.0] * 4, Q=[0.0] * 4, r_v=0.05, bound="dummy")
    lam3 = np.array([-50.0, -3.0, 0.0, 2.5, 40.0])
    T = ocp.optimal_tension(lam3)
    assert np.all((T > 0) & (T < ocp.T_max))
    v = np.sqrt(T * (ocp.T_max - T))
    g = ocp.R * (T - ocp.T_ref) - lam3 + ocp.r_v * (2 * T - ocp.T_max) / (2 * v)
    # bisection to T_max 2^-60; g' is at least R = 1 so |g| is of that order or rounding
    np.testing.assert_allclose(g, 0.0, atol=1e-9)


def test_bounded_bvp_tends_to_unbounded_as_the_dummy_weight_vanishes():
    x0 = np.array([1.0, 0, 0, 0])
    kw = dict(x_target=[0.8, 0, 0, 0], S_f=[10.0] * 4, Q=[1.0] * 4)
    free = open_loop_optimum_bvp(TetherOCP(**kw), x0, 2.0)
    tiny = open_loop_optimum_bvp(TetherOCP(**kw, r_v=1e-7, bound="dummy"), x0, 2.0, bound=True)
    assert free["success"] and tiny["success"]
    # the dummy term changes the tension by ~r_v and the cost by ~r_v * int v (v <= 5)
    assert tiny["physical_cost"] == pytest.approx(free["cost"], abs=1e-5)
    np.testing.assert_allclose(tiny["x_final"], free["x_final"], atol=1e-5)


@pytest.mark.slow
def test_fixed_final_time_feedback_converges_to_the_optimum(tether_cfg):
    r = fixed_final_time_study({"start": 1.0, "target": 0.8}, tether_cfg, 1.0, [10, 20, 40])
    # Euler over the horizon: cost error O(N^-2) (stationary at the optimum), state O(1/N);
    # measured slopes -2.06 and -1.08 on this short manoeuvre
    assert r["cost_error_slope"] == pytest.approx(-2.0, abs=0.3)
    assert r["state_error_slope"] == pytest.approx(-1.0, abs=0.2)
    errs = [abs(row["rel_cost_error"]) for row in r["rows"]]
    assert errs == sorted(errs, reverse=True) and errs[-1] < 1e-3  # measured 2.5e-4
    # no admissible input beats the continuous optimum (quadrature error O(dt^2) ~ 1e-6)
    assert r["min_rel_cost_error"] > -1e-5
    assert r["bvp"]["cost_check_diff"] < 1e-8
