"""single_input_spectral_factor (gncrepro.lq.poles.stepwise) at its edges, each result checked
by an independent LQR solve (scipy's solve_continuous_are with Q = h h^T, R = 1): one state
(D(s) a constant, the closed form Q = p^2 - a^2); D(0) = 0 (a double root of D at s = 0, kept in
N); and systems with an eigenvalue at 2 or at -2 (the sample points 1 + rho (1 + j), rho the
spectral radius, lie outside the spectrum, so (s I - A) is invertible at every one)."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.stepwise import single_input_spectral_factor


def _lqr_poles(A, b, Q):
    P = solve_continuous_are(A, b[:, None], Q, np.eye(1))
    return np.sort_complex(np.linalg.eigvals(A - np.outer(b, b) @ P))


def test_one_state_closed_form():
    # A = a, b = 1, pole p < 0: P = a + sqrt(a^2 + q) and a - P = p give q = p^2 - a^2
    Q, h = single_input_spectral_factor(np.array([[1.0]]), np.array([1.0]), np.array([-2.0]))
    assert Q.shape == (1, 1) and h.shape == (1,)
    assert Q[0, 0] == pytest.approx(3.0, rel=1e-14)  # 4 - 1, to rounding


@pytest.mark.parametrize(
    "eigs,poles",
    [
        # det A = 4 = prod of the poles: D(0) = Delta_cl(0)^2 - Delta(0)^2 = 0
        ([-1.0, -4.0], [-0.5, -8.0]),  # and D(jw) = 47.25 w^2 >= 0
        ([2.0, -1.0], [-3.0, -1.5]),  # eigenvalue 2 = 1 + rho / 2 (rho = 2)
        ([-2.0, 3.0, 0.5], [-3.0, -2.5, -1.0]),  # eigenvalue -2 = 1 - rho (rho = 3)
    ],
)
def test_poles_placed_for_edge_spectra(eigs, poles):
    n = len(eigs)
    rng = np.random.default_rng(3)
    T = np.eye(n) + 0.3 * rng.normal(size=(n, n))  # a similarity keeps the eigenvalues
    A = T @ np.diag(eigs) @ np.linalg.inv(T)
    b = rng.normal(size=n)
    Q, h = single_input_spectral_factor(A, b, np.array(poles))
    np.testing.assert_allclose(Q, np.outer(h, h), rtol=0, atol=0)  # documented: h h^T
    # the LQR poles of Q: to 1e-8 (the spectral factor's root finding and the solve)
    np.testing.assert_allclose(_lqr_poles(A, b, Q), np.sort_complex(np.array(poles)), atol=1e-8)
