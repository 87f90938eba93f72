"""Kill tests (docs/mutation.md) for the dummy inputs' cost with the dummy inputs eliminated
(``OCP.dummy_cost``) against its closed form ``-sum_j r_j sqrt(max(0, -(u_j - low_j)(u_j -
high_j)))``, vectorised over leading axes, for one shared weight (factored out: its bits are
``-r (v_1 + v_2 + ...)``), per-input weights, one input, and the problems that have none."""

import functools

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP

B0, B1 = (-1, 2), (-2, 1)


def _args(nu=3):
    x, u = sp.Symbol("x"), sp.symbols(f"u0:{nu}")
    return [x], list(u), [-x + sum(u)], (x**2 + sum(v**2 for v in u)) / 2, x**2


@functools.cache
def _problems():
    """Three inputs (the last unbounded) with per-input weights and with one shared weight;
    one input; fb bounds; dummy treatment without bounds."""
    own = OCP.from_sympy(*_args(), u_bounds=[B0, B1, None], bound="dummy",
                         dummy_weight=[0.01, 0.03])  # fmt: skip
    shared = OCP.from_sympy(*_args(), u_bounds=[B0, B1, None], bound="dummy", dummy_weight=0.02)
    one = OCP.from_sympy(*_args(1), u_bounds=[B0], bound="dummy", dummy_weight=0.05)
    fb = OCP.from_sympy(*_args(), u_bounds=[B0, B1, None], bound="fb")
    free = OCP.from_sympy(*_args(), bound="dummy")
    for p in (own, shared, one, fb, free):
        p.dummy_cost(np.zeros(p.nu))  # lambdified here
    return own, shared, one, fb, free


@pytest.fixture(scope="module")
def problems():
    return _problems()


def v(u, b):
    return np.sqrt(np.maximum(0.0, -(u - b[0]) * (u - b[1])))


def test_per_input_and_shared_weights_over_leading_axes(problems):
    own, shared, _, _, _ = problems
    rng = np.random.default_rng(0)
    for shape in ((3,), (5, 3), (2, 4, 3)):
        u = rng.uniform(-3, 3, shape)  # in and out of the bounds
        v0, v1 = v(u[..., 0], B0), v(u[..., 1], B1)
        out = own.dummy_cost(u)
        assert out.shape == shape[:-1]
        # the same operations in the same order: equal bits
        np.testing.assert_array_equal(out, -(0.01 * v0 + 0.03 * v1))
        out = shared.dummy_cost(u)
        assert out.shape == shape[:-1]
        np.testing.assert_array_equal(out, -0.02 * (v0 + v1))
    assert (v(rng.uniform(-3, 3, 100), B0) == 0).any()  # the outside is sampled


def test_one_input_shapes_and_integer_inputs(problems):
    """One input: a number gives a number, ``(n,)`` and ``(n, 1)`` give ``(n,)``, ``(a, b, 1)``
    gives ``(a, b)``; integers are read as floats (``(u + 1)(u - 2)`` of ``u = 4e9`` overflows
    int64: outside the bound the cost is 0)."""
    _, _, one, _, _ = problems
    u = np.array([-1.5, -0.5, 0.0, 1.0, 2.5])
    expect = -0.05 * v(u, B0)
    for arg, shape in ((u, (5,)), (u[:, None], (5,)), (u.reshape(1, 5, 1), (1, 5))):
        out = one.dummy_cost(arg)
        assert out.shape == shape
        np.testing.assert_array_equal(out.ravel(), expect)
    out = one.dummy_cost(0.5)
    assert out.shape == () and out == -0.05 * v(0.5, B0)
    np.testing.assert_array_equal(one.dummy_cost(np.array([4_000_000_000, 0])), [0.0, expect[2]])
    np.testing.assert_array_equal(
        problems[0].dummy_cost([4_000_000_000, 0, 7]), -(0.03 * v(0.0, B1))
    )


def test_no_dummy_inputs_cost_nothing(problems):
    """``bound="fb"`` (bounded or not) and the dummy treatment without bounds: zeros of the
    leading shape."""
    _, _, _, fb, free = problems
    for p in (fb, free):
        for shape in ((3,), (5, 3), (2, 4, 3)):
            out = p.dummy_cost(np.ones(shape))
            assert out.shape == shape[:-1]
            np.testing.assert_array_equal(out, 0.0)
