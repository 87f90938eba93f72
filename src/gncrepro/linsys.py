"""Small general numerics shared by the studies: grids, slopes, SISO zeros, relative errors.

Nothing here knows about a particular study or paper; the studies import it instead of
writing their own.
"""

from __future__ import annotations

import numpy as np

__all__ = ["log_sweep", "fit_slope", "siso_zeros", "no_rhp_zero", "rel_error", "modal_spacing"]


def log_sweep(lo: float, hi: float, points_per_decade: int) -> np.ndarray:
    """Logarithmic grid from ``lo`` to ``hi`` (both included), ``points_per_decade`` per decade.

    Returns
    -------
    ndarray, shape (max(2, round(log10(hi / lo) * points_per_decade) + 1),)
    """
    n = int(round(np.log10(hi / lo) * points_per_decade)) + 1
    return np.logspace(np.log10(lo), np.log10(hi), max(n, 2))


def fit_slope(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of ``log10 y`` against ``log10 x`` (a power law's exponent)."""
    return float(np.polyfit(np.log10(x), np.log10(y), 1)[0])


def siso_zeros(A, B, C) -> np.ndarray:
    """Finite zeros of ``C (sI - A)^-1 B`` for one input and one output (empty otherwise).

    The finite generalized eigenvalues of the Rosenbrock pencil
    ``[[A, B], [C, 0]] - s [[I, 0], [0, 0]]`` (QZ; no polynomial is formed): an eigenvalue
    counts as finite when ``|alpha| < 1e8 ||M||_1 |beta|``, which separates the infinite ones
    (``beta`` at rounding level) from every zero of a plant of this project.  Agrees with
    ``scipy.signal.ss2zpk`` to 8e-13 (relative, worst of 300 random systems of 1-11 states;
    tests/test_asymptotes.py) without importing scipy.signal (0.9 s per job).

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, 1)
    C : array_like, shape (1, n)

    Returns
    -------
    ndarray of complex, shape (nz,)
    """
    from scipy.linalg import eigvals

    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.atleast_2d(B)
    C = np.atleast_2d(C)
    if B.shape[1] != 1 or C.shape[0] != 1:
        return np.zeros(0, dtype=complex)
    n = A.shape[0]
    M = np.block([[A, B], [C, np.zeros((1, 1))]])
    E = np.zeros((n + 1, n + 1))
    E[:n, :n] = np.eye(n)
    alpha, beta = eigvals(M, E, homogeneous_eigvals=True)
    finite = (np.abs(beta) > 0) & (
        np.abs(alpha) < 1e8 * max(1.0, np.linalg.norm(M, 1)) * np.abs(beta)
    )
    return np.asarray(alpha[finite] / beta[finite], dtype=complex)


def no_rhp_zero(zeros) -> bool:
    """No zero in the open right half-plane (relative tolerance for rounding; s = 0 allowed)."""
    z = np.asarray(zeros, dtype=complex)
    scale = max(1.0, float(np.max(np.abs(z)))) if z.size else 1.0
    return bool(np.all(z.real <= 1e-9 * scale))


def rel_error(a, b, axis=None):
    """Relative error ``||a - b|| / ||b||``.

    Parameters
    ----------
    a, b : array_like
        Same shape (real or complex); with ``axis=None`` only the same number of entries
        (both are flattened, so a (1, n) gain compares with an (n,) closed form).
    axis : None, int, tuple of int or ``()``
        ``None``: one number over all entries (Frobenius); an axis or axes: the 2-norm over
        them (``np.linalg.norm``'s ``axis``); ``()``: entry by entry, ``|a - b| / |b|``.

    Returns
    -------
    float or ndarray
    """
    a = np.asarray(a)
    b = np.asarray(b)
    if axis == ():
        return np.abs(a - b) / np.abs(b)
    if axis is None:
        return float(np.linalg.norm(np.ravel(a) - np.ravel(b)) / np.linalg.norm(np.ravel(b)))
    return np.linalg.norm(a - b, axis=axis) / np.linalg.norm(b, axis=axis)


def modal_spacing(omega, zeta) -> np.ndarray:
    """Each mode's distance to its nearest neighbour in half-power bandwidths ``2 zeta omega``.

    ``(min_j |omega_i - omega_j|) / (2 zeta_i omega_i)``: large for widely spaced modes (the
    premise of Eq. 13, "the modal spacing is large"), below about 1 where neighbouring resonances
    overlap.  ``inf`` for a single or undamped mode.

    Parameters
    ----------
    omega, zeta : array_like, shape (modes,)

    Returns
    -------
    ndarray, shape (modes,)
    """
    w = np.asarray(omega, dtype=float)
    z = np.broadcast_to(np.asarray(zeta, dtype=float), w.shape)
    if w.size < 2:
        return np.full(w.shape, np.inf)
    gap = np.abs(w[:, None] - w[None, :])
    np.fill_diagonal(gap, np.inf)
    with np.errstate(divide="ignore"):
        return gap.min(axis=1) / (2.0 * z * w)
