"""Kill tests (docs/mutation.md) for the edges of ``verify.on_manifold``: an unbounded input
before a bounded one (each bounded input still gets its dummy unknowns), and inputs outside or
on their bounds (``v = 0``: the product is clipped at zero before the square root, so the
dummy input is 0, not NaN)."""

import functools

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, verify


@functools.cache
def _problem():
    x, u = sp.Symbol("x"), sp.symbols("u0:3")
    ocp = OCP.from_sympy([x], list(u), [-x + sum(u)], (x**2 + sum(v**2 for v in u)) / 2, x**2,
                         u_bounds=[None, (-0.5, 0.8), (-2.0, 1.0)], bound="dummy",
                         dummy_weight=[0.01, 0.03])  # fmt: skip
    return ocp


@pytest.fixture(scope="module")
def problem():
    return _problem()


def test_an_unbounded_input_first_and_inputs_outside_their_bounds(problem):
    """``w = [u0, u1, u2, v1, mu1, v2, mu2]``; ``u1 = 0.8`` is on its upper bound and
    ``u2 = 1.5`` outside: ``v = 0`` (and ``mu = r / 0 = inf``); inside, the closed form."""
    useq = np.array([[3.0, 0.1, -1.0], [0.0, 0.8, 1.5]])
    with np.errstate(divide="ignore"):
        W = verify.on_manifold(problem, useq).reshape(2, problem.nw)
    np.testing.assert_array_equal(W[:, :3], useq)
    v1 = np.sqrt((0.1 + 0.5) * (0.8 - 0.1))
    v2 = np.sqrt((-1.0 + 2.0) * (1.0 + 1.0))
    np.testing.assert_allclose(W[0, 3:], [v1, 0.01 / (2 * v1), v2, 0.03 / (2 * v2)], rtol=1e-15)
    assert W[1, 3] == 0.0 and W[1, 5] == 0.0
    assert W[1, 4] == np.inf and W[1, 6] == np.inf
