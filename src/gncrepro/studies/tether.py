"""Tethered-subsatellite runs: real-time C/GMRES feedback vs classical tension laws (issue 5).

Numerics only (figures in :mod:`gncrepro.figures.tether`).  Time is dimensionless
(``tau = Omega t``; one orbit is ``2 pi``); results are reported in orbits.
"""

from __future__ import annotations

import numpy as np

from gncrepro.models import tether as tm
from gncrepro.rhc.baselines import length_rate_law, lqr_tension_law
from gncrepro.rhc.cgmres import CGMRES
from gncrepro.rhc.tether_ocp import TetherOCP

__all__ = ["rk4_step", "simulate_law", "simulate_cgmres", "tether_case", "physics_checks"]


def _ocp(case: dict, weights: dict, formulation: str) -> TetherOCP:
    """The tether problem for a manoeuvre ``case`` (``start``/``target`` lengths)."""
    return TetherOCP(
        x_target=[case["target"], 0.0, 0.0, 0.0],
        S_f=weights["S_f"],
        Q=weights["Q"],
        R=weights["R"],
        formulation=formulation,
        T_max=weights["T_max"],
        r_v=weights["r_v"],
    )


def rk4_step(x, u, dt):
    """One classical Runge-Kutta step of Eqs. 1-2 at constant tension ``u``."""
    k1 = tm.dynamics(x, u)
    k2 = tm.dynamics(x + dt / 2 * k1, u)
    k3 = tm.dynamics(x + dt / 2 * k2, u)
    k4 = tm.dynamics(x + dt * k3, u)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _summary(t, X, T, target, nf=None, tol=0.02):
    err = np.abs(X[:, 0] - target[0]) + np.abs(X[:, 1])
    bad = np.nonzero(err > tol)[0]
    settle = (
        float(t[bad[-1] + 1])
        if bad.size and bad[-1] + 1 < t.size
        else (0.0 if not bad.size else float("nan"))
    )
    one_orbit = t <= tm.ORBIT
    out = {
        "final_state": X[-1],
        "final_length_error": float(abs(X[-1, 0] - target[0])),
        "final_angle": float(X[-1, 1]),
        "min_tension": float(np.min(T)),
        "peak_abs_theta": float(np.max(np.abs(X[:, 1]))),
        "mean_theta_first_orbit": float(np.mean(X[one_orbit, 1])),
        "settling_time_orbits": settle / tm.ORBIT if np.isfinite(settle) else None,
    }
    if nf is not None:
        out["max_norm_F"] = float(np.max(nf))
        out["final_norm_F"] = float(nf[-1])
    return out


def simulate_law(law, x0, target, t_final, dt):
    """Closed loop with a state-feedback tension law ``law(x) -> That`` (RK4, zero-order hold)."""
    n = int(round(t_final / dt))
    X = np.empty((n + 1, 4))
    T = np.empty(n)
    X[0] = x0
    for k in range(n):
        T[k] = law(X[k])
        X[k + 1] = rk4_step(X[k], T[k], dt)
    t = dt * np.arange(n + 1)
    return {"t": t, "x": X, "tension": T, "summary": _summary(t[:-1], X[:-1], T, target)}


