"""Kill tests (docs/mutation.md) for the plant side of the closed loop (``closed_loop``:
``InputPlant``'s checks, ``limits`` and ``applied``; ``received_limits``; ``receiver``; the
integrators ``_rk4`` and ``_euler``; ``closed_loop_cost``) against their docstrings: exact
values on binary fractions, RK4 exact for a cubic in the time (Simpson's rule), and the
trapezoidal cost of a hand-made run."""

import functools
import types

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP
from gncrepro.rhc.closed_loop import (
    InputPlant,
    _euler,
    _rk4,
    closed_loop_cost,
    received_limits,
    receiver,
)

INF = np.inf


@functools.cache
def _problem():
    """``x1' = -x1 + u``, ``x2' = t^3``; ``l = (x1^2 + u^2) / 2 + t x2``, ``phi = x1^2 + t``;
    ``u`` in ``[-1, 2]`` (dummy inputs, weight 0.25)."""
    x1, x2, u, t = sp.symbols("x1 x2 u t")
    ocp = OCP.from_sympy([x1, x2], [u], [-x1 + u, t**3], (x1**2 + u**2) / 2 + t * x2,
                         x1**2 + t, t=t, u_bounds=[(-1.0, 2.0)], bound="dummy",
                         dummy_weight=0.25)  # fmt: skip
    ocp.f(np.zeros(2), np.zeros(1))
    ocp.stage_cost(np.zeros(2), np.zeros(1))
    ocp.dummy_cost(np.zeros(1))
    return ocp


@pytest.fixture(scope="module")
def ocp():
    return _problem()


@pytest.mark.parametrize("kw, match", [
    (dict(method="midpoint"), "method must be one of"),
    (dict(gain=True), "gain must be a finite number"),
    (dict(gain="1"), "gain must be a finite number"),
    (dict(gain=np.inf), "gain must be a finite number"),
    (dict(gain=np.nan), "gain must be a finite number"),
    (dict(low="a"), "low must be a number"),
    (dict(high=[[1.0]]), "high must be a number"),
    (dict(low=[0.0, np.nan]), "low must be a number"),
    (dict(low=INF), "low must be a number"),
    (dict(high=-INF), "high must be a number"),
    (dict(low=[0.0, 2.0], high=1.0), "low must be <= high"),
])  # fmt: skip
def test_input_plant_refuses_by_name(kw, match):
    with pytest.raises(ValueError, match="^InputPlant: " + match):
        InputPlant(**kw)


def test_input_plant_accepts_and_lays_out_its_limits():
    InputPlant(gain=2, low=-INF, high=INF, method="euler")
    InputPlant(gain=np.float64(0.5), low=1.0, high=1.0)  # equal limits: one input value
    InputPlant(low=[-1.0, -2.0])
    p = InputPlant(gain=2.0, low=[-1.0, -INF], high=3.0)
    np.testing.assert_array_equal(p.limits(2), [2.0, -1.0, 3.0, -INF, 3.0])
    np.testing.assert_array_equal(InputPlant().limits(3), [1.0, -INF, INF] * 1 + [-INF, INF] * 2)
    with pytest.raises(ValueError, match="^InputPlant: low has 2 values for 3 input"):
        p.limits(3)
    u = np.array([[1.0, -4.0], [-1.0, 0.25], [2.0, 1.0]])
    np.testing.assert_array_equal(p.applied(u), [[2.0, -8.0], [-1.0, 0.5], [3.0, 2.0]])
    np.testing.assert_array_equal(p.applied([1, 2]), [2.0, 3.0])


def test_received_limits_take_the_tighter_of_each_pair():
    p = InputPlant(gain=0.5, low=-2.0, high=[1.0, 4.0, 3.0])
    bounds = [(-1.0, 2.0), (None, 3.5), None]
    np.testing.assert_array_equal(received_limits(p, bounds, False), p.limits(3))
    np.testing.assert_array_equal(received_limits(p, bounds, True),
                                  [0.5, -1.0, 1.0, -2.0, 3.5, -2.0, 3.0])  # fmt: skip
    np.testing.assert_array_equal(received_limits(p, [(-3.0, None), (5.0, None), None],
                                                  False)[1:3], [-2.0, 1.0])  # fmt: skip
    with pytest.raises(ValueError, match="the plant's limits on input 1 and u_bounds"):
        received_limits(p, [None, (5.0, None), None], True)  # 5 > the plant's 4
    np.testing.assert_array_equal(received_limits(p, [None, (4.0, None), None], True)[3:5],
                                  [4.0, 4.0])  # equal: one value  # fmt: skip


