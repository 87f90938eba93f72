"""Systems shared by the rescue kill tests (test_poles_rescue*.py): LQR-reachable targets of a
random system, and a weight that annihilates a direction, with the check of a weight's poles
by scipy's Riccati solver (independent of the library)."""

import numpy as np
from scipy.linalg import solve_continuous_are


def canonical(tg):
    """The targets in the library's order: real ones, then each pair's upper then lower half."""
    return np.concatenate([tg[tg.imag == 0], tg[tg.imag > 0], np.conj(tg[tg.imag > 0])])


def lqr_system(seed=1, n=4, m=2):
    """``A, B, Q0, tg``: a random system and the closed-loop poles of its LQR for a random
    ``Q0 >= 0`` (``R = I``), so the targets are reachable by construction."""
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
    C = rng.normal(size=(n, n))
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, np.eye(m))
    return A, B, Q0, canonical(np.linalg.eigvals(A - B @ B.T @ P0))


def touching_system(rng):
    """``A, B, Q0, X, tg`` drawn from ``rng`` (4 states, 2 inputs): a weight with ``Q0 X = 0``
    (``C``'s columns made orthogonal to ``X``) and its LQR poles."""
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    X = rng.normal(size=(4, 1))
    C = rng.normal(size=(4, 3))
    C -= X @ np.linalg.lstsq(X, C, rcond=None)[0]
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, np.eye(2))
    return A, B, Q0, X, canonical(np.linalg.eigvals(A - B @ B.T @ P0))


def pole_error(A, B, Q, tg):
    """Largest relative distance between scipy's LQR poles of ``Q`` and the targets (both
    ways)."""
    P = solve_continuous_are(A, B, Q, np.eye(B.shape[1]))
    lam = np.linalg.eigvals(A - B @ B.T @ P)
    err = np.abs(lam[:, None] - tg[None, :]) / np.maximum(1, abs(tg))[None, :]
    return max(err.min(axis=0).max(), err.min(axis=1).max())
