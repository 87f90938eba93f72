"""Kill tests (docs/mutation.md) for the bounded-minimum check of the real-time solution
(``verify._bounded_minimum_check``) and the condensed cost it minimises
(``OCP.condensed_cost``), against closed forms: a linear problem with a quadratic cost is a
box-constrained linear least-squares problem in the inputs (solved exactly by
``scipy.optimize.lsq_linear``'s bounded-variable method), and a double-well input cost has its
local minima at the roots of a cubic."""

import functools
import warnings

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import lsq_linear

from gncrepro.rhc import OCP
from gncrepro.rhc.verify import _bounded_minimum_check

# x' = -x + u0 + u1 + u2 + u3 + c t,  l = q x^2 / 2 + sum_j r_j u_j^2 / 2 - a u1 + b t u3,
# phi = s (x - d t)^2 / 2; u0 in [-0.5, 0.5], u1 <= 0.3, u2 >= -0.2, u3 free (N = 3 steps:
# 12 inputs, not 4, so that the inputs' count and the steps' are not confused)
Q, R, A, B, C, S, D = 1.0, (1.0, 0.5, 2.0, 1.5), 1.0, 0.7, 0.4, 5.0, 0.3
BOUNDS = [(-0.5, 0.5), (None, 0.3), (-0.2, None), None]
N, T, TIME = 3, 1.2, 0.45
X0 = np.array([4.0])


@functools.cache
def _lq():
    x, t = sp.Symbol("x"), sp.Symbol("t")
    u = sp.symbols("u0:4")
    f = [-x + sum(u) + C * t]
    stage = Q * x**2 / 2 + sum(r * v**2 / 2 for r, v in zip(R, u, strict=True))
    stage += -A * u[1] + B * t * u[3]
    return OCP.from_sympy([x], list(u), f, stage, S * (x - D * t) ** 2 / 2, u_bounds=BOUNDS,
                          bound="fb", t=t)  # fmt: skip


@pytest.fixture(scope="module")
def lq():
    return _lq()


def least_squares_form(x0, T_, t):
    """``J(u) = ||M u - c||^2 / 2 + const`` of the Euler horizon (u stacked step by step):
    each state is affine in the inputs, ``x_i = x0_i + G_i u``."""
    n, dtau = 4 * N, T_ / N
    rows, rhs, const = [], [], 0.0
    xa, G = float(x0[0]), np.zeros(n)  # x_i = xa + G @ u
    for i in range(N):
        ti = t + i * dtau
        w = np.sqrt(dtau)
        rows.append(w * np.sqrt(Q) * G)
        rhs.append(-w * np.sqrt(Q) * xa)
        for j in range(4):
            e = np.zeros(n)
            e[4 * i + j] = w * np.sqrt(R[j])
            # r u^2 / 2 - a u = r (u - a / r)^2 / 2 - a^2 / (2 r); likewise b t u3
            lin = A if j == 1 else (-B * ti if j == 3 else 0.0)
            rows.append(e)
            rhs.append(w * np.sqrt(R[j]) * lin / R[j])
            const -= dtau * lin**2 / (2 * R[j])
        g = np.zeros(n)
        g[4 * i : 4 * i + 4] = dtau
        xa, G = xa + dtau * (-xa + C * ti), G * (1 - dtau) + g
    tN = t + N * dtau
    rows.append(np.sqrt(S) * G)
    rhs.append(-np.sqrt(S) * (xa - D * tN))
    return np.array(rows), np.array(rhs), const


def closed_form_cost(us, x0, T_, t):
    M, c, const = least_squares_form(x0, T_, t)
    return 0.5 * float(np.sum((M @ np.ravel(us) - c) ** 2)) + const


def bounded_optimum(x0, T_, t):
    M, c, const = least_squares_form(x0, T_, t)
    lo = [-np.inf if b is None or b[0] is None else b[0] for b in BOUNDS] * N
    hi = [np.inf if b is None or b[1] is None else b[1] for b in BOUNDS] * N
    res = lsq_linear(M, c, bounds=(lo, hi), method="bvls", tol=1e-14)
    return res.x, 0.5 * float(np.sum((M @ res.x - c) ** 2)) + const


def test_the_condensed_cost_is_the_euler_horizon_cost_at_the_given_time(lq):
    """Random inputs (in and out of the bounds: the cost does not look at them), the time
    entering the dynamics, the stage cost and the terminal cost; ``rel=1e-13``: rounding of a
    dozen terms of order 1.  Integer-valued arrays are read as floats, and the time defaults
    to zero."""
    rng = np.random.default_rng(1)
    for t in (TIME, 0.0):
        for _ in range(3):
            us = rng.uniform(-1, 1, (N, 4))
            expect = closed_form_cost(us, X0, T, t)
            assert lq.condensed_cost(us, X0, T, t) == pytest.approx(expect, rel=1e-13, abs=0)
            assert lq.condensed_cost(us.ravel(), list(X0), T, t) == pytest.approx(
                expect, rel=1e-13, abs=0
            )
    ints = np.array([[1, 0, -1, 2]] * N)
    assert lq.condensed_cost(ints, np.array([4]), 1, 0) == pytest.approx(
        closed_form_cost(ints.astype(float), X0, 1.0, 0.0), rel=1e-13, abs=0
    )
    assert lq.condensed_cost(ints, X0, T) == lq.condensed_cost(ints, X0, T, 0.0)
    # the initial state is not changed in place
    x0 = X0.copy()
    lq.condensed_cost(ints, x0, T, TIME)
    np.testing.assert_array_equal(x0, X0)


