"""Tethered-subsatellite studies: real-time C/GMRES feedback vs classical tension laws.

Numerics only (figures in :mod:`gncrepro.papers.tether.figures`); the problem is
:func:`gncrepro.papers.tether.model.tether_ocp`, the solver and the closed loop
:mod:`gncrepro.rhc`.  Time is dimensionless (``tau = Omega t``; one orbit is ``2 pi``);
results are reported in orbits.  ``cfg`` is the config's ``tether`` section.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from gncrepro.papers.tether import model as tm
from gncrepro.papers.tether.baseline_runs import shared_baselines
from gncrepro.papers.tether.baselines import length_rate_law, lqr_tension_law
from gncrepro.papers.tether.tables import TetherCaseTable, TetherTiming
from gncrepro.rhc import verify
from gncrepro.rhc.cgmres import CGMRESDiverged
from gncrepro.rhc.settings import CGMRESSettings
from gncrepro.rhc.simulate import (
    InputPlant,
    closed_loop_cost,
    make_solver,
    simulate,
    simulate_law,
    start_solver,
)

__all__ = [
    "HORIZON_STARTS",
    "tether_problem",
    "solver_settings",
    "TetherRun",
    "run_cgmres",
    "run_law",
    "tether_case",
    "compile_problems",
]

#: Defaults of the optional settings (the config schema fills the same ones).
_DEFAULTS = {"bound": "fb", "backend": "compiled", "f_bound": 1e6, "start": "continuation"}
#: How a receding-horizon run starts: ``"continuation"``, the full horizon from ``t = 0`` at
#: its optimum by the stabilized continuation in the horizon length (the seed's device);
#: ``"grow"``, the horizon grown from zero, ``T_f (1 - exp(-alpha t))``, from the solution at
#: ``T = 0`` (Ohtsuka 2004).
HORIZON_STARTS = ("continuation", "grow")


def _opt(cfg: dict, key: str):
    return cfg.get(key, _DEFAULTS[key])


def tether_problem(case: dict, cfg: dict, formulation: str = "deviation", bound=None):
    """The tether problem for a manoeuvre ``case`` (``start``/``target`` lengths) with the
    config's weights; ``bound`` defaults to the config's."""
    w = cfg["weights"]
    return tm.tether_ocp(
        case["target"], w["S_f"], w["Q"], w["R"], formulation, w["T_max"],
        bound or _opt(cfg, "bound"), w["r_v"],
    )  # fmt: skip


def solver_settings(cfg: dict, start: str | None = None, **changes) -> CGMRESSettings:
    """The config's receding-horizon settings for a ``start`` (``"continuation"``: the full
    horizon from ``t = 0``, ``alpha`` unused)."""
    start = start or _opt(cfg, "start")
    if start not in HORIZON_STARTS:
        raise ValueError(f"start must be one of {HORIZON_STARTS}, got {start!r}")
    kw = dict(
        N=cfg["N"], horizon=cfg["horizon"], alpha=0.0 if start == "continuation" else cfg["alpha"],
        kmax=cfg["kmax"], zeta=cfg["zeta_factor"] / cfg["dt"], f_bound=_opt(cfg, "f_bound"),
    )  # fmt: skip
    return CGMRESSettings(**{**kw, **changes})


def _settings_table(cfg: dict) -> dict:
    """The settings a table was made with (quoted by the report)."""
    keys = ("dt", "N", "horizon", "alpha", "kmax", "zeta_factor")
    return {
        **{k: cfg.get(k) for k in keys},
        **{k: _opt(cfg, k) for k in ("backend", "f_bound", "bound", "start")},
        "zeta": cfg["zeta_factor"] / cfg["dt"],
        # the weights and the baseline laws' gains, for the figures' captions
        "weights": cfg.get("weights"),
        "baselines": cfg.get("baselines"),
    }


def _plant(gain: float = 1.0) -> InputPlant:
    """The tether: ``gain`` times the command, saturated at zero (a tether cannot push)."""
    return InputPlant(gain=gain, low=0.0)


def _summary(t_all, X_all, That, target, nf=None, tol=0.02) -> dict:
    """Run metrics; ``t_all``, ``X_all`` (n + 1) include the final state, ``T`` (n,)."""
    t, X = t_all[:-1], X_all[:-1]  # aligned with the tensions
    err = np.abs(X[:, 0] - target) + np.abs(X[:, 1])
    bad = np.nonzero(err > tol)[0]
    if not bad.size:
        settle = 0.0
    else:
        settle = float(t[bad[-1] + 1]) if bad[-1] + 1 < t.size else None
    neg = np.nonzero(That < 0)[0]
    out = {
        "final_state": X_all[-1],
        "final_length_error": float(abs(X_all[-1, 0] - target)),
        "final_angle": float(X_all[-1, 1]),
        "min_tension": float(np.min(That)),
        "peak_abs_theta": float(np.max(np.abs(X[:, 1]))),
        "mean_theta_first_orbit": float(np.mean(X[t <= tm.ORBIT, 1])),
        "settling_time_orbits": None if settle is None else settle / tm.ORBIT,
        "negative_tension_steps": int(neg.size),
        "last_negative_tension_orbits": float(t[neg[-1]] / tm.ORBIT) if neg.size else None,
    }
    if nf is not None:
        out["max_norm_F"] = float(np.max(nf))
        out["final_norm_F"] = float(nf[-1])
        out["norm_F_at_min_tension"] = float(nf[int(np.argmin(That))])
    return out


def _orbits_message(exc: CGMRESDiverged) -> str:
    t = exc.t
    if t is None or exc.norm_F is None:
        return str(exc)
    return f"||F|| = {exc.norm_F:.3e} at t = {t:.4f} ({t / tm.ORBIT:.3f} orbits)"


@dataclass(frozen=True)
class TetherRun:
    """One closed-loop run of the tether, every step.

    Attributes
    ----------
    t : ndarray, shape (n + 1,)
        Time (dimensionless: one orbit is ``2 pi``).
    x : ndarray, shape (n + 1, 4)
        State ``[Lambda, Theta, Lambda', Theta']``.
    tension : ndarray, shape (n,)
        The commanded tension ``That`` of each step.
    summary : dict
        Settling, tension and cost figures of the run (JSON values).
    norm_F : ndarray, shape (n,) or None
        C/GMRES's residual norm after each update (``None`` for a tension law).
    newton_check : list of dict or None
        Dense-Newton checks at sampled instants (:func:`gncrepro.rhc.verify.newton_checks`).
    timing : dict or None
        Microseconds per update (:func:`update_timing`; never in :meth:`to_dict`: times
        differ from build to build).
    """

    t: np.ndarray
    x: np.ndarray
    tension: np.ndarray
    summary: dict
    norm_F: np.ndarray | None = None
    newton_check: list | None = None
    timing: dict | None = None

    def with_summary(self, **entries) -> TetherRun:
        """The same run with ``entries`` added to its summary."""
        return replace(self, summary={**self.summary, **entries})

    def to_dict(self, every: int = 1) -> dict:
        """The run at the JSON boundary, its trajectories every ``every`` steps (the Newton
        checks are reported apart: see :func:`tether_case`)."""
        out = {"t": self.t[::every], "x": self.x[::every], "tension": self.tension[::every],
               "summary": self.summary}  # fmt: skip
        if self.norm_F is not None:
            out["norm_F"] = self.norm_F[::every]
        return out


def run_cgmres(ocp, x0, cfg: dict, start=None, gain=1.0, checks=False, perturbation=0.0,
               progress=None, timed=False) -> dict:  # fmt: skip
    """One receding-horizon C/GMRES run of ``cfg["orbits"]`` orbits from ``x0``.

    The first guess of every step's tension is the stationkeeping tension at the initial
    length, ``3 Lambda_0``; ``start`` (default the config's) says how the run starts
    (:data:`HORIZON_STARTS`).  The plant receives ``gain`` times the command, saturated at zero.
    ``checks``: Newton and minimum checks at sampled instants (:mod:`gncrepro.rhc.verify`).
    ``perturbation``: the starting unknowns scaled by ``1 + perturbation``.
    ``timed``: each update timed by replaying the run (:func:`update_timing`).

    Returns a :class:`TetherRun` (with its ``newton_check`` when ``checks``, its ``timing``
    when ``timed``).

    Raises
    ------
    CGMRESDiverged
        Naming the time in orbits.
    """
    start = start or _opt(cfg, "start")
    settings = solver_settings(cfg, start)
    dt = cfg["dt"]
    x0 = np.asarray(x0, dtype=float)
    n = int(round(cfg["orbits"] * tm.ORBIT / dt))
    try:
        run = simulate(
            ocp, x0, n * dt, dt, settings, u0=[tm.equilibrium_tension(x0[0])],
            plant=_plant(gain), progress=progress, backend=_opt(cfg, "backend"),
            start="continuation" if start == "continuation" else "newton",
            start_perturbation=perturbation,
            snapshot_steps=verify.check_steps(n) if checks else None,
        )  # fmt: skip
    except CGMRESDiverged as exc:
        raise CGMRESDiverged(_orbits_message(exc), t=exc.t, norm_F=exc.norm_F) from exc
    That = run.u[:, 0]
    summary = {
        **_summary(run.t, run.x, That, ocp.params["x_f0"], run.residual_norm),
        "closed_loop_cost": closed_loop_cost(ocp, run, _plant(gain)),
        "start_norm_F": run.start_residual_norm,
    }
    rows = None
    if checks:
        found = verify.newton_checks(
            make_solver(ocp, settings, _opt(cfg, "backend")), run.snapshots, dt
        )
        rows = [{**r, "t_orbits": r["t"] / tm.ORBIT} for r in found]
    timing = None
    if timed:
        timing = update_timing(ocp, x0, cfg, run, start, settings)
    return TetherRun(run.t, run.x, That, summary, norm_F=run.residual_norm, newton_check=rows,
                     timing=timing)  # fmt: skip


def update_timing(ocp, x0, cfg: dict, run, start: str, settings) -> dict:
    """Microseconds per C/GMRES update of a closed loop ``run`` (a
    :class:`~gncrepro.rhc.closed_loop.ClosedLoopRun` of :func:`run_cgmres`): median, 99th
    percentile and largest over its updates, each replayed and timed alone
    (:func:`gncrepro.rhc.update_timing.time_updates`), and the loop's own mean (update and
    plant step)."""
    from gncrepro.rhc.update_timing import summarise_times, time_updates

    r = time_updates(
        ocp, settings, x0, run.x, run.u, cfg["dt"], backend=_opt(cfg, "backend"),
        u0=[tm.equilibrium_tension(x0[0])],
        start="continuation" if start == "continuation" else "newton",
    )  # fmt: skip
    return {
        **summarise_times(r["seconds"]),
        "loop_mean_us": 1e6 * run.seconds_per_update,
        "updates": r["updates"],
        "passes": r["passes"],
        "max_command_diff": r["max_command_diff"],
        "N": settings.N,
        "kmax": settings.kmax,
        "backend": _opt(cfg, "backend"),
    }


def run_law(law, ocp, x0, target: float, cfg: dict, gain: float = 1.0) -> TetherRun:
    """Closed loop with a tension law ``law(k, x) -> That`` over ``cfg["orbits"]`` orbits."""
    dt = cfg["dt"]
    n = int(round(cfg["orbits"] * tm.ORBIT / dt))
    run = simulate_law(law, ocp, x0, n * dt, dt, plant=_plant(gain))
    That = run.u[:, 0]
    return TetherRun(run.t, run.x, That, _summary(run.t, run.x, That, target))


_SWEEP_KEYS = ("min_tension", "negative_tension_steps", "closed_loop_cost", "max_norm_F",
               "final_length_error")  # fmt: skip


def tether_case(
    case: dict, formulation: str, cfg: dict, progress=None, kmax_sweep=(), timings=None
) -> TetherCaseTable:
    """One manoeuvre (``case``: ``start``, ``target`` lengths): C/GMRES started as the config
    says (with Newton checks), the other start, the other bound treatment, rounding probes, the
    same run with each GMRES iteration count of ``kmax_sweep``, and the baseline tension laws.
    Trajectories are stored every ``cfg["store_every"]`` steps.  ``timings``, a dict: the
    first run's microseconds per update (:func:`update_timing`) are stored in it under
    ``formulation`` (kept out of the table: times differ from build to build)."""
    x0 = np.array([case["start"], 0.0, 0.0, 0.0])
    target = case["target"]
    ocp = tether_problem(case, cfg, formulation)
    kind = "deployment" if target > x0[0] else "retrieval"
    name = f"{formulation} {kind} {x0[0]:g} -> {target:g}"
    try:
        run = run_cgmres(ocp, x0, cfg, checks=True, progress=progress,
                         timed=timings is not None)  # fmt: skip
    except CGMRESDiverged as exc:
        raise CGMRESDiverged(
            f"tether case {name!r} diverged: {exc}", t=exc.t, norm_F=exc.norm_F
        ) from exc
    start = _opt(cfg, "start")
    other_start = HORIZON_STARTS[1 - HORIZON_STARTS.index(start)]
    alt = run_cgmres(ocp, x0, cfg, start=other_start)
    other = "dummy" if ocp.bound == "fb" else "fb"
    ocp_other = tether_problem(case, cfg, formulation, other)
    alt_bound = run_cgmres(ocp_other, x0, cfg)
    run, alt_bound = (  # how far rounding-sized changes travel
        r.with_summary(rounding_probe=_rounding_probe(o, x0, cfg, r))
        for o, r in ((ocp, run), (ocp_other, alt_bound))
    )
    sweep = []
    for k in kmax_sweep:
        sk = run_cgmres(ocp, x0, {**cfg, "kmax": int(k)}).summary
        sweep.append({"kmax": int(k), **{key: sk[key] for key in _SWEEP_KEYS}})
    b = cfg["baselines"]
    laws = {
        "lqr": lqr_tension_law(target, b["lqr_q"], b["lqr_r"]),
        "length_rate": length_rate_law(target, b["kp"], b["kd"]),
    }
    base = shared_baselines(ocp, x0, target, cfg, laws, run_law)
    ev = cfg["store_every"]
    run = run.with_summary(first_update=_first_update_probe(ocp, x0, cfg))
    if timings is not None:
        timings[formulation] = run.timing
    checks = run.newton_check
    summary = verify.summarise_checks(checks)
    summary["first_sample_orbits"] = summary["first_sample_t"] / tm.ORBIT
    return TetherCaseTable(
        case=case,
        formulation=formulation,
        cgmres=run.to_dict(ev),
        baselines={k: v.to_dict(ev) for k, v in base.items()},
        settings=_settings_table(cfg),
        cgmres_other_start=alt.to_dict(ev),
        summary={
            "cgmres": run.summary,
            "cgmres_other_start": {"start": other_start, **alt.summary},
            "cgmres_other_bound": {"bound": other, **alt_bound.summary},
            "kmax_sweep": [
                {"kmax": cfg["kmax"], **{k: run.summary[k] for k in _SWEEP_KEYS}},
                *sweep,
            ],  # fmt: skip
            **{k: v.summary for k, v in base.items()},
        },
        newton_check=checks,
        newton_check_summary=summary,
    )


def _rounding_probe(ocp, x0, cfg, run: TetherRun) -> dict:
    """The same run with the starting unknowns changed by 1e-12 (relative): how far a
    rounding-sized change travels (cost and states)."""
    probe = run_cgmres(ocp, x0, cfg, perturbation=1e-12)
    c0 = run.summary["closed_loop_cost"]
    return {
        "perturbation": 1e-12,
        "rel_cost_change": (probe.summary["closed_loop_cost"] - c0) / c0,
        "max_state_change": float(np.max(np.abs(probe.x - run.x))),
        "final_state_change": float(np.max(np.abs(probe.x[-1] - run.x[-1]))),
    }


def _first_update_probe(ocp, x0, cfg) -> dict:
    """Where the residual after the first update comes from: ``||F||`` at the state the plant
    reaches (RK4 over ``dt``) against ``||F||`` at the state the update predicted to first
    order (``x0 + dt f(x0, u0)``), both with the updated unknowns."""
    from gncrepro.rhc.simulate import _rk4

    settings = solver_settings(cfg)
    s = make_solver(ocp, settings, _opt(cfg, "backend"))
    start = _opt(cfg, "start")
    start_solver(s, x0, [tm.equilibrium_tension(x0[0])],
                 "continuation" if start == "continuation" else "newton")  # fmt: skip
    dt = cfg["dt"]
    u, nf0 = s.update(x0, 0.0, dt)
    x_plant = _rk4(ocp, x0, _plant().applied(u), dt)
    x_euler = x0 + dt * ocp.f(x0, u)
    return {
        "norm_F_start": nf0,
        "norm_F_plant_state": float(np.linalg.norm(s.residual(s.U, x_plant, dt))),
        "norm_F_predicted_state": float(np.linalg.norm(s.residual(s.U, x_euler, dt))),
        "state_prediction_error": float(np.linalg.norm(x_plant - x_euler)),
    }


def compile_problems(bounds=("fb", "dummy")) -> dict:
    """Compile (or load) the tether problems of the given bound treatments
    (:func:`gncrepro.rhc.compiled.precompile`); returns ``{bound: module name}``.  Weights are
    run-time parameters: one module per treatment serves every study."""
    from gncrepro.rhc.compiled import precompile

    return {b: precompile(tm.tether_ocp(1.0, [10.0] * 4, [1.0] * 4, bound=b)) for b in bounds}


def _progress(name):
    return lambda msg: print(f"[{name}] {msg}", flush=True)


def run(models: dict, params: dict) -> dict[str, TetherCaseTable | TetherTiming]:
    """The ``tether_run`` study, one job per manoeuvre (:mod:`gncrepro.papers.contract`):
    :func:`tether_case` for each formulation, one table each, by formulation, and the
    ``timing`` of their first runs (:class:`TetherTiming`)."""
    from gncrepro.machine import machine

    case, cfg = dict(params["case"]), dict(params["cfg"])
    name = f"{case['start']} -> {case['target']}"
    timings: dict = {}
    tables = {
        f: tether_case(case, f, cfg, kmax_sweep=list(params["kmax_sweep"]),
                       progress=_progress(f"{name} {f}"), timings=timings)
        for f in params["formulations"]
    }  # fmt: skip
    return {**tables, "timing": TetherTiming(case=case, machine=machine(), runs=timings)}
