"""Time per control update of the tether C/GMRES against CasADi + IPOPT (and CasADi's SQP).

Run:  pip install -e ".[bench]" && OPENBLAS_NUM_THREADS=1 python benchmarks/bench_cgmres.py
      [--orbits 3] [--N 10 20 50]
Writes benchmarks/results/cgmres.json.

Every solver controls the same closed loop: the config's deployment (tension-deviation cost,
config weights and receding horizon T(t) = T_f (1 - exp(-alpha t)), dt, RK4 plant), and solves
the same discretised horizon (Euler over N steps, the config's tension bound: for ``"fb"``,
the exact bounds 0 <= That <= T_max, which IPOPT and SQP take as variable bounds; for
``"dummy"``, also the dummy input's ``-r_v v``, ``v = sqrt(That (T_max - That))``).  The plant
saturates every command at zero.  Per update:

* ``numba``: the compiled C/GMRES (k = 5 GMRES iterations), timed inside the compiled loop
  (total loop time / updates, median of 5 whole runs; the RK4 plant step, ~0.1 us, included)
  and per call from Python (median of repeated calls at a mid-run state);
* ``numpy``: the generic reference solver, per call;
* ``ipopt``: CasADi + IPOPT, single shooting over the same N inputs, warm-started from the
  previous update's solution and multipliers, tolerance 1e-8; each solve timed
  (``perf_counter`` around the call; median over the run);
* ``sqp``: CasADi's ``sqpmethod`` with its ``qrqp`` QP solver, warm-started likewise.

The closed-loop cost of each run is computed by the same routine
(:func:`gncrepro.studies.tether.closed_loop_cost`, without the dummy term).
"""

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, median_time  # noqa: E402

from gncrepro.config import load_config  # noqa: E402
from gncrepro.models import tether as tm  # noqa: E402
from gncrepro.rhc.tether_jit import simulate  # noqa: E402
from gncrepro.studies.tether import (  # noqa: E402
    closed_loop_cost,
    make_solver,
    rk4_step,
    tether_problem,
)

ROOT = Path(__file__).resolve().parents[1]


def _solver(ocp, cfg, N, backend):
    return make_solver(
        ocp, N, cfg["horizon"], "receding", cfg["alpha"], cfg["kmax"],
        cfg["zeta_factor"] / cfg["dt"], backend,
    )  # fmt: skip


def bench_cgmres(ocp, cfg, N, x0, t_final, backend):
    dt = cfg["dt"]
    s = _solver(ocp, cfg, N, backend)
    s.initialise(x0, 0.0, ocp.initial_guess(tm.equilibrium_tension(x0[0])))
    U0, Ud0 = s.U.copy(), s.Udot.copy()
    n = int(round(t_final / dt))
    if backend == "numba":
        runs = []
        for _ in range(5):
            s.U[:], s.Udot[:] = U0, Ud0
            t0 = time.perf_counter()
            _, X, T, NF = simulate(s, x0, t_final, dt, chunks=1)
            runs.append((time.perf_counter() - t0) / n)
        in_loop = statistics.median(runs)
    else:
        t0 = time.perf_counter()
        X = np.empty((n + 1, 4))
        X[0] = x0
        T = np.empty(n)
        for k in range(n):
            u, _ = s.update(X[k], k * dt, dt)
            T[k] = u[0]
            X[k + 1] = rk4_step(X[k], max(T[k], 0.0), dt)  # as the compiled loop
        in_loop = (time.perf_counter() - t0) / n
    # per Python call, at the state and solution one orbit into the run
    k_mid = min(int(round(tm.ORBIT / dt)), n - 1)
    s2 = _solver(ocp, cfg, N, backend)
    s2.initialise(x0, 0.0, ocp.initial_guess(tm.equilibrium_tension(x0[0])))
    for k in range(k_mid):  # replay to the mid-run solution
        s2.update(X[k], k * dt, dt)
    Um, Udm, xm, tm_ = s2.U.copy(), s2.Udot.copy(), X[k_mid].copy(), k_mid * dt

    def one():
        s2.U[:] = Um
        s2.Udot[:] = Udm
        s2.update(xm, tm_, dt)

    per_call = median_time(one, repeat=7, min_total=0.05)
    return {
        "per_update_in_loop_s": in_loop,
        "per_update_call_s": per_call,
        "closed_loop_cost": closed_loop_cost(ocp, X, np.maximum(T, 0.0), dt),
        "final_length_error": float(abs(X[-1, 0] - ocp.x_target[0])),
        "min_tension": float(T.min()),
    }


