"""The moves of the step-wise pole shifting (:mod:`gncrepro.lq.poles.stepwise`): the d x d
inverse LQR problems of one real eigenvalue (d = 1) or one pair (d = 2), in the notation there
(``Lam`` the d x d block of the eigenvalues to move, ``G~ = W^T B R^-1 B^T W``, targets ``mu``).

* d = 1, real ``lam -> mu``: ``P~ = (lam - mu) / g``, ``Q~ = (mu^2 - lam^2) / g`` with
  ``g = w^T G w``; possible iff ``mu <= -|lam|`` (and ``g > 0``).
* d = 2: ``P~`` symmetric with ``tr(G~ P~) = tr(Lam) - (mu1 + mu2)`` and
  ``det(Lam - G~ P~) = mu1 mu2`` (a conic in the three entries of ``P~``); among its points
  with ``Q~ >= 0`` the one with the smallest gain increment ``||R^-1 B^T W P~||_F`` is chosen
  (a search over the conic followed by a local refinement); closed-form spectral factor when
  one input acts on the pair.  A pair whose 2x2 return-difference condition fails (no
  ``Q~ >= 0`` exists, whatever ``G~``) is refused before the search.

Sign convention: ``u = -K x``, ``K = R^-1 B^T P``.
"""

from __future__ import annotations

import math

import numpy as np

from gncrepro.lq.poles.kernels import fminbound
from gncrepro.lq.riccati.solve import lqr

__all__ = ["StepwiseFailure", "shift_real", "shift_pair"]

_BIG = 1e300  # objective value of an infeasible point in the local searches
#: A pair step whose 2x2 return-difference condition (:func:`_spectral_condition`) fails by
#: more than this (relative) is refused before the conic search, which cannot succeed there
#: (the search accepts ``min eig(Q~) >= -1e-12 ||Q~||``: the margin keeps every request it
#: could accept at the rounding level).
_RD_SKIP = 1e-6


class StepwiseFailure(ArithmeticError):
    """A step of the step-wise method found no nonnegative block weight (not a certificate).

    See Also
    --------
    gncrepro.lq.poles.stepwise.stepwise_weight : Raises it.
    gncrepro.lq.poles.newton.newton_weight : The complete method run after it.

    References
    ----------
    Solheim, "Design of optimal control systems with prescribed eigenvalues", Int. J. Control 15(1),
    143-160 (1972).
    """


def _values(z) -> str:
    """Eigenvalues for a message, ``[-0.1+2j, -0.1-2j]`` (6 significant digits; numpy's array
    printing costs more than the step it reports on)."""
    zs = [complex(v) for v in np.ravel(z)]
    return "[" + ", ".join(f"{v.real:.6g}" if v.imag == 0 else f"{v:.6g}" for v in zs) + "]"


def _move(Lam, mu) -> str:
    return f"{_values(np.linalg.eigvals(Lam))} to {_values(mu)}"


def shift_real(lam: float, mu: float, g: float) -> tuple[np.ndarray, np.ndarray]:
    """The 1 x 1 inverse LQR step ``(P~, Q~)`` that moves the real eigenvalue ``lam`` to ``mu``
    (``g = w^T G w``), or :class:`StepwiseFailure` unless ``mu <= -|lam|`` and ``g > 0``.

    See Also
    --------
    shift_pair : The 2 x 2 move.

    References
    ----------
    Solheim, "Design of optimal control systems with prescribed eigenvalues", Int. J. Control 15(1),
    143-160 (1972).
    """
    if mu > -abs(lam) + 1e-12 * max(1.0, abs(lam)):
        raise StepwiseFailure(
            f"the step-wise method moves a real eigenvalue {lam:.6g} alone, which a nonnegative "
            f"weight can only send to mu <= -|lam| = {-abs(lam):.6g}; target {mu:.6g}"
        )
    if g <= 0:
        raise StepwiseFailure(f"eigenvalue {lam:.6g} is uncontrollable; it cannot move")
    return np.array([[(lam - mu) / g]]), np.array([[max(mu * mu - lam * lam, 0.0) / g]])


def _sym(v):
    return np.array([[v[0], v[1]], [v[1], v[2]]])


