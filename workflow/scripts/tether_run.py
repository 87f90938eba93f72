"""One tether manoeuvre with C/GMRES and the baseline tension laws."""

from gncrepro.io import write_json
from gncrepro.joblog import job_log
from gncrepro.studies.tether import tether_case

sm = snakemake  # noqa: F821  (injected by Snakemake)
name = f"{sm.wildcards.case} {sm.wildcards.formulation}"
with job_log(sm.log[0], f"tether {name}"):
    cfg = dict(sm.params.cfg)
    table = tether_case(
        dict(sm.params.case),
        sm.wildcards.formulation,
        cfg,
        kmax_sweep=list(sm.params.kmax_sweep),
        progress=lambda msg: print(f"[{name}] {msg}", flush=True),
    )
    write_json(sm.output[0], table)
    print(table["summary"])