def casadi_solver(ocp, N, method):
    """NLP of the discretised horizon: unknowns the N tensions, parameters ``[x0, T]``."""
    import casadi as ca

    u = ca.SX.sym("u", N)
    p = ca.SX.sym("p", 5)
    x = p[:4]
    T = p[4]
    dtau = T / N
    xf = ocp.x_target
    J = 0
    for i in range(N):
        lam, th, dlam, dth = x[0], x[1], x[2], x[3]
        e = x - xf
        J += dtau * (
            0.5 * ocp.R * (u[i] - ocp.T_ref) ** 2
            + 0.5 * sum(ocp.Q[j] * e[j] ** 2 for j in range(4))
        )
        if ocp.bound == "dummy":  # the dummy input eliminated: its cost -r_v v
            J -= dtau * ocp.r_v * ca.sqrt(u[i] * (ocp.T_max - u[i]))
        f = ca.vertcat(
            dlam,
            dth,
            lam * dth**2 + 2 * lam * dth + 3 * lam * ca.cos(th) ** 2 - u[i],
            -2 * (dlam / lam) * (dth + 1) - 3 * ca.sin(th) * ca.cos(th),
        )
        x = x + dtau * f
    e = x - xf
    phi = 0.5 * sum(ocp.S_f[j] * e[j] ** 2 for j in range(4))
    e0 = p[:4] - xf
    phi0 = 0.5 * sum(ocp.S_f[j] * e0[j] ** 2 for j in range(4))
    # (J + phi - phi(x0)) / dtau: the same minimiser for dtau > 0, and well scaled as the
    # receding horizon grows from zero (C/GMRES's stationarity conditions are scaled alike)
    obj = (J + phi - phi0) / dtau
    nlp = {"x": u, "p": p, "f": obj}
    if method == "ipopt":
        opts = {
            "print_time": False,
            "ipopt.print_level": 0,
            "ipopt.sb": "yes",
            "ipopt.tol": 1e-8,
            "ipopt.warm_start_init_point": "yes",
            "ipopt.warm_start_bound_push": 1e-9,
            "ipopt.warm_start_mult_bound_push": 1e-9,
            "ipopt.mu_init": 1e-6,
        }
        return ca.nlpsol("ipopt", "ipopt", nlp, opts)
    opts = {
        "print_time": False,
        "print_header": False,
        "print_iteration": False,
        "print_status": False,
        "qpsol": "qrqp",
        "qpsol_options": {"print_iter": False, "print_header": False, "error_on_fail": False},
        "error_on_fail": False,
        "tol_pr": 1e-8,
        "tol_du": 1e-8,
    }
    return ca.nlpsol("sqp", "sqpmethod", nlp, opts)


