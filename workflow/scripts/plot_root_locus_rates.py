"""Figure: rates at which the root locus reaches its limits."""

from gncrepro.figures.root_locus import plot_root_locus_rates
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_root_locus_rates"):
    save_svg(plot_root_locus_rates([read_json(f) for f in sm.input.tables]), sm.output[0])
