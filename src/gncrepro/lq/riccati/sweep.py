"""LQR or Kalman gains of one small system over many weights (:func:`lqr_sweep`,
:func:`kalman_sweep`).

``lqr_sweep(A, B, Q, w)`` returns what ``[lqr(A, B, Q, w_i I) for w_i in w]`` returns, to the
bit, with every solution verified as :func:`gncrepro.lq.riccati.lqr` verifies it (the same
residual, stability, definiteness and correction checks after the same two refinement steps),
and raises what that loop raises first.  It is faster for small systems (``n <= SWEEP_MAX``)
because the layer's numpy operations on 2 x 2 or 4 x 4 matrices, whose cost is the per-call
overhead, are made once on the stack of all the weights' matrices; only the LAPACK calls (the
Schur forms, the LU and Sylvester solves, the balancing) stay one call per weight.

How the result stays the reference's
------------------------------------
Every step is the operation of :mod:`gncrepro.lq.riccati.core` and
:mod:`gncrepro.lq.riccati.verify` applied to a stack: elementwise arithmetic is the same per
element; a stacked matrix product is the same BLAS call per matrix (with the same memory
layouts); stacked ``numpy.linalg.eigvals``/``eigvalsh`` are numpy's per-matrix LAPACK calls
(equal to the layer's direct calls below their size limits); Frobenius norms are
``numpy.vecdot`` over C-ordered rows, the BLAS dot product of ``fro_norm``.  A weight whose
solve leaves the common path anywhere (a failed initial Schur solve, a refinement step not
kept, a failed check, a bad weight) is solved again by the reference itself, so its result or
its error is the reference's by construction.  ``tests/test_riccati_sweep.py`` compares the
two bit for bit.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack

from gncrepro.lq.lyapunov import real_schur
from gncrepro.lq.riccati.axis import axis_mode_problem
from gncrepro.lq.riccati.bound import stacked_bounds
from gncrepro.lq.riccati.core import (
    AXIS_TOL,
    NEWTON_STEPS,
    InitialSolveFailed,
    fro_norm,
    solve_triangular,
    stable_subspace_solution,
)
from gncrepro.lq.riccati.solve import kalman, lqr
from gncrepro.lq.riccati.stacked import _f_stack, _fro, _lyapunov_solve, _norm_1, _residual, _t
from gncrepro.lq.riccati.verify import (
    DEFAULT_CORRECTION_TOL,
    DEFAULT_ERROR_TOL,
    DEFAULT_RESIDUAL_TOL,
    RiccatiInfo,
    as_matrix,
    failed_check,
)

__all__ = ["SWEEP_MAX", "lqr_sweep", "kalman_sweep"]

#: Largest number of states solved on the stacked path; larger systems are solved one weight at
#: a time by :func:`gncrepro.lq.riccati.lqr` (the overhead saved is negligible there).
SWEEP_MAX = 16
_EPS = float(np.finfo(float).eps)
_TINY = float(np.finfo(float).tiny)


def _stacked_solve(A, Bs, Q, ok, name, tols):
    """The schur-path solve of :func:`gncrepro.lq.riccati.care` for each problem
    ``(A, Bs[i], Q)`` with ``ok[i]``: the steps of
    :func:`gncrepro.lq.riccati.chain.verified_solve` (balancing, the initial Schur solve, two
    kept refinement steps, the checks) on the stack.  Returns ``(P, infos,
    ok)``, ``ok[i]`` false where problem ``i`` left that path (its entries are then unused)."""
    k, n, _ = Bs.shape
    ok = ok.copy()
    tol = [tols[k] for k in ("residual_tol", "correction_tol", "error_tol")]
    G = Bs @ _t(Bs)
    # symplectic_scaling
    M = np.empty((k, 2 * n, 2 * n))
    np.abs(A, out=M[:, :n, :n])
    np.abs(G, out=M[:, :n, n:])
    np.abs(Q, out=M[:, n:, :n])
    np.abs(A.T, out=M[:, n:, n:])
    M.reshape(k, -1)[:, :: 2 * n + 1] = 0.0
    ok &= np.isfinite(M).all(axis=(1, 2))
    sca = np.ones((k, 2 * n))
    for i in np.flatnonzero(ok):
        _, lo, hi, ps, info = lapack.dgebal(M[i], scale=1, permute=0)
        if info < 0:
            ok[i] = False
        else:
            sca[i, lo : hi + 1] = ps[lo : hi + 1]
    d = 2.0 ** np.round((np.log2(sca[:, n:]) - np.log2(sca[:, :n])) / 2.0)
    dd = d[:, :, None] * d[:, None, :]
    # balanced
    Ab = A * (d[:, :, None] / d[:, None, :])
    Bsb = d[:, :, None] * Bs
    Qb = Q / d[:, :, None] / d[:, None, :]
    norm_q, norm_a = fro_norm(Q), fro_norm(A)
    # initial_schur
    Gb = Bsb @ _t(Bsb)
    H = np.empty((k, 2 * n, 2 * n))
    H[:, :n, :n] = Ab
    np.negative(Gb, out=H[:, :n, n:])
    np.negative(Qb, out=H[:, n:, :n])
    np.negative(_t(Ab), out=H[:, n:, n:])
    h_norm = _norm_1(H)
    P0 = np.zeros((k, n, n))
    for i in np.flatnonzero(ok):
        try:
            P0[i] = stable_subspace_solution(H[i], h_norm[i])
        except (InitialSolveFailed, ValueError):
            ok[i] = False
    P0 = 0.5 * (P0 + _t(P0))
    # refine: a Newton step about P0, then a chord step with its closed-loop Schur form
    nqb, nab = _fro(Qb), _fro(Ab)
    res, r, _ = _residual(Ab, Bsb, Qb, P0, nqb, nab)
    r0 = r
    Acl0 = _t(Ab - Bsb @ (_t(Bsb) @ P0))
    T = np.zeros((k, n, n))
    Z = _f_stack(k, n)
    for i in np.flatnonzero(ok):
        try:
            T[i], Z[i], _ = real_schur(Acl0[i])
        except (np.linalg.LinAlgError, ValueError):
            ok[i] = False
    P = P0
    for _ in range(NEWTON_STEPS):
        dP = _lyapunov_solve(T, Z, -res, ok)
        P1 = P + dP
        ok &= np.isfinite(P1).all(axis=(1, 2))
        res1, r1, _ = _residual(Ab, Bsb, Qb, P1, nqb, nab)
        ok &= ~(r1 > 10.0 * np.maximum(r, _EPS))  # a step not kept: the reference's business
        P, res, r = P1, res1, r1
        corr = _fro(dP) / np.maximum(_fro(P), _TINY)
    Pb = P
    P = P * dd
    # solution_info and failed_check, on the caller's problem
    _, res_o, res_p = _residual(A, Bs, Q, P, norm_q, norm_a)
    Acl = A - Bs @ (_t(Bs) @ P)
    okm = ok[:, None, None]
    try:
        abscissa = np.linalg.eigvals(np.where(okm, Acl, 0.0)).real.max(axis=1)
        min_eig = np.linalg.eigvalsh(np.where(okm, P, 0.0)).min(axis=1)
    except np.linalg.LinAlgError:
        return P, [None] * k, np.zeros(k, dtype=bool)
    margin = AXIS_TOL * _norm_1(Acl)
    infos = [None] * k
    bound = stacked_bounds(Ab, Bsb, Qb, Pb, res, T, Z, dd, P, ok)  # riccati_bound's, per i
    for i in np.flatnonzero(ok):
        info = RiccatiInfo(
            float(res_o[i]),
            float(res_p[i]),
            float(r0[i]),
            NEWTON_STEPS,
            float(abscissa[i]),
            float(min_eig[i]),
            "schur",
            float(corr[i]),
            float(bound[i]),
        )
        problem = failed_check(name, info, P[i], tol[0], margin[i], *tol[1:])
        if (problem or axis_mode_problem(name, A, Q, abscissa[i], margin[i])) is None:
            infos[i] = info
        else:
            ok[i] = False
    return P, infos, ok


def _as_weights(weights) -> np.ndarray:
    w = np.asarray(weights)
    if np.iscomplexobj(w):
        raise ValueError("weights must be real, got a complex array")
    w = np.atleast_1d(w.astype(float))
    if w.ndim != 1:
        raise ValueError(f"weights must be 1-D, got shape {w.shape}")
    return w


def _empty(prepared, size, name):
    """The results of no weights: empty stacks of the documented shapes, ``K`` (0, m, n) (or
    ``L`` (0, n, p)) and ``P`` (0, n, n), no records; ``n = 0`` if ``A`` does not convert (the
    loop over no weights raises nothing)."""
    try:
        n = prepared()[0].shape[0]
    except ValueError:
        n = 0
    shape = (n, size) if name == "kalman" else (size, n)
    return np.zeros((0, *shape)), np.zeros((0, n, n)), []


def _sweep(w, size, reference, prepared, name, tols, gain):
    """``[reference(i) for i in range(len(w))]`` (the first error raised as that loop raises
    it), the problems after the first solved on the stacked path where they stay on it.

    ``reference(i)`` is the one-weight solve; ``prepared()`` (called once the first solve has
    passed the common arguments' checks) returns ``(A, B, Q)`` as that solve checks them;
    ``size`` is the order of the weight matrices; ``gain(Rc, Bs, P)`` forms the gain."""
    k = w.size
    if k == 0:
        return _empty(prepared, size, name)
    first = reference(0)
    results = [first] + [None] * (k - 1)
    A, B, Q = prepared()
    n = A.shape[0]
    if k > 1 and n <= SWEEP_MAX:
        with np.errstate(all="ignore"):  # entries of problems that left the path are unused
            ws = w[1:]
            Q = 0.5 * (Q + Q.T)  # checked()'s symmetrisation
            R = ws[:, None, None] * np.eye(size)
            R = 0.5 * (R + _t(R))
            ok = np.isfinite(ws)
            if size == 1:
                ok &= R[:, 0, 0] > 0.0
                Rc = np.sqrt(np.where(ok[:, None, None], R, 1.0))
            else:
                try:
                    Rc = np.linalg.cholesky(np.where(ok[:, None, None], R, np.eye(size)))
                except np.linalg.LinAlgError:
                    ok[:] = False
                    Rc = np.broadcast_to(np.eye(size), R.shape)
            Bs = np.zeros((ws.size, n, B.shape[1]))
            for i in np.flatnonzero(ok):
                try:
                    Bs[i] = solve_triangular(Rc[i], B.T, lower=True).T
                except (ValueError, np.linalg.LinAlgError):
                    ok[i] = False
            P, infos, ok = _stacked_solve(A, Bs, Q, ok, name, tols)
        for i in np.flatnonzero(ok):
            results[i + 1] = (gain(Rc[i], Bs[i], P[i]), P[i], infos[i])
    for i in range(1, k):
        if results[i] is None:
            results[i] = reference(i)
    return (
        np.stack([r[0] for r in results]),
        np.stack([r[1] for r in results]),
        [r[2] for r in results],
    )


def _order(name: str, M) -> int:
    """The number of rows (``B``'s columns are read by the caller) of ``M`` if it converts,
    else 1 (the reference then raises the conversion's error before it looks at the weight)."""
    try:
        return as_matrix(name, M).shape[1 if name in ("B",) else 0]
    except ValueError:
        return 1


def lqr_sweep(
    A,
    B,
    Q,
    weights,
    *,
    residual_tol: float = DEFAULT_RESIDUAL_TOL,
    correction_tol: float = DEFAULT_CORRECTION_TOL,
    error_tol: float = DEFAULT_ERROR_TOL,
):
    """LQR gains of one system for each input weight ``R = w I``: :func:`lqr` over a sweep.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        State weight, symmetric ``>= 0``.
    weights : array_like, shape (k,)
        The scalars ``w`` of the input weights ``R = w I_m`` (each ``> 0``; for one input,
        ``R = w``).
    residual_tol, correction_tol, error_tol : float, optional
        As :func:`gncrepro.lq.riccati.lqr`.

    Returns
    -------
    K : ndarray, shape (k, m, n)
        ``K[i]`` is ``lqr(A, B, Q, weights[i] * I)[0]``, bit for bit.
    P : ndarray, shape (k, n, n)
        The Riccati solutions, likewise.
    infos : list of RiccatiInfo
        Likewise.

    Raises
    ------
    ValueError, RiccatiError
        What the first failing call ``lqr(A, B, Q, weights[i] * I)`` raises.

    See Also
    --------
    gncrepro.lq.riccati.lqr : The one-weight solve it reproduces bit for bit.
    kalman_sweep : The dual sweep.

    References
    ----------
    Campbell & Crawley (the seed's second note), Eqs. 4-6 (``R_uu = rho I`` over a sweep of
    ``rho``); Laub, "A Schur method for solving algebraic Riccati equations", IEEE Trans. Autom.
    Control 24(6), 913-921 (1979); Kleinman, "On an iterative technique for Riccati equation
    computations", IEEE Trans. Autom. Control 13(1), 114-115 (1968).

    Examples
    --------
    >>> import numpy as np
    >>> from gncrepro.lq.riccati import lqr
    >>> A = np.array([[0.0, 1.0], [0.0, 0.0]]); B = np.array([[0.0], [1.0]])
    >>> K, P, infos = lqr_sweep(A, B, np.eye(2), [0.1, 1.0, 10.0])
    >>> K.shape, bool(np.array_equal(K[1], lqr(A, B, np.eye(2), np.eye(1))[0]))
    ((3, 1, 2), True)
    """
    w = _as_weights(weights)
    tols = {"residual_tol": residual_tol, "correction_tol": correction_tol, "error_tol": error_tol}
    m = _order("B", B)

    def reference(i):
        return lqr(A, B, Q, w[i] * np.eye(m), **tols)

    def prepared():
        return as_matrix("A", A), as_matrix("B", B), as_matrix("Q", Q)

    def gain(Rc, Bs, P):
        return solve_triangular(Rc.T, Bs.T @ P, lower=False)

    return _sweep(w, m, reference, prepared, "lqr", tols, gain)


def kalman_sweep(
    A,
    Bw,
    C,
    W,
    weights,
    *,
    residual_tol: float = DEFAULT_RESIDUAL_TOL,
    correction_tol: float = DEFAULT_CORRECTION_TOL,
    error_tol: float = DEFAULT_ERROR_TOL,
):
    """Kalman gains of one system for each sensor-noise intensity ``V = w I``: :func:`kalman`
    over a sweep.

    Parameters
    ----------
    A : array_like, shape (n, n)
    Bw : array_like, shape (n, d)
    C : array_like, shape (p, n)
    W : array_like, shape (d, d) or scalar
        Process-noise intensity, ``>= 0``.
    weights : array_like, shape (k,)
        The scalars ``w`` of ``V = w I_p`` (each ``> 0``; for one sensor, ``V = w``).
    residual_tol, correction_tol, error_tol : float, optional
        As :func:`gncrepro.lq.riccati.kalman`.

    Returns
    -------
    L : ndarray, shape (k, n, p)
        ``L[i]`` is ``kalman(A, Bw, C, W, weights[i] * I)[0]``, bit for bit.
    S : ndarray, shape (k, n, n)
        The filter Riccati solutions, likewise.
    infos : list of RiccatiInfo
        Likewise.

    Raises
    ------
    ValueError, RiccatiError
        What the first failing call ``kalman(A, Bw, C, W, weights[i] * I)`` raises.

    See Also
    --------
    gncrepro.lq.riccati.kalman : The one-intensity solve it reproduces bit for bit.
    lqr_sweep : The dual sweep.

    References
    ----------
    Campbell & Crawley (the seed's second note), Eq. 7 (``E{v v^T} = theta I`` over a sweep of
    ``theta``); Kalman & Bucy, "New results in linear filtering and prediction theory", J. Basic
    Eng. 83(1), 95-108 (1961); Laub, "A Schur method for solving algebraic Riccati equations", IEEE
    Trans. Autom. Control 24(6), 913-921 (1979).
    """
    w = _as_weights(weights)
    tols = {"residual_tol": residual_tol, "correction_tol": correction_tol, "error_tol": error_tol}
    p = _order("C", C)

    def reference(i):
        return kalman(A, Bw, C, W, w[i] * np.eye(p), **tols)

    def prepared():
        # the dual problem as kalman() hands it to the solver: (A^T, C^T, Bw W Bw^T)
        A0, Bw0, C0, W0 = (as_matrix(nm, x) for nm, x in (("A", A), ("Bw", Bw), ("C", C),
                                                           ("W", W)))  # fmt: skip
        Qf = Bw0 @ W0 @ Bw0.T
        return A0.T, C0.T, 0.5 * (Qf + Qf.T)

    def gain(Vc, Cs, S):
        return solve_triangular(Vc.T, Cs.T @ S, lower=False).T

    return _sweep(w, p, reference, prepared, "kalman", tols, gain)
