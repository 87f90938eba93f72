"""Kill tests (docs/mutation.md) for the state-feedback loop ``simulate.simulate_law`` and the
loop's helpers ``loop_args._default_u0``, ``python_plant``, ``plant_name``.

The plant ``x0' = u + 3 t^2``, ``x1' = -x1`` has closed-form steps: RK4 integrates the first
exactly (Simpson's rule is exact for a quadratic in t), ``x0 + dt u + (t + dt)^3 - t^3``, and
multiplies the second by RK4's amplification factor ``1 - h + h^2/2 - h^3/6 + h^4/24`` at
``h = dt``; forward Euler gives ``x0 + dt (u + 3 t^2)`` and ``(1 - dt) x1``.  The law depends on
the update ``k`` and the state, so the record is computed here step by step from those forms."""

import time
import types

import numpy as np
import pytest

from gncrepro.rhc.closed_loop import InputPlant
from gncrepro.rhc.loop_args import _default_u0, plant_name, python_plant
from gncrepro.rhc.simulate import simulate_law

DT, T_FINAL, N = 0.1, 1.0, 10
X0 = np.array([0.3, 1.2])
# the same operations as the loop's in another order: rounding of terms of order 1
TOL = dict(rtol=0, atol=1e-13)


def _f(x, u, t=0.0):
    return np.array([u[0] + 3.0 * t**2, -x[1]])


@pytest.fixture(scope="module")
def ocp():
    # what simulate_law reads of a problem (OCP.from_sympy of the same f gives the same
    # numbers, but takes seconds)
    return types.SimpleNamespace(nx=2, nu=1, u_bounds=[None], f=_f)


def law(k, x):
    return 0.25 * k - 1.0 - 0.1 * x[1]


def closed_form(method, received):
    X, U = [X0.copy()], []
    amp = 1 - DT + DT**2 / 2 - DT**3 / 6 + DT**4 / 24
    for k in range(N):
        t, x = k * DT, X[-1]
        u = law(k, x)
        U.append(u)
        w = received(u)
        if method == "rk4":
            X.append(np.array([x[0] + DT * w + (t + DT) ** 3 - t**3, amp * x[1]]))
        else:
            X.append(np.array([x[0] + DT * (w + 3 * t**2), (1 - DT) * x[1]]))
    return np.array(X), np.array(U)


@pytest.mark.parametrize("method", ["rk4", "euler"])
def test_law_on_an_input_plant_matches_the_closed_form(ocp, method):
    plant = InputPlant(gain=2.0, low=-1.5, high=1.0, method=method)

    def received(u):  # clip(gain u, low, high): InputPlant's docstring
        return min(max(2.0 * u, -1.5), 1.0)

    X, U = closed_form(method, received)
    wall = time.perf_counter()
    run = simulate_law(law, ocp, X0, T_FINAL, DT, plant=plant)
    wall = time.perf_counter() - wall
    np.testing.assert_allclose(run.x, X, **TOL)
    np.testing.assert_allclose(run.u[:, 0], U, **TOL)
    np.testing.assert_allclose(run.u_applied[:, 0], [received(u) for u in U], **TOL)
    np.testing.assert_allclose(run.t, DT * np.arange(N + 1), **TOL)
    assert run.t.shape == (N + 1,)
    # a law has no residual: zero at every update and at the start (the docstring)
    assert run.start_residual_norm == 0.0 and not run.residual_norm.any()
    # the loop's own time per update: positive, at most the wall time of the call over N
    assert isinstance(run.seconds_per_update, float)
    assert 0.0 < run.seconds_per_update <= wall / N


def test_seconds_per_update_is_the_loops_time_over_the_updates(ocp):
    """A law that sleeps 2 ms per call: the loop's time per update is at least that, and at
    most the call's wall time over the ``N`` updates (the loop dominates the call)."""

    def slow_law(k, x):
        time.sleep(0.002)
        return 0.0

    wall = time.perf_counter()
    run = simulate_law(slow_law, ocp, X0, T_FINAL, DT)
    wall = time.perf_counter() - wall
    assert 0.002 <= run.seconds_per_update <= wall / N


