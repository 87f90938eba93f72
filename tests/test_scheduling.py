"""A local run is scheduled without Snakemake's job-rate limiter (gncrepro.pipeline.scheduling)."""

import inspect
from types import SimpleNamespace

from gncrepro.pipeline.scheduling import drop_local_rate_limiter


def _workflow(local, limiter="limiter", max_jobs=100, timespan=1):
    limit = SimpleNamespace(max_jobs=max_jobs, timespan=timespan)
    return SimpleNamespace(
        local_exec=local,
        scheduler=SimpleNamespace(job_rate_limiter=limiter),
        scheduling_settings=SimpleNamespace(max_jobs_per_timespan=limit),
    )


def test_a_local_run_loses_its_limiter():
    wf = _workflow(local=True)
    assert drop_local_rate_limiter(wf) is True
    assert wf.scheduler.job_rate_limiter is None


def test_a_cluster_run_keeps_its_limiter():
    wf = _workflow(local=False)
    assert drop_local_rate_limiter(wf) is False
    assert wf.scheduler.job_rate_limiter == "limiter"


def test_a_limit_of_the_runs_own_is_kept():
    for wf in (_workflow(local=True, max_jobs=5), _workflow(local=True, timespan=60)):
        assert drop_local_rate_limiter(wf) is False
        assert wf.scheduler.job_rate_limiter == "limiter"


def test_nothing_to_drop_is_left_alone():
    assert drop_local_rate_limiter(SimpleNamespace()) is False  # no scheduler yet
    assert drop_local_rate_limiter(_workflow(local=True, limiter=None)) is False  # a dry run


def test_the_installed_snakemake_has_what_it_changes():
    # the attributes the function reads and sets, in the Snakemake the project runs with: if a
    # release renames them the function leaves the run as it is, and this test says so
    import snakemake.api  # noqa: F401  (first: snakemake.workflow alone is a circular import)
    import snakemake.cli
    from snakemake.scheduling.job_scheduler import JobScheduler
    from snakemake.workflow import Workflow

    init = inspect.getsource(JobScheduler.__init__)
    assert "self.job_rate_limiter = " in init
    assert "self.job_rate_limiter is None" in inspect.getsource(JobScheduler.job_selector)
    assert isinstance(inspect.getattr_static(Workflow, "local_exec"), property)
    assert "self.scheduler = JobScheduler(" in inspect.getsource(Workflow.execute)
    # the default the function recognises (cli.py: --max-jobs-per-timespan default "100/1s")
    from snakemake.settings.types import MaxJobsPerTimespan

    default = MaxJobsPerTimespan.parse_choice("100/1s")
    assert (default.max_jobs, default.timespan) == (100, 1)
    assert '"100/1s"' in inspect.getsource(snakemake.cli.get_argument_parser)


def test_the_module_is_standard_library_only():
    # the Snakefile's onstart imports it on every run (a no-op rebuild's budget is 2 s)
    import subprocess
    import sys

    code = (
        "import sys, gncrepro.pipeline.scheduling; "
        "print(sorted({'numpy', 'snakemake'} & set(sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
