"""Levenberg-Marquardt with geodesic acceleration, for residual maps whose curvature stalls
the first-order steps of :mod:`gncrepro.lq.poles.iterate`.

Why
---
Near a weight with closed-loop poles of very different sizes the residual map ``M -> r`` of
:class:`~gncrepro.lq.poles.problem.Problem` is strongly curved along the directions a
Gauss-Newton step takes: on scipy's 5-state test system (a Jordan chain at 0) with the LQR
poles of ``Q ~ 1e-6`` as targets, the slow poles move like ``q^(1/6)`` (a Butterworth pattern
of a chain of three integrators), the Jacobian's singular values span 376 to 7.7e-5, and the
full least-norm step lands at ``||r|| = 9.6e-7`` where the linear model predicts 1.1e-8.
Backtracking then takes a tenth of each step; the residual falls by about 1% an iteration,
and the stall rule stops the iteration at ``max |r| = 1.4e-8`` (a true miss: confirmed in
60-digit arithmetic, not rounding).

The method
----------
With the damped least-norm step ``v = -J^T (J J^T + mu s I)^-1 r`` the second directional
derivative ``r''(v, v)`` is taken by one extra evaluation, ``r''_v ~ (2 / h) ((r(M + h v) -
r(M)) / h - J v)`` (``h`` = :data:`FD_STEP`), and the step is ``v + a / 2`` with the
acceleration ``a = -J^T (J J^T + mu s I)^-1 r''_v``: the second-order (geodesic) term of the
path along which the residual falls linearly.  The step is taken when ``||a|| <= ALPHA ||v||``
(the expansion is still a good model) and ``||r||^2`` falls; otherwise ``mu`` grows.  The loop
and its stopping rules are those of :func:`gncrepro.lq.poles.iterate.gauss_newton`.  On the
case above it reaches the rounding floor (4.9e-13) in 95 iterations from the stalled weight.

Sign convention: ``u = -K x``, ``K = R^-1 B^T P`` (the residual map's).

References
----------
Transtrum & Sethna, "Improvements to the Levenberg-Marquardt algorithm for nonlinear
least-squares minimization", arXiv:1201.5885 (2012) (geodesic acceleration, the acceptance
ratio ``||a|| / ||v|| <= 0.75``); Transtrum, Machta & Sethna, "Geometry of nonlinear least
squares with applications to sloppy models and optimization", Phys. Rev. E 83, 036701 (2011).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.poles.iterate import STALL_WINDOW, _iterate, accepted_if_lower

__all__ = ["ALPHA", "FD_STEP", "geodesic_levenberg_marquardt"]

#: Largest ``||a|| / ||v||`` (acceleration over velocity) of an accepted step (Transtrum &
#: Sethna's value).
ALPHA = 0.75
#: Finite-difference step, as a fraction of ``v``, of the second directional derivative.
FD_STEP = 0.1


def _geodesic_step(prob, M, r, J, f, state):
    """Geodesic-accelerated Levenberg-Marquardt step, ``mu`` raised until it is accepted
    (``mu`` kept in ``state`` between steps); None when no ``mu <= 1e8`` gives one."""
    JJ = J @ J.T
    s = max(np.trace(JJ) / JJ.shape[0], 1e-300)
    mu = state.get("mu", 1e-3)
    eye = np.eye(JJ.shape[0])
    while mu <= 1e8:
        try:
            S = np.linalg.inv(JJ + mu * s * eye)
        except np.linalg.LinAlgError:
            mu *= 5
            continue
        v = -(J.T @ (S @ r))
        try:
            rh, _, _, _ = prob.evaluate(M + FD_STEP * v.reshape(M.shape), jacobian=False)
            rvv = (2.0 / FD_STEP) * ((rh - r) / FD_STEP - J @ v)
            a = -(J.T @ (S @ rvv))
            if np.linalg.norm(a) <= ALPHA * np.linalg.norm(v):
                M2 = M + (v + 0.5 * a).reshape(M.shape)
                if (step := accepted_if_lower(prob, M2, f, mu)) is not None:
                    return step
        except FloatingPointError:
            pass
        mu *= 5
    return None


def geodesic_levenberg_marquardt(prob, M, max_iter, trace=None, window=STALL_WINDOW):
    """Levenberg-Marquardt with geodesic acceleration from ``M`` (see the module).

    Parameters
    ----------
    prob : gncrepro.lq.poles.problem.Problem
        The residual map (``evaluate`` and ``complete``).
    M : ndarray, shape (k, n)
        The start (``L = N M``, ``Q_s = L L^T``).
    max_iter : int
        Iterations at most (each costs three evaluations and a Jacobian).
    trace : list, optional
        Receives ``residual`` and ``L`` per iteration.
    window : int
        Stall window (:func:`gncrepro.lq.poles.iterate.gauss_newton`).

    Returns
    -------
    M : ndarray, shape (k, n)
    converged : bool
        Every ``|r_k|`` at its rounding floor.
    iterations : int
    residual : float
        ``max |r_k|`` at the returned ``M``.

    See Also
    --------
    gncrepro.lq.poles.iterate.levenberg_marquardt : The first-order steps.
    gncrepro.lq.poles.rescue.rescued_weight : Uses it in the polish.

    References
    ----------
    Transtrum & Sethna, "Improvements to the Levenberg-Marquardt algorithm for nonlinear
    least-squares minimization", arXiv:1201.5885 (2012).
    """
    return _iterate(prob, M, max_iter, trace, _geodesic_step, window=window)
