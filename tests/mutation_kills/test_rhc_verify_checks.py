"""Kill tests (docs/mutation.md) for the checks of the real-time solution (``verify``:
``check_steps``, ``discrete_lq_inputs``, ``on_manifold``, ``newton_checks`` and its minimum
checks, ``summarise_checks``) against closed forms and independent computations: the documented
sampling, the linear-quadratic horizon as a linear least-squares problem in the inputs, the
auxiliary equations the manifold makes vanish, second differences of the condensed cost.  All
on the numpy reference solver (nothing compiled)."""

import functools
import math

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the bounded check: here, at collection)
import sympy as sp

from gncrepro.papers.tether.rhc_lq import mode_ocp
from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, verify

MODE = dict(omega=1.0, zeta=0.01, b=1.0, q=[1.0, 1.0], r=1.0, s=[10.0, 10.0])


def test_check_steps_samples_the_start_up_then_evenly():
    """Steps 1, 2, 4, ..., 64 below ``n``, then ``uniform`` interior points of
    ``linspace(0, n, uniform + 2)`` rounded down, sorted without repeats."""
    assert verify.check_steps(100) == [1, 2, 4, 8, 9, 16, 18, 27, 32, 36, 45, 54, 63, 64, 72,
                                       81, 90]  # fmt: skip
    assert verify.check_steps(200, uniform=3) == [1, 2, 4, 8, 16, 32, 50, 64, 100, 150]
    assert verify.check_steps(64, 1) == [1, 2, 4, 8, 16, 32]  # 64 is not below 64
    assert verify.check_steps(65, 1) == [1, 2, 4, 8, 16, 32, 64]


def lq_least_squares(A, B, Q, R, S, x0, T, N):
    """The Euler horizon's cost as ``||M u - c||^2 / 2`` (``u`` stacked step by step): the
    states are affine in the inputs; Cholesky factors of the weights."""
    nx, nu = B.shape
    dtau = T / N
    Ad, Bd = np.eye(nx) + dtau * A, dtau * B
    LQ, LR, LS = (np.linalg.cholesky(W) for W in (Q, R, S))
    rows, rhs = [], []
    xa, G = np.array(x0, dtype=float), np.zeros((nx, N * nu))
    for i in range(N):
        rows.append(np.sqrt(dtau) * LQ.T @ G)
        rhs.append(-np.sqrt(dtau) * LQ.T @ xa)
        E = np.zeros((nu, N * nu))
        E[:, i * nu : (i + 1) * nu] = np.sqrt(dtau) * LR.T
        rows.append(E)
        rhs.append(np.zeros(nu))
        Bi = np.zeros((nx, N * nu))
        Bi[:, i * nu : (i + 1) * nu] = Bd
        xa, G = Ad @ xa, Ad @ G + Bi
    rows.append(LS.T @ G)
    rhs.append(-LS.T @ xa)
    return np.vstack(rows), np.concatenate(rhs)


def test_discrete_lq_inputs_minimise_the_euler_horizon_cost():
    """The Riccati recursion's inputs are the least-squares minimiser of the same cost
    (``atol=1e-12``: two exact methods, rounding), and ``u_0 = -K0 x0`` for every ``x0``;
    two inputs, unequal weights (a transposed gain or a dropped weight shows), and a scalar
    problem given as numbers."""
    rng = np.random.default_rng(2)
    A = np.array([[0.0, 1.0, 0.0], [-2.0, -0.3, 1.0], [0.5, 0.0, -1.0]])
    B = np.array([[0.0, 1.0], [1.0, 0.0], [0.5, 2.0]])
    Q, R = np.diag([1.0, 2.0, 0.5]), np.array([[1.0, 0.2], [0.2, 3.0]])
    S = np.diag([10.0, 4.0, 1.0])
    for T, N in ((1.0, 5), (2.5, 7)):
        x0 = rng.normal(size=3)
        u, K0 = verify.discrete_lq_inputs(A, B, Q, R, S, x0, T, N)
        assert u.shape == (N, 2) and K0.shape == (2, 3)
        M, c = lq_least_squares(A, B, Q, R, S, x0, T, N)
        ls = np.linalg.lstsq(M, c, rcond=None)[0]
        np.testing.assert_allclose(u.ravel(), ls, rtol=0, atol=1e-12)
        np.testing.assert_allclose(u[0], -K0 @ x0, rtol=0, atol=1e-12)
    u, K0 = verify.discrete_lq_inputs(-1.0, 2.0, 3, 0.5, 4, [1.5], 1.0, 3)
    M, c = lq_least_squares(*(np.array([[v]]) for v in (-1.0, 2.0, 3.0, 0.5, 4.0)), [1.5], 1.0, 3)
    np.testing.assert_allclose(u.ravel(), np.linalg.lstsq(M, c, rcond=None)[0], atol=1e-12)
    assert K0.shape == (1, 1) and u[0, 0] == pytest.approx(-1.5 * K0[0, 0], rel=1e-14)


