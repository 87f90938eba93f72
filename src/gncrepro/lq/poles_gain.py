"""Choosing among the weights with the same LQR poles: the least gain ``||K||_F``.

With ``m > 1`` inputs the weights ``Q >= 0`` that give a set of poles form a family (a fibre of
the map ``Q -> poles``); their gains differ.  :func:`least_gain_on_fibre` moves along the fibre
to a local minimum of ``||K||_F^2`` (``K = R^-1 B^T P``, ``u = -K x``): a Gauss-Newton method for
the constrained least-squares problem

    min ||k(M)||^2   subject to   r(M) = 0,

with ``k = vec K`` and ``r`` the pole residuals of :mod:`gncrepro.lq.poles_newton` (``Q = L
L^T``, ``L = N M``).  Each step minimises ``||k + J_k d||^2 + mu ||d||^2`` subject to
``J_r d = -r`` (Woodbury identities keep it to ``mn x mn`` and ``n x n`` solves), is followed
by Gauss-Newton corrections back onto the fibre, and is accepted when ``||K||_F`` falls
(``mu`` adapted as in Levenberg-Marquardt).

Gain sensitivities, in the eigenbasis of ``A_cl = W Lambda W^-1`` (scaled coordinates):
``dP = W^-T X W^-1`` with ``X = -(W^T dQ W) o Xi``, ``Xi_ij = 1 / (lambda_i + lambda_j)``, so
``dK = F1 X F2`` with ``F1 = Rh Bs^T W^-T``, ``F2 = W^-1 D^-1`` and

    dK_ab = <G_ab, dQ>,   G_ab = -W diag(F1_a) Xi diag(F2_b) W^T,

then ``<G, dL L^T + L dL^T> = <(G + G^T) L, dL>``.  All ``mn`` rows cost O(m n^4).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.poles_newton import gauss_newton, scaled_problem, unknowns_from, weight_from

__all__ = ["least_gain_on_fibre", "gain_jacobian"]


def gain_jacobian(prob, D, Rh, state):
    """``k = vec K`` (row-major, (m n,)) and ``dk/dM`` ((m n, k n)) at an evaluated state."""
    W, Winv, lam, L = state["W"], state["Winv"], state["lam"], state["L"]
    Bs = prob.B
    K = (Rh @ Bs.T @ state["P"]) / D[None, :]
    F1 = Rh @ Bs.T @ Winv.T  # (m, n)
    F2 = Winv / D[None, :]  # (n, n)
    Xi = 1.0 / (lam[:, None] + lam[None, :])
    WtL = W.T @ L  # (n, n)
    rows = []
    for a in range(F1.shape[0]):
        Ta = (W * F1[a][None, :]) @ Xi  # W diag(F1_a) Xi
        # G_ab L = -Ta diag(F2_b) W^T L ; G_ab^T L = -W diag(F2_b) Ta^T L
        GL = -(Ta[None] * F2.T[:, None, :]) @ WtL[None]
        GtL = -(W[None] * F2.T[:, None, :]) @ (Ta.T @ L)[None]
        rows.append(np.einsum("pa,bpq->baq", prob.N, (GL + GtL).real))
    Jk = np.concatenate(rows, axis=0).reshape(K.size, -1)
    return K.ravel(), Jk


def _woodbury(Jk, mu, blocks):
    """``(Jk^T Jk + mu I)^-1 V`` for each ``V`` in ``blocks`` (one ``mn x mn`` solve)."""
    S = mu * np.eye(Jk.shape[0]) + Jk @ Jk.T
    V = np.hstack(blocks)
    out = (V - Jk.T @ np.linalg.solve(S, Jk @ V)) / mu
    return np.split(out, np.cumsum([b.shape[1] for b in blocks])[:-1], axis=1)


def least_gain_on_fibre(A, B, Rinv, targets, Q, *, X=None, max_steps=30, rtol=1e-4):
    """Refine ``Q`` to a local minimum of ``||K||_F`` among the weights with the same poles.

    Parameters
    ----------
    A, B, Rinv : ndarray, shapes (n, n), (n, m), (m, m)
    targets : ndarray of complex, shape (n,)
        Distinct, closed under conjugation (``Q`` places them).
    Q : ndarray, shape (n, n)
        A weight with these poles (``Q >= 0``; ``Q X = 0`` if ``X`` is given).
    X : ndarray, shape (n, k), optional
        Directions every admissible weight annihilates.
    max_steps : int
        Gauss-Newton steps at most.
    rtol : float
        Stop when an accepted step lowers ``||K||_F`` by less than this (relative).

    Returns
    -------
    Q : ndarray, shape (n, n)
        Nonnegative definite (``Q = L L^T``); its poles are verified by the caller.
    info : dict
        ``gain_norm_start``, ``gain_norm``, ``steps`` (accepted), ``stopped``
        (``"converged"``, ``"max_steps"`` or ``"no decrease"``).
    """
    prob, D, Rh = scaled_problem(A, B, Rinv, targets, X)
    M = unknowns_from(prob, D, Q)
    r, Jr, _, state = prob.evaluate(M)
    k, Jk = gain_jacobian(prob, D, Rh, state)
    g0 = g = float(np.linalg.norm(k))
    mu = 1e-3 * max(np.trace(Jk @ Jk.T) / Jk.shape[0], 1e-300)
    steps, stopped = 0, "max_steps"
    for _ in range(max_steps):
        HJr, Hk = _woodbury(Jk, mu, [Jr.T, (Jk.T @ k)[:, None]])
        Hk = Hk[:, 0]
        lam_ = np.linalg.lstsq(Jr @ HJr, r - Jr @ Hk, rcond=1e-13)[0]
        d = -(Hk + HJr @ lam_)
        M2, ok, _, _ = gauss_newton(prob, M + d.reshape(M.shape), 10)
        g2 = np.inf
        if ok:
            r2, Jr2, _, state2 = prob.evaluate(M2)
            k2, Jk2 = gain_jacobian(prob, D, Rh, state2)
            g2 = float(np.linalg.norm(k2))
        if g2 < g:
            rel = (g - g2) / g
            M, r, Jr, k, Jk, g = M2, r2, Jr2, k2, Jk2, g2
            mu = max(mu / 3, 1e-12 * max(np.trace(Jk @ Jk.T) / Jk.shape[0], 1e-300))
            steps += 1
            if rel < rtol:
                stopped = "converged"
                break
        else:
            mu *= 4
            if mu > 1e12 * max(np.trace(Jk @ Jk.T) / Jk.shape[0], 1e-300):
                stopped = "no decrease"
                break
    return weight_from(prob, D, M), {
        "gain_norm_start": g0,
        "gain_norm": g,
        "steps": steps,
        "stopped": stopped,
    }
