"""Kill tests (docs/mutation.md) for the examples (``examples.cartpole``, ``pendubot``,
``hexacopter``, ``mobilerobot``): each problem is stated in its docstring's variables, as
real symbols (``spec.user_symbols``: the names a row is printed with, e.g. in
``check_printable``'s message), and the edges of the hexacopter's and the mobile robot's task
checks (strict inequalities of their docstrings, the last 5 s including its first sample, the
position error per sample, the body's z axis from roll and pitch).  Each problem is built once
per module, by a fixture of its own (a test of one example builds that one)."""

import types

import numpy as np
import pytest
import sympy as sp
from _examples_built import example_fixture

from gncrepro.rhc import examples

# the docstrings' variables, states then inputs (then the time, if the problem reads it)
NAMES = {
    "cartpole": "y theta dy dtheta u",
    "pendubot": "theta1 theta2 dtheta1 dtheta2 u",
    "hexacopter": "X Y Z phi theta psi dX dY dZ dphi dtheta dpsi u1 u2 u3 u4 u5 u6 t",
    "mobilerobot": "X Y theta v omega t",
}


hexacopter = example_fixture("hexacopter")
mobilerobot = example_fixture("mobilerobot")


@pytest.fixture(scope="module", params=sorted(NAMES))
def named(request):
    """(name, example) of each example in turn, each built once for the module."""
    return request.param, examples.EXAMPLES[request.param]()


def test_each_problem_is_stated_in_its_real_variables(named):
    name, ex = named
    spec = ex.ocp.spec
    user = [s for _, s in spec.user_symbols]
    assert user == list(sp.symbols(NAMES[name], real=True))  # names and assumptions


def run_of(t, x):
    return types.SimpleNamespace(t=t, x=x)


def _hexacopter_run():
    t = np.arange(0, 10.01, 0.5)  # t[-1] - 5 = 5.0 is a sample
    x = np.zeros((t.size, 12))
    x[:, :3] = np.stack([np.sin(2 * t), 1 - np.cos(2 * t), 5 + 2 * np.sin(t)], axis=1)
    return t, x


def test_hexacopter_check_edges(hexacopter):
    check = hexacopter.check
    t, x = _hexacopter_run()
    assert check(run_of(t, x))["success"] is True
    first = np.flatnonzero(t == 5.0)[0]  # the first sample of the last 5 s counts
    off = x.copy()
    off[first, 0] += 1.0
    assert check(run_of(t, off))["success"] is False
    # 0.2 m off at two samples: the largest error per sample is 0.2 (not the 0.28 of both)
    off = x.copy()
    off[-2, 0] += 0.2
    off[-3, 1] += 0.2
    out = check(run_of(t, off))
    assert out["position_error"] == pytest.approx(0.2, rel=1e-12) and out["success"] is True
    # exactly 0.25 m (z in [4, 8): adding 0.25 is exact): not below 0.25, no success
    off = x.copy()
    off[-2, 2] += 0.25
    out = check(run_of(t, off))
    assert out["position_error"] == 0.25 and out["success"] is False
    # roll and pitch at one sample: the body's z axis is cos(phi) cos(theta) up
    tilt = x.copy()
    tilt[-2, 3:6] = 0.5, 0.4, 0.3
    out = check(run_of(t, tilt))
    assert out["min_body_z_up"] == pytest.approx(np.cos(0.5) * np.cos(0.4), rel=1e-14)
    assert out["success"] is True  # 0.808 > 0.8
    # exactly 0.8: not above it
    phi = np.arccos(0.8)
    for _ in range(64):  # the float nearest arccos(0.8) whose cosine is 0.8 exactly
        if np.cos(phi) == 0.8:
            break
        phi = np.nextafter(phi, 0.0 if np.cos(phi) < 0.8 else 2.0)
    assert np.cos(phi) == 0.8
    tilt = x.copy()
    tilt[-2, 3] = phi
    out = check(run_of(t, tilt))
    assert out["min_body_z_up"] == 0.8 and out["success"] is False


def test_mobilerobot_final_error_of_exactly_5_cm_is_no_success(mobilerobot):
    check = mobilerobot.check
    t = np.linspace(0.0, 10.0, 11)
    x = np.zeros((t.size, 3))
    x[:, 0] = 0.4 * t
    x[:, 1] = 0.8  # well clear of both obstacles (|Y - 0.25| - 0.5 > 0)
    x[-1, 1] = 0.05  # |Y| = 0.05 at the end, not below it
    out = check(run_of(t, x))
    assert out["final_error"] == [0.0, 0.05] and out["min_clearance"] > 0
    assert out["success"] is False
    x[-1, 1] = 0.04
    assert check(run_of(t, x))["success"] is True


def test_quadratic_needs_a_weight_per_error():
    x, y = sp.symbols("x y", real=True)
    assert examples._quadratic([x, y], [2, 4]) == x**2 + 2 * y**2  # sum w e^2 / 2
    with pytest.raises(ValueError):  # zip(..., strict=True): a weight missing
        examples._quadratic([x, y], [2])
