"""Step-wise pole shifting: the fast path of :func:`gncrepro.lq.poles.assign.lqr_pole_assignment`.

Method (pole shifting in the spirit of Solheim 1972 and the pole-shifting work after it):
move one real eigenvalue, or one complex pair / two real eigenvalues together, at a time.
For the current closed loop ``A_k`` take a real basis ``W`` (n x d, d = 1 or 2, orthonormal)
of the *left* invariant subspace of the eigenvalues to move, so ``W^T A_k = Lam W^T``.  With
``G = B R^-1 B^T`` and ``G~ = W^T G W``, a weight ``Q_k = W Q~ W^T`` gives the Riccati solution
``P_k = W P~ W^T`` where ``P~`` solves the d x d equation

    Lam^T P~ + P~ Lam + Q~ - P~ G~ P~ = 0,

and only the chosen eigenvalues move, to ``eig(Lam - G~ P~)``; every other eigenvalue keeps its
right eigenvector.  Since ``P1 + P2`` solves the Riccati equation of ``(A, Q1 + Q2)`` whenever
``P1`` solves it for ``(A, Q1)`` and ``P2`` for ``(A - G P1, Q2)``, the steps add up:
``Q = sum Q_k >= 0`` (each ``Q~ >= 0``) and ``P = sum P_k`` is the stabilizing solution for
``(A, Q)`` once all poles are stable.

The d x d inverse problems (the moves) are in :mod:`gncrepro.lq.poles.moves`.

The method is not complete: one block at a time cannot reach every pole set an LQR can have
(a coupled weight can, for instance, lower a modal frequency slightly).  A failed step raises
:class:`StepwiseFailure`, which is *not* a proof of infeasibility; the caller then runs the
complete method (:mod:`gncrepro.lq.poles.newton`).  :func:`single_input_spectral_factor` is
the closed form of the single-input case, independent of both (used as a check).

Sign convention: ``u = -K x``, ``K = R^-1 B^T P``.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.poles.feasibility import InfeasiblePolesError
from gncrepro.lq.poles.kernels import eig_right
from gncrepro.lq.poles.moves import StepwiseFailure, shift_pair, shift_real

__all__ = ["StepwiseFailure", "stepwise_weight", "single_input_spectral_factor"]


def _split(values, tol):
    real = sorted([v.real for v in values if abs(v.imag) <= tol], key=abs)
    pairs = sorted([v for v in values if v.imag > tol], key=abs)
    return real, pairs


def _plan(ev, targets, tol):
    """Blocks ``(eigs, targets)`` with 1 or 2 eigenvalues each (complex as conj pairs)."""
    er, ec = _split(ev, tol)
    tr, tc = _split(targets, tol)
    blocks = []
    # complex targets <-> complex eigen pairs, by magnitude order
    k = min(len(tc), len(ec))
    for e, t in zip(ec[:k], tc[:k], strict=True):
        blocks.append(([e, np.conj(e)], [t, np.conj(t)]))
    tc, ec = tc[k:], ec[k:]
    # leftover complex targets take the two real eigenvalues of largest magnitude
    for t in tc:
        if len(er) < 2:
            raise StepwiseFailure("not enough real eigenvalues to form a complex target pair")
        e2 = [er.pop(), er.pop()]
        blocks.append(([complex(e2[0]), complex(e2[1])], [t, np.conj(t)]))
    # leftover complex eigen pairs go to the two real targets of largest magnitude
    for e in ec:
        if len(tr) < 2:
            raise StepwiseFailure("not enough real targets for a complex eigenvalue pair")
        t2 = [tr.pop(), tr.pop()]
        blocks.append(([e, np.conj(e)], [complex(t2[0]), complex(t2[1])]))
    # reals <-> reals, sorted by magnitude (the order that best satisfies mu <= -|lam|)
    for e, t in zip(er, tr, strict=True):
        blocks.append(([complex(e)], [complex(t)]))
    return blocks


def _left_basis(Ak, eigs, tol):
    """Orthonormal real basis W of the left invariant subspace of ``eigs`` and Lam = W^T Ak W."""
    ev, U = eig_right(np.asarray_chkfinite(Ak.T))
    cols = []
    used = set()
    for e in eigs:
        if e.imag < -tol:
            continue  # represented by its conjugate
        d = np.abs(ev - e)
        d[list(used)] = np.inf
        j = int(np.argmin(d))
        used.add(j)
        u = U[:, j]
        if abs(e.imag) > tol:
            cols += [u.real, u.imag]
        else:
            cols.append(np.real_if_close(u * np.exp(-1j * np.angle(u[np.argmax(np.abs(u))]))).real)
    W, _ = np.linalg.qr(np.column_stack(cols))
    Lam = W.T @ Ak @ W
    return W, Lam, ev[list(used)]


def stepwise_weight(A, B, Rinv, targets):
    """The step-wise shifts; returns ``(Q, P, steps)`` or raises :class:`StepwiseFailure`.

    ``Q`` (n, n) is the sum of the steps' ``W Q~ W^T`` and ``P`` the sum of their Riccati
    solutions (the stabilizing solution for ``Q`` once every step succeeded).

    See Also
    --------
    gncrepro.lq.poles.moves.shift_real : The 1 x 1 move.
    gncrepro.lq.poles.moves.shift_pair : The 2 x 2 move.
    gncrepro.lq.poles.newton.newton_weight : The complete method when a step fails.

    References
    ----------
    Solheim, "Design of optimal control systems with prescribed eigenvalues", Int. J. Control 15(1),
    143-160 (1972); The seed's first note (LQR pole assignment with ``Q >= 0``), its Conclusions.
    """
    n = A.shape[0]
    G = B @ Rinv @ B.T
    scale = max(1.0, np.abs(targets).max(), np.abs(np.linalg.eigvals(A)).max())
    tol = 1e-9 * scale
    blocks = _plan(np.linalg.eigvals(A), targets, tol)
    Ak = A.copy()
    Ptot = np.zeros((n, n))
    Qtot = np.zeros((n, n))
    steps = []
    for eigs, tgts in blocks:
        W, Lam, found = _left_basis(Ak, eigs, tol)
        Gt = W.T @ G @ W
        if W.shape[1] == 1:
            lam = float(Lam[0, 0])
            mu = float(tgts[0].real)
            if abs(lam - mu) <= 1e-14 * scale:
                continue
            Pt, Qt = shift_real(lam, mu, float(Gt[0, 0]))
        else:
            cur = np.sort_complex(np.linalg.eigvals(Lam))
            if np.allclose(cur, np.sort_complex(np.array(tgts)), rtol=0, atol=1e-14 * scale):
                continue
            Pt, Qt = shift_pair(Lam, Gt, np.array(tgts), Rinv @ B.T @ W)
        Pk = W @ Pt @ W.T
        Ptot += Pk
        Qtot += W @ Qt @ W.T
        Ak = Ak - G @ Pk
        steps.append(
            {
                "eigenvalues": list(found),
                "targets": list(tgts),
                "eig_q_step": np.linalg.eigvalsh(Qt).tolist(),
            }
        )
    return Qtot, Ptot, steps


def single_input_spectral_factor(A, b, poles):
    """Closed-form weight for a single-input system (Kalman's inverse LQR problem).

    With ``Delta(s) = det(sI - A)`` and ``Delta_cl(s) = prod(s - p_i)``, the poles are LQR
    poles for ``Q = h h^T``, ``R = 1`` iff ``D(s) = Delta_cl(s) Delta_cl(-s) - Delta(s)
    Delta(-s)`` factors as ``N(s) N(-s)`` with ``N(s) = h^T adj(sI - A) b`` (``D(jw) >= 0``).
    ``N`` takes the left-half-plane root of each pair ``+-z`` of ``D``; ``h`` matches ``N`` at
    ``n`` real sample points.  Independent of :func:`lqr_pole_assignment` (used as its check).

    Parameters
    ----------
    A : array_like, shape (n, n)
    b : array_like, shape (n,) or (n, 1)
    poles : array_like, shape (n,)

    Returns
    -------
    Q : ndarray, shape (n, n)
        ``h h^T``.
    h : ndarray, shape (n,)

    See Also
    --------
    gncrepro.lq.poles.lqr_pole_assignment : Uses it for one input.
    gncrepro.lq.poles.feasibility.return_difference_check : The condition ``D(jw) >= 0``.

    References
    ----------
    Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60 (1964) (the
    inverse problem of one input); Kwakernaak & Sivan, *Linear Optimal Control Systems*,
    Wiley-Interscience (1972); Anderson & Moore, *Optimal Control: Linear Quadratic Methods*,
    Prentice Hall (1990) (spectral factorisation).
    """
    A = np.asarray(A, dtype=float)
    b = np.asarray(b, dtype=float).reshape(-1)
    n = A.shape[0]

    def mirror(c):  # coefficients of p(-s), highest power first
        deg = len(c) - 1
        return np.array([ci * (-1) ** (deg - i) for i, ci in enumerate(c)])

    d_ol = np.real(np.poly(A))
    d_cl = np.real(np.poly(np.asarray(poles, dtype=complex)))
    D = np.polysub(np.polymul(d_cl, mirror(d_cl)), np.polymul(d_ol, mirror(d_ol)))
    D = np.trim_zeros(np.where(np.abs(D) <= 1e-12 * np.abs(D).max(), 0.0, D), "f")
    deg = len(D) - 1
    if deg % 2:
        raise ValueError("D(s) is not even: the targets are not closed under conjugation")
    k = deg // 2
    lead = D[0] * (-1) ** k
    if lead < 0:
        raise InfeasiblePolesError(
            "D(jw) < 0 at high frequency: no Q >= 0 gives these poles (return-difference condition)"
        )
    roots = np.roots(D)
    half = sorted(roots, key=lambda z: (z.real, z.imag))[:k]  # the left half of each +-z pair
    N = np.sqrt(lead) * np.real(np.poly(half)) if k else np.array([np.sqrt(lead)])
    # n distinct real points beyond the spectrum (spacing at least 1: a nilpotent A, spectral
    # radius 0, would otherwise put all n at s = 1 and leave one equation for n unknowns)
    rho = max(float(np.abs(np.linalg.eigvals(A)).max()), 1.0)
    s = 1.0 + rho * (1.0 + np.arange(n))
    rows = np.array([np.linalg.solve(sj * np.eye(n) - A, b) for sj in s])
    rhs = np.polyval(N, s) / np.polyval(d_ol, s)
    try:
        h = np.linalg.solve(rows, rhs)
    except np.linalg.LinAlgError:
        # (A, b) not controllable: the rows (s I - A)^-1 b span only the controllable subspace,
        # and N carries each uncontrollable eigenvalue as a root, so the equations are
        # consistent; the least-squares h (its uncontrollable part zero) matches N
        h = np.linalg.lstsq(rows, rhs, rcond=None)[0]
    return np.outer(h, h), h