def _spectral_condition(Lam, mu):
    """The 2x2 return-difference condition for moving ``eig(Lam)`` to ``mu``.

    With ``Delta(s) = s^2 + a1 s + a0`` (of ``Lam``) and ``Delta_cl(s) = s^2 + c1 s + c0``,
    ``|Delta_cl(jw)|^2 - |Delta(jw)|^2 = n0sq + n1sq w^2``, ``n0sq = c0^2 - a0^2``,
    ``n1sq = c1^2 - 2 c0 - a1^2 + 2 a0``: both must be >= 0 for a weight ``Q~ >= 0`` to exist,
    whatever ``G~`` (every LQR has ``|det(I + L(jw))| >= 1``); with one effective input they
    also suffice.  Returns ``(n0sq, n1sq, scale)``, ``scale = max(1, |c0|, c1^2)``.
    """
    a1, a0 = -np.trace(Lam), np.linalg.det(Lam)
    c1, c0 = -(mu[0] + mu[1]).real, (mu[0] * mu[1]).real
    n0sq = c0 * c0 - a0 * a0
    n1sq = c1 * c1 - 2 * c0 - a1 * a1 + 2 * a0
    return n0sq, n1sq, max(1.0, abs(c0), c1 * c1)


def _shift_pair_rank1(Lam, g, mu):
    """2x2 inverse LQR with a rank-one ``G~ = g g^T`` (one effective input): spectral factor.

    With ``Delta(s) = s^2 + a1 s + a0`` (open) and ``Delta_cl(s) = s^2 + c1 s + c0``, the LQR
    identity ``Delta_cl(s) Delta_cl(-s) = Delta(s) Delta(-s) + N(s) N(-s)`` with
    ``N(s) = h^T adj(sI - Lam) g = n1 s + n0`` needs ``n0^2 = c0^2 - a0^2 >= 0`` and
    ``n1^2 = c1^2 - 2 c0 - a1^2 + 2 a0 >= 0``; then ``Q~ = h h^T``, where ``h`` solves
    ``h^T g = n1``, ``h^T (Lam - tr(Lam) I) g = n0`` (``adj(sI - Lam) = sI + Lam - tr(Lam) I``).
    """
    n0sq, n1sq, scale = _spectral_condition(Lam, mu)
    if n0sq < -1e-12 * scale or n1sq < -1e-12 * scale:
        raise StepwiseFailure(
            f"no nonnegative weight moves {_move(Lam, mu)} with one effective input: the "
            f"spectral condition needs c0^2 - a0^2 = {n0sq:.4g} >= 0 and "
            f"c1^2 - 2 c0 - a1^2 + 2 a0 = {n1sq:.4g} >= 0"
        )
    n0, n1 = np.sqrt(max(n0sq, 0.0)), np.sqrt(max(n1sq, 0.0))
    Mh = np.vstack([g, (Lam - np.trace(Lam) * np.eye(2)) @ g])
    if abs(np.linalg.det(Mh)) <= 1e-12 * np.linalg.norm(Mh) ** 2:
        raise StepwiseFailure(f"eigenvalues {_values(np.linalg.eigvals(Lam))} are not controllable")
    h = np.linalg.solve(Mh, np.array([n1, n0]))
    Qt = np.outer(h, h)
    _, Pt, _ = lqr(Lam, g[:, None], Qt, 1.0)
    return Pt, Qt


