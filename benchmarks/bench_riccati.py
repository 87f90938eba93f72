"""Time per LQR solve: gncrepro.lqr vs control.lqr vs bare scipy, same problems, same run.

Run:  OPENBLAS_NUM_THREADS=1 python benchmarks/bench_riccati.py
Writes benchmarks/results/riccati.json and prints a table (median of repeated runs).

Problems: undamped-to-lightly-damped modal plants with n = 2, 20, 100 states (1, 10, 50 modes),
one input, position performance output, rho = 1.  gncrepro.lqr adds two Newton refinement
steps (two Lyapunov solves) and residual/stability checks to the Schur solve, so it is expected
to cost about 2-3x the bare solve; the benchmark says how much exactly.
"""

import json
import sys
from functools import partial
from pathlib import Path

import numpy as np
import scipy.linalg as sla

sys.path.insert(0, str(Path(__file__).resolve().parent))
import control  # noqa: E402
from _machine import machine, median_time  # noqa: E402

from gncrepro.lq import lqr  # noqa: E402
from gncrepro.models import modal_model  # noqa: E402


def problem(n_states: int):
    m = n_states // 2
    omega = np.linspace(1.0, 10.0, m)
    zeta = np.linspace(0.0, 0.02, m)
    model = modal_model(omega, zeta, np.ones(m), c_zq=np.ones(m))
    return model.A, model.Bu, model.Cz.T @ model.Cz, np.eye(1)


def main():
    rows = []
    for n in (2, 20, 100):
        A, B, Q, R = problem(n)
        cands = {
            "gncrepro.lqr": partial(lqr, A, B, Q, R),
            "control.lqr": partial(control.lqr, A, B, Q, R),
            "scipy solve_continuous_are": partial(sla.solve_continuous_are, A, B, Q, R),
        }
        for name, fn in cands.items():
            t = median_time(fn, repeat=7)
            rows.append({"n_states": n, "solver": name, "median_s": t})
            print(f"n = {n:4d}  {name:28s} {t * 1e3:9.3f} ms")
    out = {"machine": machine(), "results": rows, "repeats": 7}
    path = Path(__file__).resolve().parent / "results" / "riccati.json"
    path.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
