"""``OCP.step_unknowns`` (a step's unknowns for given inputs) and ``OCP.project`` (the dummy
inputs and multipliers made >= 0), checked against their documented formulas."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc.ocp import OCP

p, u0, u1 = sp.symbols("p u0 u1")


@pytest.fixture(scope="module")
def dummy2():
    """Two inputs, the first unbounded, the second in (-1, 3) with dummy input ``v`` and
    multiplier ``mu`` (w = [u0, u1, v, mu]); ``r_v = 0.5``."""
    cost = (p**2 + u0**2 + u1**2) / 2
    bounds = [None, (-1.0, 3.0)]
    return OCP.from_sympy(
        [p],
        [u0, u1],
        [u0 + u1 - p],
        cost,
        p**2 / 2,
        u_bounds=bounds,
        bound="dummy",
        dummy_weight=0.5,
    )


def _expected(u, lo=-1.0, hi=3.0, rv=0.5):
    # the docstring's v = sqrt(-(u - low)(u - high)) and mu = r_v / (2 v)
    v = np.sqrt(-(u[1] - lo) * (u[1] - hi))
    return [u[0], u[1], v, rv / (2 * v)]


@pytest.mark.parametrize("u", [(0.25, 0.5), (-2.0, 2.75), (1.0, -0.9)])
def test_dummy_unknowns_are_the_documented_v_and_mu(dummy2, u):
    # a bound after an unbounded input: its v, mu in the slots after the inputs
    np.testing.assert_allclose(dummy2.step_unknowns(list(u)), _expected(u), rtol=1e-15, atol=0)


def test_the_dummy_equation_holds_at_the_start_unknowns(dummy2):
    # v solves (u - low)(u - high) + v^2 = 0, and mu the stationarity in v: 2 mu v - r_v = 0
    w = dummy2.step_unknowns([0.0, 2.0])
    assert (2.0 + 1.0) * (2.0 - 3.0) + w[2] ** 2 == pytest.approx(0.0, abs=1e-14)
    assert 2 * w[3] * w[2] - 0.5 == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("edge", [-1.0, 3.0])
def test_an_input_on_its_bound_is_refused_by_name(dummy2, edge):
    # v = 0 there and mu = r_v / 0 undefined: documented refusal ("strictly inside")
    with pytest.raises(ValueError, match=r"^u0\[1\] = .* must lie strictly inside its bounds"):
        dummy2.step_unknowns([0.0, edge])


def test_rational_inputs_give_the_float_unknowns(dummy2):
    # numbers that are not floats (a Fraction) are converted first: the same unknowns
    w = dummy2.step_unknowns([Fraction(1, 4), Fraction(1, 2)])
    assert w.dtype == np.float64
    np.testing.assert_allclose(w, _expected((0.25, 0.5)), rtol=1e-15, atol=0)


def test_project_makes_the_dummy_entries_nonnegative_for_any_integer_dtype(dummy2):
    # |-128| is 128: in int8 it wraps to -128, so the projection must work in float64
    U = np.array([-128, -128, -128, -128, 5, -7, -3, -128], dtype=np.int8)
    out = dummy2.project(U)
    np.testing.assert_array_equal(out, [-128.0, -128.0, 128.0, 128.0, 5.0, -7.0, 3.0, 128.0])
    assert out.dtype == np.float64


def test_longdouble_inputs_give_the_float64_unknowns(dummy2):
    # the inputs are converted to float64 first: a longdouble holding the same values gives the
    # same bits (a longdouble v and mu, rounded afterwards, differ in the last bit for some)
    rng = np.random.default_rng(0)
    for u in rng.uniform(-0.9, 2.9, 20):
        w64 = dummy2.step_unknowns([0.5, u])
        np.testing.assert_array_equal(dummy2.step_unknowns(np.array([0.5, u], np.longdouble)), w64)
