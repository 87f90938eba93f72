"""Kill tests (docs/mutation.md) for ``rhc.constraints``: the per-bound weights' documented
ranges (``fb_eps >= 0``, ``dummy_weight > 0``, one number or one per bounded input, never a
boolean or a non-number), the inequalities' smoothing ``0 <= ineq_eps < inf`` (semismooth at
0), the message naming each range, and the extra parameters' names when both weights are given
per bound."""

import numpy as np
import pytest
import sympy as sp
import sympy.tensor.tensor  # noqa: F401  (the first expression check imports it, 1-2 s)

from gncrepro.rhc.constraints import Constraints, checked_constraints

X = sp.Symbol("x")


def _check(fb_eps=1e-8, dummy_weight=0.01, ineq=None, ineq_eps=1e-8, nb=2):
    return checked_constraints(None, ineq, ineq_eps, fb_eps, dummy_weight, nb, {X})


@pytest.mark.parametrize("fb_eps", [0, 0.0, 1e-8, np.float64(0.0), [0.0, 1e-6], (1, 0)])
def test_fb_eps_may_be_zero(fb_eps):
    c = _check(fb_eps=fb_eps)
    expected = None if np.ndim(fb_eps) == 0 else tuple(float(v) for v in fb_eps)
    assert c.bound_eps == expected


@pytest.mark.parametrize("weight", [1e-3, 2, np.float32(0.5), [0.5, 1]])
def test_dummy_weight_above_zero_is_accepted(weight):
    c = _check(dummy_weight=weight)
    assert c.bound_rv == (None if np.ndim(weight) == 0 else (0.5, 1.0))


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(fb_eps=-1e-8), r"^fb_eps must be a number >= 0 \(or one per bounded input\)"),
        (dict(fb_eps=-1), r"^fb_eps must be a number >= 0 "),
        (dict(fb_eps="a"), r"^fb_eps must be a number >= 0 "),
        (dict(fb_eps=True), r"^fb_eps must be a number >= 0 "),
        (dict(fb_eps=[True, 1e-8]), r"^fb_eps must hold numbers >= 0, got \[True"),
        (dict(fb_eps=[1e-8, -1e-8]), r"^fb_eps must hold numbers >= 0"),
        (dict(dummy_weight=0), r"^dummy_weight must be a number > 0 \(or one per bounded"),
        (dict(dummy_weight=0.0), r"^dummy_weight must be a number > 0 "),
        (dict(dummy_weight=-0.5), r"^dummy_weight must be a number > 0 "),
        (dict(dummy_weight=False), r"^dummy_weight must be a number > 0 "),
        (dict(dummy_weight=[0.5, 0.0]), r"^dummy_weight must hold numbers > 0, got"),
        (dict(dummy_weight=[1.0, False]), r"^dummy_weight must hold numbers > 0"),
    ],
)
def test_weights_out_of_range_are_refused_by_name(kw, match):
    with pytest.raises(ValueError, match=match):
        _check(**kw)


@pytest.mark.parametrize("eps", [0, 0.0, 1e-8, [0.0, 2.0]])
def test_ineq_eps_zero_is_the_semismooth_equation(eps):
    c = _check(ineq=[X - 1, -X], ineq_eps=eps)
    assert c.ineq_eps == ((float(eps),) * 2 if np.ndim(eps) == 0 else (0.0, 2.0))


@pytest.mark.parametrize("eps", [np.inf, [0.0, np.inf], -1e-8, True])
def test_ineq_eps_infinite_or_negative_is_refused(eps):
    with pytest.raises(ValueError, match=r"^ineq_eps must be one number >= 0 or one per"):
        _check(ineq=[X - 1, -X], ineq_eps=eps)


def test_param_names_list_both_weights_per_bound_then_the_smoothing():
    c = Constraints(ineq=(X,), ineq_eps=(0.0,), bound_eps=(1e-8, 1e-6), bound_rv=(0.5, 1.0))
    assert c.param_names([0, 2]) == [
        "_fb_eps_u0",
        "_fb_eps_u2",
        "_dummy_weight_u0",
        "_dummy_weight_u2",
        "_fb_eps_g0",
    ]
    assert c.param_values() == [1e-8, 1e-6, 0.5, 1.0, 0.0]
    only_rv = Constraints(bound_rv=(0.5,))
    assert only_rv.param_names([1]) == ["_dummy_weight_u1"]
