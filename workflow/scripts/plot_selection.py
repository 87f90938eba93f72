"""The selection study's figures (params.figures), from its table."""

from gncrepro.figures.selection import FIGURES
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_selection"):
    table = read_json(sm.input.table)
    for figure, out in zip(sm.params.figures, sm.output, strict=True):
        save_svg(FIGURES[figure](table), out)
