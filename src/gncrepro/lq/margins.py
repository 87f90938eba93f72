"""Stability margins of feedback loops, in one place: gain, phase and return difference.

The margins of one loop (:class:`LoopMargins`, :func:`siso_margins`, :func:`loop_margins`,
:func:`frequency_grid`) live in :mod:`gncrepro.lq.loop_margins` and are re-exported here; the
conventions (negative feedback, the loop broken at the plant input) are stated there.

:func:`state_feedback_margins` gives, for ``u = -K x`` with several inputs, the smallest
singular value of the return difference ``I + L(jw)`` (refined, not just gridded; an LQR with
``R = rho I`` has it >= 1) and each loop's margins with the other loops closed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gncrepro.lq.loop_margins import (
    LoopMargins,
    frequency_grid,
    loop_margins,
    off_undamped_modes,
    siso_margins,
    user_grid,
)
from gncrepro.validation import real_matrix, square_matrix

__all__ = [
    "LoopMargins",
    "FeedbackMargins",
    "siso_margins",
    "loop_margins",
    "return_difference_minimum",
    "state_feedback_margins",
    "frequency_grid",
]


@dataclass(frozen=True)
class FeedbackMargins:
    """Robustness of a multi-input state feedback ``u = -K x`` (``K = R^-1 B^T P`` for an LQR).

    Attributes
    ----------
    sigma_min : float
        ``min over w of sigma_min(I + K (jwI - A)^-1 B)``, refined between grid points.
    omega_sigma_min : float
        Where that minimum is attained (rad/s; ``inf`` for the high-frequency limit).
    omega : ndarray, shape (N,)
        The grid used.
    sigma_curve : ndarray, shape (N,)
        ``sigma_min(I + L(jw))`` on the grid.
    loops : list of LoopMargins, length m
        Loop ``i`` broken, the other loops closed.

    See Also
    --------
    state_feedback_margins : Computes it.
    gncrepro.lq.loop_margins.LoopMargins : The margins of one loop.

    References
    ----------
    Safonov & Athans, IEEE Trans. Autom. Control 22 (1977); the seed's first note, Conclusions.
    """

    sigma_min: float
    omega_sigma_min: float
    omega: np.ndarray
    sigma_curve: np.ndarray
    loops: list

    def to_dict(self) -> dict:
        """The fields by name, ``loops`` as their ``to_dict()`` (arrays kept as ndarrays)."""
        return {
            "sigma_min": self.sigma_min,
            "omega_sigma_min": self.omega_sigma_min,
            "omega": self.omega,
            "sigma_curve": self.sigma_curve,
            "loops": [lp.to_dict() for lp in self.loops],
        }


def _sigma_min(A, B, K, w):
    w = np.atleast_1d(np.asarray(w, dtype=float))
    n, m = B.shape
    S = 1j * w[:, None, None] * np.eye(n)[None] - A[None]
    X = np.linalg.solve(S, np.broadcast_to(B, (w.size, n, m)))
    return np.linalg.svd(np.eye(m)[None] + K[None] @ X, compute_uv=False).min(axis=1)


def return_difference_minimum(A, B, K, omega=None, n_refine: int = 3):
    """Smallest singular value of the return difference ``I + K (jwI - A)^-1 B`` over ``w >= 0``.

    Refined between grid points (not just gridded); the loop is ``u = -K x`` broken at the plant
    input.

    Parameters
    ----------
    A, B, K : array_like, shapes (n, n), (n, m), (m, n)
        The plant and the gain of ``u = -K x``.
    omega : array_like, shape (N,), optional
        Grid (default :func:`frequency_grid` of the open- and closed-loop eigenvalues; a user's
        is checked by :func:`gncrepro.lq.loop_margins.user_grid`); ``0`` leaves it when ``A``
        is singular (an eigenvalue within ``1e-12 max(1, max |A_ij|)`` of 0), and so do the
        frequencies of undamped modes of ``A``, where ``jwI - A`` is singular (with
        ``s = max(1, max |eig A|)``: an eigenvalue of magnitude above ``1e-12 s`` and real part
        within ``1e-12 s`` of 0; every point within ``1e-12 s`` of its ``|Im|`` leaves).
    n_refine : int
        How many of the lowest local minima on the grid are refined by a bounded scalar
        search in ``log w`` between their neighbours.

    Returns
    -------
    sigma : float
        The minimum (the high-frequency limit 1 included for strictly proper loops).
    w : float
        Where it is attained (``inf`` for the limit).
    omega : ndarray, shape (N,)
    curve : ndarray, shape (N,)
        ``sigma_min`` on ``omega``.

    Raises
    ------
    ValueError
        Naming the argument: ``A`` not square, ``B`` or ``K`` of the wrong shape, non-finite
        entries; ``omega`` not a grid of finite frequencies ``>= 0``, or none left to evaluate.

    See Also
    --------
    state_feedback_margins : This and each loop's margins.
    gncrepro.lq.riccati.lqr : An LQR gain, whose return difference has ``sigma_min >= 1`` for
        ``R = rho I``.

    References
    ----------
    The return-difference inequality of an LQR, ``(I + L(jw))^H R (I + L(jw)) >= R``: Kalman,
    "When is a linear control system optimal?", J. Basic Eng. 86 (1964); multiloop margins from
    it: Safonov & Athans, IEEE Trans. Autom. Control 22 (1977).  The first note of the seed
    (its Conclusions) keeps ``Q >= 0`` for these margins.

    Examples
    --------
    An LQR gain (``Q = I``, ``R = 1``) of a double integrator has ``sigma_min >= 1``, with
    equality at high frequency:

    >>> import numpy as np
    >>> from gncrepro.lq.riccati import lqr
    >>> A = np.array([[0.0, 1.0], [0.0, 0.0]]); B = np.array([[0.0], [1.0]])
    >>> K, _, _ = lqr(A, B, np.eye(2), np.eye(1))
    >>> sigma, w, _, _ = return_difference_minimum(A, B, K)
    >>> sigma, w
    (1.0, inf)
    """
    A = square_matrix("A", A)
    B = real_matrix("B", B, rows=A.shape[0])
    K = real_matrix("K", K, rows=B.shape[1], cols=A.shape[0])
    ev = np.linalg.eigvals(A)
    if omega is None:
        omega = frequency_grid(ev, np.linalg.eigvals(A - B @ K))
    else:
        omega = user_grid(omega)
    if np.abs(ev).min() <= 1e-12 * max(1.0, np.abs(A).max()):
        omega = omega[omega > 0]  # jwI - A is singular at w = 0
    omega = off_undamped_modes(omega, ev, max(1.0, np.abs(ev).max()))
    if omega.size == 0:
        raise ValueError(
            "omega holds no frequency away from A's undamped modes (where jwI - A is singular)"
        )
    curve = _sigma_min(A, B, K, omega)
    best, wbest = 1.0, np.inf
    j = int(np.argmin(curve))
    if curve[j] < best:
        best, wbest = float(curve[j]), float(omega[j])
    interior = np.nonzero((curve[1:-1] <= curve[:-2]) & (curve[1:-1] <= curve[2:]))[0] + 1
    for j in interior[np.argsort(curve[interior])][:n_refine]:
        lo, hi = omega[j - 1], omega[j + 1]
        if lo <= 0:
            lo = min(omega[j], hi) * 1e-3
        from scipy.optimize import minimize_scalar

        res = minimize_scalar(
            lambda u: _sigma_min(A, B, K, np.exp(u))[0],
            bounds=(np.log(lo), np.log(hi)),
            method="bounded",
            options={"xatol": 1e-10},
        )
        if res.fun < best:
            best, wbest = float(res.fun), float(np.exp(res.x))
    return best, wbest, omega, curve


def state_feedback_margins(A, B, K, omega=None) -> FeedbackMargins:
    """Return-difference minimum and per-loop margins of ``u = -K x``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    K : array_like, shape (m, n)
        The gain of ``u = -K x`` (an LQR's ``K = R^-1 B^T P``).
    omega : array_like, shape (N,), optional
        Grid for the return-difference curve (see :func:`return_difference_minimum`).

    Returns
    -------
    FeedbackMargins
        ``loops[i]`` is :func:`siso_margins` of loop ``i`` with the other loops closed,
        ``L_i(s) = K_i (sI - A + B_o K_o)^-1 B_i``.  LQR with ``R = rho I`` guarantees
        ``sigma_min >= 1``, hence ``gain_margin_down <= 1/2``, ``gain_margin_up = inf`` and
        ``phase_margin_deg >= 60`` in every loop.

    Raises
    ------
    ValueError
        Naming the argument: ``A`` not square, ``B`` or ``K`` of the wrong shape, non-finite
        entries.

    See Also
    --------
    return_difference_minimum, siso_margins
    gncrepro.lq.poles.lqr_pole_assignment : Gains with ``Q >= 0`` (the first note's method),
        whose margins this checks.
    control.stability_margins : python-control's margins of one loop.

    References
    ----------
    Safonov & Athans, "Gain and phase margin for multiloop LQG regulators", IEEE Trans. Autom.
    Control 22 (1977); the seed's first note, Conclusions ("large gain and phase margins" from
    ``Q >= 0``).

    Examples
    --------
    The two-input LQR of two decoupled integrators (``Q = I``, ``R = I``, ``K = I``): each loop
    is ``1/s`` with the other closed, phase margin 90 deg, no upper gain margin:

    >>> import numpy as np
    >>> fm = state_feedback_margins(np.zeros((2, 2)), np.eye(2), np.eye(2))
    >>> round(fm.sigma_min, 6), [round(lp.phase_margin_deg, 6) for lp in fm.loops]
    (1.0, [90.0, 90.0])
    >>> [lp.gain_margin_up for lp in fm.loops], [lp.gain_margin_down for lp in fm.loops]
    ([inf, inf], [0.0, 0.0])
    """
    A = square_matrix("A", A)
    B = real_matrix("B", B, rows=A.shape[0])
    K = real_matrix("K", K, rows=B.shape[1], cols=A.shape[0])
    n, m = B.shape
    if A.shape != (n, n) or K.shape != (m, n):
        raise ValueError(f"need A ({n}, {n}), K ({m}, {n}); got {A.shape}, {K.shape}")
    sig, wsig, omega, curve = return_difference_minimum(A, B, K, omega)
    loops = []
    for i in range(m):
        o = [j for j in range(m) if j != i]
        Ai = A - B[:, o] @ K[o, :]
        loops.append(siso_margins(Ai, B[:, [i]], K[[i], :]))
    return FeedbackMargins(sig, wsig, omega, curve, loops)
