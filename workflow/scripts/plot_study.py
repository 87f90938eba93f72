"""The figures of one Section III/IV study (params.area, params.figures), from its table."""

from importlib import import_module

from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], f"plot {sm.params.area} {', '.join(sm.params.figures)}"):
    draw = import_module(f"gncrepro.figures.{sm.params.area}").FIGURES
    table = read_json(sm.input.table)
    for figure, out in zip(sm.params.figures, sm.output, strict=True):
        save_svg(draw[figure](table), out)