ST4 = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0)


@functools.cache
def _dummy():
    x, u = sp.Symbol("x"), sp.symbols("u0:2")
    ocp = OCP.from_sympy([x], list(u), [-x + u[0] + u[1]], (x**2 + u[0] ** 2 + u[1] ** 2) / 2,
                          x**2, u_bounds=[(-0.5, 0.8), (-2.0, 1.0)], bound="dummy",
                          dummy_weight=[0.01, 0.03])  # fmt: skip
    ocp.condensed_cost(np.zeros(2), [0.0], 1.0)  # lambdified in the setup
    return ocp


@pytest.fixture(scope="module")
def dummy():
    return _dummy()


def _fb_args():
    x, u = sp.Symbol("x"), sp.symbols("u0:2")
    return [x], list(u), [-x + u[0] + u[1]], (x**2 + u[0] ** 2 + u[1] ** 2) / 2, x**2


@functools.cache
def _fb_and_free():
    fb = OCP.from_sympy(*_fb_args(), u_bounds=[(-0.5, 0.8), None], bound="fb")
    free = OCP.from_sympy(*_fb_args())
    return fb, free


@pytest.fixture(scope="module")
def fb_and_free():
    return _fb_and_free()


@functools.cache
def _fb_active():
    """Two inputs, ``u0`` in [-0.3, 0.3], ``u1 <= 0.2``, pushed negative from ``x = 3``: the
    optimum by the dense Newton (a start off it, then the solve, in the setup)."""
    x, u = sp.Symbol("x"), sp.symbols("u0:2")
    fb = OCP.from_sympy([x], list(u), [-x + u[0] + u[1]], (x**2 + u[0] ** 2 + u[1] ** 2) / 2,
                        5 * x**2, u_bounds=[(-0.3, 0.3), (None, 0.2)], bound="fb")  # fmt: skip
    s = CGMRES(fb, ST4)
    W0 = np.tile(fb.step_unknowns(np.array([0.0, 0.0])), 4)
    return s, s.newton_dense(np.array([3.0]), 1.0, W0)


@pytest.fixture(scope="module")
def fb_active():
    return _fb_active()


@functools.cache
def _dummy_inside():
    dummy = _dummy()
    s = CGMRES(dummy, ST4)
    W0 = np.tile(dummy.step_unknowns(np.array([0.0, 0.0])), 4)
    return s, s.newton_dense(np.array([0.3]), 1.0, W0)


@pytest.fixture(scope="module")
def dummy_inside():
    return _dummy_inside()


