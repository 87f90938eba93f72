"""Kill tests (docs/mutation.md) for the plant's input treatment in ``rhc.closed_loop``, against
the docstrings: ``receiver(lim)(u) = clip(lim[0] u, lim[1::2], lim[2::2])`` in double precision
(as the compiled loop computes it) for each combination of gain and limits; the limits of the
second input (``received_limits``, ``InputPlant.applied``); ``InputPlant``'s refusal of
complex and missing values and its ``low <= high`` check made on the limits as the plant
applies them (float64); and ``closed_loop_cost``'s step ``dt = t[1] - t[0]`` of a run that does
not start at ``t = 0``.

Every expected value is a binary fraction (exact in float64), so the comparisons are exact
unless a tolerance is given."""

import types
from fractions import Fraction

import numpy as np
import pytest

from gncrepro.rhc.closed_loop import InputPlant, closed_loop_cost, received_limits, receiver

INF = np.inf


def _reference(lim, u):
    """The documented formula, in float64."""
    u = np.asarray(u, dtype=np.float64)
    return np.clip(float(lim[0]) * u, np.asarray(lim[1::2]), np.asarray(lim[2::2]))


LIMS = [
    [1.0, -INF, INF, -INF, INF],  # nothing to apply: the identity
    [2.0, -INF, INF, -INF, INF],  # a gain only
    [1.0, -1.0, INF, -0.5, INF],  # lower limits only
    [1.0, -INF, 1.0, -INF, 0.5],  # upper limits only
    [2.0, -1.0, INF, -0.5, INF],  # a gain and lower limits
    [2.0, -INF, 1.0, -INF, 0.5],  # a gain and upper limits
    [0.5, -1.0, 1.0, -INF, 0.25],
    [1.0, INF, INF, INF, INF],  # lower limits at +inf: every input received as +inf
]
U = np.array([[-5.0, 3.0], [0.25, -0.75], [5.0, -5.0]])


@pytest.mark.parametrize("lim", LIMS)
def test_receiver_is_the_documented_clip_for_each_kind_of_limit(lim):
    lim = np.array(lim)
    got = receiver(lim)(U)
    np.testing.assert_array_equal(got, _reference(lim, U))
    assert got.dtype == np.float64 and got is not U


@pytest.mark.parametrize("lim", LIMS)
@pytest.mark.parametrize("dtype", [np.float32, np.longdouble, np.int64])
def test_receiver_computes_in_double_precision(lim, dtype):
    """Commands of another dtype are received as their float64 values, gain and clip applied in
    float64 (a float32 product ``2 * 0.1f`` and a long-double result differ from it)."""
    lim = np.array(lim)
    u = (np.array([[0.1, -0.7], [3.3, 0.3]]) * (10 if dtype is np.int64 else 1)).astype(dtype)
    got = receiver(lim)(u)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, _reference(lim, u.astype(np.float64)))


def test_the_second_inputs_limits_are_its_own():
    """Per-input plant limits that differ between the inputs: the bounds of input 1 are
    compared with the plant's limits of input 1 (``lim[3]``, ``lim[4]``), not of input 0."""
    p = InputPlant(low=[-5.0, -1.0], high=[5.0, 10.0])
    np.testing.assert_array_equal(
        received_limits(p, [None, (-3.0, 3.0)], True), [1.0, -5.0, 5.0, -1.0, 3.0]
    )
    np.testing.assert_array_equal(
        received_limits(p, [None, (-0.5, None)], True), [1.0, -5.0, 5.0, -0.5, 10.0]
    )
    # applied: input 1 clipped to its own upper limit 10, input 0 to 5
    np.testing.assert_array_equal(p.applied([[7.0, 7.0], [12.0, 12.0]]), [[5.0, 7.0], [5.0, 10.0]])
    q = InputPlant(gain=2.0, high=[1.0, 4.0])
    np.testing.assert_array_equal(q.applied([1.5, 1.5]), [1.0, 3.0])


@pytest.mark.parametrize("kw", [dict(low=1j), dict(high=[1.0, 2.0 + 1e-3j]), dict(low=[1.0, None])])
def test_complex_or_missing_limits_are_refused_by_name(kw):
    """A complex limit is not a number the plant can apply, and ``None`` inside a list is no
    number (numpy would read it as NaN): refused with the builder's own message."""
    name = next(iter(kw))
    with pytest.raises(ValueError, match=f"^InputPlant: {name} must be a number"):
        InputPlant(**kw)


def test_low_above_high_is_judged_on_the_float64_limits():
    """``low <= high`` is checked on the limits the plant applies (``limits``: float64): a
    rational limit that rounds onto the other one is one input value, not a refusal, and one
    that stays above it is refused."""
    third = InputPlant(low=Fraction(1, 3), high=1 / 3)
    np.testing.assert_array_equal(third.limits(1), [1.0, 1 / 3, 1 / 3])
    tenth = InputPlant(low=[0.1, 0.0], high=[Fraction(1, 10), 1.0])
    np.testing.assert_array_equal(tenth.limits(2), [1.0, 0.1, 0.1, 0.0, 1.0])
    with pytest.raises(ValueError, match="^InputPlant: low must be <= high"):
        InputPlant(low=Fraction(1, 2), high=0.25)


def test_closed_loop_cost_of_a_run_that_starts_late():
    """``l = x^2 + u^2``, ``phi = x + t``; a run on ``t = 1, 1.25, 1.5`` (``dt = 0.25``): the
    trapezoidal sum by hand."""
    ocp = types.SimpleNamespace(
        stage_cost=lambda x, u, t: x[:, 0] ** 2 + u[:, 0] ** 2,
        terminal_cost=lambda x, t: float(x[0]) + t,
        dummy_cost=lambda u: np.zeros(len(u)),
    )
    t = np.array([1.0, 1.25, 1.5])
    x = np.array([[1.0], [0.5], [0.25]])
    u = np.array([[0.5], [-1.0]])
    run = types.SimpleNamespace(t=t, x=x, u=u, u_applied=None)
    by_hand = 0.25 * (0.5 * (1.0 + 0.25 + 0.25 + 0.25) + 0.5 * (0.25 + 1.0 + 0.0625 + 1.0))
    # a sum of a few binary fractions: exact up to one rounding of the last additions
    assert closed_loop_cost(ocp, run) == pytest.approx(by_hand + 0.25 + 1.5, rel=1e-15)
