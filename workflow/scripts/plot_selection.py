"""One figure of the selection study (which one: params.figure)."""

from gncrepro.figures.selection import FIGURES
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"plot_selection {sm.params.figure}"):
    save_svg(FIGURES[sm.params.figure](read_json(sm.input.table)), sm.output[0])
