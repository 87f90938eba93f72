"""General linear-systems helpers (gncrepro.linsys)."""

import warnings

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.signal import ss2zpk

from gncrepro.linsys import siso_zeros


def test_siso_zeros_agree_with_scipy_signal_on_random_systems():
    """The Rosenbrock-pencil zeros against scipy.signal.ss2zpk (an independent, polynomial
    route) on 300 random systems of 1-11 states: same count, same values to 1e-10 relative
    (measured worst 8e-13; ss2zpk's polynomial roots carry the larger rounding)."""
    rng = np.random.default_rng(0)
    for _ in range(300):
        n = int(rng.integers(1, 12))
        A, B, C = rng.normal(size=(n, n)), rng.normal(size=(n, 1)), rng.normal(size=(1, n))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = np.asarray(ss2zpk(A, B, C, np.zeros((1, 1)))[0], dtype=complex)
        z = siso_zeros(A, B, C)
        assert z.shape == ref.shape
        if ref.size:
            d = np.abs(ref[:, None] - z[None, :])
            r, c = linear_sum_assignment(d)
            assert d[r, c].max() <= 1e-10 * max(1.0, np.abs(ref).max())


def test_siso_zeros_closed_forms():
    """A mode q'' + 2 zeta w q' + w^2 q = u: position output, no finite zero (relative degree
    2); rate output, one zero at s = 0; output q' + a q, one zero at -a.  Multi-input: empty."""
    w, z = 3.0, 0.01
    A = np.array([[0.0, 1.0], [-(w**2), -2 * z * w]])
    B = np.array([[0.0], [1.0]])
    assert siso_zeros(A, B, [[1.0, 0.0]]).size == 0
    np.testing.assert_allclose(siso_zeros(A, B, [[0.0, 1.0]]), [0.0], atol=1e-14)
    np.testing.assert_allclose(siso_zeros(A, B, [[0.7, 1.0]]), [-0.7], rtol=1e-13)
    assert siso_zeros(A, np.eye(2), [[1.0, 0.0]]).size == 0
