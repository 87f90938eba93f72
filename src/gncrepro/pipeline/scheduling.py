"""How Snakemake schedules a local run: without its job-rate limiter.

Snakemake (8 and 9) limits job submissions to ``--max-jobs-per-timespan`` (default 100 per
second) for every executor, the local one included.  To apply the limit its scheduler arms a
one-second ``threading.Timer`` at the end of every scheduling pass, and each timer's firing
starts another pass, which arms another timer; a finished job starts a pass too, so every job
adds one more self-renewing chain of passes.  Late in a cold build some fifty passes a second
run while two jobs hold both cores, each re-evaluating the params of every waiting job and
calling ``stat`` on all their inputs (the code inputs alone are hundreds of files).  The
chains tick once a second each, so the cost grows with the build's wall time: the Snakemake
process's own CPU in a cold build on the 2-core machine (``/proc/<pid>/stat`` read while the
build ran) was 13-14 s in builds of 80-110 s and 35-56 s in builds of 8-12 minutes on a loaded
machine, against 7-8 s and 11-13 s without the limiter: CPU taken from the jobs.

A limit on submissions protects a cluster's queue; on one machine ``--cores`` already bounds
what runs.  :func:`drop_local_rate_limiter` removes the limiter of a local run (the workflow's
``onstart`` handler calls it, after Snakemake made its scheduler and before the first pass):
the scheduler then runs a pass when a job ends, as Snakemake's dry runs always do, and as
Snakemake 7 did for local runs.  A run on a cluster (``profiles/slurm``) keeps its limiter, and
so does a run given a ``--max-jobs-per-timespan`` of its own.
Standard library only (the Snakefile imports this module on every run).
"""

from __future__ import annotations

from typing import Any

__all__ = ["drop_local_rate_limiter"]


def drop_local_rate_limiter(workflow: Any) -> bool:
    """Remove the job-rate limiter of a local run's scheduler; ``True`` when one was removed.

    Parameters
    ----------
    workflow : snakemake.workflow.Workflow
        The Snakefile's ``workflow`` (its ``scheduler`` made, no scheduling pass run yet: the
        ``onstart`` handler).  Left as it is when the run is not local (a cluster executor),
        when it has no scheduler or no limiter (a dry run), or when a Snakemake version lacks
        these attributes (then the run is scheduled as Snakemake does by default), and when
        the run was given a limit of its own (a ``--max-jobs-per-timespan`` other than
        Snakemake's default, 100 per second).
    """
    scheduler = getattr(workflow, "scheduler", None)
    if scheduler is None or getattr(scheduler, "job_rate_limiter", None) is None:
        return False
    try:
        local = bool(workflow.local_exec)
    except Exception:  # an executor plugin that cannot say: keep Snakemake's default
        return False
    if not local or not _is_default(getattr(workflow, "scheduling_settings", None)):
        return False
    scheduler.job_rate_limiter = None
    return True


def _is_default(settings: Any) -> bool:
    """Whether the run's ``max_jobs_per_timespan`` is Snakemake's default, 100 jobs per 1 s."""
    limit = getattr(settings, "max_jobs_per_timespan", None)
    return getattr(limit, "max_jobs", None) == 100 and getattr(limit, "timespan", None) == 1
