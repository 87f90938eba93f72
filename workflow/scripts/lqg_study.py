"""Section IV studies: Bode comparisons (params.study == "bode") or selection."""

from pathlib import Path

from gncrepro.io import read_json, write_json
from gncrepro.joblog import job_log
from gncrepro.models.modal import model_from_dict
from gncrepro.studies.lqg import run_bode, run_selection

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"lqg {sm.params.study}"):
    models = {Path(f).stem: model_from_dict(read_json(f)) for f in sm.input.models}
    cfg = dict(sm.params.cfg)
    if sm.params.study == "bode":
        table = run_bode(models, cfg)
    else:
        table = run_selection(models[cfg["selection_plant"]], cfg)
    write_json(sm.output[0], table)
    print(table["summary"])
