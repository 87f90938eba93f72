"""Pole-assignment sweep over random systems and targets."""

from gncrepro.io import write_json
from gncrepro.joblog import job_log
from gncrepro.studies.pole_assignment import sweep

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "pole_sweep"):
    p = sm.params.sweep
    table = sweep(p["seed"], p["samples"], p["n_states"], p["n_inputs"])
    write_json(sm.output[0], table)
    for fam in ("shifted", "lqr", "infeasible"):
        print(fam, {k: v for k, v in table[fam].items() if k != "pole_errors"})
