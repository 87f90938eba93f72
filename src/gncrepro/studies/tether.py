"""Tethered-subsatellite runs: real-time C/GMRES feedback vs classical tension laws (issue 5).

Numerics only (figures in :mod:`gncrepro.figures.tether`).  Time is dimensionless
(``tau = Omega t``; one orbit is ``2 pi``); results are reported in orbits.
"""

from __future__ import annotations

import math

import numpy as np

from gncrepro.models import tether as tm
from gncrepro.rhc.baselines import (
    length_rate_law,
    lqr_tension_law,
    open_loop_optimum,
    open_loop_optimum_bvp,
)
from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.tether_jit import TetherCGMRES, chunk_edges, simulate
from gncrepro.rhc.tether_ocp import TetherOCP

__all__ = [
    "rk4_step",
    "tether_problem",
    "make_solver",
    "closed_loop_cost",
    "newton_checks",
    "simulate_law",
    "simulate_cgmres",
    "tether_case",
    "physics_checks",
    "feedback_study",
    "sensitivity_study",
    "fixed_final_time_study",
]


#: Defaults of the optional solver settings (the config schema fills the same ones).
_DEFAULTS = {"bound": "fb", "backend": "numba", "f_bound": 1e6}


def tether_problem(
    case: dict, cfg: dict, formulation: str = "deviation", bound: str | None = None
) -> TetherOCP:
    """The tether problem for a manoeuvre ``case`` (``start``/``target`` lengths) with the
    weights of the config's ``tether`` section ``cfg``; ``bound`` defaults to ``cfg``'s."""
    w = cfg["weights"]
    return TetherOCP(
        bound=bound or cfg.get("bound", _DEFAULTS["bound"]),
        x_target=[case["target"], 0.0, 0.0, 0.0],
        S_f=w["S_f"],
        Q=w["Q"],
        R=w["R"],
        formulation=formulation,
        T_max=w["T_max"],
        r_v=w["r_v"],
    )


def rk4_step(x, u, dt):
    """One classical Runge-Kutta step of Eqs. 1-2 at constant tension ``u``."""
    k1 = tm.dynamics(x, u)
    k2 = tm.dynamics(x + dt / 2 * k1, u)
    k3 = tm.dynamics(x + dt / 2 * k2, u)
    k4 = tm.dynamics(x + dt * k3, u)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _solver_args(cfg: dict) -> tuple:
    """``(N, horizon, alpha, kmax, zeta)`` of the config's ``tether`` section."""
    return (cfg["N"], cfg["horizon"], cfg["alpha"], cfg["kmax"], cfg["zeta_factor"] / cfg["dt"])


def _settings(cfg: dict) -> dict:
    """The solver settings a table was made with (quoted by the report)."""
    keys = ("dt", "N", "horizon", "alpha", "kmax", "zeta_factor")
    return {
        **{k: cfg.get(k) for k in keys},
        **_solver_options(cfg),
        "bound": cfg.get("bound", _DEFAULTS["bound"]),
        "zeta": cfg["zeta_factor"] / cfg["dt"],
    }


def _solver_options(cfg: dict) -> dict:
    return {k: cfg.get(k, _DEFAULTS[k]) for k in ("backend", "f_bound")}


