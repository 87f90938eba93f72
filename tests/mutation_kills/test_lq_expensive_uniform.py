"""The uniform expensive-control gain per mode against the exact single-mode Riccati gain, and
the per-mode gain error's documented column/row conventions (mutation kills).

``expensive_gain_uniform`` treats the modes as uncoupled (its docstring): the columns of mode
``i`` are the expansion, for ``beta s << omega^2``, of the LQR gain of the plant that has mode
``i`` alone. That gain is computed here independently with scipy's CARE solver, for a model with
two inputs, two performance outputs (so ``|b|^2``, ``|c_zq|^2`` and ``s`` are none of them 1),
an undamped mode and a mode no input reaches placed between others.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.asymptotes import expensive_gain_uniform, modal_gain_error
from gncrepro.lq.gramians import mode_energy
from gncrepro.models.modal import modal_model

OMEGA = [1.0, 5.0, 20.0, 60.0]
ZETA = [0.02, 0.0, 0.05, 0.01]
B_U = np.array([[0.7, -0.3], [0.9, 0.5], [0.0, 0.0], [1.2, 0.4]])  # mode 3: no input
C_ZQ = np.array([[1.5, 0.8, -2.0, 0.6], [0.4, 0.6, 1.1, -0.9]])
C_ZQD = np.array([[0.3, 0.9, 0.2, 0.5], [-0.5, 0.1, 0.7, 0.3]])


def _single_mode_lqr(i, rho):
    mi = modal_model(
        [OMEGA[i]], [ZETA[i]], B_U[i : i + 1], c_zq=C_ZQ[:, i : i + 1], c_zqd=C_ZQD[:, i : i + 1]
    )
    R = rho * np.eye(B_U.shape[1])
    P = sla.solve_continuous_are(mi.A, mi.Bu, mi.Cz.T @ mi.Cz, R)
    return mi.Bu.T @ P / rho


@pytest.mark.parametrize("rho", [1e4, 1e6])
def test_uniform_gain_is_each_modes_exact_gain_expanded(rho):
    m = modal_model(OMEGA, ZETA, B_U, c_zq=C_ZQ, c_zqd=C_ZQD)
    K = expensive_gain_uniform(m, rho)
    assert K.shape == (2, 8)
    s = mode_energy(m)
    for i in range(m.n_modes):
        cols = K[:, 2 * i : 2 * i + 2]
        nb2 = float(B_U[i] @ B_U[i])
        if nb2 == 0:
            # documented: zero for a mode with b_u_i = 0
            np.testing.assert_array_equal(cols, 0.0)
            continue
        K_exact = _single_mode_lqr(i, rho)
        # the expansion drops terms of relative order beta s / omega^2 (and the position
        # column's own correction is of that order too): 10 times it is ample, and still
        # 1e-5 at rho = 1e4 where a wrong power, index or factor is off by O(1)
        small = nb2 / rho * s[i] / OMEGA[i] ** 2
        for j in (0, 1):  # position, velocity column
            err = np.linalg.norm(cols[:, j] - K_exact[:, j]) / np.linalg.norm(K_exact[:, j])
            assert err < 10 * small + 1e-12, (i, j, err, small)


def test_gain_error_columns_rows_and_states():
    # an LQR gain of one input and two modes: columns (0, 2) position, (1, 3) velocity
    K = np.array([[1.0, 2.0, 3.0, 4.0]])
    K_ref = np.array([[2.0, 4.0, 4.0, 8.0]])
    # |1-2|/2, |3-4|/4 and |2-4|/4, |4-8|/8: exact binary fractions
    np.testing.assert_array_equal(modal_gain_error(K, K_ref, "position"), [0.5, 0.25])
    np.testing.assert_array_equal(modal_gain_error(K, K_ref, "velocity"), [0.5, 0.5])
    # the transposed (Kalman, states x sensors) gain: the same per-mode values
    np.testing.assert_array_equal(modal_gain_error(K.T, K_ref.T, "position"), [0.5, 0.25])
    # a square gain (two inputs, one mode) is an LQR gain: its columns are the states
    Ks = np.array([[3.0, 1.0], [4.0, 0.0]])
    Ks_ref = np.array([[0.0, 1.0], [0.0, 2.0]])
    # velocity column: |(0, -2)| / |(1, 2)| = 2 / sqrt(5); rows would give |(3, -2)|/|(0, 1)|
    np.testing.assert_allclose(
        modal_gain_error(Ks, Ks_ref, "velocity"), [2 / np.sqrt(5)], rtol=1e-15
    )  # one rounding of a norm and a quotient
    with pytest.raises(KeyError):
        modal_gain_error(K, K_ref, "pos")


@pytest.mark.parametrize("dtype", [np.float32, np.longdouble])
@pytest.mark.parametrize("which", ["K", "K_ref", "both"])
def test_gain_error_of_other_precisions_is_computed_in_double(dtype, which):
    # float32 values, and longdouble ones holding doubles, are exact float64 values; the
    # function converts to float64, so the result is the float64 computation, bit for bit
    # (float32 arithmetic rounds at 6e-8, longdouble's differently again)
    rng = np.random.default_rng(3)
    K = rng.standard_normal((2, 6)).astype(np.float32).astype(np.float64)
    K_ref = rng.standard_normal((2, 6)).astype(np.float32).astype(np.float64)
    args = (
        K.astype(dtype) if which in ("K", "both") else K,
        K_ref.astype(dtype) if which in ("K_ref", "both") else K_ref,
    )
    got = modal_gain_error(*args)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, modal_gain_error(K, K_ref))
