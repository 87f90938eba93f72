"""Shared fixtures."""

import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: What a copy of the project needs to build (no results, no report, no virtual environment).
PROJECT_FILES = ["Snakefile", "config", "workflow", "report", "src", "profiles"]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


def _copy_project(dst: Path) -> Path:
    for name in PROJECT_FILES:
        src = ROOT / name
        if src.is_dir():
            ignore = shutil.ignore_patterns("__pycache__", "index.html", "*.egg-info")
            shutil.copytree(src, dst / name, ignore=ignore)
        else:
            shutil.copy2(src, dst / name)
    return dst


@pytest.fixture(scope="session")
def copy_project():
    """``copy_project(dst)``: the project's sources copied into ``dst`` (returned), for tests
    that run Snakemake away from the checkout."""
    return _copy_project


@pytest.fixture
def tether_cfg() -> dict:
    """A short tether section (0.3 orbits, N = 10) for fast study-level tests."""
    return {
        "dt": 0.01,
        "orbits": 0.3,
        "N": 10,
        "horizon": 1.0,
        "alpha": 1.0,
        "kmax": 5,
        "zeta_factor": 1.0,
        "store_every": 5,
        "weights": {"S_f": [10.0] * 4, "Q": [1.0] * 4, "R": 1.0, "T_max": 10.0, "r_v": 0.01},
        "baselines": {"lqr_q": [1.0] * 4, "lqr_r": 1.0, "kp": 6.0, "kd": 4.0},
    }


#: Markers whose tests run only when ``-m`` names them (``pytest -m slow``, ``-m cluster``): a
#: bare ``pytest`` stays under 3 minutes on 2 cores.  ``slow``: 10 s or more each (.ci/run runs
#: them); ``cluster``: starts Slurm daemons as root and builds the pipeline twice.
OPT_IN = ("slow", "cluster")


def pytest_configure(config):
    """Under a mutant of a mutation run only (docs/mutation.md): leave the inherited objects to
    the parent (no garbage collection walks them) and collect only the tests it runs.  In its
    clean pass only: note which lines each test runs (``mutation_lines``)."""
    from mutation_collect import narrow_args
    from mutation_lines import start_recording
    from mutation_order import (
        clear_test_caches,
        empty_caches_for_line_record,
        freeze_inherited_objects,
    )

    freeze_inherited_objects()
    narrow_args(config)
    start_recording(config, empty_caches_for_line_record, clear_test_caches)


def pytest_unconfigure(config):
    """In a mutation run's clean pass only: keep which tests ran which lines, then give the
    free heap back before mutmut forks the mutants' runs from this process."""
    from mutation_lines import finish_recording
    from mutation_order import cache_names, release_free_memory

    finish_recording(config, cache_names())
    release_free_memory()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """In a mutation run's clean pass only: credit the lines a test runs to it."""
    from mutation_lines import enter, leave

    enter(item.nodeid)
    yield
    leave()


@pytest.hookimpl(tryfirst=True)
def pytest_pycollect_makeitem(collector, name, obj):
    """Under a mutant of a mutation run only: make no items of the tests it does not run."""
    from mutation_collect import collects

    return None if collects(collector, name) else []


@pytest.hookimpl(tryfirst=True)
def pytest_ignore_collect(collection_path, config):
    """Under a mutant of a mutation run only: skip the files and folders it does not run."""
    from mutation_collect import ignores

    return True if ignores(collection_path) else None


@pytest.hookimpl(hookwrapper=True)
def pytest_fixture_setup(fixturedef, request):
    """In a mutation run's recorded pass only: note what each fixture's set-up calls (in its
    clean pass: the lines it runs)."""
    from mutation_lines import enter, fixture_context, leave
    from mutation_order import begin_fixture_setup, end_fixture_setup

    saved = begin_fixture_setup()
    enter(fixture_context(fixturedef))
    yield
    leave()
    end_fixture_setup(fixturedef, saved)


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_call(item):
    """In a mutation run's recorded (and clean) pass only: credit a test with what its fixtures
    called (and the lines they ran)."""
    from mutation_lines import note_fixtures
    from mutation_order import credit_fixtures

    credit_fixtures(item)
    note_fixtures(item)


def pytest_runtest_logreport(report):
    """Under a mutant of a mutation run only: note the test that killed it (docs/mutation.md)."""
    if report.failed:
        from mutation_order import note_kill

        note_kill(report.nodeid)


def pytest_collection_modifyitems(config, items):
    """Leave out the opt-in tests (:data:`OPT_IN`) unless the ``-m`` expression mentions them."""
    expr = config.getoption("markexpr") or ""
    opt_out = [m for m in OPT_IN if m not in expr]
    keep, drop = [], []
    for item in items:
        (drop if any(item.get_closest_marker(m) for m in opt_out) else keep).append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = keep
    # under a mutant of a mutation run only (docs/mutation.md): fastest first, slow ones capped
    from mutation_order import order_for_mutant

    order_for_mutant(config, items)


def _small_config(cfg: dict) -> None:
    """Shrink every sweep of a config in place: a project that builds in about a minute (the
    workflow tests run Snakemake on it)."""
    cfg["riccati_check"]["weight"]["points_per_decade"] = 1
    cfg["riccati_check"]["zeta"] = [0.0, 0.01]
    cfg["root_locus"]["rho"]["points_per_decade"] = 5
    cfg["root_locus"]["zeta"] = [0.0, 0.01, 0.1]
    cfg["pole_assignment"]["sweep"]["samples"] = 10
    cfg["pole_assignment"]["damping_reach"]["levels"]["points"] = 3
    cfg["tether"]["orbits"] = 0.5
    cfg["tether"]["sensitivity"] = {"R": [1.0], "horizon": [1.0, 2.0]}
    cfg["tether"]["fixed_final_time"].update(t_final=1.0, N=[10, 20, 40])
    cfg["scale"].update(modes=[5, 10], check_modes=5)
    cfg["selection"].update(
        beam={"n_modes": 4, "zeta": 0.01, "disturbance": 0.6913, "performance": 0.4137},
        actuators={"min": 0.1, "max": 0.9, "count": 4},
        sensors={"min": 0.1, "max": 0.9, "count": 4},
        weights=[1e-2, 1e-6],
        bootstrap={"samples": 100, "seed": 1},
    )
    cfg["scale_map"].update(modes=[5, 10], placements={"seeds": [1], "margin": 0.05},
                            zeta=[0.02], kappa=[0.3])  # fmt: skip
    cfg["selection_scope"].update(count=3)
    cfg["tether"]["kmax_sweep"] = [10]
    cfg["rhc_lq"] = {"run": {"N": 20, "horizon": 2.0, "dt": 0.01, "t_final": 1.0, "kmax": 5},
                     "limit": [[10, 1.0], [40, 2.0], [160, 4.0]]}  # fmt: skip


@pytest.fixture(scope="session")
def small_config():
    """``small_config(cfg)``: shrink every sweep of a config in place (:func:`_small_config`)."""
    return _small_config