def _summary(t_all, X_all, T, target, nf=None, tol=0.02):
    """Run metrics; ``t_all``, ``X_all`` (n + 1) include the final state, ``T`` (n,)."""
    t, X = t_all[:-1], X_all[:-1]  # aligned with the tensions
    err = np.abs(X[:, 0] - target[0]) + np.abs(X[:, 1])
    bad = np.nonzero(err > tol)[0]
    settle = (
        float(t[bad[-1] + 1])
        if bad.size and bad[-1] + 1 < t.size
        else (0.0 if not bad.size else float("nan"))
    )
    one_orbit = t <= tm.ORBIT
    out = {
        "final_state": X_all[-1],
        "final_length_error": float(abs(X_all[-1, 0] - target[0])),
        "final_angle": float(X_all[-1, 1]),
        "min_tension": float(np.min(T)),
        "peak_abs_theta": float(np.max(np.abs(X[:, 1]))),
        "mean_theta_first_orbit": float(np.mean(X[one_orbit, 1])),
        "settling_time_orbits": settle / tm.ORBIT if np.isfinite(settle) else None,
    }
    neg = np.nonzero(np.asarray(T) < 0)[0]
    out["negative_tension_steps"] = int(neg.size)
    out["last_negative_tension_orbits"] = float(t[neg[-1]] / tm.ORBIT) if neg.size else None
    if nf is not None:
        out["max_norm_F"] = float(np.max(nf))
        out["final_norm_F"] = float(nf[-1])
        out["norm_F_at_min_tension"] = float(nf[int(np.argmin(T))])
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
    return {"t": t, "x": X, "tension": T, "summary": _summary(t, X, T, target)}


BACKENDS = ("numba", "numpy")
STARTS = ("grow", "continuation")


def make_solver(
    ocp: TetherOCP,
    N: int,
    horizon: float,
    mode: str = "receding",
    alpha: float = 1.0,
    kmax: int = 5,
    zeta: float = 100.0,
    backend: str = "numba",
    f_bound: float = 1e6,
) -> CGMRES:
    """A C/GMRES solver for the tether problem: compiled (``"numba"``) or the generic numpy
    reference (``"numpy"``); both run the same algorithm."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    cls = TetherCGMRES if backend == "numba" else CGMRES
    return cls(
        ocp, N=N, Tf=horizon, mode=mode, alpha=alpha, zeta=zeta, h=1e-6, kmax=kmax,
        f_bound=f_bound,
    )  # fmt: skip


def closed_loop_cost(ocp: TetherOCP, X, T, dt: float, dummy: bool = False) -> float:
    """Cost of a sampled closed-loop run: tension held over each step (exact), state term by
    the trapezoidal rule (error O(dt^2)), terminal cost at ``X[-1]``; ``dummy`` adds the
    dummy input's ``-r_v v`` (:meth:`TetherOCP.dummy_cost`)."""
    X = np.asarray(X)
    T = np.asarray(T)
    e = X - ocp.x_target
    q = 0.5 * np.sum(ocp.Q * e * e, axis=1)
    run = np.sum(0.5 * ocp.R * (T - ocp.T_ref) ** 2) * dt + np.sum(0.5 * (q[:-1] + q[1:])) * dt
    if dummy:
        run += float(np.sum(ocp.dummy_cost(T)) * dt)
    return float(run + ocp.terminal_cost(X[-1]))


def _run_loop(
    solver, x0, t_final, dt, actuator_gain, progress, snapshots, chunks=10, snapshot_steps=None
):
    """Closed loop of either solver (the numpy path has the contract of ``tether_jit.simulate``)."""
    if isinstance(solver, TetherCGMRES):
        return simulate(
            solver, x0, t_final, dt, actuator_gain=actuator_gain, progress=progress,
            chunks=chunks, snapshots=snapshots, snapshot_steps=snapshot_steps,
        )  # fmt: skip
    n = int(round(t_final / dt))
    X = np.empty((n + 1, 4))
    T = np.empty(n)
    NF = np.empty(n)
    X[0] = x0
    prog, snap, _ = chunk_edges(n, chunks, snapshot_steps)
    for k in range(n):
        if k in snap and snapshots is not None:
            snapshots.append((k, X[k].copy(), solver.U.copy()))
        u, NF[k] = solver.update(X[k], k * dt, dt)
        T[k] = u[0]
        X[k + 1] = rk4_step(X[k], max(actuator_gain * T[k], 0.0), dt)  # a tether cannot push
        if progress is not None and (k + 1) in prog:
            progress(f"t = {(k + 1) * dt / tm.ORBIT:.2f} orbits, ||F|| = {NF[k]:.2e}")
    return dt * np.arange(n + 1), X, T, NF


