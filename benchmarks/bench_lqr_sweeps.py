"""Solves per second of the Riccati layer vs control.lqr (default method), n = 2, 20, 100, 200.

Run:  OPENBLAS_NUM_THREADS=1 python benchmarks/bench_lqr_sweeps.py
Writes benchmarks/results/lqr_sweeps.json: per size, median time per solve and solves per second
for gncrepro.lqr, control.lqr and (n = 2) the vectorised single-mode closed form over a
1000-point rho grid, plus the largest normalised residual of gncrepro's solves; and the
measured wall time of the Section III sweeps (the Section III study jobs' benchmark files, if the
pipeline has run).
"""

import csv
import json
import sys
from functools import partial
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import control  # noqa: E402
from _machine import machine, median_time  # noqa: E402

from gncrepro.lq import lqr, single_mode  # noqa: E402
from gncrepro.models import modal_model  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def problem(n_states):
    m = n_states // 2
    model = modal_model(np.linspace(1.0, 10.0, m), 0.01, np.ones(m), c_zq=np.ones(m))
    return model.A, model.Bu, model.Cz.T @ model.Cz


def main():
    rows = []
    for n in (2, 20, 100, 200):
        A, B, Q = problem(n)
        rep = 7 if n <= 100 else 3
        worst = max(lqr(A, B, Q, rho)[2].residual for rho in (1e-6, 1.0, 1e6))
        t_g = median_time(partial(lqr, A, B, Q, 1.0), rep)
        t_c = median_time(partial(control.lqr, A, B, Q, np.eye(1)), rep)
        row = {
            "n_states": n,
            "gncrepro_lqr_s": t_g,
            "control_lqr_s": t_c,
            "gncrepro_solves_per_s": 1 / t_g,
            "control_solves_per_s": 1 / t_c,
            "max_residual": worst,
        }
        if n == 2:
            rho = np.logspace(-10, 10, 1000)
            t_cf = median_time(partial(single_mode.lqr_gain, 1.0, 0.01, 1.0, 1.0, 0.0, rho), 7)
            row["closed_form_solves_per_s"] = rho.size / t_cf
        rows.append(row)
        print(json.dumps(row))
    sweeps = []
    bdir = ROOT / "results" / "benchmarks" / "study" / "asymptotes"
    for f in sorted(bdir.glob("*.tsv")):
        with open(f) as fh:
            rec = list(csv.DictReader(fh, delimiter="\t"))[-1]
        sweeps.append({"study": f.stem, "seconds": float(rec["s"])})
    out = {
        "machine": machine(),
        "results": rows,
        "section_iii_sweeps": sweeps,
        "section_iii_total_s": sum(s["seconds"] for s in sweeps) if sweeps else None,
    }
    print("Section III sweeps:", out["section_iii_total_s"], "s")
    (ROOT / "benchmarks" / "results" / "lqr_sweeps.json").write_text(
        json.dumps(out, indent=1, sort_keys=True) + "\n"
    )


if __name__ == "__main__":
    main()
