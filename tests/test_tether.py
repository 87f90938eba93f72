"""Tether dynamics (seed Eqs. 1-2), the C/GMRES solver and the tether problem (issue 5, partial)."""

import numpy as np
import pytest

from gncrepro.models import tether as tm
from gncrepro.rhc.baselines import length_rate_law, lqr_tension_law
from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged, gmres_fixed
from gncrepro.rhc.tether_ocp import TetherOCP
from gncrepro.studies.tether import rk4_step as rk4


def test_stationkeeping_and_linearisation_closed_form():
    for L in (0.3, 1.0, 2.0):
        x = np.array([L, 0.0, 0.0, 0.0])
        np.testing.assert_allclose(tm.dynamics(x, tm.equilibrium_tension(L)), 0.0, atol=1e-15)
        A, _ = tm.linearisation(L)
        ev = np.sort_complex(np.linalg.eigvals(A))
        # s^4 + 4 s^2 - 9 for every length: rounding only
        np.testing.assert_allclose(
            ev, np.sort_complex(tm.linearised_eigenvalues_closed_form()), atol=1e-12
        )


def test_jacobians_match_finite_differences():
    rng = np.random.default_rng(0)
    for _ in range(5):
        x = np.array([rng.uniform(0.2, 2), rng.uniform(-1, 1), rng.normal(), rng.normal()])
        u = rng.uniform(0, 5)
        fx, fu = tm.jacobians(x, u)
        eps = 1e-7
        num = np.column_stack(
            [
                (tm.dynamics(x + eps * e, u) - tm.dynamics(x - eps * e, u)) / (2 * eps)
                for e in np.eye(4)
            ]
        )
        np.testing.assert_allclose(fx, num, rtol=1e-6, atol=1e-7)  # central differences
        np.testing.assert_allclose(
            fu, (tm.dynamics(x, u + eps) - tm.dynamics(x, u - eps)) / (2 * eps), atol=1e-7
        )


def test_vectorised_dynamics():
    X = np.array([[1.0, 0.1, 0.0, 0.0], [0.5, -0.2, 0.1, 0.0]])
    out = tm.dynamics(X, np.array([3.0, 1.0]))
    for k in range(2):
        np.testing.assert_allclose(out[k], tm.dynamics(X[k], [3.0, 1.0][k]))


def test_gmres_fixed_solves_small_systems_exactly():
    rng = np.random.default_rng(1)
    A = rng.normal(size=(6, 6)) + 6 * np.eye(6)
    b = rng.normal(size=6)
    x = gmres_fixed(lambda v: A @ v, b, np.zeros(6), 6)
    np.testing.assert_allclose(A @ x, b, atol=1e-10)  # full Krylov space: exact


def _deploy(formulation, orbits=3.0, dt=0.01):
    ocp = TetherOCP(x_target=[1, 0, 0, 0], S_f=[10] * 4, Q=[1] * 4, R=1.0, formulation=formulation)
    s = CGMRES(ocp, N=20, Tf=2.0, alpha=1.0, zeta=1 / dt, h=1e-6, kmax=5)
    x = np.array([0.2, 0.0, 0.0, 0.0])
    assert s.initialise(x, 0.0, ocp.initial_guess(0.6)) < 1e-10
    t, th_min, T_min, nf_max = 0.0, 0.0, np.inf, 0.0
    for _ in range(int(orbits * tm.ORBIT / dt)):
        u, nf = s.update(x, t, dt)
        x = rk4(x, u[0], dt)
        t += dt
        th_min, T_min, nf_max = min(th_min, x[1]), min(T_min, u[0]), max(nf_max, nf)
    return x, th_min, T_min, nf_max


@pytest.mark.slow
def test_receding_deployment_reaches_target_and_eq3_settles_short():
    x, th_min, T_min, nf = _deploy("deviation")
    assert abs(x[0] - 1.0) < 2e-3 and abs(x[1]) < 1e-3  # measured 0.9996 after 3 orbits
    assert th_min < -0.1  # deployment drives the libration angle negative (Coriolis)
    assert nf < 10
    # Eq. 3 as printed penalises the holding tension 3 Lambda: the tether stops short
    x3, *_ = _deploy("eq3")
    assert x3[0] < 0.7  # measured 0.58


def test_tension_laws_hold_stationkeeping():
    for law in (lqr_tension_law(1.0), length_rate_law(1.0)):
        x = np.array([1.0, 0.0, 0.0, 0.0])
        assert law(x) == pytest.approx(3.0)
        x = np.array([1.05, 0.0, 0.0, 0.0])
        for _ in range(2000):
            x = rk4(x, law(x), 0.01)
        assert abs(x[0] - 1.0) < 0.05


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="target length"):
        TetherOCP(x_target=[0.0, 0, 0, 0], S_f=[1] * 4, Q=[0] * 4)
    with pytest.raises(ValueError, match="formulation"):
        TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[1] * 4, Q=[0] * 4, formulation="x")
    ocp = TetherOCP(x_target=[1.0, 0, 0, 0], S_f=[1] * 4, Q=[0] * 4)
    with pytest.raises(ValueError, match="N must be"):
        CGMRES(ocp, N=0, Tf=1.0)
    s = CGMRES(ocp, N=5, Tf=1.0, f_bound=1e-30)
    with pytest.raises(CGMRESDiverged, match="t = 0"):
        s.update(np.array([0.5, 0, 0, 0]), 0.0, 0.01)


def test_physics_checks_and_short_case(tether_cfg):
    from gncrepro.studies.tether import physics_checks, tether_case

    p = physics_checks()
    assert p["equilibrium_residual_max"] < 1e-14 and p["eigenvalue_error_max"] < 1e-12
    cfg = {**tether_cfg, "dt": 0.02}
    t = tether_case({"start": 0.2, "target": 1.0}, "deviation", cfg)
    s = t["summary"]
    assert s["cgmres"]["mean_theta_first_orbit"] < 0  # Coriolis sign in deployment
    assert s["lqr"]["min_tension"] >= 0 and s["length_rate"]["min_tension"] >= 0  # clipped
    assert len(t["cgmres"]["t"]) == len(t["cgmres"]["x"])
