"""Shared fixtures."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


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


def pytest_collection_modifyitems(config, items):
    """Opt-in tests: ``cluster`` tests run only when ``-m`` names the marker (``-m cluster``).

    They start Slurm daemons as root and build the pipeline twice; a bare ``pytest`` (or any
    ``-m`` expression that does not mention ``cluster``) leaves them out.
    """
    if "cluster" in (config.getoption("markexpr") or ""):
        return
    keep, drop = [], []
    for item in items:
        (drop if item.get_closest_marker("cluster") else keep).append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = keep
