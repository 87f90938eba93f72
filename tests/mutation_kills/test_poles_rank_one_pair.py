"""The pair move with one effective input (G~ = g g^T: gncrepro.lq.poles.moves.shift_pair's
spectral-factor branch) at the edges of its conditions, with exact-integer requests: Kalman's
2x2 condition ``n0sq = c0^2 - a0^2 >= 0`` and ``n1sq = c1^2 - 2 c0 - a1^2 + 2 a0 >= 0``
(``Delta = s^2 + a1 s + a0`` of ``Lam``, ``Delta_cl = s^2 + c1 s + c0`` of the targets) is
necessary and sufficient for one input, so a request with either clearly negative is refused,
one with both >= 0 (including exactly 0, or negative at the rounding level 1e-13) is placed; and
``(Lam, g)`` nearly uncontrollable (``|det [g, (Lam - tr Lam I) g]| <= 1e-12 ||.||^2``) is
refused. A placed move is checked against scipy's solve_continuous_are and the eigenvalues."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps

# Lam with eigenvalues 0 and 5 (a1 = -5, a0 = 0), and 1 and 3 (a1 = -4, a0 = 3)
L05 = np.array([[0.0, 1.0], [0.0, 5.0]])
L13 = np.array([[1.0, 1.0], [0.0, 3.0]])


def _place(Lam, g, mu):
    g = np.asarray(g, dtype=float)
    Pt, Qt = ps.shift_pair(Lam, np.outer(g, g), np.asarray(mu, dtype=complex), np.eye(2))
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * max(abs(w).max(), 1e-300)  # Q~ >= 0, clipped at rounding
    # the stabilizing Riccati solution for Q~: scipy's, 1e-9 relative (a well-conditioned
    # 2x2 equation; the requests near a boundary are placed to 1e-13)
    Pref = solve_continuous_are(Lam, g[:, None], Qt, np.eye(1))
    np.testing.assert_allclose(Pt, Pref, rtol=1e-9, atol=1e-9 * max(1.0, abs(Pt).max()))
    # eig(Lam - g g^T P~) = mu, 1e-6 relative (a target pair 1e-13 inside the boundary is
    # placed with its constant term off by that, the roots by up to its square root)
    ach = np.sort_complex(np.linalg.eigvals(Lam - np.outer(g, g) @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), atol=1e-6 * max(1.0, np.abs(mu).max()))
    assert abs(w[0]) <= 1e-9 * w[1]  # the spectral factor's weight h h^T: rank one
    return Pt, Qt


@pytest.mark.parametrize(
    "Lam, g, mu",
    [
        (L05, [0.0, 1.0], [-3.0, -4.0]),  # n1sq = 9 + 16 - 25 = 0 exactly, n0sq = 144
        (L05, [0.0, 1.0], [-3.0, -4.0 * (1 - 1e-13)]),  # n1sq ~ -3e-12, within 1e-12 * 49
        (L13, [0.0, 1.0], [-0.5, -6.0]),  # n0sq = 9 - 9 = 0 exactly, n1sq = 26.25
        (L13, [0.0, 1.0], [-0.5, -6.0 * (1 - 1e-13)]),  # n0sq ~ -2e-12, within 1e-12 * 42.25
        (L05, [0.0, 1e-4], [-3.0, -4.5]),  # a small input: det [g, (Lam - 5 I) g] = -1e-8
    ],
)
def test_one_input_pair_on_or_just_inside_the_boundary_is_placed(Lam, g, mu):
    _place(Lam, g, mu)


@pytest.mark.parametrize(
    "Lam, mu",
    [
        (L13, [-0.5, -5.0]),  # n0sq = 6.25 - 9 < 0, n1sq = 15.25 > 0
        (L05, [-3.0, -3.5]),  # n1sq = 42.25 - 21 - 25 < 0, n0sq = 110.25 > 0
    ],
)
def test_one_input_pair_outside_either_condition_is_refused(Lam, mu):
    with pytest.raises(ps.StepwiseFailure, match="spectral condition"):
        ps.shift_pair(Lam, np.outer([0.0, 1.0], [0.0, 1.0]), np.array(mu, complex), np.eye(2))


@pytest.mark.parametrize("c", [4e-4, 1.0, 1e3])
def test_nearly_uncontrollable_one_input_pair_is_refused(c):
    # Lam = diag(-1, 2), g = c (1, 1e-12): [g, (Lam - I) g] = c^2 [[1, 1e-12], [-2, 1e-12]] has
    # det 3e-12 c^2, 6e-13 of its squared norm 5 c^2: below the 1e-12 relative threshold at
    # every scale c (targets -3 +- j satisfy the 2x2 condition: n0sq = 96, n1sq = 11)
    Lam = np.diag([-1.0, 2.0])
    g = c * np.array([1.0, 1e-12])
    with pytest.raises(ps.StepwiseFailure, match="not controllable"):
        ps.shift_pair(Lam, np.outer(g, g), np.array([-3 + 1j, -3 - 1j]), np.eye(2))
