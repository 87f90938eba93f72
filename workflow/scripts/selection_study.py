"""The actuator/sensor selection study on the configured beam."""

from gncrepro.io import write_json
from gncrepro.joblog import job_log
from gncrepro.studies.selection import selection_study

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "selection"):
    table = selection_study(dict(sm.params.cfg))
    write_json(sm.output[0], table)
    print(table["summary"])
