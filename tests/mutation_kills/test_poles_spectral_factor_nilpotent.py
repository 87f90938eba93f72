"""single_input_spectral_factor (gncrepro.lq.poles.stepwise) for a nilpotent ``A`` (every
eigenvalue 0: chains of integrators), checked by an independent LQR solve (scipy's
solve_continuous_are with ``Q = h h^T``, ``R = 1``) and, for the double integrator, the closed
form.

The weight ``h`` is matched to ``N(s) / Delta(s)`` at ``n`` real points beyond the spectrum;
with the spectral radius 0 these must still be ``n`` distinct points (a defect found by the
mutation run: they all fell on ``s = 1``, the solve was singular, and the least-squares fallback
for uncontrollable systems returned a weight placing other poles: ``-1.23, -1.73`` for the
double integrator's request ``-1, -2``)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.stepwise import single_input_spectral_factor


def _chain(n):
    A = np.diag(np.ones(n - 1), 1)  # x1' = x2, ..., xn' = u
    b = np.zeros(n)
    b[-1] = 1.0
    return A, b


@pytest.mark.parametrize(
    "poles",
    [[-1.0, -2.0], [-1.0, -2.0, -3.0], [-0.5 + 1j, -0.5 - 1j, -2.0], [-1.0, -1.5, -2.0, -4.0]],
)
def test_chain_of_integrators_gets_its_poles(poles):
    n = len(poles)
    A, b = _chain(n)
    Q, h = single_input_spectral_factor(A, b, np.array(poles, dtype=complex))
    assert Q.shape == (n, n) and h.shape == (n,)
    np.testing.assert_array_equal(Q, np.outer(h, h))
    P = solve_continuous_are(A, b[:, None], Q, np.eye(1))
    lam = np.sort_complex(np.linalg.eigvals(A - np.outer(b, b) @ P))
    # 1e-9: the polynomial coefficients' rounding through np.roots and the 4x4 Riccati solve
    np.testing.assert_allclose(lam, np.sort_complex(np.array(poles, dtype=complex)), atol=1e-9)


def test_double_integrator_closed_form():
    # Delta_cl(s) = s^2 + 3 s + 2, Delta(s) = s^2: D(s) = (s^2+2)^2 - 9 s^2 - s^4 = 4 - 5 s^2,
    # N(s) = 2 + sqrt(5) s = h^T adj(sI - A) b = h1 + h2 s: h = (2, sqrt 5) up to sign
    A, b = _chain(2)
    Q, h = single_input_spectral_factor(A, b, np.array([-1.0, -2.0]))
    # 1e-13: np.roots of D and the 2x2 interpolation solve, to rounding
    np.testing.assert_allclose(Q, [[4.0, 2 * 5**0.5], [2 * 5**0.5, 5.0]], rtol=1e-13)
