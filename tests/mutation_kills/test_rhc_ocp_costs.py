"""Kill tests (docs/mutation.md) for the problem's cost evaluations (``OCP.stage_cost``,
``terminal_cost``, ``condensed_cost``) on a one-input problem, against a numpy transcription of
its formulas: ``stage_cost`` vectorised over a batch with the single input given as ``(...,)``
or ``(..., 1)`` and a time per point; integer arguments computed as floats (``4e9**2``
overflows int64: a cost computed in integers would wrap); ``condensed_cost`` as the Euler sum it
documents.  One problem for the module (sympy, lambdified in the fixture)."""

import functools

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP

BIG = 4_000_000_000  # BIG**2 = 1.6e19 > 2**63: wraps in int64, exact enough in float64
RT = 1e-13  # the same formulas in another order: rounding of a few terms


@functools.cache
def _problem():
    p, q, v, t = sp.symbols("p q v t")
    ocp = OCP.from_sympy([p, q], [v], [q, v - p], (p**2 + 3 * q**2 + v**2) / 2 + t * p,
                         2 * p**2 + q**2 + t, t=t)  # fmt: skip
    ocp.stage_cost(np.zeros(2), np.zeros(1))  # lambdified here
    ocp.terminal_cost(np.zeros(2))
    return ocp


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def l_ref(x, u, t):
    x, u = np.asarray(x, float), np.asarray(u, float)
    return (x[..., 0] ** 2 + 3 * x[..., 1] ** 2 + u**2) / 2 + t * x[..., 0]


def phi_ref(x, t):
    return 2 * x[0] ** 2 + x[1] ** 2 + t


def test_stage_cost_vectorised_with_one_input(ocp):
    rng = np.random.default_rng(3)
    x, u, t = rng.normal(size=(5, 2)), rng.normal(size=5), rng.normal(size=5)
    ref = l_ref(x, u, t)
    for uu in (u, u[:, None]):  # (5,) and (5, 1): the one input either way (the docstring)
        got = ocp.stage_cost(x, uu, t)
        assert got.shape == (5,) and got.dtype == np.float64
        np.testing.assert_allclose(got, ref, rtol=RT)
    one = ocp.stage_cost(x[0], u[0], t[0])  # a point: x (2,), u a number
    assert one.shape == () and one == pytest.approx(ref[0], rel=RT)
    np.testing.assert_allclose(ocp.stage_cost(x, u, 0.7), l_ref(x, u, 0.7), rtol=RT)


def test_costs_take_integers_as_floats(ocp):
    x, u = np.array([BIG, 1]), np.array([BIG])
    xf, uf = x.astype(float), u.astype(float)
    assert ocp.stage_cost(x, u) == pytest.approx(l_ref(xf, uf[0], 0.0), rel=RT)
    assert ocp.stage_cost(xf, u) == pytest.approx(l_ref(xf, uf[0], 0.0), rel=RT)
    assert ocp.terminal_cost(x, 0.5) == pytest.approx(phi_ref(xf, 0.5), rel=RT)
    assert ocp.terminal_cost([0.5, 0.25]) == 0.5 + 0.0625  # the time 0 by default; exact
    # condensed: the first stage sees x0 and u as given
    useq = np.array([[BIG], [0]])
    ref = ocp.condensed_cost(useq.astype(float), xf, 1.0)
    assert ocp.condensed_cost(useq, xf, 1.0) == pytest.approx(ref, rel=RT)
    assert ocp.condensed_cost(useq.astype(float), x, 1.0) == pytest.approx(ref, rel=RT)


def test_condensed_cost_is_the_documented_euler_sum(ocp):
    """``sum_i dtau l(x_i, u_i, t + i dtau) + phi(x_N, t + T)`` with ``x_{i+1} = x_i + dtau
    f(x_i, u_i)``, ``dtau = T / N``; ``useq`` may be flat (N,) for one input."""
    rng = np.random.default_rng(4)
    useq, x0, T, t0 = rng.normal(size=4), np.array([0.3, -0.2]), 0.8, 0.25
    dtau, x, J = T / 4, x0.copy(), 0.0
    for i, u in enumerate(useq):
        J += dtau * float(l_ref(x, u, t0 + i * dtau))
        x = x + dtau * np.array([x[1], u - x[0]])
    J += phi_ref(x, t0 + T)
    for shaped in (useq, useq[:, None]):
        assert ocp.condensed_cost(shaped, x0, T, t0) == pytest.approx(J, rel=RT)
