"""Figure: pole assignment (path)."""

from gncrepro.figures.pole_assignment import plot_path
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_pole_path"):
    save_svg(plot_path(read_json(sm.input.table)), sm.output[0])
