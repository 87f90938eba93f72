"""``single_input_spectral_factor`` reads the target poles in double precision whatever their
dtype (mutation kills, review of tests/equivalent_mutants.md: the entry argued that the
``dtype=complex`` of the poles makes no difference for a real or complex input; true for float64
and complex128, but ``np.poly`` computes in its argument's dtype: complex64 poles would give
single-precision coefficients, longdouble poles extended-precision ones, which ``np.roots``,
a ``numpy.linalg`` eigenvalue problem, then refuses).

Poles given as complex64 or longdouble hold exactly representable double values: the weight is
that of the complex128 poles, bit for bit, and it places the poles (scipy's Riccati solution).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import single_input_spectral_factor

LD = np.longdouble


def _problem():
    rng = np.random.default_rng(11)
    A, b = rng.normal(size=(3, 3)), rng.normal(size=(3, 1))
    C = rng.normal(size=(1, 3))
    P0 = solve_continuous_are(A, b, C.T @ C + 0.1 * np.eye(3), np.eye(1))
    p = np.linalg.eigvals(A - b @ b.T @ P0)  # LQR poles of a weight: reachable
    return A, b, p.astype(np.complex64).astype(complex)  # values exact in single precision


def _places(A, b, Q, p):
    P = solve_continuous_are(A, b, Q, np.eye(1))
    got = np.sort_complex(np.linalg.eigvals(A - b @ b.T @ P))
    # a well-conditioned 3-state CARE: 1e-7 covers the Riccati and eigenvalue rounding
    np.testing.assert_allclose(got, np.sort_complex(p), rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("dtype", [np.complex64, LD])
def test_poles_of_another_dtype_give_the_double_precision_weight(dtype):
    A, b, p = _problem()
    if dtype is LD:
        if np.finfo(LD).nmant <= np.finfo(float).nmant:
            pytest.skip("longdouble is float64 here")
        A, b = np.diag([-1.0, 2.0, 0.5]), np.array([1.0, 0.7, -0.4])
        p = np.array([-1.5, -2.5, -0.75])  # real LQR poles of this plant (|p| > |lambda|)
        q = p.astype(LD)
    else:
        q = p.astype(np.complex64)
    Q, h = single_input_spectral_factor(A, b, p)
    Q2, h2 = single_input_spectral_factor(A, b, q)
    assert h2.dtype == np.float64
    np.testing.assert_array_equal(h2, h)
    np.testing.assert_array_equal(Q2, Q)
    _places(A, b.reshape(-1, 1), Q2, p)
