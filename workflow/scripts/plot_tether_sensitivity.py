"""Figure: sensitivity of the deployment to the tension weight and the horizon."""

from gncrepro.figures.style import save_svg
from gncrepro.figures.tether import plot_sensitivity
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_tether_sensitivity"):
    save_svg(plot_sensitivity(read_json(sm.input.table)), sm.output[0])