def check_steps(n: int, uniform: int = 10) -> list[int]:
    """Updates at which :func:`newton_checks` samples an ``n``-step run: densely through the
    start-up (steps 1, 2, 4, ..., 64), where ``||F||`` is largest, then ``uniform`` evenly."""
    early = [2**j for j in range(7) if 2**j < n]
    even = np.linspace(0, n, uniform + 2).astype(int)[1:-1].tolist()
    return sorted(set(early) | set(even))


def condensed_cost(ocp: TetherOCP, tensions, x, T: float) -> float:
    """The discretised horizon cost as a function of the tensions alone (for the dummy input,
    eliminated: ``v = sqrt(That (T_max - That))``; for ``"fb"``, inactive bounds), Euler over
    ``len(tensions)`` steps of ``T / N``; written independently of the costate recursion, to
    check it."""
    N = len(tensions)
    dtau = T / N
    lam, th, dlam, dth = (float(c) for c in x)
    xf, Q = ocp.x_target, ocp.Q
    J = 0.0
    for Ti in tensions:
        e = (lam - xf[0], th - xf[1], dlam - xf[2], dth - xf[3])
        J += dtau * (
            0.5 * ocp.R * (Ti - ocp.T_ref) ** 2
            + 0.5 * (Q[0] * e[0] ** 2 + Q[1] * e[1] ** 2 + Q[2] * e[2] ** 2 + Q[3] * e[3] ** 2)
        )
        if ocp.bound == "dummy":
            J -= dtau * ocp.r_v * math.sqrt(max(Ti * (ocp.T_max - Ti), 0.0))
        c, sn = math.cos(th), math.sin(th)
        lam, th, dlam, dth = (
            lam + dtau * dlam,
            th + dtau * dth,
            dlam + dtau * (lam * dth * dth + 2 * lam * dth + 3 * lam * c * c - Ti),
            dth + dtau * (-2 * (dlam / lam) * (dth + 1) - 3 * sn * c),
        )
    return J + ocp.terminal_cost(np.array([lam, th, dlam, dth]))


def _on_manifold(ocp: TetherOCP, tensions) -> np.ndarray:
    """``U`` for the tensions with the other unknowns where their equations vanish (dummy:
    ``v = sqrt(That (T_max - That))``, ``mu = r_v / (2 v)``; ``"fb"``: zero multipliers, exact
    for interior tensions up to ``fb_eps``), so that ``dtau H_That`` is the condensed cost's
    gradient."""
    Ts = np.asarray(tensions, dtype=float)
    if ocp.bound == "fb":  # inactive bounds: zero multipliers
        return np.column_stack([Ts, np.zeros_like(Ts), np.zeros_like(Ts)]).ravel()
    v = np.sqrt(Ts * (ocp.T_max - Ts))
    return np.column_stack([Ts, v, ocp.r_v / (2 * v)]).ravel()


def newton_checks(solver: CGMRES, snapshots, dt: float) -> list[dict]:
    """The real-time ``U`` at sampled instants against a converged dense-Newton solve of the same
    discretised horizon (:meth:`CGMRES.newton_dense`), started from it.

    Each row: ``t_orbits``, ``norm_F`` (C/GMRES), ``norm_F_newton``, ``rel_dU``
    (``||U - U*|| / ||U*||``), ``dT0`` (applied tension minus the optimum's), ``bound_ratio``
    (``||U - U*||`` over its first-order bound ``||J^-1|| ||F(U)||``), and the checks that
    ``U*`` is the minimum: ``min_aux``, the smallest auxiliary unknown (multipliers for ``"fb"``,
    ``v`` and ``mu`` for the dummy input: all >= 0 on the minimising branch) and
    ``hessian_min_ratio``, the smallest over the largest eigenvalue of the condensed cost's
    Hessian in the tensions off their bounds (> 0: a strict local minimum; ``None`` when the
    dummy input sits at a bound, where its condensed cost is not smooth).
    ``adjoint_rel_error`` compares ``dtau H_That`` from the costate recursion with central
    differences of :func:`condensed_cost` at interior tensions near the real-time ones (an
    independent check of the derivation and its implementation).
    """
    ocp = solver.problem
    rows = []
    for k, x, U in snapshots:
        T = solver.horizon(k * dt)
        if T <= 0:
            continue
        N = solver.N
        nf = float(np.linalg.norm(solver.residual_T(U, x, T)))
        r = solver.newton_dense(x, T, U)
        Us = r["U"].reshape(N, 3)
        dU = float(np.linalg.norm(U - r["U"]))
        row = {
            "t_orbits": k * dt / tm.ORBIT,
            "horizon": T,
            "norm_F": nf,
            "norm_F_newton": r["norm_F"],
            "newton_iterations": r["iterations"],
            "converged": r["converged"],
            "rel_dU": dU / float(np.linalg.norm(r["U"])),
            "dT0": float(U[0] - r["U"][0]),
            "bound_ratio": dU / (r["inv_jacobian_norm"] * nf) if nf > 0 else 0.0,
            "min_aux": float(Us[:, 1:].min()),
            "min_tension": float(Us[:, 0].min()),
        }
        if isinstance(ocp, TetherOCP):
            row.update(_minimum_checks(solver, ocp, x, T, U, Us))
        rows.append(row)
    return rows


