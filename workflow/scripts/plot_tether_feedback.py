"""Figure: why feedback (C/GMRES vs replayed tension)."""

from gncrepro.figures.style import save_svg
from gncrepro.figures.tether import plot_feedback
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_tether_feedback"):
    save_svg(plot_feedback(read_json(sm.input.table)), sm.output[0])
