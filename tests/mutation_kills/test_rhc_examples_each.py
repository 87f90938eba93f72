"""Kill tests (docs/mutation.md) for the example builders (``examples.cartpole``, ``pendubot``,
``hexacopter``, ``mobilerobot``), each example built by its own fixture and checked whole (its
problem, settings, plant, set-up and task check) by the first test that uses it.

The checks are ``test_rhc_examples_problems.py``'s (a numpy transcription of each docstring's
equations); what differs is the attribution.  There one fixture builds all four examples in the
set-up of the first test, so mutmut's recorded run credits that one test (the cart pole's) with
every builder's calls, and a mutant of another builder runs only it: in the run of 2026-12-24
the mobile robot's and the pendubot's builder mutants survived so (a test of the file run
alone kills them).  Here a builder's calls are credited to the test that checks what it built."""

import numpy as np
import pytest
import test_rhc_examples_problems as P  # the checks; its tests are not collected from here

from gncrepro.rhc import examples

# N, horizon, alpha, kmax, condense_bounds of each example's settings (its docstring)
SETTINGS = {"cartpole": (100, 2.0, 0.0, 5, False), "pendubot": (50, 1.0, 0.0, 5, False),
            "hexacopter": (50, 1.0, 1.0, 5, True),
            "mobilerobot": (50, 1.5, 0.0, 10, True)}  # fmt: skip


def _build(name):
    ex = examples.EXAMPLES[name]()
    ex.ocp.stage_cost(np.zeros(ex.ocp.nx), np.zeros(ex.ocp.nu))  # lambdified here
    ex.ocp.hu(np.zeros(ex.ocp.nx), np.zeros(ex.ocp.nw), np.zeros(ex.ocp.nx))
    return ex


@pytest.fixture(scope="module")
def cartpole():
    return _build("cartpole")


@pytest.fixture(scope="module")
def pendubot():
    return _build("pendubot")


@pytest.fixture(scope="module")
def hexacopter():
    return _build("hexacopter")


@pytest.fixture(scope="module")
def mobilerobot():
    return _build("mobilerobot")


def check_settings_and_plant(ex):
    N, T, alpha, kmax, condense = SETTINGS[ex.name]
    s = ex.settings
    assert (s.N, s.horizon, s.alpha, s.kmax, s.condense_bounds) == (N, T, alpha, kmax, condense)
    assert s.zeta == 1000.0 and s.fd_step == 1e-8
    assert ex.plant.method == "euler" and ex.plant.gain == 1.0


def test_cartpole_built_whole(cartpole):
    P.test_cartpole({"cartpole": cartpole})
    check_settings_and_plant(cartpole)
    check_swing_up(cartpole, 1)


def test_pendubot_built_whole(pendubot):
    P.test_pendubot({"pendubot": pendubot})
    check_settings_and_plant(pendubot)
    check_swing_up(pendubot, 0)


def test_hexacopter_built_whole(hexacopter):
    P.test_hexacopter({"hexacopter": hexacopter})
    check_settings_and_plant(hexacopter)
    P.test_hexacopter_check({"hexacopter": hexacopter})


def test_mobilerobot_built_whole(mobilerobot):
    P.test_mobilerobot({"mobilerobot": mobilerobot})
    check_settings_and_plant(mobilerobot)
    P.test_mobilerobot_check({"mobilerobot": mobilerobot})


def check_swing_up(ex, angle):
    """``test_rhc_examples_problems.test_swing_up_checks`` for one example: upright over the
    last second within 0.05 in every state (the angle is state ``angle``, the others 0)."""
    t = np.arange(0, 3.01, 0.5)
    x = np.zeros((t.size, 4))
    x[:, angle] = np.pi
    x[0] = 5.0  # before the last second: not looked at
    assert ex.check(P.run_of(t, x))["success"] is True
    for j in range(4):
        bad = x.copy()
        bad[-1, j] += 0.06
        assert ex.check(P.run_of(t, bad))["success"] is False, j
    bad = x.copy()
    bad[-1, angle] += 0.04
    assert ex.check(P.run_of(t, bad))["success"] is True
