"""``modal_responses`` computes in double precision whatever the arguments' dtype, and is the
modal closed form ``sum_i (c_q,i + c_qd,i s) b_i / (s^2 + 2 zeta_i omega_i s + omega_i^2)``
(mutation kills)."""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.models.response import modal_responses

F32 = np.float32
ARGS = dict(
    omega_n=np.array([[0.7, 2.3]]),
    zeta=np.array([[0.013, 0.05]]),
    b=np.array([[1.3, -0.4], [0.6, 0.9]]),
    c_q=np.array([[0.8, 0.1]]),
    c_qd=np.array([[0.45, -0.3]]),
    omega=np.array([0.31, 0.69, 2.2, 5.1]),
)


def _closed_form(a):
    s = 1j * a["omega"]
    g = np.zeros((s.size, 1, 2), dtype=complex)
    for i in range(2):
        wn, zn = a["omega_n"][0, i], a["zeta"][0, i]
        num = a["c_q"][0, i] + a["c_qd"][0, i] * s
        g[:, 0, :] += (num / (s**2 + 2 * zn * wn * s + wn**2))[:, None] * a["b"][i][None, :]
    return g


@pytest.mark.parametrize("name", list(ARGS))
def test_one_single_precision_argument(name):
    a32 = dict(ARGS)
    a32[name] = ARGS[name].astype(F32)
    a64 = dict(a32)
    a64[name] = a32[name].astype(float)
    got = modal_responses(**a32)
    ref = modal_responses(**a64)
    assert got.dtype == np.complex128 and got.shape == (1, 4, 1, 2)
    # the same float64 numbers: equal to the last bits (float32 arithmetic: ~1e-7); 1e-13
    np.testing.assert_allclose(got, ref, rtol=1e-13, atol=0)
    # the closed form, term by term (rounding level, away from the resonances; 1e-12)
    np.testing.assert_allclose(got[0], _closed_form(a64), rtol=1e-12)
