"""The scale study's figures (params.figures), from the tables and the timings."""

from pathlib import Path

from gncrepro.figures.scale import FIGURES
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_scale"):
    tables = {Path(f).stem: read_json(f) for f in sm.input.tables}
    timings = {Path(f).stem: read_json(f) for f in sm.input.timings}
    for figure, out in zip(sm.params.figures, sm.output, strict=True):
        save_svg(FIGURES[figure](tables, timings), out)