def simulate_cgmres(
    ocp: TetherOCP,
    x0,
    t_final,
    dt,
    N,
    horizon,
    alpha,
    kmax,
    zeta,
    progress=None,
    actuator_gain: float = 1.0,
):
    """Closed loop with the real-time C/GMRES controller (receding horizon).

    The plant receives ``actuator_gain`` times the commanded tension (1: a perfect actuator);
    ``tension`` records the command.

    Raises :class:`gncrepro.rhc.cgmres.CGMRESDiverged` (naming the time) if ``||F||`` blows up.
    """
    s = CGMRES(ocp, N=N, Tf=horizon, mode="receding", alpha=alpha, zeta=zeta, h=1e-6, kmax=kmax)
    x0 = np.asarray(x0, dtype=float)
    s.initialise(x0, 0.0, ocp.initial_guess(tm.equilibrium_tension(x0[0])))
    n = int(round(t_final / dt))
    X = np.empty((n + 1, 4))
    T = np.empty(n)
    NF = np.empty(n)
    X[0] = x0
    for k in range(n):
        u, NF[k] = s.update(X[k], k * dt, dt)
        T[k] = u[0]
        X[k + 1] = rk4_step(X[k], actuator_gain * T[k], dt)
        if progress is not None and k % max(n // 10, 1) == 0:
            progress(f"t = {k * dt / tm.ORBIT:.2f} orbits, ||F|| = {NF[k]:.2e}")
    t = dt * np.arange(n + 1)
    cost = float(np.sum(ocp.stage_cost(X[:-1], T)) * dt + ocp.terminal_cost(X[-1]))
    out = {
        "t": t,
        "x": X,
        "tension": T,
        "norm_F": NF,
        "summary": _summary(t[:-1], X[:-1], T, ocp.x_target, NF),
    }
    out["summary"]["closed_loop_cost"] = cost
    return out


def _decimate(run: dict, every: int) -> dict:
    out = {k: v for k, v in run.items() if k != "summary"}
    for k in ("t", "x"):
        out[k] = run[k][::every]
    for k in ("tension", "norm_F"):
        if k in run:
            out[k] = run[k][::every]
    out["summary"] = run["summary"]
    return out


def tether_case(case: dict, formulation: str, cfg: dict, progress=None) -> dict:
    """One manoeuvre (``case``: ``start``, ``target`` lengths) with C/GMRES and the baselines.

    ``cfg`` is the config's ``tether`` section.  Trajectories are stored every
    ``cfg["store_every"]`` steps; the summaries use every step.
    """
    x0 = np.array([case["start"], 0.0, 0.0, 0.0])
    xf = np.array([case["target"], 0.0, 0.0, 0.0])
    ocp = _ocp(case, cfg["weights"], formulation)
    dt = cfg["dt"]
    tf = cfg["orbits"] * tm.ORBIT
    run = simulate_cgmres(
        ocp,
        x0,
        tf,
        dt,
        cfg["N"],
        cfg["horizon"],
        cfg["alpha"],
        cfg["kmax"],
        cfg["zeta_factor"] / dt,
        progress=progress,
    )
    b = cfg["baselines"]
    lqr_law = lqr_tension_law(case["target"], b["lqr_q"], b["lqr_r"])
    base = {
        "lqr": simulate_law(lqr_law, x0, xf, tf, dt),
        "length_rate": simulate_law(
            length_rate_law(case["target"], b["kp"], b["kd"]), x0, xf, tf, dt
        ),
    }
    ev = cfg["store_every"]
    return {
        "case": case,
        "formulation": formulation,
        "cgmres": _decimate(run, ev),
        "baselines": {k: _decimate(v, ev) for k, v in base.items()},
        "summary": {"cgmres": run["summary"], **{k: v["summary"] for k, v in base.items()}},
    }


def physics_checks(lengths=(0.2, 0.5, 1.0, 2.0)) -> dict:
    """Closed-form checks of the model: stationkeeping tension and linearised eigenvalues."""
    res = []
    eig_err = []
    for L in lengths:
        x = np.array([L, 0.0, 0.0, 0.0])
        res.append(float(np.max(np.abs(tm.dynamics(x, tm.equilibrium_tension(L))))))
        A, _ = tm.linearisation(L)
        ev = np.sort_complex(np.linalg.eigvals(A))
        cf = np.sort_complex(tm.linearised_eigenvalues_closed_form())
        eig_err.append(float(np.max(np.abs(ev - cf))))
    # retrieval at a constant relative rate c: Theta'' - 2 c Theta' + 3 Theta = ..., growth +c
    c = 0.05
    A_ret = np.array([[0.0, 1.0], [-3.0, 2 * c]])
    growth = float(np.max(np.linalg.eigvals(A_ret).real))
    return {
        "lengths": list(lengths),
        "equilibrium_residual_max": max(res),
        "eigenvalue_error_max": max(eig_err),
        "retrieval_rate": c,
        "retrieval_libration_growth_rate": growth,
        "retrieval_growth_error": abs(growth - c),
    }


def feedback_study(case: dict, cfg: dict, perturbation: dict, progress=None) -> dict:
    """Why feedback: C/GMRES vs replaying the nominal tension, off-nominal (issue 5, study 3).

    The nominal C/GMRES run (deviation formulation) gives a tension history; it is replayed
    open loop (a) from a perturbed initial state and (b) with a tension actuator error (the
    applied tension is ``actuator_gain`` times the command), against C/GMRES under the same
    perturbations.

    ``perturbation``: ``{"dtheta": ..., "dlength_rate": ..., "actuator_gain": ...}``.
    """
    x0 = np.array([case["start"], 0.0, 0.0, 0.0])
    xf = np.array([case["target"], 0.0, 0.0, 0.0])
    ocp = _ocp(case, cfg["weights"], "deviation")
    dt, tf = cfg["dt"], cfg["orbits"] * tm.ORBIT
    args = (cfg["N"], cfg["horizon"], cfg["alpha"], cfg["kmax"], cfg["zeta_factor"] / dt)
    nominal = simulate_cgmres(ocp, x0, tf, dt, *args, progress=progress)
    T_nom = nominal["tension"]
    x_pert = x0 + np.array([0.0, perturbation["dtheta"], perturbation["dlength_rate"], 0.0])
    g = perturbation["actuator_gain"]

    def replay(x_init, gain):
        X = np.empty((T_nom.size + 1, 4))
        X[0] = x_init
        for k, T in enumerate(T_nom):
            X[k + 1] = rk4_step(X[k], gain * T, dt)
        return X

    def cgmres_with_gain(x_init, gain):
        return simulate_cgmres(ocp, x_init, tf, dt, *args, actuator_gain=gain)["x"]

    def err(X):
        return float(np.linalg.norm(X[-1] - xf))

    runs = {
        "nominal_cgmres": nominal["x"],
        "perturbed_cgmres": cgmres_with_gain(x_pert, 1.0),
        "perturbed_replay": replay(x_pert, 1.0),
        "actuator_cgmres": cgmres_with_gain(x0, g),
        "actuator_replay": replay(x0, g),
    }
    ev = cfg["store_every"]
    t = dt * np.arange(T_nom.size + 1)
    return {
        "case": case,
        "perturbation": perturbation,
        "t": t[::ev],
        "runs": {k: v[::ev] for k, v in runs.items()},
        "final_error": {k: err(v) for k, v in runs.items()},
        "nominal_replay_final_error": err(replay(x0, 1.0)),
    }


def sensitivity_study(case: dict, cfg: dict, R_values, horizons, progress=None) -> dict:
    """Settling time, peak |Theta| and minimum tension vs the tension weight and the horizon.

    Each pair ``(R, T_f)`` is a full receding-horizon C/GMRES run of ``case`` (deviation
    formulation, the other settings from ``cfg``).  A run whose solver diverges is recorded
    with its error message instead of numbers.
    """
    from gncrepro.rhc.cgmres import CGMRESDiverged

    rows = []
    for R in R_values:
        for Tf in horizons:
            c = dict(cfg)
            c["weights"] = {**cfg["weights"], "R": float(R)}
            c["horizon"] = float(Tf)
            x0 = np.array([case["start"], 0.0, 0.0, 0.0])
            ocp = _ocp(case, c["weights"], "deviation")
            dt = c["dt"]
            try:
                run = simulate_cgmres(
                    ocp,
                    x0,
                    c["orbits"] * tm.ORBIT,
                    dt,
                    c["N"],
                    Tf,
                    c["alpha"],
                    c["kmax"],
                    c["zeta_factor"] / dt,
                )
                s = run["summary"]
                rows.append(
                    {
                        "R": float(R),
                        "horizon": float(Tf),
                        "diverged": None,
                        "settling_time_orbits": s["settling_time_orbits"],
                        "peak_abs_theta": s["peak_abs_theta"],
                        "min_tension": s["min_tension"],
                        "final_length_error": s["final_length_error"],
                    }
                )
            except CGMRESDiverged as exc:
                rows.append(
                    {
                        "R": float(R),
                        "horizon": float(Tf),
                        "diverged": str(exc),
                        "settling_time_orbits": None,
                        "peak_abs_theta": None,
                        "min_tension": None,
                        "final_length_error": None,
                    }
                )
            if progress is not None:
                progress(f"R = {R:g}, T_f = {Tf:g}: {rows[-1]}")
    return {
        "case": case,
        "R": list(map(float, R_values)),
        "horizon": list(map(float, horizons)),
        "rows": rows,
    }
