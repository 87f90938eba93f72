"""The iterations of the complete pole-assignment method (:mod:`gncrepro.lq.poles.newton`):
Gauss-Newton with backtracking and Levenberg-Marquardt steps of least norm on a
:class:`~gncrepro.lq.poles.newton.Problem` (residuals ``r`` of the closed-loop poles and their
Jacobian ``J`` in the unknowns ``L`` of ``Q = L L^T``), with the convergence test and the stall
detection both use.
"""

from __future__ import annotations

import numpy as np

__all__ = ["converged", "gauss_newton", "levenberg_marquardt", "STALL_WINDOW"]


def converged(r, floor, loose=1.0):
    """Every residual at its rounding floor (``loose`` times it), or below 1e-13.

    See Also
    --------
    gauss_newton : Stops with it.
    levenberg_marquardt : Stops with it.

    References
    ----------
    Golub & Van Loan, *Matrix Computations*, 4th ed., Johns Hopkins University Press (2013), Section
    7.2 (first-order eigenvalue perturbation, ``eps kappa_i ||A||``).
    """
    return bool(np.all(np.abs(r) <= np.maximum(loose * floor, 1e-13)))


#: A start is abandoned when ``||r||^2`` fell by less than a factor 2 over this many iterations.
STALL_WINDOW = 40


def _gn_step(prob, M, r, J, f, state):
    """Least-norm Gauss-Newton step, halved until ``||r||^2`` falls (Armijo, 1e-4)."""
    JJ = J @ J.T
    s = max(np.trace(JJ) / JJ.shape[0], 1e-300)
    d = (J.T @ np.linalg.solve(JJ + 1e-12 * s * np.eye(JJ.shape[0]), -r)).reshape(M.shape)
    alpha = 1.0
    for _ in range(30):
        try:
            r2, _, _, state2 = prob.evaluate(M + alpha * d, jacobian=False)
            if r2 @ r2 < (1 - 1e-4 * alpha) * f:
                return M + alpha * d, r2, state2
        except FloatingPointError:
            pass
        alpha *= 0.5
    return None


def accepted_if_lower(prob, M2, f, mu):
    """``(M2, r2, state2)`` when the residual at ``M2`` is below ``f = ||r||^2`` (the next
    step's damping, ``mu / 5``, kept in ``state2``), else ``None``; a damped step's trial.
    Raises ``FloatingPointError`` as ``prob.evaluate`` does."""
    r2, _, _, state2 = prob.evaluate(M2, jacobian=False)
    if r2 @ r2 < f:
        state2["mu"] = max(mu / 5, 1e-15)
        return M2, r2, state2
    return None


def _lm_step(prob, M, r, J, f, state):
    """Levenberg-Marquardt step, ``mu`` raised until ``||r||^2`` falls (``mu`` kept in
    ``state`` between steps)."""
    JJ = J @ J.T
    s = max(np.trace(JJ) / JJ.shape[0], 1e-300)
    mu = state.get("mu", 1e-3)
    while mu <= 1e8:
        M2 = M + (J.T @ np.linalg.solve(JJ + mu * s * np.eye(JJ.shape[0]), -r)).reshape(M.shape)
        try:
            if (step := accepted_if_lower(prob, M2, f, mu)) is not None:
                return step
        except FloatingPointError:
            pass
        mu *= 5
    return None


def _iterate(prob, M, max_iter, trace, step, last=None, window=STALL_WINDOW):
    """The Newton loop shared by :func:`gauss_newton` and :func:`levenberg_marquardt`.

    Runs while it makes progress (``||r||^2`` at least halves every :data:`STALL_WINDOW`
    iterations), at most ``max_iter`` iterations: near weights of low rank the convergence is
    linear, since the residual is quadratic in the vanishing singular values of ``L``.
    Returns ``(M, converged, iterations, max |r|)``; ``last`` (a dict), when given, receives
    the Jacobian ``J`` and the evaluated ``state`` at the returned ``M``; ``window``: the
    stall window (default :data:`STALL_WINDOW`).
    """
    try:
        r, J, floor, state = prob.evaluate(M)
    except FloatingPointError:
        return M, False, 0, np.inf
    f, history = r @ r, []
    for it in range(max_iter):
        if trace is not None:
            trace.append({"residual": float(np.abs(r).max()), "L": state["L"]})
        if converged(r, floor):
            return _done(last, J, state, (M, True, it, float(np.abs(r).max())))
        history.append(f)
        if len(history) > window and f > 0.5 * history[-window - 1]:
            return _done(last, J, state, (M, False, it, float(np.abs(r).max())))
        out = step(prob, M, r, J, f, state)
        if out is None:  # no step lowers the residual: converged to rounding, or stuck
            out = (M, converged(r, floor, loose=10.0), it, float(np.abs(r).max()))
            return _done(last, J, state, out)
        M, r, state = out
        J, floor = prob.complete(state)
        f = r @ r
    return _done(last, J, state, (M, converged(r, floor), max_iter, float(np.abs(r).max())))


def _done(last, J, state, result):
    if last is not None:
        last["J"], last["state"] = J, state
    return result


def gauss_newton(prob, M, max_iter, trace=None, last=None, window=STALL_WINDOW):
    """Least-norm Gauss-Newton steps with backtracking from ``M``.

    Each step solves ``J dM = -r`` in the least-norm sense (``dM = J^T (J J^T + 1e-12 s I)^-1
    (-r)``, ``s`` the mean diagonal; the tiny shift only matters for the exactly dependent rows
    of a touching request) and halves it until ``||r||^2`` falls.  Stopping rules, returns and
    ``last``, ``window``: :func:`_iterate`.

    See Also
    --------
    levenberg_marquardt : The damped steps tried first.
    gncrepro.lq.poles.newton.newton_weight : Its caller.

    References
    ----------
    Nocedal & Wright, *Numerical Optimization*, 2nd ed., Springer (2006), Chapter 10 (Gauss-Newton,
    least-norm steps) and Chapter 3 (backtracking, Armijo).
    """
    return _iterate(prob, M, max_iter, trace, _gn_step, last, window)


def levenberg_marquardt(prob, M, max_iter, trace=None, window=STALL_WINDOW):
    """Levenberg-Marquardt from ``M``: ``dM = J^T (J J^T + mu s I)^-1 (-r)``, ``mu`` adapted.

    The damping keeps early steps short where the Jacobian is poorly determined, which keeps
    the iteration in the basin of the start (the structural requests need it); stopping rules
    and returns: :func:`_iterate`.

    See Also
    --------
    gauss_newton : The undamped steps after a stall.

    References
    ----------
    Levenberg, "A method for the solution of certain non-linear problems in least squares", Quart.
    Appl. Math. 2(2), 164-168 (1944); Marquardt, "An algorithm for least-squares estimation of
    nonlinear parameters", J. SIAM 11(2), 431-441 (1963); Nocedal & Wright, *Numerical
    Optimization*, 2nd ed., Springer (2006), Chapter 10.
    """
    return _iterate(prob, M, max_iter, trace, _lm_step, window=window)
