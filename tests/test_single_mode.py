"""Single-mode closed forms checked independently of the Riccati layer."""

import numpy as np
import pytest

from gncrepro.lq import single_mode


@pytest.mark.parametrize("rho", [1e-3, 1.0, 1e3])
@pytest.mark.parametrize("zeta", [0.0, 0.02])
def test_closed_form_p_satisfies_the_are(rho, zeta):
    w, b, cq, cd = 1.7, 0.6, 0.9, -0.4
    P = single_mode.lqr_riccati(w, zeta, b, cq, cd, rho)
    A = np.array([[0, 1], [-w * w, -2 * zeta * w]])
    B = np.array([[0], [b]])
    c = np.array([[cq, cd]])
    res = A.T @ P + P @ A + c.T @ c - P @ B @ B.T @ P / rho
    # Moderate weights: no cancellation, residual at rounding level of ||P|| ~ O(1).
    assert np.abs(res).max() < 1e-12 * max(1, np.abs(P).max())
    assert np.all(np.linalg.eigvalsh(P) > 0)
    K = single_mode.lqr_gain(w, zeta, b, cq, cd, rho)
    np.testing.assert_allclose(K, (B.T @ P / rho).ravel(), rtol=1e-12)


def test_poles_are_the_roots_of_the_closed_loop_polynomial():
    rho = np.logspace(-6, 8, 29)
    poles = single_mode.closed_loop_poles(1.0, 0.01, 1.0, 1.0, 1.0, rho)
    a0, a1, _, _ = single_mode.closed_loop_coefficients(1.0, 0.01, 1.0, 1.0, 1.0, rho)
    np.testing.assert_allclose(poles.sum(axis=1).real, -a1, rtol=1e-12)
    np.testing.assert_allclose((poles[:, 0] * poles[:, 1]).real, a0, rtol=1e-12)


def test_expensive_limit_reproduces_eq14_velocity_gain():
    """For a damped mode, rho * k_qdot -> b (c_q^2/w^2 + c_qd^2) / (4 z w) (seed Eq. 14, F = -K)."""
    w, z, b, cq, cd = 2.0, 0.01, 0.8, 1.0, 0.3
    rho = 1e9
    k = single_mode.lqr_gain(w, z, b, cq, cd, rho)
    eq14 = b / (4 * z * w) * (cq**2 / w**2 + cd**2)
    # Next order is relatively beta (c^2) / (z w)^2 ~ 1e-9 / 1.6e-3 < 1e-6.
    assert abs(rho * k[1] / eq14 - 1) < 1e-5


def test_rejects_bad_weights():
    with pytest.raises(ValueError, match="rho"):
        single_mode.lqr_gain(1.0, 0.01, 1.0, 1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="zeta"):
        single_mode.lqr_gain(1.0, -0.01, 1.0, 1.0, 0.0, 1.0)
