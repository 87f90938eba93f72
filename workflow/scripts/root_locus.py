"""Single-mode LQR root locus for one plant."""

from gncrepro.io import read_json, write_json
from gncrepro.joblog import job_log
from gncrepro.linsys import log_sweep
from gncrepro.models.modal import model_from_dict
from gncrepro.studies.root_locus import single_mode_root_locus

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"root_locus {sm.wildcards.plant}"):
    model = model_from_dict(read_json(sm.input.model))
    r = sm.params.rho
    rhos = log_sweep(r["min"], r["max"], r["points_per_decade"])
    table = single_mode_root_locus(model, sm.params.zeta, rhos)
    write_json(sm.output[0], table)
    print(table["summary"])