def test_on_manifold_makes_the_auxiliary_equations_vanish(dummy, fb_and_free):
    """``"dummy"``: ``v = sqrt(-(u - low)(u - high))``, ``mu = r_v / (2 v)`` with each input's
    own weight, so that the two auxiliary rows of every step vanish (``1e-14``: rounding) and
    ``dtau H_u`` is the condensed cost's gradient (central differences, ``rel=1e-6``);
    ``"fb"``: zero multipliers; no bounds: the inputs themselves."""
    ocp = dummy
    s = CGMRES(ocp, CGMRESSettings(N=3, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0))
    useq = np.array([[0.1, -1.0], [0.5, 0.3], [-0.2, 0.9]])
    W = verify.on_manifold(ocp, useq).reshape(3, ocp.nw)
    np.testing.assert_array_equal(W[:, [0, 1]], useq)
    for j, (lo, hi), r in ((0, (-0.5, 0.8), 0.01), (1, (-2.0, 1.0), 0.03)):
        v = np.sqrt((useq[:, j] - lo) * (hi - useq[:, j]))
        np.testing.assert_allclose(W[:, 2 + 2 * j], v, rtol=1e-15)
        np.testing.assert_allclose(W[:, 3 + 2 * j], r / (2 * v), rtol=1e-15)
    F = s.residual_T(W.ravel(), [0.4], 1.0).reshape(3, ocp.nw)
    assert np.abs(F[:, 2:]).max() < 1e-14
    h = 1e-6
    g = [(ocp.condensed_cost(useq.ravel() + h * e, [0.4], 1.0)
          - ocp.condensed_cost(useq.ravel() - h * e, [0.4], 1.0)) / (2 * h)
         for e in np.eye(6)]  # fmt: skip
    np.testing.assert_allclose(F[:, :2].ravel() / 3, g, rtol=1e-6)
    # a flat sequence is read as (N, nu); the fb multipliers and an unbounded problem
    np.testing.assert_array_equal(verify.on_manifold(ocp, useq.ravel()), W.ravel())
    fb, free = fb_and_free
    Wf = verify.on_manifold(fb, useq).reshape(3, fb.nw)
    np.testing.assert_array_equal(Wf, np.column_stack([useq, np.zeros((3, 2))]))
    np.testing.assert_array_equal(verify.on_manifold(free, useq), useq.ravel())


@functools.cache
def _mode():
    ocp, Mx = mode_ocp(**MODE)
    ocp.condensed_cost(np.zeros(1), [0.0, 0.0], 1.0)  # lambdified in the setup
    return ocp, Mx


@pytest.fixture(scope="module")
def mode():
    return _mode()


@functools.cache
def _pendulum():
    q, v, u, t = sp.symbols("q v u t")
    ocp = OCP.from_sympy([q, v], [u], [v, -sp.sin(q) + u + sp.cos(2 * t) / 2],
                         (q**2 + v**2 + u**2) / 2 + q**4, q**2 + v**2, t=t)  # fmt: skip
    ocp.condensed_cost(np.zeros(1), [0.0, 0.0], 1.0)
    ocp.hu(np.zeros(2), np.zeros(1), np.zeros(2))
    return ocp


@pytest.fixture(scope="module")
def pendulum():
    return _pendulum()


@functools.cache
def _tracking():
    x, u, t = sp.symbols("x u t")
    ocp = OCP.from_sympy([x], [u], [0], (u - t) ** 2 / 2, x**2 / 2, t=t)
    ocp.condensed_cost(np.zeros(1), [0.0], 1.0)
    ocp.hu(np.zeros(1), np.zeros(1), np.zeros(1))
    return ocp


@pytest.fixture(scope="module")
def tracking():
    return _tracking()


