"""Seed Eqs. 25-29 (the SISO LQG asymptotes) against frequency responses evaluated directly,
``C (jwI - A)^-1 B`` by a dense solve at each frequency (mutation kills).

The model has two disturbances, inputs and sensors (the asymptotes use the first of each) and
three modes whose velocity gains times disturbance coefficients, ``|F_qdot_i b_w_i|``, are
largest for the last mode while the ratios ``|F_qdot_i / b_w_i|`` are largest for the middle
one, so Eq. 28's choice of the dominant mode is checked.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.lqg_asymptotes import high_gain_asymptote, low_gain_asymptote
from gncrepro.models.modal import modal_model

W = np.array([0.3, 1.1, 2.4, 3.9, 7.0])


def _model():
    return modal_model(
        [1.0, 2.5, 4.0],
        [0.03, 0.02, 0.05],
        [[1.0, 0.4], [0.6, -0.2], [0.8, 1.1]],
        b_w=[[1.0, 0.2], [0.3, -0.7], [3.0, 0.5]],
        c_zq=[[0.4, 0.2, 0.1], [0.3, 0.0, 1.0]],
        c_zqd=[[1.0, 0.5, 0.7], [0.0, 0.2, 0.1]],
        c_yq=[[0.2, 0.1, 0.4], [1.0, 0.0, 0.3]],
        c_yqd=[[1.0, 0.8, 0.6], [0.3, 0.1, 0.9]],
    )


# F_qdot = [1.0, 2.0, 0.5]: times b_w = [1.0, 0.6, 1.5] (mode 3), over b_w = [1, 6.7, 0.17]
F = np.array([[0.3, 1.0, -0.2, 2.0, 0.1, 0.5]])


def _tf(C, A, B, w):
    """``C (jwI - A)^-1 B`` of the first input and output, by a dense solve per frequency."""
    n = A.shape[0]
    return np.array([(C[:1] @ np.linalg.solve(1j * x * np.eye(n) - A, B[:, :1]))[0, 0] for x in W])


@pytest.mark.parametrize("dominant_only", [False, True])
@pytest.mark.parametrize("form", ["eq26", "eq25"])
def test_low_gain_asymptote_against_direct_responses(form, dominant_only):
    m = _model()
    Fe = F
    if dominant_only:  # Eq. 28: only the velocity gain of the mode with the largest |F b_w|
        Fe = np.zeros_like(F)
        Fe[0, 5] = F[0, 5]
    fpw, fpb = _tf(Fe, m.A, m.Bw, W), _tf(Fe, m.A, m.Bu, W)
    cpw, cpb = _tf(m.Cy, m.A, m.Bw, W), _tf(m.Cy, m.A, m.Bu, W)
    if form == "eq25":  # F Phi Bw / (Cy Phi Bw + Cy Phi Bw F Phi Bu - Cy Phi Bu F Phi Bw)
        ref = fpw / (cpw + cpw * fpb - cpb * fpw)
    else:  # Eq. 26: F Phi Bw / (Cy Phi Bw)
        ref = fpw / cpw
    got = low_gain_asymptote(m, F, W, dominant_only=dominant_only, form=form)
    assert got.shape == W.shape
    # 6x6 solves away from the poles (damping >= 2 %): rounding level; 1e-10 relative
    np.testing.assert_allclose(got, ref, rtol=1e-10)


def test_low_gain_asymptote_of_an_integer_gain_is_the_float_gain():
    m = _model()
    Fi = [[0, 1, 0, 2, 0, 1]]
    got = low_gain_asymptote(m, Fi, W, dominant_only=True)
    ref = low_gain_asymptote(m, np.array(Fi, dtype=float), W, dominant_only=True)
    np.testing.assert_array_equal(got, ref)  # the same numbers: identical


def _hg_model(c_zq, c_zqd):
    # Cz Bu = c_zqd . b_u and Cy Bw = c_yqd . b_w: both exactly 1 for c_zqd = [0.5, 1.0]
    return modal_model(
        [1.0, 3.0], 0.02, [1.0, 0.5], b_w=[0.5, 2.0], c_zq=c_zq, c_zqd=c_zqd, c_yqd=[1.0, 0.25]
    )


def test_high_gain_asymptote_against_direct_responses():
    m = _hg_model([0.2, -0.1], [0.5, 1.0])
    assert (m.Cz @ m.Bu)[0, 0] == 1.0 and (m.Cy @ m.Bw)[0, 0] == 1.0  # exactly, by design
    rho, theta = 1e-4, 4e-6
    gzw, gzu = _tf(m.Cz, m.A, m.Bw, W), _tf(m.Cz, m.A, m.Bu, W)
    gyw, gyu = _tf(m.Cy, m.A, m.Bw, W), _tf(m.Cy, m.A, m.Bu, W)
    # Eq. 29 with sF = sign(Cz Bu) = +1, sH = sign(Cy Bw) = +1
    ref = gzw / (np.sqrt(rho) * gyw + np.sqrt(theta) * gzu + (gzu * gyw - gyu * gzw))
    # 4x4 solves away from the poles: rounding level, amplified by the determinant's
    # cancellation (the terms are O(1), the difference O(1e-2) here); 1e-9 relative
    np.testing.assert_allclose(high_gain_asymptote(m, rho, theta, W), ref, rtol=1e-9)


def test_high_gain_asymptote_refuses_a_position_only_performance():
    m = _hg_model([0.2, -0.1], None)  # Cz Bu = 0, Cy Bw = 1: relative degree two on z
    with pytest.raises(ValueError, match=r"Cz Bu != 0"):
        high_gain_asymptote(m, 1e-4, 1e-4, W)
