"""A forward-error bound for a computed Riccati solution (``info.error_bound`` of
:mod:`gncrepro.lq.riccati`).

For ``Res(P) = A^T P + P A + Q - P G P`` and the exact stabilising solution ``P*``, the error
``E = P - P*`` satisfies, to first order,

    Omega(E) = Res(P),   Omega(X) = Ac^T X + X Ac,   Ac = A - G P

(the closed-loop Lyapunov operator; the term ``E G E`` is second order).  The residual a
program can compute is not ``Res(P)`` but its floating-point value ``R``; entry by entry
(Higham, *Accuracy and Stability*, Section 3.5; the weight SLICOT's SB02RD and LAPACK's
``xGERFS`` use for their forward-error bounds)

    |Res(P)| <= W = |R| + gamma (|A^T| |P| + |P| |A| + |Q| + U |Y|^T + |Y| U^T + |Y| |Y|^T),

with ``gamma = (n + m + 4) eps`` (the inner products of length ``n`` and ``m`` and the four
additions), ``Y = fl(P Bs)`` and ``U = |P| |Bs|``: the residual is computed with
``P G P = Y Y^T`` (``Bs Bs^T = G``), so the rounding of that term is the error
``|Y - P Bs| <= gamma U`` carried through the product, plus the product's own.  This is at
most three times the textbook ``|P| |G| |P|`` weight (``|Y| <= U`` up to rounding) and far
smaller when ``P Bs`` cancels: a Kalman filter at sensor noise ``theta -> 0`` has
``|S C^T| ~ sqrt(theta) |S| |C|``, where the textbook weight would bound the error of a
solution accurate to 1e-16 by 4e-5.  So ``|E| <= |Omega^-1| W`` entry by entry, and

    max_ij |E_ij| <= || D_W Omega^-T ||_1   (as an n^2 x n^2 operator, D_W = diag(vec W)),

a norm of the inverse operator (computed exactly from the Kronecker form for ``n <= 8``)
that Hager's and Higham's 1-norm estimator (LAPACK ``dlacn2``,
Higham 1988) estimates from a few applications of ``Omega^-1`` and ``Omega^-T``: each is a
Lyapunov solve on the real Schur form ``Ac^T = Z T Z^T`` the refinement has already computed
(``Omega^-T`` by the same triangular solver on the flipped ``J T^T J``).  The estimate is a
lower bound of that norm, almost always within a factor of 3 of it; the iterates are kept
symmetric (``E`` and ``W`` are).

The solve works in the balanced coordinates ``P_b = D^-1 P D^-1`` (powers of two, so the
residual's rounding there is the caller's scaled exactly); the diagonal ``D`` enters as one
more entrywise weight, so the bound is on the caller's ``P``:

    error_bound = est || D_W Omega_b^-T D_dd ||_1 / max_ij |P_ij|   (dd = d d^T)

-- an estimate of the relative error in the largest entry, ``max|P - P*| / max|P|``; the
Frobenius-norm relative error is at most ``n`` times it.  It costs about five Lyapunov solves
(``O(n^3)``), reusing the refinement's Schur form of the closed loop.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.lyapunov import SchurLyapunov, _lyapunov_quasi_triangular

__all__ = [
    "KRONECKER_MAX",
    "residual_weight",
    "error_bound",
    "kronecker_bounds",
    "norm1_estimate",
    "solution_bound",
    "stacked_bounds",
]

_EPS = float(np.finfo(float).eps)
_TINY = float(np.finfo(float).tiny)
#: Up to this order the operator norm is computed exactly from the explicit ``n^2 x n^2``
#: Kronecker form of ``Omega`` (faster there than the estimator's Lyapunov solves, whose cost
#: at small ``n`` is per-call overhead: 0.85 ms per 2-state solve against 0.05 ms).
KRONECKER_MAX = 8


def _t(x):
    return np.swapaxes(x, -1, -2)


def kronecker_bounds(T, Z, W, dd, p_max) -> np.ndarray:
    """The bound with the norm computed exactly, for a stack of ``k`` problems (``T``, ``Z``,
    ``W``, ``dd`` of shape (k, n, n), ``p_max`` (k,)): ``max_ij (dd o (|Omega^-1| W))_ij /
    p_max`` from the inverse of ``Omega``'s matrix ``I (x) M + M (x) I`` (``M = Ac^T =
    Z T Z^T``, column-major ``vec``), the quantity :func:`norm1_estimate` estimates.  The
    same operations per problem whatever ``k`` (the one-problem path is ``k = 1``), so a
    stacked sweep gets the bits of the one-problem solve.  Raises
    ``numpy.linalg.LinAlgError`` when an operator is singular.

    See Also
    --------
    norm1_estimate : Estimates the same norm for ``n > KRONECKER_MAX``.
    error_bound : The one-problem bound that calls it.

    References
    ----------
    Kenney, Laub & Wette, "Error bounds for Newton refinement of solutions to algebraic Riccati
    equations", Math. Control Signals Systems 3(3), 211-224 (1990); Higham, *Accuracy and Stability
    of Numerical Algorithms*, 2nd ed., SIAM (2002), Chapter 16 (the Sylvester equation in Kronecker
    form).
    """
    k, n, _ = T.shape
    T, Z, W, dd = (np.ascontiguousarray(M) for M in (T, Z, W, dd))
    M = np.ascontiguousarray(Z @ T @ _t(Z))
    eye = np.eye(n)
    # I (x) M + M (x) I as (j, i, l, k) per problem: row i + n j, column k + n l (np.kron's
    # layout, written out: np.kron's generic code dominated a 2-state solve)
    L = (
        eye[None, :, None, :, None] * M[:, None, :, None, :]
        + M[:, :, None, :, None] * eye[None, None, :, None, :]
    )
    Linv = np.linalg.inv(L.reshape(k, n * n, n * n))
    w = _t(W).reshape(k, 1, n * n)  # vec(W), column-major
    v = (np.abs(Linv) * w).sum(axis=-1)
    est = (_t(dd).reshape(k, n * n) * v).max(axis=-1)
    out = est / np.maximum(p_max, _TINY)
    return np.where(np.isfinite(out), out, np.inf)


def _kronecker_bound(T, Z, W, dd, p_max) -> float:
    try:
        return float(kronecker_bounds(T[None], Z[None], W[None], dd[None], np.array([p_max]))[0])
    except np.linalg.LinAlgError:
        return float("inf")


def residual_weight(A, Bs, Q, P, R) -> np.ndarray:
    """``W`` (n, n): ``|R| + gamma (|A^T||P| + |P||A| + |Q| + U|Y|^T + |Y|U^T + |Y||Y|^T)``
    (``Y = P Bs``, ``U = |P||Bs|``), the bound on the exact residual of ``P`` given its
    computed value ``R`` (module docstring).  Also for stacks (leading axis; ``A`` may be
    shared), with the same operations per problem.

    See Also
    --------
    error_bound : The bound it weights.

    References
    ----------
    Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., SIAM (2002), Section 3.5
    (rounding of matrix products); Anderson et al., *LAPACK Users' Guide*, 3rd ed., SIAM (1999)
    (``xGERFS``'s weight).
    """
    n, m = Bs.shape[-2:]
    A, Bs, Q, P, R = (np.ascontiguousarray(M) for M in (A, Bs, Q, P, R))
    absP = np.abs(P)
    PA = absP @ np.abs(A)
    U = absP @ np.abs(Bs)
    Y = np.abs(P @ Bs)
    UY = U @ _t(Y)
    gamma = (n + m + 4) * _EPS
    return np.abs(R) + gamma * (PA + _t(PA) + np.abs(Q) + UY + _t(UY) + Y @ _t(Y))


def norm1_estimate(apply, apply_t, n: int, max_iter: int = 5) -> float:
    """Hager/Higham estimate of ``||C||_1`` for a linear operator ``C`` on symmetric
    ``n x n`` matrices (as vectors of their entries), given ``apply(X) = C X`` and
    ``apply_t(X) = C^T X``: LAPACK ``dlacn2``'s iteration with its final alternative test
    vector, with symmetric iterates (a unit vector ``e_ij`` becomes ``(e_ij + e_ji) / 2``).

    See Also
    --------
    error_bound : Applies it to the weighted inverse Lyapunov operator.
    scipy.sparse.linalg.onenormest : The block generalisation of the same estimator.

    References
    ----------
    Hager, "Condition estimates", SIAM J. Sci. Stat. Comput. 5(2), 311-316 (1984); Higham, "FORTRAN
    codes for estimating the one-norm of a real or complex matrix, with applications to condition
    estimation", ACM Trans. Math. Softw. 14(4), 381-396 (1988) (LAPACK's ``dlacn2``).
    """
    X = np.full((n, n), 1.0 / (n * n))
    Y = apply(X)
    est = float(np.abs(Y).sum())
    if n * n == 1:
        return est
    S = np.where(Y >= 0, 1.0, -1.0)
    Z = apply_t(S)
    j_prev = None
    for _ in range(max_iter):
        j = np.unravel_index(int(np.argmax(np.abs(Z))), Z.shape)
        if j_prev is not None and (np.abs(Z).max() <= (Z * X).sum() or j == j_prev):
            break
        X = np.zeros((n, n))
        X[j] += 0.5
        X[j[::-1]] += 0.5
        Y = apply(X)
        new = float(np.abs(Y).sum())
        S_new = np.where(Y >= 0, 1.0, -1.0)
        if new <= est or np.array_equal(S_new, S) or np.array_equal(S_new, -S):
            est = max(est, new)
            break
        est, S, j_prev = new, S_new, j
        Z = apply_t(S)
    # the alternative vector: entries of alternating sign growing from 1 to 2
    k = np.arange(n * n)
    X = ((-1.0) ** k * (1.0 + k / (n * n - 1))).reshape(n, n)
    X = 0.5 * (X + X.T)
    Y = apply(X)
    # ||C X||_1 / ||X||_1, a lower bound as every estimate here: dlacn2's 2 ||C x||_1 / (3 N)
    # is this ratio for its unsymmetrised x, whose 1-norm is 3 N / 2 (N = n^2)
    alt = float(np.abs(Y).sum()) / float(np.abs(X).sum())
    return max(est, alt)


def error_bound(T, Z, W, dd, p_max) -> float:
    """``info.error_bound`` (module docstring).

    Parameters
    ----------
    T, Z : ndarray, shape (n, n)
        Real Schur form ``Ac_b^T = Z T Z^T`` of the transposed closed loop in the balanced
        coordinates (what :class:`gncrepro.lq.lyapunov.SchurLyapunov` of the refinement keeps).
    W : ndarray, shape (n, n)
        :func:`residual_weight` of the balanced problem and solution.
    dd : ndarray, shape (n, n)
        ``d d^T``, the balancing (``P = dd * P_b``).
    p_max : float
        ``max |P_ij|`` of the caller's ``P``.

    Returns
    -------
    float
        The estimated bound on ``max|P - P*| / max|P|`` (``inf`` when it cannot be formed).

    See Also
    --------
    solution_bound : Forms its arguments from a refined solution.
    kronecker_bounds : The exact norm it uses for small ``n``.
    gncrepro.lq.riccati.verify.RiccatiInfo : Reports it as ``error_bound``.

    References
    ----------
    Kenney, Laub & Wette, "Error bounds for Newton refinement of solutions to algebraic Riccati
    equations", Math. Control Signals Systems 3(3), 211-224 (1990); Higham, "FORTRAN codes for
    estimating the one-norm of a real or complex matrix, with applications to condition estimation",
    ACM Trans. Math. Softw. 14(4), 381-396 (1988); Higham, *Accuracy and Stability of Numerical
    Algorithms*, 2nd ed., SIAM (2002), Section 3.5.
    """
    n = T.shape[0]
    T, Z, W, dd = (np.ascontiguousarray(M) for M in (T, Z, W, dd))
    if n <= KRONECKER_MAX:
        return _kronecker_bound(T, Z, W, dd, p_max)
    Tf = np.asfortranarray(T[::-1, ::-1].T)  # J T^T J: Omega^-T by the same solver

    def omega_inv(F):  # Ac^T X + X Ac = F
        X = Z @ _lyapunov_quasi_triangular(T, Z.T @ F @ Z) @ Z.T
        return 0.5 * (X + X.T)

    def omega_inv_t(F):  # Ac X + X Ac^T = F
        G = (Z.T @ F @ Z)[::-1, ::-1]
        X = Z @ _lyapunov_quasi_triangular(Tf, np.ascontiguousarray(G))[::-1, ::-1] @ Z.T
        return 0.5 * (X + X.T)

    try:
        with np.errstate(all="ignore"):
            est = norm1_estimate(
                lambda X: W * omega_inv_t(dd * X), lambda X: dd * omega_inv(W * X), n
            )
    except (np.linalg.LinAlgError, ValueError):
        return float("inf")
    if not np.isfinite(est):
        return float("inf")
    return float(est / max(p_max, _TINY))


def solution_bound(Ab, Bsb, Qb, Pb, res_b, lyap, dd, p_max) -> float:
    """:func:`error_bound` of a refined solution ``Pb`` (balanced coordinates; residual
    matrix ``res_b``), reusing the refinement's :class:`SchurLyapunov` ``lyap`` of the closed
    loop (formed here if ``None``).  ``dd = d d^T``; ``p_max = max |P|`` (caller's ``P``).

    See Also
    --------
    error_bound : What it computes.
    stacked_bounds : The same for a stack of problems.

    References
    ----------
    Kenney, Laub & Wette, "Error bounds for Newton refinement of solutions to algebraic Riccati
    equations", Math. Control Signals Systems 3(3), 211-224 (1990).
    """
    try:
        if lyap is None:
            lyap = SchurLyapunov((Ab - Bsb @ (Bsb.T @ Pb)).T)
        W = residual_weight(Ab, Bsb, Qb, Pb, res_b)
    except (np.linalg.LinAlgError, ValueError):
        return float("inf")
    if not np.isfinite(W).all():
        return float("inf")
    return error_bound(lyap.T, lyap.Z, W, dd, p_max)


def stacked_bounds(Ab, Bsb, Qb, Pb, res, T, Z, dd, P, ok) -> np.ndarray:
    """:func:`solution_bound` of each problem ``i`` with ``ok[i]`` of a stack (the sweep of
    :mod:`gncrepro.lq.riccati.sweep`; shapes (k, ...), ``Ab`` shared or stacked; ``T``, ``Z``
    the refinement's Schur forms; ``P = dd * Pb``), with the same bits as the one-problem
    path: on the stack where the norm is the explicit Kronecker one (:func:`kronecker_bounds`
    makes the same operations per problem), else one :func:`error_bound` per problem.
    Entries with ``ok[i]`` false are unused.

    See Also
    --------
    solution_bound : The one-problem bound it reproduces bit for bit.
    gncrepro.lq.riccati.sweep.lqr_sweep : Its caller.

    References
    ----------
    Kenney, Laub & Wette, "Error bounds for Newton refinement of solutions to algebraic Riccati
    equations", Math. Control Signals Systems 3(3), 211-224 (1990).
    """
    n = Pb.shape[-1]
    W = residual_weight(Ab, Bsb, Qb, Pb, res)
    p_max = np.abs(P).max(axis=(1, 2))
    if n <= KRONECKER_MAX:
        okm = ok[:, None, None]
        try:
            return kronecker_bounds(
                np.where(okm, T, np.eye(n)), np.where(okm, Z, np.eye(n)), W, dd, p_max
            )
        except np.linalg.LinAlgError:
            pass
    out = np.full(len(ok), np.inf)
    for i in np.flatnonzero(ok):
        out[i] = error_bound(T[i], Z[i], W[i], dd[i], p_max[i])
    return out
