"""Figure: the fixed-final-time closed loop against the open-loop optimum."""

from gncrepro.figures.style import save_svg
from gncrepro.figures.tether import plot_fixed_final_time
from gncrepro.io import read_json
from gncrepro.joblog import job_log

sm = snakemake  # noqa: F821  (injected by Snakemake)
with job_log(sm.log[0], "plot_tether_fixed_final_time"):
    save_svg(plot_fixed_final_time(read_json(sm.input.table)), sm.output[0])
