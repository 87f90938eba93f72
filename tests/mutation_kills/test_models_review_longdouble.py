"""``modal_responses`` computes in double precision also for extended-precision
(``numpy.longdouble``) damping ratios and output coefficients (mutation kills, review of
tests/equivalent_mutants.md).

A ``longdouble`` array holding float64 values is the same input as the float64 array; the
function converts ``zeta``, ``c_q`` and ``c_qd`` to float64, so the result is the complex128
array of the float64 call, bit for bit (left unconverted, the arithmetic would run in extended
precision and return complex256). The values are checked against the modal closed form too.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.models.response import modal_responses

LD = np.longdouble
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


@pytest.mark.skipif(np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64")
@pytest.mark.parametrize("name", ["omega_n", "zeta", "b", "c_q", "c_qd", "omega"])
def test_one_extended_precision_argument(name):
    a = dict(ARGS)
    a[name] = ARGS[name].astype(LD)
    got = modal_responses(**a)
    ref = modal_responses(**ARGS)
    assert got.dtype == np.complex128
    np.testing.assert_array_equal(got, ref)
    # the closed form summed in another order: rounding level of well-separated poles
    np.testing.assert_allclose(got[0], _closed_form(ARGS), rtol=1e-12)