def test_law_on_a_callable_plant_gets_the_received_input(ocp):
    seen = []

    def plant(x, u, dt):  # forward Euler of the same dynamics, without the time term
        seen.append(u.copy())
        return x + dt * np.array([u[0], -x[1]])

    run = simulate_law(law, ocp, X0, T_FINAL, DT, plant=plant)
    X, U = [X0.copy()], []
    for k in range(N):
        U.append(law(k, X[-1]))
        X.append(X[-1] + DT * np.array([U[-1], -X[-1][1]]))
    np.testing.assert_allclose(run.x, X, **TOL)
    np.testing.assert_allclose(np.concatenate(seen), U, **TOL)  # no bounds: u as the law gave


@pytest.mark.parametrize(("x0", "match"), [([], r"^x0 must have shape \(2,\), got \(0,\)"),
                                           ([0.1], r"^x0 must have shape \(2,\)"),
                                           ([np.nan, 0.0], r"^x0 must be finite")])  # fmt: skip
def test_law_refuses_a_bad_x0_by_name(ocp, x0, match):
    with pytest.raises(ValueError, match=match):
        simulate_law(law, ocp, x0, T_FINAL, DT)


# the docstring: zero, or the point of the bounds nearest zero; the midpoint where zero is not
# strictly inside and both sides are finite (an interior point for the dummy input)
U0_CASES = [
    (None, 0.0),
    ((None, None), 0.0),
    ((-1.0, 1.0), 0.0),
    ((None, 2.0), 0.0),
    ((-3.0, None), 0.0),
    ((1.0, 3.0), 2.0),
    ((-4.0, -2.0), -3.0),
    ((0.0, 2.0), 1.0),
    ((-2.0, 0.0), -1.0),
    ((-2.0, 0.5), 0.0),
    ((1.0, None), 1.0),
    ((None, -2.0), -2.0),
]


def test_default_u0_per_input():
    bounds = [b for b, _ in U0_CASES]
    ocp = types.SimpleNamespace(nu=len(bounds), u_bounds=bounds)  # what _default_u0 reads
    np.testing.assert_array_equal(_default_u0(ocp), [v for _, v in U0_CASES])  # exact numbers
    # each alone too (a bounded input after others is still set)
    for b, v in U0_CASES:
        one = types.SimpleNamespace(nu=2, u_bounds=[None, b])
        np.testing.assert_array_equal(_default_u0(one), [0.0, v])


@pytest.mark.parametrize("b", [(1e308, 1.7e308), (-1.7e308, -1e308)])
def test_default_u0_is_a_finite_point_of_huge_bounds(b):
    # lo + hi overflows to infinity here: the start must still be a number inside the bounds
    u = _default_u0(types.SimpleNamespace(nu=1, u_bounds=[b]))[0]
    assert np.isfinite(u) and b[0] <= u <= b[1]


class _Plant:  # a callable object: no __qualname__ of its own
    def __call__(self, x, u, dt):
        u += 0.5  # updates its arguments in place (python_plant hands it float copies)
        x += dt * u[0]
        return None if u[0] > 10 else x


def test_python_plant_copies_as_floats_and_names_a_callable_object():
    p = _Plant()
    assert plant_name(p) == "_Plant" and plant_name(law) == "law"
    step = python_plant(p, 2, 0.5)
    x, u = [1, 2], [3]  # integers: the plant gets float copies, the caller's lists unchanged
    out = step(0, x, u)
    np.testing.assert_array_equal(out, [2.75, 3.75])  # exact: quarters of small integers
    assert out.dtype == float and x == [1, 2] and u == [3]
    with pytest.raises(ValueError, match=r"^plant _Plant returned None"):
        step(0, x, [11])
