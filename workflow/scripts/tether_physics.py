"""Closed-form checks of the tether model."""

from gncrepro.io import write_json
from gncrepro.joblog import job_log
from gncrepro.studies.tether_physics import physics_checks

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "tether physics"):
    table = physics_checks()
    write_json(sm.output[0], table)
    print(table)
