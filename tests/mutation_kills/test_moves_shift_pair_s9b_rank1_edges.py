"""The one-input pair move (gncrepro.lq.poles.moves.shift_pair with a rank-one ``G~``, the
closed-form spectral factor) on requests exactly at its acceptance tolerance.

The spectral condition ``n0^2 = c0^2 - a0^2 >= 0`` and ``n1^2 = c1^2 - 2 c0 - a1^2 + 2 a0 >= 0``
is tested to ``-1e-12 scale`` (``scale = max(1, |c0|, c1^2)``), and a value on that bound is
accepted (clipped to ``n = 0``): a request short of the condition by rounding is placed, up to
the miss the tolerance allows.  The two requests below are built so that ``n0^2`` or ``n1^2``
is exactly ``-1e-12 scale`` in floating point (numpy's ``det`` of the 2x2 ``Lam`` included);
each move is checked against its definition (``Q~ >= 0`` of rank one, ``P~`` scipy's
stabilizing Riccati solution for it, the targets placed)."""

import numpy as np
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps


def _check_rank_one_move(Lam, g, mu, Pt, Qt, atol):
    w = np.linalg.eigvalsh(Qt)
    assert w[0] >= -1e-12 * max(w[1], 1e-300)  # Q~ >= 0
    assert abs(w[0]) <= 1e-10 * max(w[1], 1e-300)  # of rank one (Q~ = h h^T)
    Pref = solve_continuous_are(Lam, g[:, None], Qt, np.eye(1))
    np.testing.assert_allclose(Pt, Pref, rtol=0, atol=1e-9 * max(1.0, np.abs(Pref).max()))
    ach = np.sort_complex(np.linalg.eigvals(Lam - np.outer(g, g) @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=atol)


def test_n1_on_the_tolerance_bound_is_accepted_and_placed():
    # Lam = [[0, 1], [t, 0]] (trace 0, det -t ~ -2e-12) and targets -p +- p j (p ~ 1): then
    # c1^2 - 2 c0 - a1^2 = 0 exactly and n1^2 = 2 a0 = -1e-12 * 4 p^2 = -1e-12 scale (t, p
    # chosen so that the float values are equal); n0^2 = c0^2 - a0^2 ~ 4 > 0
    t, p = 1.9999999999998743e-12, 0.9999999999999694
    Lam = np.array([[0.0, 1.0], [t, 0.0]])
    mu = np.array([complex(-p, p), complex(-p, -p)])
    n0sq, n1sq, scale = ps._spectral_condition(Lam, mu)
    assert n1sq == -1e-12 * scale and n0sq > 0  # the request is on the bound
    g = np.array([0.0, 1.0])
    Pt, Qt = ps.shift_pair(Lam, np.outer(g, g), mu, np.eye(2))
    # the clipped n1 = 0 misses c1^2 by |n1^2| = 4e-12: the targets move by ~1e-12; the
    # double-integrator-like LQR is well conditioned (1e-9 leaves the margin)
    _check_rank_one_move(Lam, g, mu, Pt, Qt, atol=1e-9)


def test_n0_on_the_tolerance_bound_is_accepted_and_placed():
    # Lam = diag(-c1/2, -2a/c1) (det a, 2.7e-6) and targets 0, -c1: c0 = 0 and n0^2 = -a^2,
    # equal in float to -1e-12 c1^2 = -1e-12 scale (c1, a chosen so); n1^2 ~ 5.5 > 0
    c1, a = 2.7142857142857144, 2.714285714285714e-06
    Lam = np.diag([-(c1 / 2), -a / (c1 / 2)])
    mu = np.array([0.0, -c1])
    n0sq, n1sq, scale = ps._spectral_condition(Lam, mu)
    assert n0sq == -1e-12 * scale and n1sq > 0  # the request is on the bound
    g = np.array([1.0, 1.0])
    Pt, Qt = ps.shift_pair(Lam, np.outer(g, g), mu, np.eye(2))
    # with n0 clipped to 0 the closed loop keeps |c0| = |a0| = a instead of 0: the target 0
    # is missed by a / c1 ~ 1e-6 (the miss the tolerance sqrt(1e-12 scale) allows), 2e-6
    # leaves the margin
    _check_rank_one_move(Lam, g, mu, Pt, Qt, atol=2e-6)
