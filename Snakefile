# gncrepro: regenerate and check three JGCD control notes.  Run: snakemake --cores 2
import os
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("8.20")


configfile: "config/config.yaml"


# The checkout's own library, for the Snakefile and every job; one BLAS thread per job
# (jobs run in parallel instead; two threads were measured slower than one).
SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
os.environ.update(
    PYTHONPATH=os.pathsep.join([SRC, os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
)
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from gncrepro.config import ConfigError, validate_config

try:
    validate_config(config, source="config (config/config.yaml and --config overrides)")
except ConfigError as err:
    sys.exit(f"gncrepro: {err}\nNothing was run; existing results are untouched.")


include: "workflow/rules/common.smk"
include: "workflow/rules/models.smk"
include: "workflow/rules/lq.smk"
include: "workflow/rules/poles.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/scale.smk"
include: "workflow/rules/selection.smk"
include: "workflow/rules/tether.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        "report/index.html",
        "results/checks.json",
