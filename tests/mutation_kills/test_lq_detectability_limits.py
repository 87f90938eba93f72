"""Unobservable modes with a rank tolerance that matters and modes at the imaginary-axis
threshold; the polar factor of non-square matrices; the cheap/low-noise limits and the LQG gains
with two channels each; the refusal of Eq. 29 without relative degree one (mutation kills of
detectability, cheap_limits, lqg and lqg_asymptotes).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.cheap_limits import kalman_low_noise_limit, polar_factor
from gncrepro.lq.detectability import axis_unobservable_modes, unobservable_modes
from gncrepro.lq.lqg import lqg_gains
from gncrepro.lq.lqg_asymptotes import high_gain_asymptote_from_responses
from gncrepro.models.modal import modal_model


def test_a_weakly_observed_mode_counts_as_unobservable_under_a_coarse_rtol():
    # C sees mode -2 through 1e-6 only: observable at the default rtol 1e-10, not at 1e-3
    # (the Krylov block's new direction has singular value ~1e-6 against tol = 1e-3 ||A||)
    A = np.diag([-1.0, -2.0])
    C = [[1.0, 1e-6]]
    assert unobservable_modes(A, C).shape == (0,)
    lam = unobservable_modes(A, C, rtol=1e-3)
    # the direction kept is e2 to within 1e-6: its Rayleigh quotient is -2 to 1e-12
    np.testing.assert_allclose(lam, [-2.0], rtol=1e-9)
    # the same with a mode at 0: on the axis, found only with the coarse tolerance
    A0 = np.diag([-1.0, 0.0])
    assert axis_unobservable_modes(A0, C).shape == (0,)
    np.testing.assert_allclose(axis_unobservable_modes(A0, C, rtol=1e-3), [0.0], atol=1e-11)


def test_one_unobservable_mode_and_none():
    A = np.array([[0.0, 1.0], [0.0, -2.0]])
    lam = unobservable_modes(A, [[0.0, 1.0]])  # the position is not seen: mode 0
    assert lam.dtype == np.complex128
    np.testing.assert_allclose(lam, [0.0], atol=1e-15)
    none = unobservable_modes(A, [[1.0, 0.0]])  # observable: (k,) = (0,), complex
    assert none.shape == (0,) and none.dtype == np.complex128


def test_unobservable_modes_of_a_longdouble_matrix_are_the_double_ones():
    A = np.array([[-1.0, 0.5, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, -3.0]])
    C = [[1.0, 0.0, 0.0]]  # mode -3 unobservable; -2 seen through the coupling 0.5
    got = unobservable_modes(A.astype(np.longdouble), C)
    np.testing.assert_array_equal(got, unobservable_modes(A, C))
    np.testing.assert_allclose(got, [-3.0], rtol=1e-14)


@pytest.mark.parametrize(
    ("block", "on_axis"),
    [
        # |Re lambda| <= axis_tol max(1, |lambda|), axis_tol = 1e-8 (the docstring's test)
        (np.array([[-1e-8]]), True),  # at the threshold, |lambda| < 1
        (np.array([[-1.5e-8]]), False),
        (np.array([[-5e-8, 10.0], [-10.0, -5e-8]]), True),  # |lambda| = 10: 5e-8 <= 1e-7
        (np.array([[-2e-7, 10.0], [-10.0, -2e-7]]), False),
    ],
)
def test_axis_threshold_relative_to_the_mode(block, on_axis):
    k = block.shape[0]
    A = sla.block_diag(block, [[-1.0]])
    C = np.zeros((1, k + 1))
    C[0, -1] = 1.0  # only the last state is seen: the block is unobservable
    lam = axis_unobservable_modes(A, C)
    assert lam.size == (k if on_axis else 0)
    # and the modes themselves: V^T A V of an exact invariant subspace, to rounding
    np.testing.assert_allclose(
        np.sort_complex(unobservable_modes(A, C)),
        np.sort_complex(np.linalg.eigvals(block)),
        rtol=1e-12,
    )


@pytest.mark.parametrize("shape", [(3, 2), (2, 3), (4, 4)])
def test_polar_factor_is_scipys(shape):
    M = np.random.default_rng(7).standard_normal(shape)
    W = polar_factor(M)
    side = "right" if shape[0] >= shape[1] else "left"
    U, _ = sla.polar(M, side=side)  # M = U P (right) or P U (left): U the nearest orthonormal
    # both from one SVD of a well-conditioned random matrix: rounding level
    np.testing.assert_allclose(W, U, atol=1e-12)


def _two_channel_model():
    return modal_model(
        [1.0, 3.0],
        [0.02, 0.05],
        [[1.0, 0.3], [-0.4, 0.8]],
        b_w=[[0.9, 0.2], [0.1, 1.1]],
        c_zq=[[1.0, 0.5], [0.2, -0.7]],
        c_zqd=[[0.6, 0.1], [-0.3, 0.9]],
        c_yq=[[0.3, 1.0], [0.8, -0.2]],
        c_yqd=[[1.0, 0.4], [0.2, 0.7]],
    )


def test_low_noise_kalman_limit_with_two_sensors():
    # velocity sensors collocated with the disturbances (Cy = Bw^T): minimum phase, as
    # Eq. 17 needs, and Cy Bw = b_w^T b_w of full rank
    b_w = np.array([[0.9, 0.2], [0.1, 1.1]])
    m = modal_model([1.0, 3.0], [0.02, 0.05], [[1.0, 0.3], [-0.4, 0.8]], b_w=b_w, c_yqd=b_w.T)
    theta = 1e-8
    # Eq. 17 against the Kalman gain of scipy's CARE (the filter's dual): the limit's
    # relative error is O(sqrt(theta)) = 1e-4 here (2e-5 measured)
    P = sla.solve_continuous_are(m.A.T, m.Cy.T, m.Bw @ m.Bw.T, theta * np.eye(2))
    L = P @ m.Cy.T / theta
    H = kalman_low_noise_limit(m, theta)
    assert np.linalg.norm(H - L) < 1e-3 * np.linalg.norm(L)


def test_lqg_gains_with_two_inputs_and_two_sensors():
    m = _two_channel_model()
    rho, theta = 0.3, 0.2
    F, H = lqg_gains(m, rho, theta)
    P = sla.solve_continuous_are(m.A, m.Bu, m.Cz.T @ m.Cz, rho * np.eye(2))
    S = sla.solve_continuous_are(m.A.T, m.Cy.T, m.Bw @ m.Bw.T, theta * np.eye(2))
    # two backward-stable Riccati solvers on a well-conditioned problem
    np.testing.assert_allclose(F, m.Bu.T @ P / rho, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(H, S @ m.Cy.T / theta, rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize(("czbu", "cybw"), [(0.0, 1.0), (1.0, 0.0)])
def test_eq29_refuses_either_product_zero(czbu, cybw):
    g = {k: np.ones(3, dtype=complex) for k in ("g_zw", "g_zu", "g_yw", "g_yu")}
    with pytest.raises(ValueError, match="relative degree one"):
        high_gain_asymptote_from_responses(g, czbu, cybw, 1e-6, 1e-6)
