"""Riccati layer vs single-mode closed forms for one plant."""

from gncrepro.io import read_json, write_json
from gncrepro.joblog import job_log
from gncrepro.linsys import log_sweep
from gncrepro.models.modal import model_from_dict
from gncrepro.studies.riccati_check import riccati_check

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"riccati_check {sm.wildcards.plant}"):
    model = model_from_dict(read_json(sm.input.model))
    w = sm.params.weight
    weights = log_sweep(w["min"], w["max"], w["points_per_decade"])
    table = riccati_check(model, sm.params.zeta, weights, residual_tol=sm.params.residual_tol)
    write_json(sm.output[0], table)
    print(table["summary"])