def bench_casadi(ocp, cfg, N, x0, t_final, method):
    dt = cfg["dt"]
    solver = casadi_solver(ocp, N, method)
    n = int(round(t_final / dt))
    X = np.empty((n + 1, 4))
    X[0] = x0
    T = np.empty(n)
    times = []
    fails = 0
    w = np.full(N, tm.equilibrium_tension(x0[0]))
    lam_x = np.zeros(N)
    # exact bounds for "fb"; for the dummy input's sqrt, a hair inside them
    eps = 0.0 if ocp.bound == "fb" else 1e-6 * ocp.T_max
    for k in range(n):
        Th = max(cfg["horizon"] * (1 - np.exp(-cfg["alpha"] * k * dt)), 1e-9)
        t0 = time.perf_counter()
        sol = solver(x0=w, p=np.r_[X[k], Th], lbx=eps, ubx=ocp.T_max - eps, lam_x0=lam_x)
        times.append(time.perf_counter() - t0)
        if not solver.stats()["success"]:
            fails += 1
        w = np.asarray(sol["x"]).ravel()
        lam_x = np.asarray(sol["lam_x"]).ravel()
        T[k] = w[0]
        X[k + 1] = rk4_step(X[k], max(T[k], 0.0), dt)
    return {
        "per_update_median_s": statistics.median(times),
        "per_update_p90_s": float(np.percentile(times, 90)),
        "failed_solves": fails,
        "updates": n,
        "closed_loop_cost": closed_loop_cost(ocp, X, T, dt),
        "final_length_error": float(abs(X[-1, 0] - ocp.x_target[0])),
        "min_tension": float(T.min()),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--orbits", type=float, default=None, help="run length (default: config)")
    ap.add_argument("--N", type=int, nargs="+", default=[10, 20, 50])
    args = ap.parse_args()
    cfg = load_config(ROOT / "config" / "config.yaml")["tether"]
    ocp = tether_problem(cfg["deployment"], cfg)
    x0 = np.array([cfg["deployment"]["start"], 0.0, 0.0, 0.0])
    t_final = (args.orbits or cfg["orbits"]) * tm.ORBIT
    # compile (or load the cache) outside the timings
    warm = _solver(ocp, cfg, 5, "numba")
    warm.initialise(x0, 0.0, ocp.initial_guess(0.6))
    simulate(warm, x0, 0.05, cfg["dt"], chunks=1)
    rows = []
    for N in args.N:
        row = {"N": N, "kmax": cfg["kmax"]}
        for backend in ("numba", "numpy"):
            row[backend] = bench_cgmres(ocp, cfg, N, x0, t_final, backend)
            print(N, backend, row[backend], flush=True)
        for method in ("ipopt", "sqp"):
            try:
                row[method] = bench_casadi(ocp, cfg, N, x0, t_final, method)
            except Exception as exc:  # record, do not hide, a solver that cannot run
                row[method] = {"error": f"{type(exc).__name__}: {exc}"}
            print(N, method, row[method], flush=True)
        nb = row["numba"]
        for method in ("ipopt", "sqp"):
            r = row[method]
            if "error" not in r:
                r["speedup_vs_numba"] = r["per_update_median_s"] / nb["per_update_in_loop_s"]
                r["speedup_vs_numba_call"] = r["per_update_median_s"] / nb["per_update_call_s"]
                r["cost_rel_diff_numba"] = (nb["closed_loop_cost"] - r["closed_loop_cost"]) / r[
                    "closed_loop_cost"
                ]
        rows.append(row)
    # Where the closed-loop cost gap comes from: more GMRES iterations per update (N = 20)
    sweep = []
    ipopt20 = next((r["ipopt"] for r in rows if r["N"] == 20 and "error" not in r["ipopt"]), None)
    for k in (5, 10, 20, 60):
        c = {**cfg, "kmax": k}
        r = {"kmax": k, "numba": bench_cgmres(ocp, c, 20, x0, t_final, "numba")}
        if ipopt20 is not None:
            r["cost_rel_diff_ipopt"] = (
                r["numba"]["closed_loop_cost"] - ipopt20["closed_loop_cost"]
            ) / ipopt20["closed_loop_cost"]
        print("kmax sweep", r, flush=True)
        sweep.append(r)
    import casadi

    out = {
        "machine": machine(),
        "casadi": casadi.__version__,
        "case": {"deployment": cfg["deployment"], "orbits": t_final / tm.ORBIT, "dt": cfg["dt"]},
        "rows": rows,
        "kmax_sweep_N20": sweep,
    }
    dst = ROOT / "benchmarks" / "results" / "cgmres.json"
    dst.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
