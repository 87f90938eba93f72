"""Continuous Lyapunov equations by Bartels-Stewart with a recursive (blocked) triangular stage.

``A X + X A^T = C`` (``C`` symmetric) is reduced by the real Schur form ``A = Z T Z^T`` to
``T Y + Y T^T = Z^T C Z`` with ``X = Z Y Z^T``.  LAPACK's ``dtrsyl`` solves the quasi-triangular
equation one (1x1 or 2x2) block at a time, which is memory-bound: 72 ms at 400 states on one
core here, more than the Schur decomposition itself.  Splitting ``T = [[T11, T12], [0, T22]]``
(never inside a 2x2 block) gives

    T22 Y22 + Y22 T22^T = F22                          (Lyapunov, recursively)
    T11 Y12 + Y12 T22^T = F12 - T12 Y22                (Sylvester, dtrsyl)
    T11 Y11 + Y11 T11^T = F11 - T12 Y12^T - Y12 T12^T  (Lyapunov, recursively)

so most of the work becomes matrix products (``Y21 = Y12^T`` by symmetry).  Measured here
(one BLAS thread): 400 states 11 ms instead of 72 ms, 200 states 2.2 ms instead of 7 ms, to the
same relative residual (about 1e-15).  This is the Lyapunov solve of the Newton refinement in
:mod:`gncrepro.lq.riccati.solve` and of the gramians at scale.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
from scipy.linalg import lapack

from gncrepro.validation import square_matrix, symmetric_matrix

__all__ = ["solve_lyapunov", "SchurLyapunov", "real_schur"]

#: Below this size the quasi-triangular equation goes to ``dtrsyl`` directly.
_LEAF = 32

#: ``dgees``' optimal workspace per order ``n``: its workspace query depends on ``n`` only
#: (through ``ILAENV`` and ``dhseqr``'s own query), so it is asked once per size.
_GEES_LWORK: dict[int, int] = {}


def _select_none(wr, wi=None):
    return None


def _select_lhp(wr, wi=None):
    return wr < 0.0


def real_schur(M: np.ndarray, *, sort_lhp: bool = False, overwrite: bool = False):
    """Real Schur form ``M = Z T Z^T`` by LAPACK ``dgees``, without scipy's per-call overhead.

    The call ``scipy.linalg.schur(M, sort="lhp" if sort_lhp else None, check_finite=False)``
    makes (same routine, same workspace, so the same bits) without its per-call argument
    handling, which dominates for the small matrices of a parameter sweep.

    Parameters
    ----------
    M : ndarray, shape (n, n)
        Real float64, finite (not checked: the callers check their arguments), ``n >= 1``.
    sort_lhp : bool
        Order the eigenvalues with negative real part first.
    overwrite : bool
        ``M`` may be overwritten (used only when it is Fortran-contiguous).

    Returns
    -------
    T, Z : ndarray, shape (n, n)
        ``T`` upper quasi-triangular (2x2 blocks for complex pairs), ``Z`` orthogonal.
    sdim : int
        The number of eigenvalues with negative real part (0 when ``sort_lhp`` is false).

    Raises
    ------
    numpy.linalg.LinAlgError
        As :func:`scipy.linalg.schur`: the Schur form was not found, or the ordered one could
        not be formed (eigenvalues that change sides during the swaps).
    ValueError
        An illegal argument reported by LAPACK.

    See Also
    --------
    scipy.linalg.schur : The same decomposition (the reference for these bits).
    SchurLyapunov : Keeps it for repeated Lyapunov solves.

    References
    ----------
    Golub & Van Loan, *Matrix Computations* (the real Schur decomposition); LAPACK's ``dgees``.

    Examples
    --------
    >>> import numpy as np
    >>> M = np.array([[0.0, 1.0], [-4.0, -0.4]])
    >>> T, Z, sdim = real_schur(M, sort_lhp=True)
    >>> bool(np.allclose(Z @ T @ Z.T, M)), sdim
    (True, 2)
    """
    n = M.shape[0]
    lwork = _GEES_LWORK.get(n)
    if lwork is None:
        lwork = int(lapack.dgees(_select_none, M, lwork=-1)[-2][0].real)
        _GEES_LWORK[n] = lwork
    T, sdim, _, _, Z, _, info = lapack.dgees(
        _select_lhp if sort_lhp else _select_none,
        M,
        lwork=lwork,
        overwrite_a=overwrite,
        sort_t=1 if sort_lhp else 0,
    )
    if info < 0:
        raise ValueError(f"illegal value in {-info}-th argument of internal gees")
    if info == n + 1:
        raise np.linalg.LinAlgError("Eigenvalues could not be separated for reordering.")
    if info == n + 2:
        raise np.linalg.LinAlgError("Leading eigenvalues do not satisfy sort condition.")
    if info > 0:
        raise np.linalg.LinAlgError("Schur form not found. Possibly ill-conditioned.")
    return T, Z, sdim


def _sylvester_quasi_triangular(T1, T2, F):
    """``T1 X + X T2^T = F`` for upper quasi-triangular ``T1``, ``T2`` (LAPACK ``dtrsyl``)."""
    X, scale, info = lapack.dtrsyl(T1, T2, F, tranb="T")
    if info < 0 or not scale > 0:
        raise np.linalg.LinAlgError(f"dtrsyl failed (info = {info}, scale = {scale})")
    # info = 1: T1 and -T2 have close eigenvalues; the solution is computed with perturbed
    # values (the caller's residual checks decide whether it is good enough).
    return X / scale if scale != 1.0 else X


def _lyapunov_quasi_triangular(T, F):
    """``T Y + Y T^T = F``, ``T`` upper quasi-triangular (real Schur form), ``F`` symmetric."""
    n = T.shape[0]
    if n <= _LEAF:
        return _sylvester_quasi_triangular(T, T, F)
    k = n // 2
    if T[k, k - 1] != 0.0:  # keep a 2x2 block whole
        k += 1
    T11, T12, T22 = T[:k, :k], T[:k, k:], T[k:, k:]
    Y22 = _lyapunov_quasi_triangular(T22, F[k:, k:])
    Y12 = _sylvester_quasi_triangular(T11, T22, F[:k, k:] - T12 @ Y22)
    W = T12 @ Y12.T
    Y11 = _lyapunov_quasi_triangular(T11, F[:k, :k] - W - W.T)
    Y = np.empty_like(F)
    Y[:k, :k] = Y11
    Y[:k, k:] = Y12
    Y[k:, :k] = Y12.T
    Y[k:, k:] = Y22
    return Y


class SchurLyapunov:
    """Repeated solves of ``M X + X M^T = C`` for one ``M`` (its real Schur form is kept).

    Bartels-Stewart with the recursive triangular stage of the module docstring; the Schur
    decomposition is paid once, each :meth:`solve` costs two products with ``Z`` and the
    triangular stage.

    Parameters
    ----------
    M : array_like, shape (n, n)
        Real; ``M`` and ``-M`` must have no common eigenvalue (e.g. ``M`` stable).  Not
        validated here (:func:`solve_lyapunov` validates).

    See Also
    --------
    solve_lyapunov : One solve, with argument checks.
    gncrepro.lq.gramians.observability_gramian : Uses it (seed Eq. 12).
    scipy.linalg.solve_continuous_lyapunov : scipy's (``dtrsyl`` on the whole Schur form).

    References
    ----------
    Bartels & Stewart, "Solution of the matrix equation AX + XB = C", Comm. ACM 15 (1972);
    Jonsson & Kagstrom, "Recursive blocked algorithms for solving triangular systems", ACM Trans.
    Math. Softw. 28 (2002), for the recursive splitting.

    Examples
    --------
    >>> import numpy as np
    >>> A = np.array([[0.0, 1.0], [-4.0, -0.4]])
    >>> lyap = SchurLyapunov(A)
    >>> X1, X2 = lyap.solve(-np.eye(2)), lyap.solve(-np.diag([0.0, 1.0]))
    >>> bool(np.allclose(A @ X1 + X1 @ A.T, -np.eye(2)))
    True
    >>> bool(np.allclose(A @ X2 + X2 @ A.T, -np.diag([0.0, 1.0])))
    True
    >>> [round(float(r), 12) for r in lyap.eigenvalues_real_part]
    [-0.2, -0.2]
    """

    def __init__(self, M):
        M = np.asarray(M, dtype=float)
        if M.size:
            self.T, self.Z, _ = real_schur(M)  # M = Z T Z^T
        else:
            self.T, self.Z = sla.schur(M, check_finite=False)

    @property
    def eigenvalues_real_part(self) -> np.ndarray:
        """Real parts of the eigenvalues of ``M``, shape (n,) (the diagonal of the standardised
        real Schur form, whose 2x2 blocks have equal diagonal entries)."""
        return np.diag(self.T).copy()

    def solve(self, C) -> np.ndarray:
        """``X`` (n, n), symmetric, with ``M X + X M^T = C`` (``C`` symmetric, shape (n, n))."""
        Z = self.Z
        if not Z.size:  # the empty system (dtrsyl refuses empty arrays)
            return np.zeros((0, 0))
        Y = _lyapunov_quasi_triangular(self.T, Z.T @ np.asarray(C, dtype=float) @ Z)
        X = Z @ Y @ Z.T
        return 0.5 * (X + X.T)


def solve_lyapunov(M, C) -> np.ndarray:
    """Solve ``M X + X M^T = C`` for symmetric ``C``, with the recursive triangular stage.

    ``scipy.linalg.solve_continuous_lyapunov``'s convention; its triangular stage is the
    recursive one of the module docstring (most of the work in matrix products).

    Parameters
    ----------
    M : array_like, shape (n, n)
        ``M`` and ``-M`` with no common eigenvalue (e.g. ``M`` stable).
    C : array_like, shape (n, n)
        Symmetric.

    Returns
    -------
    X : ndarray, shape (n, n)
        Symmetric.

    Raises
    ------
    ValueError
        ``M`` not square, ``C`` not symmetric or of another size, non-finite entries.
    numpy.linalg.LinAlgError
        The Schur form or the triangular solve failed.

    See Also
    --------
    SchurLyapunov : Many right-hand sides for one ``M``.
    gncrepro.lq.gramians.observability_gramian : Seed Eq. 12 by it (and the dual gramian).
    scipy.linalg.solve_continuous_lyapunov, control.lyap : The library alternatives.

    References
    ----------
    Bartels & Stewart, Comm. ACM 15 (1972); Campbell & Crawley, Eq. 12 (the gramian it solves
    for ``M = A^T``, ``C = -Cz^T Cz``).

    Examples
    --------
    The controllability gramian ``W`` of a stable ``(A, B)``, ``A W + W A^T + B B^T = 0``:

    >>> import numpy as np
    >>> A = np.array([[0.0, 1.0], [-4.0, -0.4]]); B = np.array([[0.0], [1.0]])
    >>> W = solve_lyapunov(A, -B @ B.T)
    >>> bool(np.allclose(A @ W + W @ A.T, -B @ B.T))
    True
    >>> bool(np.allclose(W, np.diag([1 / (4 * 0.1 * 2.0**3), 1 / (4 * 0.1 * 2.0)])))
    True
    """
    M = square_matrix("M", M)
    C = symmetric_matrix("C", C, M.shape[0])
    return SchurLyapunov(M).solve(C)
