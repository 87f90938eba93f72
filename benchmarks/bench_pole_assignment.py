"""Time per pole assignment: gncrepro.lq.poles.lqr_pole_assignment vs control.place.

Run:  OPENBLAS_NUM_THREADS=1 python benchmarks/bench_pole_assignment.py
Writes benchmarks/results/pole_assignment.json (median of repeated runs, same problems, same run).

Problems: random A (n x n, entries N(0, 1/n); "general") or its symmetric part (real spectrum;
"real") and B (n x 2), fixed seed; targets are A's eigenvalues mirrored into the left
half-plane and shifted left by 0.5.  control.place solves plain pole placement (no weight, no
margins); the comparison says what the weight, its nonnegativity and the independent Riccati
check cost on top.  Where the step-wise method refuses the request (it does at n = 50), the
time to refuse is reported.
"""

import json
import sys
from functools import partial
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import control  # noqa: E402
from _machine import machine, median_time  # noqa: E402

from gncrepro.lq.poles import PoleAssignmentError, lqr_pole_assignment  # noqa: E402


def problem(n, kind, seed=7):
    """``general``: A with N(0, 1/n) entries; ``real``: symmetric A (real spectrum)."""
    rng = np.random.default_rng(seed + n)
    A = rng.normal(size=(n, n)) / np.sqrt(n)
    if kind == "real":
        A = 0.5 * (A + A.T)
    B = rng.normal(size=(n, 2))
    ev = np.linalg.eigvals(A)
    if kind == "real":
        ev = ev.real
    return A, B, -np.abs(ev.real) - 0.5 + 1j * ev.imag


def main():
    rows = []
    for kind, n in [(k, n) for k in ("general", "real") for n in (4, 10, 50)]:
        A, B, tg = problem(n, kind)
        try:
            _, K, info = lqr_pole_assignment(A, B, tg)
            status, err = "assigned", info.pole_error
        except PoleAssignmentError as exc:
            status, err = f"refused: {str(exc)[:100]}", None

        def attempt(A=A, B=B, tg=tg):
            try:
                lqr_pole_assignment(A, B, tg)
            except PoleAssignmentError:
                pass

        t = median_time(attempt)  # time to assign, or to refuse
        tp = median_time(partial(control.place, A, B, tg))
        rows.append(
            {
                "n_states": n,
                "n_inputs": 2,
                "lqr_pole_assignment_s": t,
                "control_place_s": tp,
                "status": status,
                "pole_error": err,
            }
        )
        ts = f"{t * 1e3:8.2f} ms"
        print(
            f"{kind:8s} n = {n:3d}  lqr_pole_assignment {ts}  "
            f"control.place {tp * 1e3:8.3f} ms  ({status})"
        )
    out = {"machine": machine(), "results": rows, "repeats": 5}
    path = Path(__file__).resolve().parent / "results" / "pole_assignment.json"
    path.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
