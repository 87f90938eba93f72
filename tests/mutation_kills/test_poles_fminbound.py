"""fminbound against scipy's bounded Brent method, iterate for iterate: many objectives (smooth,
kinked, flat stretches, barriers, NaN regions), tolerances and evaluation budgets; the result
must be scipy's bit for bit (the module's documented contract)."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from gncrepro.lq.poles.kernels import _sign, fminbound


def _objectives(seed=7, count=400):
    rng = np.random.default_rng(seed)
    for j in range(count):
        c = rng.normal(size=5)
        xatol = float(10 ** rng.uniform(-14, -1)) if j % 11 else 0.0
        centre = float(rng.normal() * 10 ** rng.uniform(-3, 4))
        # widths from far below to far above xatol (the stopping test compares them)
        width = float(10 ** rng.uniform(-9, 1)) if j % 3 else xatol * float(rng.uniform(0.2, 8))
        width = width or 1e-6
        lo, hi = centre - 0.3 * width, centre + 0.7 * width
        c[0], c[1] = centre + 0.2 * width * c[0], centre + 0.2 * width * c[1]
        maxiter = int(rng.choice([2, 3, 5, 8, 20, 500]))
        kind = j % 8
        if kind == 0:  # smooth, several minima
            f = lambda x, c=c, w=width: math.cos(3 * (x - c[0]) / w) + c[2] * (x - c[1]) / w  # noqa: E731
        elif kind == 1:  # a kink
            f = lambda x, c=c: abs(x - c[0]) + 0.1 * c[2] * (x - c[1])  # noqa: E731
        elif kind == 2:  # flat stretch then a slope (ties in f)
            f = lambda x, c=c: max(0.0, x - c[0]) ** 2 - (x < c[1]) * 0.5  # noqa: E731
        elif kind == 3:  # a barrier value, as the conic search returns
            f = lambda x, c=c: 1e300 if x < c[0] else (x - c[1]) ** 2  # noqa: E731
        elif kind == 4:  # a quartic (parabolic steps accepted)
            f = lambda x, c=c: (x - c[0]) ** 4 + c[2] * (x - c[0]) ** 3 + 1e-3 * x  # noqa: E731
        elif kind == 5:  # monotone (the minimum at a bound)
            s = 1.0 if c[2] > 0 else -1.0
            f = lambda x, s=s, c=c: s * (x - c[0]) + 1e-3 * (x - c[0]) ** 3  # noqa: E731
        elif kind == 6:  # a staircase: many equal values
            f = lambda x, c=c, w=width: float(math.floor(4 * abs(x - c[0]) / w))  # noqa: E731
        else:  # constant
            f = lambda x: 1.0  # noqa: E731
        yield f, lo, hi, xatol, maxiter


def test_fminbound_is_scipys_bounded_method_bit_for_bit():
    for f, lo, hi, xatol, maxiter in _objectives():
        res = minimize_scalar(
            f, bounds=(lo, hi), method="bounded", options={"xatol": xatol, "maxiter": maxiter}
        )
        x, fun = fminbound(f, lo, hi, xatol=xatol, maxiter=maxiter)
        assert (x, fun) == (res.x, res.fun), (lo, hi, xatol, maxiter)


def test_fminbound_defaults_are_scipys():
    # xatol 1e-5 and maxiter 500 are minimize_scalar's defaults for method="bounded"
    f = lambda x: (x - 0.123456789) ** 2 + 0.3 * math.sin(40 * x)  # noqa: E731
    res = minimize_scalar(f, bounds=(-1.0, 2.0), method="bounded")
    assert fminbound(f, -1.0, 2.0) == (res.x, res.fun)


def test_fminbound_stops_at_its_default_budget():
    # |x| on [-1e300, 1e300] needs more than 500 steps at xatol 1e-5 (a relative tolerance
    # near the start): the default maxiter, scipy's 500, is the number of evaluations
    calls = []
    fminbound(lambda x: calls.append(x) or abs(x), -1e300, 1e300)
    assert len(calls) == 500


def test_fminbound_refuses_bounds_not_finite_or_reversed():
    for lo, hi in ((0.0, np.inf), (-np.inf, 0.0), (np.nan, 1.0), (0.0, np.nan)):
        with pytest.raises(ValueError, match="finite"):
            fminbound(abs, lo, hi)
    with pytest.raises(ValueError, match="exceeds"):
        fminbound(abs, 1.0, 1.0 - 1e-16)
    assert fminbound(lambda x: x * x, 0.25, 0.25) == (0.25, 0.0625)  # equal bounds: allowed


def test_fminbound_counts_its_evaluations():
    calls = []
    f = lambda x: calls.append(x) or (x - 0.7) ** 2 + math.cos(9 * x)  # noqa: E731
    for maxiter in (1, 2, 4, 7):
        calls.clear()
        fminbound(f, 0.0, 3.0, xatol=1e-14, maxiter=maxiter)
        # the first evaluation plus one per step, stopping once maxiter are made (at least 2)
        assert len(calls) == max(maxiter, 2)


@pytest.mark.parametrize(
    "x, s", [(2.5, 1.0), (0.0, 1.0), (-0.0, 1.0), (-1e-300, -1.0), (np.inf, 1.0), (-np.inf, -1.0)]
)
def test_sign_is_numpy_sign_plus_zero_indicator(x, s):
    assert _sign(x) == s == np.sign(x) + (x == 0)


def test_sign_keeps_nan():
    assert math.isnan(_sign(float("nan")))


@pytest.mark.parametrize(
    "f, lo, hi, xatol, maxiter",
    [
        # xatol = 0 near a minimum at 0: the steps shrink to the subnormal range, where the
        # parabolic step's acceptance tests meet their bounds with equality
        (abs, -1.3270797712192623e-07, 1.3270797712192623e-07, 0.0, 500),
        (lambda x: x * x, -7.397542884259635e-08, 9.721076677288292e-07, 0.0, 500),
        (abs, -0.05310967284078762, 0.028297532881625655, 0.0, 500),
        # a staircase: equal values at the comparison points (which point is kept on a tie)
        (lambda x: math.floor(x * 8) ** 2, -5.95091027647905, 4.604564954226676, 1e-08, 50),
        (lambda x: math.floor(x * 8) ** 2, -4.346666892935285, 15.514370239350637, 1e-08, 10),
    ],
)
def test_fminbound_matches_scipy_on_ties_and_subnormal_steps(f, lo, hi, xatol, maxiter):
    res = minimize_scalar(
        f, bounds=(lo, hi), method="bounded", options={"xatol": xatol, "maxiter": maxiter}
    )
    assert fminbound(f, lo, hi, xatol=xatol, maxiter=maxiter) == (res.x, res.fun)
