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
