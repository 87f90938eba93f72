"""Certificates that no nonnegative-definite weight gives a requested set of LQR poles.

For ``Q >= 0`` and ``R > 0`` the return-difference identity of the LQR,
``(I + L(-s))^T R (I + L(s)) = R + B^T (-sI - A^T)^-1 Q (sI - A)^-1 B``, gives on ``s = jw``

    |Delta_cl(jw)|^2 / |Delta_ol(jw)|^2 = |det(I + L(jw))|^2 = det(I + R^-1 H(jw)) >= 1,

with ``H(jw) = X(jw)^H Q X(jw) >= 0``, ``X(jw) = (jwI - A)^-1 B``, ``Delta_ol = det(sI - A)``
and ``Delta_cl`` the monic polynomial of the requested poles.  So the *ratio*
``|Delta_cl(jw)| / |Delta_ol(jw)|`` must be at least 1 at every frequency:

* at ``w = 0``: ``prod |p_i| >= prod |lambda_i(A)|``;
* as ``w -> inf`` the ratio is ``1 + c_inf / (2 w^2) + ...`` with the exact identity
  ``c_inf = sum Re(p_i^2) - sum Re(lambda_i^2) = tr(A_cl^2) - tr(A^2) = tr(R^-1 B^T Q B) >= 0``;
* in between it is minimised on a grid dense at every pole and refined by a bounded scalar
  search, so a violation narrower than the grid (a target slightly less damped than a lightly
  damped open-loop pole) is found with its frequency.

The condition is necessary for every number of inputs and sufficient for one input (Kalman's
inverse problem); with several inputs a request can pass it and still be infeasible.  Where
the ratio *touches* 1 (at ``w0``) every admissible weight must satisfy ``Q X(j w0) = 0``
(``H(j w0) = 0``), and at ``w = inf`` ``Q B = 0``: :func:`touching_constraints` returns those
directions, which the Newton method of :mod:`gncrepro.lq.poles.newton` builds in exactly.

Two more certificates: a target with a nonnegative real part (an LQR closed loop is stable),
and an uncontrollable eigenvalue of ``A`` missing from the targets (no feedback moves it).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from gncrepro.lq.poles.kernels import fminbound

__all__ = [
    "PoleAssignmentError",
    "InfeasiblePolesError",
    "PoleAssignmentNotFound",
    "VerificationError",
    "ReturnDifference",
    "return_difference_check",
    "uncontrollable_eigenvalues",
    "touching_constraints",
    "RD_TOL",
]

#: Tolerance on the ratio (rounding of the log-sums is ~1e-14): below ``1 - RD_TOL`` a request
#: is infeasible; within ``RD_TOL`` of 1 the condition is *touching* (a boundary request).
RD_TOL = 1e-9


class ReturnDifference(NamedTuple):
    """Result of :func:`return_difference_check`.

    Attributes
    ----------
    ok : bool
        ``ratio >= 1 - RD_TOL`` and ``c_inf >= -RD_TOL * sum |p|^2``.
    ratio : float
        ``min over w of |Delta_cl(jw)| / |Delta_ol(jw)|`` (refined).
    omega : float
        Where (rad/s); ``inf`` when the violation is the high-frequency one.
    c_inf : float
        ``sum Re(p^2) - sum Re(lambda^2)`` (``= tr(R^-1 B^T Q B)`` for an LQR).
    ratio_at_zero : float
        ``prod |p_i| / prod |lambda_i|`` (``inf`` if ``A`` is singular).

    See Also
    --------
    return_difference_check : Returns it.
    touching_constraints : Reads where it touches 1.

    References
    ----------
    Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60 (1964).
    """

    ok: bool
    ratio: float
    omega: float
    c_inf: float
    ratio_at_zero: float


def _log_ratio(w, p, ev):
    s = 1j * np.atleast_1d(np.asarray(w, dtype=float))
    with np.errstate(divide="ignore"):
        return np.sum(np.log(np.abs(s[:, None] - p[None, :])), axis=1) - np.sum(
            np.log(np.abs(s[:, None] - ev[None, :])), axis=1
        )


def _log_ratio_at(x, p, ev):
    """``_log_ratio(x, p, ev)[0]`` for one frequency: the same operations on 1-d arrays (the
    same pairwise sums), without the broadcasting and ``errstate`` set-up of a batch; a
    frequency that hits a pole exactly goes through :func:`_log_ratio`."""
    s = 1j * float(x)
    a, b = np.abs(s - p), np.abs(s - ev)
    if not (a.all() and b.all()):
        return _log_ratio(x, p, ev)[0]
    return np.add.reduce(np.log(a)) - np.add.reduce(np.log(b))


def return_difference_check(A, B, poles, n_freq: int = 400) -> ReturnDifference:
    """Necessary condition for LQR poles: ``|Delta_cl(jw)| >= |Delta_ol(jw)|`` for all ``w``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
        Not used by the condition (kept for the signature's symmetry with the assignment).
    poles : array_like, shape (n,)
    n_freq : int
        Points of the logarithmic part of the grid (which also holds every pole's imaginary
        part and magnitude, and ``w = 0``).

    Returns
    -------
    ReturnDifference

    See Also
    --------
    touching_constraints : The directions a touching request forces.
    gncrepro.lq.margins.return_difference_minimum : The same inequality for a given gain.

    References
    ----------
    Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60 (1964)
    (``|det(I + L(jw))| >= 1`` for every LQR with ``Q >= 0``, and its sufficiency for one input);
    Anderson & Moore, *Optimal Control: Linear Quadratic Methods*, Prentice Hall (1990) (the
    return-difference equality).
    """
    ev = np.linalg.eigvals(np.asarray(A, dtype=float)).astype(complex)
    p = np.asarray(poles, dtype=complex).ravel()
    mags = np.abs(np.concatenate([ev, p]))
    mags = mags[mags > 0]
    lo, hi = (mags.min() / 100, mags.max() * 100) if mags.size else (1e-3, 1e3)
    # dense at every pole: its imaginary part +- a few real-part widths
    centres = np.abs(np.concatenate([ev, p]).imag)
    widths = np.abs(np.concatenate([ev, p]).real)
    local = (centres[:, None] + widths[:, None] * np.linspace(-3, 3, 13)[None, :]).ravel()
    w = np.unique(
        np.concatenate([[0.0], np.logspace(np.log10(lo), np.log10(hi), n_freq), local, mags])
    )
    w = w[w >= 0]
    lr = _log_ratio(w, p, ev)
    r0 = float(np.exp(min(lr[0], 700.0)))
    best_lr, best_w = lr[0], 0.0
    interior = np.nonzero((lr[1:-1] <= lr[:-2]) & (lr[1:-1] <= lr[2:]))[0] + 1
    for j in interior[np.argsort(lr[interior])][:8]:
        x, fun = fminbound(
            lambda x: _log_ratio_at(x, p, ev), w[j - 1], w[j + 1], xatol=1e-12 * max(1.0, w[j])
        )
        val, wj = (fun, x) if fun < lr[j] else (lr[j], w[j])
        if val < best_lr:
            best_lr, best_w = float(val), float(wj)
    c_inf = float(np.sum((p**2).real) - np.sum((ev**2).real))
    scale = float(np.sum(np.abs(p) ** 2)) or 1.0
    # no lower clip: the minimum over w includes w = 0, so it must not exceed ratio_at_zero
    # (exp underflows to 0 quietly; a clip at -700 reported 1e-304 for a ratio of 0)
    ratio = float(np.exp(np.clip(best_lr, None, 700.0)))
    if c_inf < -RD_TOL * scale and ratio >= 1 - RD_TOL:
        # the ratio approaches 1 from below as w -> inf: the violation is at high frequency
        return ReturnDifference(False, float(1 + c_inf / (2 * hi**2)), float("inf"), c_inf, r0)
    ok = bool(ratio >= 1 - RD_TOL and c_inf >= -RD_TOL * scale)
    return ReturnDifference(ok, ratio, best_w, c_inf, r0)


def uncontrollable_eigenvalues(A, B, tol: float = 1e-10) -> np.ndarray:
    """Eigenvalues ``lambda`` of ``A`` with ``rank [A - lambda I, B] < n`` (PBH test).

    A relative ``sigma_min([A - lambda I, B]) <= tol * ||[A, B]||`` counts as rank-deficient.

    See Also
    --------
    gncrepro.lq.poles.lqr_pole_assignment : Refuses targets that miss an uncontrollable
        eigenvalue.

    References
    ----------
    Hautus, "Controllability and observability conditions of linear autonomous systems", Proc. Kon.
    Ned. Akad. Wetensch. A 72, 443-448 (1969) (the rank test); Kailath, *Linear Systems*,
    Prentice-Hall (1980).
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n = A.shape[0]
    scale = max(np.linalg.norm(np.hstack([A, B]), 2), 1e-300)
    ev = np.linalg.eigvals(A)
    # [A - lambda I, B] for every eigenvalue at once (one batched SVD, the same per matrix)
    M = np.empty((ev.size, n, n + B.shape[1]), dtype=complex)
    M[:, :, :n] = A[None] - ev[:, None, None] * np.eye(n)[None]
    M[:, :, n:] = B[None]
    smin = np.linalg.svd(M, compute_uv=False)[:, -1] if ev.size else np.zeros(0)
    return np.array(ev[smin <= tol * scale], dtype=complex)


def touching_constraints(A, B, rd: ReturnDifference, poles) -> tuple[np.ndarray, list[str]]:
    """Directions every admissible weight must annihilate where the ratio touches 1.

    Returns
    -------
    X : ndarray, shape (n, k)
        Real columns with ``Q X = 0`` required (``k = 0``: none): ``A^-1 B`` when the ratio is
        1 at ``w = 0``; ``Re``/``Im`` of ``(j w0 I - A)^-1 B`` at a touching ``w0 > 0``; ``B``
        when ``c_inf = 0``.
    where : list of str
        Which of these applied (for the diagnostics).

    See Also
    --------
    return_difference_check : Where the ratio touches 1.
    gncrepro.lq.poles.newton.newton_weight : Builds the directions in exactly.

    References
    ----------
    Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60 (1964)
    (``H(j w0) = X^H Q X = 0`` where the ratio is 1, so ``Q X = 0`` for ``Q >= 0``).
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n = A.shape[0]
    cols, where = [], []
    if abs(rd.ratio_at_zero - 1) <= RD_TOL:
        cols.append(np.linalg.solve(A, B))
        where.append("w = 0")
    if np.isfinite(rd.omega) and rd.omega > 0 and abs(rd.ratio - 1) <= RD_TOL:
        X = np.linalg.solve(1j * rd.omega * np.eye(n) - A, B.astype(complex))
        cols += [X.real, X.imag]
        where.append(f"w = {rd.omega:.6g} rad/s")
    p = np.asarray(poles, dtype=complex)
    if abs(rd.c_inf) <= RD_TOL * max(float(np.sum(np.abs(p) ** 2)), 1.0):
        cols.append(B)
        where.append("w = inf")
    if not cols:
        return np.zeros((n, 0)), where
    return np.hstack(cols), where


class PoleAssignmentError(ValueError):
    """Base class: no weight is returned for the requested poles.

    See Also
    --------
    InfeasiblePolesError : With a certificate.
    PoleAssignmentNotFound : Without one.

    References
    ----------
    The seed's first note (LQR pole assignment with ``Q >= 0``), its Conclusions.
    """


class InfeasiblePolesError(PoleAssignmentError):
    """No ``Q >= 0`` gives the requested poles, with a certificate.

    Attributes
    ----------
    certificate : dict
        ``kind`` (``"return difference"``, ``"unstable target"``, ``"uncontrollable
        eigenvalue"``, ``"not stabilizable"``) and the evidence: for the return difference
        ``omega`` (rad/s, ``inf`` for the high-frequency limit) and ``ratio``.

    See Also
    --------
    return_difference_check : The return-difference certificate.
    uncontrollable_eigenvalues : The stabilizability certificates.

    References
    ----------
    Kalman, "When is a linear control system optimal?", J. Basic Eng. 86(1), 51-60 (1964); Hautus,
    "Controllability and observability conditions of linear autonomous systems", Proc. Kon. Ned.
    Akad. Wetensch. A 72, 443-448 (1969).
    """

    def __init__(self, message: str, certificate: dict | None = None):
        super().__init__(message)
        self.certificate = certificate or {}


class PoleAssignmentNotFound(PoleAssignmentError):
    """The search found no weight, and no certificate of infeasibility is known.

    Attributes
    ----------
    tried : list of dict
        What was tried (each start of the Newton method with its iterations and final
        residual, and the step-wise method's failure).

    See Also
    --------
    gncrepro.lq.poles.newton.newton_weight : Raises it when no start converges.
    InfeasiblePolesError : The refusal with a certificate.

    References
    ----------
    The seed's first note (LQR pole assignment with ``Q >= 0``), its Conclusions (the method's claim
    is checked on each request, not assumed).
    """

    def __init__(self, message: str, tried: list | None = None):
        super().__init__(message)
        self.tried = tried or []


class VerificationError(PoleAssignmentNotFound):
    """A weight was built but its independent check (Riccati solve, pole error) failed.

    See Also
    --------
    gncrepro.lq.riccati.lqr : The independent check that failed.

    References
    ----------
    Laub, "A Schur method for solving algebraic Riccati equations", IEEE Trans. Autom. Control
    24(6), 913-921 (1979); Golub & Van Loan, *Matrix Computations*, 4th ed., Johns Hopkins
    University Press (2013), Section 7.2 (first-order eigenvalue perturbation,
    ``eps kappa_i ||A||``).
    """
