"""Seed Eqs. 11, 13, 14 of one mode against independent computations (mutation kills).

References used below, none of them the code under test:

- Eq. 11 evaluated as printed, with the eigenvectors from ``numpy.linalg.eig`` and the left
  eigenvectors as the rows of ``V^-1`` (so ``w_i^H v_j = delta_ij``; the library instead
  normalises scipy's left eigenvectors one by one);
- the exact gramian ``P1`` of Eq. 12 from ``scipy.linalg.solve_continuous_lyapunov``: for one
  mode ``K = B^T P1 / rho`` has velocity entry ``b s / (4 zeta omega rho)`` (Eq. 14) and
  position entry ``b c_q^2 / (2 omega^2 rho)`` (the uniform gain's), both exactly;
- the exact LQR gain from ``scipy.linalg.solve_continuous_are``;
- the uniform gain's velocity closed form evaluated in 50-digit ``mpmath``.

The mode's numbers are chosen away from 1 and 2 (``omega = 2.7``, ``b = -1.3``, ...) so that a
changed power or a dropped factor changes the result.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.asymptotes import expensive_gain_undamped
from gncrepro.lq.gramians import gramian_single_mode_exact
from gncrepro.lq.single_mode import single_mode_asymptotic_gains
from gncrepro.models.modal import modal_model

W, B, CQ, CD = 2.7, -1.3, 0.8, 0.45
RHO = np.array([1e2, 1e4, 1e6])


def _mode(omega, zeta, b, c_q, c_qd):
    A = np.array([[0.0, 1.0], [-(omega**2), -2.0 * zeta * omega]])
    Bm = np.array([[0.0], [b]])
    c = np.array([[c_q, c_qd]])
    return A, Bm, c.T @ c


def _eq11_printed(A, Bm, Q, rho):
    """Seed Eq. 11 as printed: ``rho^-1/2 sum_i sqrt(v_i^H Q v_i) (w_i^H B)^H/|w_i^H B| w_i^H``."""
    _, V = np.linalg.eig(A)
    WH = np.linalg.inv(V)  # row i is w_i^H with w_i^H v_i = 1
    K = np.zeros((Bm.shape[1], A.shape[0]), dtype=complex)
    for i in range(A.shape[0]):
        v, wh = V[:, i], WH[i]
        wb = wh @ Bm
        K += np.sqrt(np.real(v.conj() @ Q @ v)) * np.outer(wb.conj() / np.linalg.norm(wb), wh)
    return np.real(K) / np.sqrt(rho)


def _s(omega, c_q, c_qd):
    return c_q**2 / omega**2 + c_qd**2


@pytest.mark.parametrize("zeta", [0.0, 0.02])
def test_eq11_gain_against_the_printed_formula_and_the_lqr(zeta):
    k11, k14, ku = single_mode_asymptotic_gains(W, zeta, B, CQ, CD, RHO)
    assert k11.shape == k14.shape == ku.shape == (RHO.size, 2)
    # Eq. 11 is the undamped mode's gain (the docstring): evaluated on the undamped A
    A0, Bm, Q = _mode(W, 0.0, B, CQ, CD)
    ref = np.array([_eq11_printed(A0, Bm, Q, r)[0] for r in RHO])
    # a 2x2 eigendecomposition of a well-conditioned matrix: rounding level, 1e-12 leaves room
    np.testing.assert_allclose(k11, ref, rtol=1e-12, atol=1e-14 * np.abs(ref).max())
    # and the exact LQR gain of the undamped mode tends to it: relative error O(beta s / w^2),
    # about 2e-7 at rho = 1e6 (a CARE solve is good to ~1e-12 here); 1e-5 is generous
    P = sla.solve_continuous_are(A0, Bm, Q, np.array([[RHO[-1]]]))
    K = (Bm.T @ P / RHO[-1])[0]
    assert abs(k11[-1, 1] - K[1]) <= 1e-5 * abs(K[1])
    assert k11[-1, 0] == 0.0  # Eq. 11 has no position gain for one mode (exact)


def test_eq14_and_the_uniform_position_gain_are_B_P1_over_rho():
    zeta = 0.02
    k11, k14, ku = single_mode_asymptotic_gains(W, zeta, B, CQ, CD, RHO)
    A, Bm, Q = _mode(W, zeta, B, CQ, CD)
    P1 = sla.solve_continuous_lyapunov(A.T, -Q)  # P1 A + A^T P1 + Q = 0 (seed Eq. 12)
    ref = np.array([(Bm.T @ P1 / r)[0] for r in RHO])
    # a 2x2 Lyapunov solve (Bartels-Stewart): rounding level; 1e-11 covers its conditioning
    np.testing.assert_allclose(k14[:, 1], ref[:, 1], rtol=1e-11)
    assert np.all(k14[:, 0] == 0.0)  # Eq. 14: F_q = 0 exactly
    np.testing.assert_allclose(ku[:, 0], ref[:, 0], rtol=1e-11)


def test_uniform_velocity_gain_closed_form_and_exact_without_position_weight():
    zeta = 0.02
    _, _, ku = single_mode_asymptotic_gains(W, zeta, B, CQ, CD, RHO)
    mpmath.mp.dps = 50
    s = mpmath.mpf(CQ) ** 2 / mpmath.mpf(W) ** 2 + mpmath.mpf(CD) ** 2
    two_zw = 2 * mpmath.mpf(zeta) * mpmath.mpf(W)
    ref = [
        float((mpmath.sqrt(two_zw**2 + mpmath.mpf(B) ** 2 / mpmath.mpf(r) * s) - two_zw) / B)
        for r in RHO
    ]
    # the code's cancellation-free form against 50 digits: a few ulps; 1e-13 leaves room
    np.testing.assert_allclose(ku[:, 1], ref, rtol=1e-13)
    # with c_q = 0 the single-mode closed form is exact (a0 = w^2): the LQR velocity gain
    _, _, ku0 = single_mode_asymptotic_gains(W, zeta, B, 0.0, CD, RHO[:2])
    A, Bm, Q = _mode(W, zeta, B, 0.0, CD)
    for r, k in zip(RHO[:2], ku0, strict=True):
        P = sla.solve_continuous_are(A, Bm, Q, np.array([[r]]))
        # CARE solves of a 2x2 problem: about 1e-13 relative here; 1e-9 is generous
        np.testing.assert_allclose(k[1], (Bm.T @ P / r)[0, 1], rtol=1e-9)
        assert k[0] == 0.0


def test_undamped_mode_has_no_eq14_and_the_uniform_gain_is_eq11():
    k11, k14, ku = single_mode_asymptotic_gains(W, 0.0, B, CQ, CD, RHO)
    assert k14.shape == (RHO.size, 2) and np.isnan(k14).all()
    # zeta -> 0: sqrt(beta s) / b = sign(b) sqrt(s / rho), Eq. 11; rounding only
    np.testing.assert_allclose(ku[:, 1], k11[:, 1], rtol=1e-14)
    np.testing.assert_allclose(k11[:, 1], np.sign(B) * np.sqrt(_s(W, CQ, CD) / RHO), rtol=1e-14)


def test_weights_are_used_in_double_precision():
    """``rho`` given in float32 is converted to float (the documented ``dtype=float``)."""
    r32 = RHO.astype(np.float32)
    got = single_mode_asymptotic_gains(W, 0.02, B, CQ, CD, r32)
    ref = single_mode_asymptotic_gains(W, 0.02, B, CQ, CD, r32.astype(float))
    for g, r in zip(got, ref, strict=True):
        assert g.dtype == np.float64
        # the same float64 numbers: identical; float32 arithmetic would differ by ~1e-7
        np.testing.assert_allclose(g, r, rtol=1e-15)


def test_gramian_single_mode_exact_against_scipy():
    for omega, zeta, c_q, c_qd in [(W, 0.02, CQ, CD), (0.6, 0.1, 1.7, -0.3)]:
        A, _, Q = _mode(omega, zeta, 1.0, c_q, c_qd)
        ref = sla.solve_continuous_lyapunov(A.T, -Q)
        # a 2x2 Lyapunov solve: rounding level; 1e-11 covers its conditioning (1/zeta)
        np.testing.assert_allclose(
            gramian_single_mode_exact(omega, zeta, c_q, c_qd), ref, rtol=1e-11, atol=0
        )


@pytest.mark.parametrize("b_u", [[0.0, B], [B, 0.0]])
def test_eq11_skips_an_uncontrollable_mode(b_u):
    """A mode with ``b = 0`` gets no gain; the others theirs (``sign(b) sqrt(s / rho)``)."""
    omega, cq, cd = [W, 6.1], [CQ, 0.3], [CD, 0.7]
    m = modal_model(omega, [0.0, 0.0], b_u, c_zq=cq, c_zqd=cd)
    rho = 1e4
    K = expensive_gain_undamped(m, rho)
    ref = np.zeros((1, 4))
    for i in range(2):
        if b_u[i] != 0.0:
            ref[0, 2 * i + 1] = np.sign(b_u[i]) * np.sqrt(_s(omega[i], cq[i], cd[i]) / rho)
    assert K.shape == (1, 4) and np.isfinite(K).all()
    # eigenvectors of a 4x4 block-diagonal A: rounding level; atol for the exact zeros
    np.testing.assert_allclose(K, ref, rtol=1e-10, atol=1e-14)