def _minimum_checks(solver, ocp: TetherOCP, x, T: float, U, Us) -> dict:
    N = solver.N
    dtau = T / N
    # adjoint gradient vs finite differences of the condensed cost, at interior tensions
    rng = np.random.default_rng(0)
    Ts = np.clip(U.reshape(N, 3)[:, 0], 0.05 * ocp.T_max, 0.95 * ocp.T_max)
    Ts = Ts + 0.01 * ocp.T_max * rng.uniform(-1, 1, N)
    g_adj = dtau * solver.residual_T(_on_manifold(ocp, Ts), x, T)[0::3]
    h = 1e-6
    g_fd = np.array(
        [
            (condensed_cost(ocp, Ts + h * e, x, T) - condensed_cost(ocp, Ts - h * e, x, T))
            / (2 * h)
            for e in np.eye(N)
        ]
    )
    out = {
        "adjoint_rel_error": float(np.linalg.norm(g_adj - g_fd) / np.linalg.norm(g_fd)),
        "hessian_min_ratio": None,
    }
    Tst = Us[:, 0]
    margin = 1e-6 * ocp.T_max
    free = np.nonzero((Tst > margin) & (Tst < ocp.T_max - margin))[0]
    smooth = ocp.bound == "fb" or free.size == N
    if smooth and free.size:
        H = np.empty((free.size, free.size))
        for c, j in enumerate(free):
            e = np.zeros(N)
            e[j] = 1e-6
            gp = solver.residual_T(_on_manifold(ocp, Tst + e), x, T)[0::3]
            gm = solver.residual_T(_on_manifold(ocp, Tst - e), x, T)[0::3]
            H[:, c] = (dtau * (gp - gm) / 2e-6)[free]
        ev = np.linalg.eigvalsh(0.5 * (H + H.T))
        # smallest eigenvalue over the largest magnitude: > 0 only if positive definite
        out["hessian_min_ratio"] = float(ev[0] / np.abs(ev).max())
    out["active_steps"] = int(N - free.size)
    if ocp.bound == "fb" and free.size < N:
        out.update(_bounded_minimum_check(ocp, x, T, Tst))
    return out


