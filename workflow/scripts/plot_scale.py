"""One scale-study figure (which one: params.figure)."""

from pathlib import Path

from gncrepro.figures.scale import FIGURES
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"plot_scale {sm.params.figure}"):
    tables = {Path(f).stem: read_json(f) for f in sm.input.tables}
    timings = {Path(f).stem: read_json(f) for f in sm.input.timings}
    save_svg(FIGURES[sm.params.figure](tables, timings), sm.output[0])