def shift_pair(Lam, Gt, mu, BtW, n_angles: int = 256):
    """2x2 inverse LQR: P~ sym with eig(Lam - Gt P~) = mu, Q~ >= 0, least gain increment.

    The symmetric ``P~`` (three entries) must satisfy ``tr(Gt P~) = tr(Lam) - (mu1 + mu2)``
    (a plane) and ``det(Lam - Gt P~) = mu1 mu2`` (a quadric): a conic, swept by the lines
    through one point of the plane at angles ``phi`` in ``[0, pi)`` (each line meets it in up
    to two points).  On the grid, the feasible points (``Q~ >= 0``) with the least
    ``||R^-1 B^T W P~||_F`` are refined locally; when no grid point is feasible (a feasible arc
    narrower than the grid, as when ``Gt`` is nearly rank one), the most nearly feasible point
    is refined by maximising ``min eig(Q~) / ||Q~||`` first.

    See Also
    --------
    shift_real : The 1 x 1 move.
    gncrepro.lq.poles.stepwise.single_input_spectral_factor : The closed form for one input.

    References
    ----------
    Solheim, "Design of optimal control systems with prescribed eigenvalues", Int. J. Control 15(1),
    143-160 (1972); Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60
    (1964) (the 2 x 2 return-difference condition).
    """
    # The move is covariant (G~ / c: P~ and Q~ times c) and the conic's coefficients scale as
    # |G~|^2 (overflowing beyond |G~| ~ 1e154, underflowing below 1e-154); BtW enters only the
    # gains ||BtW P~||, whose least is the same point for BtW times any c. A far-from-unit G~
    # or BtW is solved scaled by the powers of two that make each near unit (exactly), and the
    # move scaled back
    e = int(np.frexp(np.abs(Gt).max())[1])
    f = int(np.frexp(np.abs(BtW).max())[1])
    if abs(e) > 100 or abs(f) > 100:
        Pt, Qt = shift_pair(Lam, np.ldexp(Gt, -e), mu, np.ldexp(BtW, -f), n_angles)
        return np.ldexp(Pt, -e), np.ldexp(Qt, -e)
    wg, vg = np.linalg.eigh(0.5 * (Gt + Gt.T))
    if wg[1] > 0 and wg[0] <= 1e-10 * wg[1]:
        return _shift_pair_rank1(Lam, np.sqrt(wg[1]) * vg[:, 1], mu)
    tau = np.trace(Lam) - (mu[0] + mu[1]).real
    delta = (mu[0] * mu[1]).real
    a = np.array([Gt[0, 0], 2 * Gt[0, 1], Gt[1, 1]])
    if not wg[1] > 0:  # Gt = W^T G W >= 0 is zero: no input reaches the pair (as shift_real's g)
        raise StepwiseFailure(
            f"eigenvalues {_values(np.linalg.eigvals(Lam))} are uncontrollable; they cannot move"
        )
    n0sq, n1sq, rd_scale = _spectral_condition(Lam, mu)
    if min(n0sq, n1sq) < -_RD_SKIP * rd_scale:
        # no Q~ >= 0 moves this pair there (a certificate for this step): skip the search
        raise StepwiseFailure(
            f"no nonnegative weight moves the pair {_move(Lam, mu)}: the 2x2 return-difference "
            f"condition needs c0^2 - a0^2 = {n0sq:.4g} >= 0 and "
            f"c1^2 - 2 c0 - a1^2 + 2 a0 = {n1sq:.4g} >= 0; this step's failure is not a proof "
            "that no Q >= 0 exists"
        )
    p0 = tau * a / (a @ a)
    _, _, vt = np.linalg.svd(a[None, :])
    E1, E2 = _sym(vt[1]), _sym(vt[2])
    M0 = Lam - Gt @ _sym(p0)
    D1, D2 = -Gt @ E1, -Gt @ E2
    c0 = np.linalg.det(M0) - delta
    P0 = _sym(p0)

    adj = np.array([[M0[1, 1], -M0[0, 1]], [-M0[1, 0], M0[0, 0]]])

    def points(phi):
        """Conic points on the line at angle(s) phi: array (len(phi), 2, 2, 2) and validity."""
        phi = np.atleast_1d(phi)
        c, s_ = np.cos(phi)[:, None, None], np.sin(phi)[:, None, None]
        D = c * D1 + s_ * D2
        c2 = D[:, 0, 0] * D[:, 1, 1] - D[:, 0, 1] * D[:, 1, 0]
        c1 = np.einsum("ij,kji->k", adj, D)
        disc = c1 * c1 - 4 * c2 * c0
        # c2 = det(D) zero to rounding (relative to ||D||_F^2, which it scales with): the
        # line meets the conic once; the test is invariant under scaling Gt, Lam and mu
        lin = np.abs(c2) <= 1e-14 * np.einsum("kij,kij->k", D, D)
        sq = np.sqrt(np.maximum(disc, 0.0))
        q = -0.5 * (c1 + np.copysign(sq, c1))
        with np.errstate(divide="ignore", invalid="ignore"):
            r1 = np.where(lin, -c0 / c1, q / c2)
            r2 = np.where(lin, np.nan, c0 / q)
        ok = np.stack([(disc >= 0) | lin, (disc >= 0) & ~lin], axis=1)
        ok &= np.isfinite(np.stack([r1, r2], axis=1))
        r = np.stack([r1, r2], axis=1)
        Dsym = c * E1 + s_ * E2
        with np.errstate(invalid="ignore"):  # an infinite r (masked by ok) times a zero of Dsym
            Pt = P0[None, None] + r[:, :, None, None] * Dsym[:, None]
        return np.nan_to_num(Pt), ok & np.isfinite(r)

    # The same operations for one angle and one branch in float arithmetic (the local
    # searches evaluate it one angle at a time): ``points(phi)[0][0, k]`` or None where
    # ``points(phi)[1][0, k]`` is False.
    d1, d2 = D1.ravel().tolist(), D2.ravel().tolist()
    e1, e2, p0 = E1.ravel().tolist(), E2.ravel().tolist(), P0.ravel().tolist()
    c0f = float(c0)

    def point(phi, k):
        ph = np.array([phi], dtype=float)
        c, s_ = float(np.cos(ph)[0]), float(np.sin(ph)[0])
        D = [c * d1[i] + s_ * d2[i] for i in range(4)]
        c2 = D[0] * D[3] - D[1] * D[2]
        c1 = float(np.einsum("ij,kji->k", adj, np.array(D).reshape(1, 2, 2))[0])
        disc = c1 * c1 - 4 * c2 * c0f
        lin = abs(c2) <= 1e-14 * (D[0] * D[0] + D[1] * D[1] + D[2] * D[2] + D[3] * D[3])
        if k == 0:
            if not (disc >= 0 or lin):
                return None
            if lin:
                if c1 == 0.0:
                    return None
                r = -c0f / c1
            else:
                if c2 == 0.0:
                    return None
                q = -0.5 * (c1 + math.copysign(math.sqrt(max(disc, 0.0)), c1))
                r = q / c2
        else:
            if not (disc >= 0 and not lin):
                return None
            q = -0.5 * (c1 + math.copysign(math.sqrt(max(disc, 0.0)), c1))
            if q == 0.0:
                return None
            r = c0f / q
        if not math.isfinite(r):
            return None
        Pt = np.array([p0[i] + r * (c * e1[i] + s_ * e2[i]) for i in range(4)]).reshape(2, 2)
        return Pt if np.isfinite(Pt).all() else np.nan_to_num(Pt)

    def evaluate(Pt):
        Qt = Pt @ Gt @ Pt - Lam.T @ Pt - Pt @ Lam
        Qt = 0.5 * (Qt + np.swapaxes(Qt, -1, -2))
        qmin = np.linalg.eigvalsh(Qt)[..., 0]
        qn = qmin / np.maximum(np.linalg.norm(Qt, axis=(-2, -1)), 1e-300)
        cost = np.linalg.norm(BtW @ Pt, axis=(-2, -1))
        return Qt, qn, cost

    def evaluate_one(Pt):
        """``evaluate`` for one 2x2 ``Pt`` (the same operations, without the batch dispatch)."""
        Qt = Pt @ Gt @ Pt - Lam.T @ Pt - Pt @ Lam
        Qt = 0.5 * (Qt + Qt.T)
        qmin = np.linalg.eigvalsh(Qt)[0]
        qn = qmin / max(np.sqrt(np.add.reduce(Qt * Qt, axis=(-2, -1))), 1e-300)
        BP = BtW @ Pt
        return Qt, qn, np.sqrt(np.add.reduce(BP * BP, axis=(-2, -1)))

    feas_tol = 1e-12
    phis = np.linspace(0.0, np.pi, n_angles, endpoint=False)
    Pt, ok = points(phis)
    with np.errstate(over="ignore", invalid="ignore"):  # the points ok masks may be huge
        _, qn, cost = evaluate(Pt)
    qn = np.where(ok, qn, -np.inf)
    step = np.pi / n_angles

    def branch_value(phi, k, which):
        P = point(phi, k)
        if P is None:
            return _BIG
        _, q, c = evaluate_one(P)
        if which == "qn":
            return -q
        return c if q >= -feas_tol else _BIG

    feasible = qn >= -feas_tol
    if feasible.any():
        j, k = np.unravel_index(np.argmin(np.where(feasible, cost, np.inf)), cost.shape)
        phi0 = phis[j]
    else:
        j, k = np.unravel_index(np.argmax(qn), qn.shape)
        x, fun = fminbound(
            lambda phi: branch_value(phi, k, "qn"), phis[j] - step, phis[j] + step, xatol=1e-13
        )
        if fun >= _BIG or -fun < -feas_tol:
            raise StepwiseFailure(
                f"the step-wise method finds no nonnegative weight moving the pair "
                f"{_move(Lam, mu)} (best min eig(Q~)/||Q~|| = "
                f"{-fun:.3g} < 0); this step's failure is not a proof that no Q >= 0 exists"
            )
        phi0 = x
    x, fun = fminbound(
        lambda phi: branch_value(phi, k, "cost"), phi0 - step, phi0 + step, xatol=1e-12
    )
    phi_best = x if fun < _BIG and fun <= branch_value(phi0, k, "cost") else phi0
    P, _ = points(phi_best)
    Pt = P[0, k]
    Qt, _, _ = evaluate(Pt)
    # Clip rounding-level negative eigenvalues of Q~ (|lambda| <= 1e-12 ||Q~||) to zero.
    wq, vq = np.linalg.eigh(Qt)
    return Pt, (vq * np.maximum(wq, 0.0)) @ vq.T