def _bounded_minimum_check(ocp: TetherOCP, x, T: float, Tst) -> dict:
    """With a bound active: the Fischer-Burmeister optimum against L-BFGS-B minimising
    :func:`condensed_cost` with the bounds as box constraints (finite-difference gradients),
    started from it.  ``bounded_cost_excess`` > 0 would mean L-BFGS-B found a lower cost."""
    from scipy.optimize import minimize

    J0 = condensed_cost(ocp, Tst, x, T)
    res = minimize(
        lambda Ts: condensed_cost(ocp, Ts, x, T),
        np.clip(Tst, 0.0, ocp.T_max),
        method="L-BFGS-B",
        bounds=[(0.0, ocp.T_max)] * len(Tst),
        options={"ftol": 1e-15, "gtol": 1e-10, "maxiter": 500},
    )
    return {
        "bounded_cost_excess": float((J0 - res.fun) / abs(res.fun)),
        "bounded_tension_diff": float(np.max(np.abs(res.x - Tst))),
    }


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
    backend: str = "numba",
    check_newton: bool = False,
    f_bound: float = 1e6,
    start: str = "grow",
    perturb_U: float = 0.0,
):
    """Closed loop with the real-time C/GMRES controller (receding horizon).

    ``start="grow"``: the horizon grows from zero, ``T(t) = horizon (1 - exp(-alpha t))``
    (Ohtsuka 2004), from the trivial solution at ``T = 0``; ``start="continuation"``: the
    full horizon from ``t = 0`` (``alpha`` unused), started from its optimum found by the
    stabilized continuation in the horizon length at the initial state, then Newton.
    ``perturb_U``: scale the starting input sequence by ``1 + perturb_U`` (a sensitivity
    probe: how much a rounding-sized change of the start moves the closed loop).

    The plant receives ``actuator_gain`` times the commanded tension (1: a perfect actuator);
    ``tension`` records the command.  ``check_newton``: compare the real-time solution with a
    converged Newton solve at ten instants (:func:`newton_checks`).

    Raises :class:`gncrepro.rhc.cgmres.CGMRESDiverged` (naming the time) if ``||F||`` is NaN
    or exceeds ``f_bound``.
    """
    if start not in STARTS:
        raise ValueError(f"start must be one of {STARTS}, got {start!r}")
    x0 = np.asarray(x0, dtype=float)
    guess = ocp.initial_guess(tm.equilibrium_tension(x0[0]))
    if start == "grow":
        s = make_solver(ocp, N, horizon, "receding", alpha, kmax, zeta, backend, f_bound)
        nf0 = s.initialise(x0, 0.0, guess)
        if not nf0 < 1e-8:
            raise CGMRESDiverged(f"initial solve at t = 0 left ||F|| = {nf0:.2e}")
    else:  # the full horizon from t = 0, its optimum found by continuation in the horizon
        s = make_solver(ocp, N, horizon, "receding", 0.0, kmax, zeta, backend, f_bound)
        try:
            open_loop_optimum(s, x0, horizon, guess)
        except RuntimeError as exc:
            raise CGMRESDiverged(f"start by continuation in the horizon, t = 0: {exc}") from exc
    if perturb_U:
        s.U = s.U * (1.0 + perturb_U)
    snaps = [] if check_newton else None
    steps = check_steps(int(round(t_final / dt))) if check_newton else None
    t, X, T, NF = _run_loop(
        s, x0, t_final, dt, actuator_gain, progress, snaps, snapshot_steps=steps
    )
    out = {
        "t": t,
        "x": X,
        "tension": T,
        "norm_F": NF,
        "summary": _summary(t, X, T, ocp.x_target, NF),
    }
    # the cost of the tension the tether carries (the plant saturates commands below zero)
    out["summary"]["closed_loop_cost"] = closed_loop_cost(
        ocp, X, np.maximum(actuator_gain * T, 0.0), dt
    )
    if check_newton:
        out["newton_check"] = newton_checks(s, snaps, dt)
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
    ocp = tether_problem(case, cfg, formulation)
    dt = cfg["dt"]
    tf = cfg["orbits"] * tm.ORBIT
    name = f"{formulation} {'deployment' if xf[0] > x0[0] else 'retrieval'}"
    name += f" {x0[0]:g} -> {xf[0]:g}"
    try:
        run = simulate_cgmres(
            ocp, x0, tf, dt, *_solver_args(cfg), progress=progress, check_newton=True,
            **_solver_options(cfg),
        )  # fmt: skip
    except CGMRESDiverged as exc:
        raise CGMRESDiverged(f"tether case {name!r} diverged: {exc}") from exc
    # the same controller started from the full horizon's optimum (continuation in T)
    alt = simulate_cgmres(
        ocp, x0, tf, dt, *_solver_args(cfg), start="continuation", **_solver_options(cfg)
    )
    # the same controller with the other way of imposing the tension bound
    other = "dummy" if ocp.bound == "fb" else "fb"
    ocp_other = tether_problem(case, cfg, formulation, other)
    alt_bound = simulate_cgmres(ocp_other, x0, tf, dt, *_solver_args(cfg), **_solver_options(cfg))
    # how far rounding-sized differences travel: the same runs with U(0) scaled by 1 + 1e-12
    for o, r in ((ocp, run), (ocp_other, alt_bound)):
        r["summary"]["rounding_probe"] = _rounding_probe(o, x0, tf, cfg, r)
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
        "settings": _settings(cfg),
        "cgmres_continuation_start": _decimate(alt, ev),
        "summary": {
            "cgmres": run["summary"],
            "cgmres_continuation_start": alt["summary"],
            "cgmres_other_bound": {"bound": other, **alt_bound["summary"]},
            **{k: v["summary"] for k, v in base.items()},
        },
        "newton_check": run["newton_check"],
        "newton_check_summary": _newton_summary(run["newton_check"]),
    }


