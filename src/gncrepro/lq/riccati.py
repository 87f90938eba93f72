"""A verified Riccati layer: LQR and Kalman gains with residual checks.

Sign convention (one for the whole package, python-control's)::

    u = -K x,   K = R^-1 B^T P,
    A^T P + P A + Q - P B R^-1 B^T P = 0,   P = P^T >= 0 stabilizing.

The seed's Eq. 5 writes ``u = F x`` with ``F = -R^-1 B^T P``, so its ``F`` is ``-K``.
The filter (dual) problem, for ``xdot = A x + Bw w``, ``y = C x + v``,
``E{w w^T} = W``, ``E{v v^T} = V``::

    A S + S A^T + Bw W Bw^T - S C^T V^-1 C S = 0,   L = S C^T V^-1,

with the estimator ``xhat_dot = A xhat + B u + L (y - C xhat)``.  The seed's ``H`` is ``L``.

How a solve is made trustworthy
-------------------------------
1. The input weight is scaled out: with ``R = G G^T`` (Cholesky), ``Bs = B G^-T`` and the
   problem is solved with ``R = I`` (for ``R = rho I`` this is ``B / sqrt(rho)``).
2. ``scipy.linalg.solve_continuous_are`` (Hamiltonian Schur method with symplectic balancing)
   gives ``P0``.
3. Two Newton (Kleinman) steps in defect-correction form refine it: solve
   ``(A - G P)^T dP + dP (A - G P) = -Res(P)`` and set ``P <- P + dP``.  For an undamped mode
   at ``rho = 1e10`` the Schur solution's gain is off by 1.2e-6 relative while its residual is
   1e-11, and at ``rho = 1e-10`` its ``P`` is off by 2e-7; after refinement both agree with
   the closed form to about 1e-15 (gain) and 2e-11 (``P``) (see ``tests/test_riccati.py``).
4. The normalised residual ``||Res||_F / (||Q|| + 2 ||A|| ||P|| + ||P Bs Bs^T P||)`` (a
   backward-error measure, invariant under scaling of ``Q`` and of ``A``), the closed-loop
   spectral abscissa and the smallest eigenvalue of ``P`` are checked; a :class:`RiccatiError`
   is raised past the bounds instead of returning a wrong answer.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import scipy.linalg as sla

__all__ = [
    "RiccatiError",
    "RiccatiInfo",
    "care",
    "lqr",
    "kalman",
    "DEFAULT_RESIDUAL_TOL",
    "NEWTON_STEPS",
]

#: Default bound on the normalised residual (see module docstring).
DEFAULT_RESIDUAL_TOL = 1e-10
#: Newton refinement steps after the Schur solve.
NEWTON_STEPS = 2


class RiccatiError(ArithmeticError):
    """Raised when a Riccati solution fails one of its checks."""


@dataclass(frozen=True)
class RiccatiInfo:
    """Diagnostics of one Riccati solve.

    Attributes
    ----------
    residual : float
        Normalised residual ``||Res||_F / (||Q||_F + 2 ||A||_F ||P||_F + ||P G P||_F)`` with
        ``G = B R^-1 B^T``; the quantity that is bounded.
    residual_over_p : float
        ``||Res||_F / ||P||_F`` (the form in DESIGN.md; inflated when ``P -> 0``).
    residual_schur : float
        Normalised residual of the Schur solution before the Newton step.
    newton_steps : int
        Number of Newton refinement steps kept (0 to ``NEWTON_STEPS``).
    spectral_abscissa : float
        ``max Re eig(A - G P)``; must be < 0.
    min_eig_p : float
        Smallest eigenvalue of the symmetric part of ``P``.
    """

    residual: float
    residual_over_p: float
    residual_schur: float
    newton_steps: int
    spectral_abscissa: float
    min_eig_p: float

    def as_dict(self) -> dict:
        return asdict(self)


def _check_square(name: str, M: np.ndarray, n: int) -> None:
    if M.shape != (n, n):
        raise ValueError(f"{name} must have shape ({n}, {n}), got {M.shape}")


def _as_matrix(name: str, M) -> np.ndarray:
    try:
        arr = np.array(M, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real numeric matrix") from exc
    if arr.ndim == 0:
        arr = arr.reshape(1, 1)
    if arr.ndim != 2:
        raise ValueError(f"{name} must be 2-D, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def _residual(A, G, Q, P):
    PA = P @ A
    PGP = P @ G @ P
    res = PA.T + PA + Q - PGP
    nres = np.linalg.norm(res)
    scale = np.linalg.norm(Q) + 2.0 * np.linalg.norm(A) * np.linalg.norm(P) + np.linalg.norm(PGP)
    normp = np.linalg.norm(P)
    return (
        nres / scale if scale > 0 else nres,
        nres / normp if normp > 0 else np.inf,
    )


def care(A, B, Q, R, *, residual_tol: float = DEFAULT_RESIDUAL_TOL, name: str = "lqr"):
    """Solve ``A^T P + P A + Q - P B R^-1 B^T P = 0`` for the stabilizing ``P``, with checks.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        Symmetric, ``>= 0``.
    R : array_like, shape (m, m) or scalar
        Symmetric, ``> 0``.
    residual_tol : float
        Bound on the normalised residual; larger raises :class:`RiccatiError`.
    name : str
        Used in error messages ("lqr" or "kalman").

    Returns
    -------
    P : ndarray, shape (n, n)
        Symmetric stabilizing solution.
    G_half : ndarray, shape (n, m)
        ``B G^-T`` with ``R = G G^T`` (the scaled input matrix).
    R_chol : ndarray, shape (m, m)
        Lower Cholesky factor ``G`` of ``R``.
    info : RiccatiInfo
    """
    A = _as_matrix("A", A)
    n = A.shape[0]
    _check_square("A", A, n)
    B = _as_matrix("B", B)
    if B.shape[0] != n:
        raise ValueError(f"B must have {n} rows (the number of states), got shape {B.shape}")
    m = B.shape[1]
    Q = _as_matrix("Q", Q)
    _check_square("Q", Q, n)
    R = _as_matrix("R", R)
    _check_square("R", R, m)
    if not np.allclose(Q, Q.T, rtol=1e-12, atol=1e-14 * max(1.0, np.abs(Q).max())):
        raise ValueError("Q must be symmetric")
    if not np.allclose(R, R.T, rtol=1e-12, atol=0.0):
        raise ValueError("R must be symmetric")
    Q = 0.5 * (Q + Q.T)
    R = 0.5 * (R + R.T)
    qmin = np.linalg.eigvalsh(Q).min() if n else 0.0
    if qmin < -1e-12 * max(1.0, np.abs(Q).max()):
        raise ValueError(f"Q must be positive semidefinite, smallest eigenvalue {qmin:.3e}")
    try:
        Rc = np.linalg.cholesky(R)
    except np.linalg.LinAlgError as exc:
        raise ValueError("R must be positive definite (e.g. rho > 0 or theta > 0)") from exc
    Bs = sla.solve_triangular(Rc, B.T, lower=True).T  # B Rc^-T
    G = Bs @ Bs.T
    try:
        P0 = sla.solve_continuous_are(A, Bs, Q, np.eye(m), balanced=True)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise RiccatiError(
            f"{name}: no stabilizing Riccati solution found ({exc}); check that the system is "
            "stabilizable and that the weighted output detects every marginally stable mode"
        ) from exc
    P0 = 0.5 * (P0 + P0.T)
    r_schur, _ = _residual(A, G, Q, P0)

    # Newton (Kleinman) refinement in defect-correction form: solve
    # (A - G P)^T dP + dP (A - G P) = -Res(P) and set P <- P + dP.  The right-hand side is the
    # (small) residual, so the Lyapunov solver's relative error lands on dP, not on P.
    P, steps = P0, 0
    for _ in range(NEWTON_STEPS):
        Acl = A - G @ P
        if np.max(np.linalg.eigvals(Acl).real) >= 0:
            break
        PA = P @ A
        resid = PA.T + PA + Q - P @ G @ P
        try:
            dP = sla.solve_continuous_lyapunov(Acl.T, -resid)
        except (np.linalg.LinAlgError, ValueError):
            break
        P1 = P + 0.5 * (dP + dP.T)
        r1, _ = _residual(A, G, Q, P1)
        if not np.all(np.isfinite(P1)) or r1 > 10.0 * max(r_schur, np.finfo(float).eps):
            break
        P, steps = P1, steps + 1
    newton = steps

    res, res_p = _residual(A, G, Q, P)
    abscissa = float(np.max(np.linalg.eigvals(A - G @ P).real))
    min_eig = float(np.linalg.eigvalsh(P).min())
    info = RiccatiInfo(float(res), float(res_p), float(r_schur), newton, abscissa, min_eig)
    if not np.isfinite(res) or res > residual_tol:
        raise RiccatiError(
            f"{name}: Riccati residual {res:.2e} exceeds the bound {residual_tol:.1e} "
            "(ill-conditioned problem; rescale the states or the weights)"
        )
    if abscissa >= 0:
        raise RiccatiError(
            f"{name}: the solution is not stabilizing (max Re eig of the closed loop = "
            f"{abscissa:.3e}); the problem is not stabilizable/detectable"
        )
    if min_eig < -1e-10 * max(np.linalg.norm(P), np.finfo(float).tiny):
        raise RiccatiError(f"{name}: solution is not positive semidefinite (min eig {min_eig:.3e})")
    return P, Bs, Rc, info


def lqr(A, B, Q, R, *, residual_tol: float = DEFAULT_RESIDUAL_TOL):
    """Infinite-horizon LQR gain, ``u = -K x``.

    Minimises ``int x^T Q x + u^T R u dt`` for ``xdot = A x + B u``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        State weight, symmetric ``>= 0`` (seed Eq. 4: ``Cz^T Cz``).
    R : array_like, shape (m, m) or scalar
        Input weight, symmetric ``> 0`` (seed Eq. 4: ``rho I``).
    residual_tol : float, optional
        Bound on the normalised residual (default ``1e-10``).

    Returns
    -------
    K : ndarray, shape (m, n)
        ``K = R^-1 B^T P``; the closed loop is ``A - B K``.  The seed's ``F`` is ``-K``.
    P : ndarray, shape (n, n)
        Stabilizing solution of ``A^T P + P A + Q - P B R^-1 B^T P = 0``.
    info : RiccatiInfo

    Raises
    ------
    ValueError
        For malformed arguments (naming the argument).
    RiccatiError
        When the solution fails its residual, stability or definiteness check.
    """
    P, Bs, Rc, info = care(A, B, Q, R, residual_tol=residual_tol, name="lqr")
    # K = R^-1 B^T P = Rc^-T (Bs^T P)
    K = sla.solve_triangular(Rc.T, Bs.T @ P, lower=False)
    return K, P, info


def kalman(A, Bw, C, W, V, *, residual_tol: float = DEFAULT_RESIDUAL_TOL):
    """Steady-state Kalman filter gain (the dual of :func:`lqr`).

    For ``xdot = A x + Bw w``, ``y = C x + v``, ``E{w w^T} = W``, ``E{v v^T} = V``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    Bw : array_like, shape (n, d)
    C : array_like, shape (p, n)
    W : array_like, shape (d, d) or scalar
        Process-noise intensity, ``>= 0`` (seed Eq. 7: ``I``).
    V : array_like, shape (p, p) or scalar
        Sensor-noise intensity, ``> 0`` (seed Eq. 7: ``theta I``).

    Returns
    -------
    L : ndarray, shape (n, p)
        ``L = S C^T V^-1``; the estimator error matrix is ``A - L C``.  The seed's ``H``.
    S : ndarray, shape (n, n)
        Stabilizing solution of ``A S + S A^T + Bw W Bw^T - S C^T V^-1 C S = 0``.
    info : RiccatiInfo
    """
    A = _as_matrix("A", A)
    Bw = _as_matrix("Bw", Bw)
    C = _as_matrix("C", C)
    W = _as_matrix("W", W)
    if Bw.shape[0] != A.shape[0]:
        raise ValueError(f"Bw must have {A.shape[0]} rows, got shape {Bw.shape}")
    if W.shape != (Bw.shape[1], Bw.shape[1]):
        raise ValueError(f"W must have shape ({Bw.shape[1]}, {Bw.shape[1]}), got {W.shape}")
    Qf = Bw @ W @ Bw.T
    S, Cs, Vc, info = care(A.T, C.T, 0.5 * (Qf + Qf.T), V, residual_tol=residual_tol, name="kalman")
    L = sla.solve_triangular(Vc.T, Cs.T @ S, lower=False).T
    return L, S, info
