"""Figures: the single-mode LQR root locus in the s-plane, and the rates at which it reaches
its limits (one job: both draw the same tables with the same module)."""

from gncrepro.figures.root_locus import plot_root_locus, plot_root_locus_rates
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_root_locus"):
    tables = [read_json(f) for f in sm.input.tables]
    save_svg(plot_root_locus(tables), sm.output.locus)
    save_svg(plot_root_locus_rates(tables), sm.output.rates)
