"""Figure: Riccati layer accuracy against the closed form."""

from gncrepro.figures.riccati_check import plot_riccati_accuracy
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_riccati_check"):
    tables = [read_json(f) for f in sm.input.tables]
    save_svg(plot_riccati_accuracy(tables), sm.output[0])