def _rounding_probe(ocp, x0, tf, cfg, run, perturbation=1e-12) -> dict:
    """Change of a run when its starting input sequence is scaled by ``1 + perturbation``."""
    probe = simulate_cgmres(
        ocp, x0, tf, cfg["dt"], *_solver_args(cfg), perturb_U=perturbation, **_solver_options(cfg)
    )
    c0 = run["summary"]["closed_loop_cost"]
    return {
        "perturbation": perturbation,
        "rel_cost_change": (probe["summary"]["closed_loop_cost"] - c0) / c0,
        "max_state_change": float(np.max(np.abs(probe["x"] - run["x"]))),
        "final_state_change": float(np.max(np.abs(probe["x"][-1] - run["x"][-1]))),
    }


def _newton_summary(rows: list[dict]) -> dict:
    """Worst cases of :func:`newton_checks` rows (a missing Hessian counts as not a minimum)."""
    hess = [r.get("hessian_min_ratio") for r in rows]
    return {
        "samples": len(rows),
        "first_sample_orbits": rows[0]["t_orbits"] if rows else None,
        "all_converged": all(r["converged"] for r in rows),
        "max_norm_F": max(r["norm_F"] for r in rows),
        "max_norm_F_newton": max(r["norm_F_newton"] for r in rows),
        "max_bound_ratio": max(r["bound_ratio"] for r in rows),
        "max_rel_dU": max(r["rel_dU"] for r in rows),
        "max_abs_dT0": max(abs(r["dT0"]) for r in rows),
        "min_aux": min(r["min_aux"] for r in rows),
        "min_hessian_ratio": min((-1.0 if h is None else h) for h in hess),
        "active_bound_samples": sum(1 for r in rows if r.get("bounded_cost_excess") is not None),
        "max_bounded_cost_excess": max(
            [r["bounded_cost_excess"] for r in rows if r.get("bounded_cost_excess") is not None],
            default=0.0,
        ),
        "max_bounded_tension_diff": max(
            [r["bounded_tension_diff"] for r in rows if r.get("bounded_tension_diff") is not None],
            default=0.0,
        ),
        "max_adjoint_rel_error": max(r.get("adjoint_rel_error", 0.0) for r in rows),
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
        # growth of the unstable mode over one orbit, exp(2 pi sqrt(sqrt(13) - 2))
        "unstable_growth_per_orbit": float(np.exp(tm.ORBIT * np.sqrt(np.sqrt(13.0) - 2.0))),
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
    ocp = tether_problem(case, cfg)
    dt, tf = cfg["dt"], cfg["orbits"] * tm.ORBIT
    args = _solver_args(cfg)
    opts = _solver_options(cfg)
    try:
        nominal = simulate_cgmres(ocp, x0, tf, dt, *args, progress=progress, **opts)
    except CGMRESDiverged as exc:
        raise CGMRESDiverged(f"tether feedback study, nominal run diverged: {exc}") from exc
    T_nom = nominal["tension"]
    x_pert = x0 + np.array([0.0, perturbation["dtheta"], perturbation["dlength_rate"], 0.0])
    g = perturbation["actuator_gain"]

    def replay(x_init, gain):
        X = np.empty((T_nom.size + 1, 4))
        X[0] = x_init
        for k, T in enumerate(T_nom):
            X[k + 1] = rk4_step(X[k], max(gain * T, 0.0), dt)
        return X

    def cgmres_with_gain(x_init, gain):
        return simulate_cgmres(ocp, x_init, tf, dt, *args, actuator_gain=gain, **opts)["x"]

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


_SENSITIVITY_KEYS = (
    "settling_time_orbits",
    "peak_abs_theta",
    "min_tension",
    "final_length_error",
    "max_norm_F",
    "negative_tension_steps",
)


def sensitivity_study(case: dict, cfg: dict, R_values, horizons, progress=None) -> dict:
    """Settling time, peak |Theta| and minimum tension vs the tension weight and the horizon.

    Each pair ``(R, T_f)`` is a full receding-horizon C/GMRES run of ``case`` (deviation
    formulation, the other settings from ``cfg``).  A run whose solver diverges is recorded
    with its error message instead of numbers.
    """
    rows = []
    for R in R_values:
        for Tf in horizons:
            c = dict(cfg)
            c["weights"] = {**cfg["weights"], "R": float(R)}
            c["horizon"] = float(Tf)
            x0 = np.array([case["start"], 0.0, 0.0, 0.0])
            ocp = tether_problem(case, c)
            dt = c["dt"]
            row = {"R": float(R), "horizon": float(Tf), "diverged": None}
            try:
                run = simulate_cgmres(
                    ocp, x0, c["orbits"] * tm.ORBIT, dt, *_solver_args(c), **_solver_options(c)
                )
                row.update({k: run["summary"][k] for k in _SENSITIVITY_KEYS})
            except CGMRESDiverged as exc:
                row.update({"diverged": str(exc), **dict.fromkeys(_SENSITIVITY_KEYS)})
            rows.append(row)
            if progress is not None:
                progress(f"R = {R:g}, T_f = {Tf:g}: {rows[-1]}")
    return {
        "case": case,
        "R": list(map(float, R_values)),
        "horizon": list(map(float, horizons)),
        "rows": rows,
    }


def _slope(n, err) -> float | None:
    """Least-squares slope of ``log err`` against ``log n`` (the observed order is minus it)."""
    n, err = np.asarray(n, float), np.asarray(err, float)
    if n.size < 2 or np.any(err <= 0):
        return None
    return float(np.polyfit(np.log(n), np.log(err), 1)[0])


def fixed_final_time_study(case: dict, cfg: dict, t_final: float, N_values, progress=None):
    """Real-time vs optimal (issue 5, study 2), fixed final time ``t_final``.

    For each horizon resolution ``N``: the optimal input sequence at ``t = 0`` by the
    stabilized continuation in the horizon length (from ``T = 0``, an initial-value problem)
    polished by Newton; then the closed loop in the fixed-final-time mode (``T(t) = t_f - t``,
    ``kmax`` GMRES iterations per update, the plant integrated by RK4).  Both are compared with
    the open-loop optimum of the same bounded cost solved independently as a two-point BVP
    (``solve_bvp``, :func:`open_loop_optimum_bvp` with ``bound=True``), whose accuracy is
    checked by a second solve at a 100x tighter tolerance.

    Euler prediction over the horizon makes the input applied at ``t`` first-order accurate in
    ``(t_f - t) / N``: expect the terminal-state error to fall as ``1/N`` and, the cost being
    stationary at the optimum, the cost error as ``1/N^2``.
    """
    x0 = np.array([case["start"], 0.0, 0.0, 0.0])
    ocp = tether_problem(case, cfg)
    dt = cfg["dt"]
    bvp = open_loop_optimum_bvp(ocp, x0, t_final, bound=True, tol=1e-8)
    bvp_fine = open_loop_optimum_bvp(ocp, x0, t_final, bound=True, tol=1e-10, n_nodes=800)
    if not (bvp["success"] and bvp_fine["success"]):
        raise RuntimeError(f"solve_bvp failed for the fixed-final-time case: {bvp['message']}")
    opts = _solver_options(cfg)
    rows = []
    for N in sorted(int(n) for n in N_values):
        s = make_solver(
            ocp, int(N), t_final, "fixed_final_time", kmax=cfg["kmax"],
            zeta=cfg["zeta_factor"] / dt, **opts,
        )  # fmt: skip
        try:
            opt = open_loop_optimum(s, x0, t_final, ocp.initial_guess(3 * x0[0]))
        except RuntimeError as exc:
            raise RuntimeError(
                f"fixed-final-time start, N = {N}, t_final = {t_final:g}: {exc}; a shorter "
                "manoeuvre (tether.fixed_final_time.t_final) or a smaller N is better conditioned"
            ) from exc
        U, nf, nf_cont, xs = opt["U"], opt["norm_F"], opt["continuation_norm_F"], opt["x"]
        Ts = U.reshape(int(N), 3)[:, 0]
        discrete = float(
            np.sum(ocp.stage_cost(xs[:-1], Ts) + ocp.dummy_cost(Ts)) * t_final / N
            + ocp.terminal_cost(xs[-1])
        )
        try:
            t, X, T, NF = _run_loop(s, x0, t_final, dt, 1.0, None, None)
        except CGMRESDiverged as exc:
            raise CGMRESDiverged(f"tether fixed-final-time case (N = {N}) diverged: {exc}") from exc
        cost = closed_loop_cost(ocp, X, np.maximum(T, 0.0), dt, dummy=True)
        rows.append(
            {
                "N": int(N),
                "continuation_norm_F": nf_cont,
                "newton_norm_F": nf,
                "discrete_optimum_cost": discrete,
                "discrete_rel_cost_error": (discrete - bvp["cost"]) / bvp["cost"],
                "closed_loop_cost": cost,
                "rel_cost_error": (cost - bvp["cost"]) / bvp["cost"],
                "terminal_state": X[-1],
                "terminal_state_error": float(np.linalg.norm(X[-1] - bvp["x_final"])),
                "max_norm_F": float(np.max(NF)),
                "min_tension": float(np.min(T)),
                "t": t[::5],
                "x": X[::5],
                "tension": T[::5],
            }
        )
        if progress is not None:
            r = rows[-1]
            progress(
                f"N = {N}: closed-loop cost {cost:.6f} (optimum {bvp['cost']:.6f}, rel. "
                f"{r['rel_cost_error']:+.2e}), terminal-state error {r['terminal_state_error']:.2e}"
            )
    Ns = [r["N"] for r in rows]
    return {
        "case": case,
        "settings": _settings(cfg),
        "t_final": float(t_final),
        "t_final_orbits": float(t_final / tm.ORBIT),
        "bvp": {
            "cost": bvp["cost"],
            "physical_cost": bvp["physical_cost"],
            "x_final": bvp["x_final"],
            "min_tension": float(np.min(bvp["That"])),
            "max_tension": float(np.max(bvp["That"])),
            "cost_check_diff": abs(bvp["cost"] - bvp_fine["cost"]),
            "state_check_diff": float(np.linalg.norm(bvp["x_final"] - bvp_fine["x_final"])),
            "t": bvp["t"][::10],
            "x": bvp["x"].T[::10],
            "tension": bvp["That"][::10],
        },
        "rows": rows,
        "cost_error_slope": _slope(Ns, [abs(r["rel_cost_error"]) for r in rows]),
        "state_error_slope": _slope(Ns, [r["terminal_state_error"] for r in rows]),
        "discrete_cost_error_slope": _slope(Ns, [abs(r["discrete_rel_cost_error"]) for r in rows]),
        "finest": rows[-1] if rows else None,
        # the continuous optimum bounds every admissible input's cost from below
        "min_rel_cost_error": min(r["rel_cost_error"] for r in rows) if rows else None,
    }
