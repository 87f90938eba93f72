"""One figure of a Section III/IV study (which: params.area, params.figure)."""

from importlib import import_module

from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"plot {sm.params.area} {sm.params.figure}"):
    figures = import_module(f"gncrepro.figures.{sm.params.area}").FIGURES
    save_svg(figures[sm.params.figure](read_json(sm.input.table)), sm.output[0])
