"""Figures: pole assignment, structural damping reach and Q's eigenvalues along the path.

Both read the reach table; one job draws both (a plot job costs about 1.3 CPU-s of start-up,
and the pipeline is at its time budget).
"""

from gncrepro.figures.pole_assignment import plot_path, plot_reach
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_pole_reach"):
    table = read_json(sm.input.table)
    save_svg(plot_reach(table), sm.output.reach)
    save_svg(plot_path(table), sm.output.path)
