"""Inputs of another floating dtype are read as their float64 values (mutation kills, review of
tests/equivalent_mutants.md: the entries argued that the ``dtype=float`` of these conversions
makes no difference, which holds for integers but not for float32, whose arithmetic with a Python
float stays float32, nor for ``numpy.longdouble``, whose arithmetic with float64 runs in extended
precision and rounds twice).

- ``summarise_times`` of float32 seconds: the microseconds of the float32 values, to double
  precision (not float32 products);
- ``verify.on_manifold`` of float32 inputs: the dummy inputs ``sqrt((u - low)(high - u))`` of the
  float32 values, to double precision;
- ``InputPlant.applied``, ``MultipleShootingCGMRES.evaluate``, ``verify.discrete_lq_inputs``: a
  longdouble array holding float64 values is the same input as the float64 array (float64
  results, bit for bit), each result also checked against its closed form or an independent
  computation.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_rhc_timing_and_ms_time import _timed  # the shared time-dependent problem
from test_rhc_verify_manifold_edges import _problem as _dummy_problem  # bounded, "dummy"

from gncrepro.rhc import CGMRESSettings, verify
from gncrepro.rhc.closed_loop import InputPlant
from gncrepro.rhc.multiple_shooting import MultipleShootingCGMRES
from gncrepro.rhc.update_timing import summarise_times

LD = np.longdouble
EXTENDED = np.finfo(LD).nmant > np.finfo(float).nmant
needs_ld = pytest.mark.skipif(not EXTENDED, reason="longdouble is float64 here")


def test_summarise_times_of_float32_seconds_in_double_precision():
    s32 = (np.random.default_rng(4).uniform(1e-6, 3e-5, 101)).astype(np.float32)
    exact = s32.astype(float) * 1e6  # one rounding of exact float32 values
    out = summarise_times(s32)
    # float64 statistics of the same values: a few ulps (float32 products would be 1e-7 off)
    assert out["median_us"] == pytest.approx(float(np.median(exact)), rel=1e-14)
    assert out["p99_us"] == pytest.approx(float(np.percentile(exact, 99)), rel=1e-14)
    assert out["max_us"] == pytest.approx(float(exact.max()), rel=1e-14)


def test_on_manifold_dummy_inputs_of_float32_inputs():
    ocp = _dummy_problem()  # w = [u0, u1, u2, v1, mu1, v2, mu2], bounds (-0.5, 0.8), (-2, 1)
    useq = np.array([[3.0, 0.1, -1.3], [0.2, -0.37, 0.61], [-1.1, 0.77, -1.9]], np.float32)
    W = verify.on_manifold(ocp, useq).reshape(3, ocp.nw)
    u = useq.astype(float)
    v1 = np.sqrt((u[:, 1] + 0.5) * (0.8 - u[:, 1]))
    v2 = np.sqrt((u[:, 2] + 2.0) * (1.0 - u[:, 2]))
    np.testing.assert_array_equal(W[:, :3], u)
    # the closed form in float64: rounding level (float32 arithmetic would be 1e-7 off)
    np.testing.assert_allclose(W[:, [3, 5]], np.column_stack([v1, v2]), rtol=1e-15)
    np.testing.assert_allclose(
        W[:, [4, 6]], np.column_stack([0.01 / (2 * v1), 0.03 / (2 * v2)]), rtol=1e-15
    )


@needs_ld
def test_input_plant_applied_to_longdouble_commands():
    plant = InputPlant(gain=0.3, low=[-0.5, -1.0, -np.inf], high=[0.45, 2.0, 0.2])
    u = np.random.default_rng(5).uniform(-3.0, 3.0, (40, 3))
    got = plant.applied(u.astype(LD))
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, plant.applied(u))
    # the documented clip(gain u, low, high), one product and a clip: exact in float64
    np.testing.assert_array_equal(got, np.clip(0.3 * u, [-0.5, -1.0, -np.inf], [0.45, 2.0, 0.2]))


@needs_ld
def test_multiple_shooting_evaluate_at_a_longdouble_state():
    ocp = _timed()
    st = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0, shooting="multiple")
    ms = MultipleShootingCGMRES(ocp, st)
    rng = np.random.default_rng(0)
    for _ in range(3):
        x, U = rng.standard_normal(1), rng.standard_normal(4)
        xs, lam, F = ms.retrieve(U, x, 1.0, 0.7)
        Xp = xs[1:] + 1e-3 * rng.standard_normal(xs[1:].shape)  # off the states of U
        F_ld, E_ld = ms.evaluate(U, x.astype(LD), Xp, lam[1:], 1.0, 0.7)
        F64, E64 = ms.evaluate(U, x, Xp, lam[1:], 1.0, 0.7)
        assert F_ld.dtype == E_ld.dtype == np.float64
        np.testing.assert_array_equal(F_ld, F64)
        np.testing.assert_array_equal(E_ld, E64)
        # at the states and costates U predicts: zero state and costate residuals, the
        # single-shooting F (the same operations: rounding level)
        F2, E = ms.evaluate(U, x.astype(LD), xs[1:], lam[1:], 1.0, 0.7)
        np.testing.assert_allclose(F2, F, rtol=1e-14)
        assert np.abs(E).max() <= 1e-14 * max(1.0, np.abs(xs).max(), np.abs(lam).max())


def _batch_inputs(A, B, Q, R, S, x0, T, N):
    """The same Euler-discretised horizon as one least-squares problem in the stacked inputs."""
    n, m = B.shape
    dtau = T / N
    Ad, Bd = np.eye(n) + dtau * A, dtau * B
    # x_i = Phi_i x0 + G_i u  (i = 0..N)
    Phi = [np.linalg.matrix_power(Ad, i) for i in range(N + 1)]
    G = [np.hstack([Phi[i - 1 - j] @ Bd if j < i else np.zeros((n, m)) for j in range(N)])
         for i in range(N + 1)]  # fmt: skip
    H = sum(dtau * G[i].T @ Q @ G[i] for i in range(N)) + G[N].T @ S @ G[N]
    H = H + dtau * np.kron(np.eye(N), R)
    g = sum(dtau * G[i].T @ Q @ Phi[i] @ x0 for i in range(N)) + G[N].T @ S @ Phi[N] @ x0
    return np.linalg.solve(H, -g).reshape(N, m)


@needs_ld
def test_discrete_lq_inputs_from_a_longdouble_state():
    A = np.array([[0.0, 1.0], [-2.0, -0.3]])
    B = np.array([[0.0], [1.0]])
    Q, R, S = np.diag([1.0, 0.2]), np.array([[0.1]]), np.diag([2.0, 0.5])
    rng = np.random.default_rng(2)
    for _ in range(3):
        x0 = rng.standard_normal(2)
        u_ld, K_ld = verify.discrete_lq_inputs(A, B, Q, R, S, x0.astype(LD), 1.5, 12)
        u64, K64 = verify.discrete_lq_inputs(A, B, Q, R, S, x0, 1.5, 12)
        assert u_ld.dtype == np.float64
        np.testing.assert_array_equal(u_ld, u64)
        np.testing.assert_array_equal(K_ld, K64)
        # the batch least-squares optimum of the same cost: a well-conditioned 12 x 12 solve
        np.testing.assert_allclose(u_ld, _batch_inputs(A, B, Q, R, S, x0, 1.5, 12), rtol=1e-9,
                                   atol=1e-12)  # fmt: skip
