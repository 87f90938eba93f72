"""Figure: pole assignment (reach)."""

from gncrepro.figures.pole_assignment import plot_reach
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_pole_reach"):
    save_svg(plot_reach(read_json(sm.input.table)), sm.output[0])