def test_receiver_applies_gain_and_limits():
    u = np.array([[3.0, -3.0], [0.5, 0.25]])
    ident = receiver(np.array([1.0, -INF, INF, -INF, INF]))
    out = ident(u)
    np.testing.assert_array_equal(out, u)
    assert out is not u and out.dtype == np.float64
    clipped = receiver(np.array([1.0, -1.0, 2.0, -INF, 0.0]))
    np.testing.assert_array_equal(clipped(u), [[2.0, -3.0], [0.5, 0.0]])
    scaled = receiver(np.array([2.0, -1.0, 2.0, -INF, INF]))
    np.testing.assert_array_equal(scaled(u), [[2.0, -6.0], [1.0, 0.5]])
    np.testing.assert_array_equal(scaled([1, 1]), [2.0, 2.0])


def test_rk4_and_euler_steps(ocp):
    """From ``x = (1, 0)`` at ``t0 = 0.5`` over ``dt = 0.25`` with ``u = 0.5``: RK4 is exact
    for ``x2' = t^3`` (Simpson's rule: ``((t0 + dt)^4 - t0^4) / 4``) and gives the degree-4
    Taylor polynomial of ``x1``'s exponential decay; Euler is ``x + dt f(x, u, t0)``."""
    x, u, t0, dt = np.array([1.0, 0.0]), np.array([0.5]), 0.5, 0.25
    out = _rk4(ocp, x, u, dt, t0)
    z = -dt
    R = 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24
    assert out[0] == pytest.approx(0.5 + (1.0 - 0.5) * R, rel=1e-15)
    assert out[1] == pytest.approx(((t0 + dt) ** 4 - t0**4) / 4, rel=1e-14)
    eu = _euler(ocp, x, u, dt, t0)
    np.testing.assert_allclose(eu, [1.0 + dt * (-1.0 + 0.5), dt * t0**3], rtol=1e-15)
    # the time defaults to 0
    np.testing.assert_allclose(_rk4(ocp, x, u, dt), [0.5 + 0.5 * R, dt**4 / 4], rtol=1e-14)
    np.testing.assert_allclose(_euler(ocp, x, u, dt), [1.0 + dt * (-0.5), 0.0], rtol=1e-15)


def test_closed_loop_cost_of_a_hand_made_run(ocp):
    """Trapezoidal in the state with the applied input held, plus ``phi`` at the end (the time
    in both); the plant given applies its own limits; the dummy inputs' cost on request."""
    t = np.array([0.0, 0.5, 1.0])
    x = np.array([[1.0, 0.0], [0.5, 0.25], [0.25, 0.5]])
    u = np.array([[1.5], [-3.0]])
    run = types.SimpleNamespace(t=t, x=x, u=u, u_applied=None)

    def stage(xk, uk, tk):
        return (xk[0] ** 2 + uk**2) / 2 + tk * xk[1]

    def trapezoid(ua):
        return sum(0.5 * (stage(x[k], ua[k], t[k]) + stage(x[k + 1], ua[k], t[k + 1])) * 0.5
                   for k in range(2))  # fmt: skip

    phi = 0.25**2 + 1.0
    assert closed_loop_cost(ocp, run) == pytest.approx(trapezoid(u[:, 0]) + phi, rel=1e-14)
    plant = InputPlant(low=-1.0)
    assert closed_loop_cost(ocp, run, plant) == pytest.approx(trapezoid([1.5, -1.0]) + phi,
                                                              rel=1e-14)  # fmt: skip
    applied = types.SimpleNamespace(t=t, x=x, u=u, u_applied=np.array([[1.0], [-1.0]]))
    assert closed_loop_cost(ocp, applied) == pytest.approx(trapezoid([1.0, -1.0]) + phi,
                                                           rel=1e-14)  # fmt: skip
    v = [np.sqrt((1.0 + 1.0) * (2.0 - 1.0)), 0.0]  # u = 1 inside [-1, 2], u = -1 on the bound
    dummy = -0.25 * (v[0] + v[1]) * 0.5
    assert closed_loop_cost(ocp, applied, dummy=True) == pytest.approx(
        trapezoid([1.0, -1.0]) + phi + dummy, rel=1e-14
    )