def test_newton_checks_of_a_linear_quadratic_run(mode):
    """Snapshots of a growing horizon (``T(t) = 0.5 (1 - exp(-t))``; the one at ``t = 0`` has
    no horizon and no row) with ``U`` the exact optimum moved by known amounts: the optimum
    from the discrete Riccati recursion (independent), the first-order bound ``||U - U*|| <=
    ||J^-1|| ||F||`` exact for a linear ``F`` (``J`` by columns: ``F`` is affine), and the
    condensed Hessian ``M^T M`` of the least-squares form."""
    ocp, Mx = mode
    st = CGMRESSettings(N=5, horizon=0.5, alpha=1.0, kmax=5, zeta=10.0)
    s = CGMRES(ocp, st)
    dt, rng = 0.25, np.random.default_rng(4)
    x = np.array([1.0, -0.3])
    snaps, expect = [(0, x, np.zeros(5))], []
    for k in (2, 6):
        T = 0.5 * (1 - math.exp(-k * dt))
        ustar = verify.discrete_lq_inputs(Mx["A"], Mx["B"], Mx["Q"], Mx["R"], Mx["S"], x, T, 5)[0]
        U = ustar.ravel() + 0.01 * rng.normal(size=5)
        snaps.append((k, x, U))
        expect.append((k * dt, T, ustar.ravel(), U))
    rows = verify.newton_checks(s, snaps, dt)
    assert len(rows) == 2
    for row, (t, T, ustar, U) in zip(rows, expect, strict=True):
        F0 = s.residual_T(np.zeros(5), x, T, t)
        J = np.column_stack([s.residual_T(e, x, T, t) - F0 for e in np.eye(5)])
        nf = float(np.linalg.norm(J @ (U - ustar)))
        dU = float(np.linalg.norm(U - ustar))
        M, _ = lq_least_squares(Mx["A"], Mx["B"], Mx["Q"], Mx["R"], Mx["S"], x, T, 5)
        ev = np.linalg.eigvalsh(M.T @ M)
        assert row["t"] == t and row["horizon"] == pytest.approx(T, rel=1e-15)
        # rounding of the residual (1e-16 of its terms of order 1) in a norm of order 0.01
        assert row["norm_F"] == pytest.approx(nf, rel=1e-9)
        assert row["norm_F_newton"] < 1e-12 and row["converged"] is True
        assert row["newton_iterations"] >= 1
        # the dense Newton's optimum equals the Riccati optimum to rounding (1e-12)
        assert row["rel_dU"] == pytest.approx(dU / np.linalg.norm(ustar), rel=1e-8)
        assert row["dU0"] == pytest.approx(abs(U[0] - ustar[0]), abs=1e-12)
        inv_norm = 1 / np.linalg.svd(J, compute_uv=False)[-1]
        assert row["bound_ratio"] == pytest.approx(dU / (inv_norm * nf), rel=1e-6)
        assert row["bound_ratio"] <= 1 + 1e-9
        assert row["min_aux"] is None
        assert row["min_u"] == pytest.approx(ustar.min(), abs=1e-12)
        # a quadratic cost: central differences are exact but for rounding, eps J / h of a
        # cost of order 5 over a gradient of order 1e-3 (measured 8e-7)
        assert row["adjoint_rel_error"] < 1e-5
        # the Hessian by differences of a linear gradient: rounding only
        assert row["hessian_min_ratio"] == pytest.approx(ev[0] / ev[-1], rel=1e-6)
        assert row["active_steps"] == 0 and "bounded_cost_excess" not in row


def test_newton_checks_of_a_nonlinear_problem_second_differences(pendulum):
    """A pendulum (``x' = [v, -sin q + u]``, a quartic state cost) at its converged optimum:
    the adjoint gradient against central differences at the probe point (below 1e-6:
    truncation ``h^2`` and rounding ``eps / h``; a step of order 1 would err by 1e-2), and
    the Hessian's eigenvalue ratio against second differences of the condensed cost
    (``rel=1e-4``: step 1e-4, truncation 1e-8 and rounding 1e-8 on eigenvalues of order
    0.1).  The snapshot's time reaches the residual (a time-dependent forcing)."""
    ocp = pendulum
    st = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0)
    s = CGMRES(ocp, st)
    x, dt, k = np.array([1.0, 0.2]), 0.1, 3
    r = s.newton_dense(x, 1.0, np.zeros(4), t=k * dt)
    (row,) = verify.newton_checks(s, [(k, x, r["U"] + 1e-3)], dt)
    assert row["converged"] and row["norm_F_newton"] < 1e-12
    assert row["rel_dU"] == pytest.approx(2e-3 / np.linalg.norm(r["U"]), rel=1e-6)
    assert row["adjoint_rel_error"] < 1e-6
    h, us = 1e-4, r["U"]
    H = np.empty((4, 4))
    for i, ei in enumerate(np.eye(4)):
        for j, ej in enumerate(np.eye(4)):
            c = [ocp.condensed_cost(us + h * (a * ei + b * ej), x, 1.0, k * dt)
                 for a, b in ((1, 1), (1, -1), (-1, 1), (-1, -1))]  # fmt: skip
            H[i, j] = (c[0] - c[1] - c[2] + c[3]) / (4 * h * h)
    ev = np.linalg.eigvalsh(0.5 * (H + H.T))
    assert row["hessian_min_ratio"] == pytest.approx(ev[0] / np.abs(ev).max(), rel=1e-4)
    # the time matters: at t = 0 the optimum is another one
    r0 = s.newton_dense(x, 1.0, np.zeros(4), t=0.0)
    assert np.abs(r0["U"] - r["U"]).max() > 1e-3


def test_newton_checks_with_an_exactly_zero_residual(tracking):
    """``l = (u - t)^2 / 2`` and no dynamics: ``F_i = u_i - t_i`` exactly, so ``U = t_i`` has
    ``||F|| = 0`` (in floating point) and the bound ratio is 0 by definition (not 0 / 0)."""
    s = CGMRES(tracking, CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0))
    U = 0.5 + np.arange(4) * 0.25
    (row,) = verify.newton_checks(s, [(2, np.array([0.0]), U)], 0.25)
    assert row["norm_F"] == 0.0 and row["bound_ratio"] == 0.0 and row["rel_dU"] == 0.0


