"""Figure: single-mode LQR root locus in the s-plane."""

from gncrepro.figures.root_locus import plot_root_locus
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_root_locus"):
    save_svg(plot_root_locus([read_json(f) for f in sm.input.tables]), sm.output[0])