def test_at_the_bounded_optimum_lbfgsb_finds_nothing_lower(lq):
    """Started at the exact bounded optimum (three bounds active: u0 at -0.5, u1 at 0.3, u2 at
    -0.2), L-BFGS-B with finite-difference gradients finds no lower cost: the relative excess
    is zero to 1e-10 (the cost's rounding and L-BFGS-B's line search at its ``ftol`` of 1e-15)
    and it moves no input by more than 1e-5 (finite-difference gradients of relative
    accuracy about 1e-8 on a Hessian of order 1).  No warning: every option is one scipy
    knows; the time defaults to 0."""
    u_opt, _ = bounded_optimum(X0, T, TIME)
    U = u_opt.reshape(N, 4)
    assert np.isclose(U[:, 0], -0.5).any() and np.isclose(U[:, 1], 0.3).any()
    assert np.isclose(U[:, 2], -0.2).any()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = _bounded_minimum_check(lq, X0, T, U, TIME)
    assert set(out) == {"bounded_cost_excess", "bounded_input_diff"}
    assert abs(out["bounded_cost_excess"]) < 1e-10
    assert out["bounded_input_diff"] < 1e-5
    # the time defaults to 0 (the optimum at 0 is not the one at TIME: the time is in the cost)
    U0 = bounded_optimum(X0, T, 0.0)[0].reshape(N, 4)
    out = _bounded_minimum_check(lq, X0, T, U0)
    assert abs(out["bounded_cost_excess"]) < 1e-10
    assert out["bounded_input_diff"] < 1e-5
    assert np.abs(U0 - U).max() > 1e-2


@pytest.mark.parametrize("shift", [0.15, -0.15])
def test_from_off_the_optimum_it_reports_the_excess_and_the_move(lq, shift):
    """Started at the optimum moved by ``shift`` (inside or outside the box), L-BFGS-B reaches
    the bounded optimum: the excess is ``(J(start) - J*) / |J*|`` of the start as given
    (``rel=1e-9``: with the check's tolerances L-BFGS-B's cost is within 1e-15 relative of the
    optimum, measured; scipy's default ones leave 5e-11) and the move the largest ``|u* -
    start|`` (``abs=1e-6``: measured within 2e-7; the default tolerances leave 2e-5)."""
    u_opt, J_opt = bounded_optimum(X0, T, TIME)
    start = (u_opt + shift * np.sin(np.arange(u_opt.size) + 1.0)).reshape(N, 4)
    out = _bounded_minimum_check(lq, X0, T, start, TIME)
    J0 = closed_form_cost(start, X0, T, TIME)
    assert out["bounded_cost_excess"] == pytest.approx((J0 - J_opt) / abs(J_opt), rel=1e-9)
    assert out["bounded_input_diff"] == pytest.approx(
        np.max(np.abs(u_opt - start.ravel())), abs=1e-6
    )


def test_the_check_starts_at_the_given_local_minimum():
    """A double well in each input, ``l = sum_j (u_j^2 - 1/4)^2 + e_j u_j`` (``x' = 0``: each
    step's inputs separate): started at a local minimum, L-BFGS-B stays in its well, whether or
    not the other well is lower (a start moved to a bound would fall into the other one), so the
    excess is 0 to 1e-10 and the move below 1e-5 (finite-difference gradients).  The minima
    are the roots of ``4 u^3 - u + e = 0``."""
    x, u = sp.Symbol("x"), sp.symbols("u0:4")
    eps = (-0.05, 0.05, -0.05, 0.05)
    stage = sum((v**2 - sp.Rational(1, 4)) ** 2 + e * v for v, e in zip(u, eps, strict=True))
    ocp = OCP.from_sympy([x], list(u), [0], stage, x**2, bound="fb",
                         u_bounds=[(-1, 1), (-1, 1), (None, 1), (-1, None)])  # fmt: skip
    minima = []
    # u0 and u2 (upper bound 1) in their left-hand well, u1 and u3 (lower bound -1) in the
    # right-hand one: a start moved to the bound would be in the other well
    for j, e in enumerate(eps):
        roots = np.sort(np.roots([4.0, 0.0, -1.0, e]).real)
        minima.append(roots[0] if j % 2 == 0 else roots[-1])
    ustar = np.tile(minima, (2, 1))
    out = _bounded_minimum_check(ocp, np.array([0.3]), 1.0, ustar, 0.0)
    assert abs(out["bounded_cost_excess"]) < 1e-10
    assert out["bounded_input_diff"] < 1e-5
