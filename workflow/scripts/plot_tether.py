"""Figure: tether runs against orbits."""

from gncrepro.figures.style import save_svg
from gncrepro.figures.tether import plot_runs
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_tether"):
    save_svg(plot_runs([read_json(f) for f in sm.input.runs]), sm.output[0])