def test_minimum_checks_with_bounds(fb_active, dummy_inside):
    """``"fb"`` with active bounds (``u0`` at -0.3 on every step, ``u1``, bounded above only,
    free): the active steps are left out of the Hessian, which is positive over the free
    inputs, and L-BFGS-B finds nothing lower (``|excess| < 1e-8``: the optimum of the smoothed
    problem is within ``fb_eps`` of the exact one); the smallest auxiliary unknown is that of
    the solve.  ``"dummy"`` with every input inside: the Hessian over all inputs, the auxiliary
    unknowns positive, no L-BFGS-B check."""
    s, r = fb_active
    assert r["converged"]
    W = r["U"].reshape(4, s.problem.nw)
    (row,) = verify.newton_checks(s, [(0, np.array([3.0]), r["U"])], 0.1)
    np.testing.assert_allclose(W[:, 0], -0.3, atol=1e-6)  # fb_eps = 1e-8 smoothing
    assert (W[:, 1] < 0.1).all() and row["active_steps"] == 4
    assert row["hessian_min_ratio"] > 0
    assert abs(row["bounded_cost_excess"]) < 1e-8 and row["bounded_input_diff"] < 1e-4
    # the check's own solve from this optimum: the same to rounding
    assert row["min_aux"] == pytest.approx(W[:, 2:].min(), abs=1e-12)
    assert row["min_u"] == pytest.approx(W[:, :2].min(), abs=1e-9)
    s, r = dummy_inside
    (row,) = verify.newton_checks(s, [(0, np.array([0.3]), r["U"])], 0.1)
    assert row["active_steps"] == 0 and row["hessian_min_ratio"] > 0
    assert row["min_aux"] > 0 and "bounded_cost_excess" not in row


def test_summarise_checks_takes_each_worst_case():
    rows = [
        dict(t=0.1, converged=True, norm_F=1e-3, norm_F_newton=1e-14, bound_ratio=0.5,
             rel_dU=1e-4, dU0=2e-4, min_aux=0.3, hessian_min_ratio=0.2, adjoint_rel_error=1e-9,
             bounded_cost_excess=-1e-12, bounded_input_diff=1e-7),
        dict(t=0.2, converged=False, norm_F=5e-3, norm_F_newton=1e-13, bound_ratio=0.9,
             rel_dU=3e-5, dU0=1e-3, min_aux=0.1, hessian_min_ratio=None, adjoint_rel_error=4e-9),
        dict(t=0.3, converged=True, norm_F=2e-4, norm_F_newton=3e-15, bound_ratio=0.7,
             rel_dU=5e-4, dU0=1e-5, min_aux=None, hessian_min_ratio=0.05, adjoint_rel_error=2e-9,
             bounded_cost_excess=3e-11, bounded_input_diff=4e-7),
    ]  # fmt: skip
    out = verify.summarise_checks(rows)
    assert out == {
        "samples": 3, "first_sample_t": 0.1, "all_converged": False, "max_norm_F": 5e-3,
        "max_norm_F_newton": 1e-13, "max_bound_ratio": 0.9, "max_rel_dU": 5e-4,
        "max_abs_dU0": 1e-3, "min_aux": 0.1, "min_hessian_ratio": -1.0,
        "active_bound_samples": 2, "max_bounded_cost_excess": 3e-11,
        "max_bounded_input_diff": 4e-7, "max_adjoint_rel_error": 4e-9,
    }  # fmt: skip
    one = verify.summarise_checks([dict(rows[2], min_aux=None, converged=True)])
    assert one["min_aux"] is None and one["all_converged"] is True
    assert one["min_hessian_ratio"] == 0.05 and one["active_bound_samples"] == 1
    bare = {k: v for k, v in rows[0].items() if not k.startswith("bounded")}
    out = verify.summarise_checks([bare])
    assert out["max_bounded_cost_excess"] == 0.0 and out["max_bounded_input_diff"] == 0.0
    assert out["active_bound_samples"] == 0 and out["min_aux"] == 0.3
