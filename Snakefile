# gncrepro: regenerate and check three JGCD control notes.  Run: snakemake --cores 2
import os
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("8.20")


# The checkout's own library, for the Snakefile and every job; one BLAS thread per job
# (jobs run in parallel instead; two threads were measured slower than one).
SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
os.environ.update(
    PYTHONPATH=os.pathsep.join([SRC, os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
)
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from snakemake.utils import update_config

import hashlib
import json

from gncrepro.pipeline.parsecache import memo, sources_digest
from gncrepro.pipeline.config import (
    ConfigError,
    canonical_config,
    load_yaml_strict,
    typed_overrides,
    validate_config,
)

_SOURCE = "config (config/config.yaml, --configfile files and --config overrides)"
try:
    # Strictly first (a duplicate key is refused, a syntax error names its line), so that
    # Snakemake's own, lenient parse below never sees a file we would not accept.
    for _f in ["config/config.yaml", *workflow.config_settings.configfiles]:
        load_yaml_strict(Path(workflow.basedir) / _f if not Path(_f).is_absolute() else _f)
except ConfigError as err:
    sys.exit(f"gncrepro: {err}\nNothing was run; existing results are untouched.")


configfile: "config/config.yaml"


# Nested --config entries arrive with every scalar a string ('tether={N: 30}' gives "30"):
# type them and merge them again over the files (only --config's: a --configfile's quoted
# "2026" stays a string).
update_config(config, typed_overrides(dict(workflow.config_settings.config or {})))
# The validated config and the scripts' imports are kept between runs, keyed by everything
# they depend on (the config and every package source, schema and script): gncrepro.pipeline.parsecache.
_PARSE_CACHE = Path(workflow.basedir) / ".snakemake" / "gncrepro"
_SOURCES = sources_digest(
    [*Path(SRC).rglob("*.py"), *(Path(workflow.basedir) / "workflow").rglob("*.*")]
)
try:
    _valid = memo(
        _PARSE_CACHE / "config.json",
        hashlib.sha256((json.dumps(config, sort_keys=True) + _SOURCES).encode()).hexdigest(),
        lambda: canonical_config(validate_config(config, source=_SOURCE)),
    )
except ConfigError as err:
    sys.exit(f"gncrepro: {err}\nNothing was run; existing results are untouched.")
config.clear()
config.update(_valid)  # canonical: key order and 1 vs 1.0 do not change any job's params


include: "workflow/rules/common.smk"
include: "workflow/rules/models.smk"
include: "workflow/rules/tether.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/report.smk"


onstart:
    # after the lock is taken and before any job: say what an interrupted run left to redo
    from gncrepro.pipeline.recovery import recovery_message
    from gncrepro.pipeline.scheduling import drop_local_rate_limiter

    if (_msg := recovery_message()) is not None:
        print(_msg, file=sys.stderr)
    # a local run schedules when a job ends, not also at every tick of the job-rate limiter's
    # timers (a tenth to a fifth of a cold build's CPU): gncrepro.pipeline.scheduling
    drop_local_rate_limiter(workflow)


# The run is over: let the process exit at once (gncrepro.pipeline.recovery.stop_rescheduling_timers).
onsuccess:
    from gncrepro.pipeline.recovery import stop_rescheduling_timers

    stop_rescheduling_timers()


onerror:
    from gncrepro.pipeline.recovery import stop_rescheduling_timers

    stop_rescheduling_timers()


rule all:
    default_target: True
    input:
        "report/index.html",
        "report/data.zip",
        "results/checks.json",
        TARGETS,
