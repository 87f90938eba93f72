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
2. An initial solution ``P0`` from the stable invariant subspace of the Hamiltonian
   ``H = [[A, -Bs Bs^T], [-Q, -A^T]]`` (Laub's Schur method).  ``H`` is first balanced by a
   symplectic diagonal similarity ``diag(D, D^-1)`` (Benner's recipe: the diagonal of a
   balancing of ``|H|``, made symplectic by taking the geometric mean of each state's two
   scalings, rounded to powers of two so that it is exact); one ordered real Schur
   decomposition ``H = Z T Z^T`` with the ``n`` stable eigenvalues first then gives
   ``P0 = D (Z21 Z11^-1) D``.  The refinement (step 3) stays in the balanced coordinates,
   where the closed loop's Schur form is far less non-normal.  This is the floor of the
   dense method: its cost is that of one ordered Schur decomposition of a ``2n x 2n``
   matrix.  scipy's ``solve_continuous_are`` works on the ``(2n + m)`` extended pencil with
   QZ, measured 3-6x slower at 200-400 states and less accurate on stiff structural models.
   When the Schur path cannot separate the stable subspace (``Z11`` singular, too few stable
   eigenvalues, ``Z11^T Z21`` not symmetric) or its refined solution fails a check below,
   the others are tried in turn (``riccati_methods.DEFAULT_CHAIN``): scipy's balanced QZ
   solver on the scaled problem (``method="scipy"``), SLICOT's ``sb02md`` and ``sb02od``
   when slycot is installed (CAREX 2.6 at ``eps >= 3e6``, a Hamiltonian whose scaling
   defeats the balancing, is solved only by them), scipy's extended pencil on the unscaled
   ``B``, ``R`` (an ill-conditioned ``R`` is never factored there); ``info.method`` names
   the one returned.  A passing solution whose refinement has not converged
   (``riccati_methods.unconverged``, CAREX 2.6 at ``eps = 1e6``) is kept while the others
   are tried; the smallest ``error_bound`` wins.  A refusal lists what each method gave.
3. Two refinement steps in defect-correction form: solve
   ``(A - G P)^T dP + dP (A - G P) = -Res(P)`` (Bartels-Stewart on the real Schur form of
   the closed loop, :mod:`gncrepro.lq.lyapunov`) and set ``P <- P + dP``.  The first is a
   Newton (Kleinman) step; the second reuses its Schur form (a chord step, as accurate here
   because the second correction is at rounding level).  A step is kept only when it does not
   make the residual worse.  For an undamped mode at ``rho = 1e10`` an unrefined solution's
   gain is off by 1.2e-6 relative while its residual is 1e-11, and at ``rho = 1e-10`` its
   ``P`` is off by 2e-7; after refinement both agree with the closed form to about 1e-15
   (gain) and 2e-11 (``P``) (see ``tests/test_riccati.py``).  One step is not enough there:
   the gain is still 1.8e-12 off at a residual of 8e-17.
4. The normalised residual ``||Res||_F / (||Q|| + 2 ||A|| ||P|| + ||P Bs Bs^T P||)`` (a
   backward-error measure, invariant under scaling of ``Q`` and of ``A``), the closed-loop
   spectral abscissa and the smallest eigenvalue of ``P`` are checked; a :class:`RiccatiError`
   is raised past the bounds instead of returning a wrong answer.  So is a solution whose
   last refinement step ``info.correction`` exceeds ``correction_tol``.
5. The accuracy statement is ``info.error_bound`` (:mod:`gncrepro.lq.riccati.bound`): an
   estimated bound on the relative forward error ``max|P - P*| / max|P|``, the norm of the
   inverse closed-loop Lyapunov operator (Hager/Higham's 1-norm estimator on the
   refinement's Schur form; exact from the Kronecker form for ``n <= 8``) applied to the
   residual plus the rounding error of computing it.  A step size is not an accuracy: on
   CAREX 2.8 at ``eps = 1e-6`` the last step was 2e-10 while ``P`` was 4.3e-5 off; the
   bound there is 1e-2.  Past ``error_tol`` (default 1e-4, :data:`DEFAULT_ERROR_TOL`: the
   bound is worst-case and exceeds the true error by 1e2-1e8 on this package's models) the
   solution is refused with the bound named.  On every CAREX case a returned ``P`` is within
   its bound (``tests/test_riccati_bound.py``, ``benchmarks/bench_carex.py``).  Every method's
   ``P0`` gets the same checks (slycot is not a dependency; the benchmarks compare it).
6. :func:`care` (:func:`lqr`, :func:`kalman` on request) refines with an exact or extended
   precision residual (:mod:`gncrepro.lq.riccati.extended`) and refuses a closed loop that
   drifts to the imaginary axis (CAREX 2.5, ``eps = 0``); every solve refuses a closed loop at
   the axis with an unobservable mode there (:mod:`gncrepro.lq.riccati.axis`).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.riccati.chain import verified_solve
from gncrepro.lq.riccati.core import AXIS_TOL, NEWTON_STEPS, solve_triangular
from gncrepro.lq.riccati.methods import Unscaled
from gncrepro.lq.riccati.verify import (
    DEFAULT_CORRECTION_TOL,
    DEFAULT_ERROR_TOL,
    DEFAULT_RESIDUAL_TOL,
    RiccatiError,
    RiccatiInfo,
    as_matrix,
    check_solution,
    check_square,
    check_symmetric,
    check_tolerances,
    checked,
    min_eigvalsh,
    validated,
)

__all__ = ["RiccatiError", "RiccatiInfo", "care", "lqr", "kalman",
           "DEFAULT_RESIDUAL_TOL", "DEFAULT_CORRECTION_TOL", "DEFAULT_ERROR_TOL",
           "NEWTON_STEPS", "METHODS", "AXIS_TOL", "check_solution"]  # fmt: skip

#: Methods for the initial solution (module docstring, :mod:`gncrepro.lq.riccati.methods`).
METHODS = ("schur", "scipy", "slycot", "sb02od", "pencil")


def care(
    A,
    B,
    Q,
    R,
    *,
    residual_tol: float = DEFAULT_RESIDUAL_TOL,
    correction_tol: float = DEFAULT_CORRECTION_TOL,
    name: str = "lqr",
    method: str = "schur",
    error_tol: float = DEFAULT_ERROR_TOL,
    extended: bool = True,
):
    """Solve ``A^T P + P A + Q - P B R^-1 B^T P = 0`` for the stabilizing ``P``, with checks.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        Symmetric, may be indefinite (CAREX 1.3, 1.4, 2.5; then ``P`` need not be ``>= 0``;
        :func:`lqr` requires ``Q >= 0``).
    R : array_like, shape (m, m) or scalar
        Symmetric, ``> 0``.
    residual_tol : float
        Bound on the normalised residual; larger raises :class:`RiccatiError`.
    correction_tol : float
        Bound on ``info.correction`` (the last refinement step); larger raises.
    name : str
        Used in error messages ("lqr" or "kalman").
    method : {"schur", "scipy", "slycot", "sb02od", "pencil"}
        The initial solve (module docstring, step 2): ``"schur"`` (default) tries the methods
        of :data:`gncrepro.lq.riccati.methods.DEFAULT_CHAIN` in turn; the others are alone.
    error_tol : float
        Bound on ``info.error_bound`` (the estimated relative forward error of ``P``,
        :class:`RiccatiInfo`); larger raises, naming the bound.
    extended : bool
        Refine further with an exact (up to 8 states) or extended-precision (up to
        :data:`~gncrepro.lq.riccati.extended.EXTENDED_MAX_N`) residual (default):
        :mod:`gncrepro.lq.riccati.extended`.  On CAREX 2.4 at ``eps = 1e-6`` this takes the
        error from 1.4e-11 to 0 (``tests/test_riccati_extended.py``).

    Returns
    -------
    P : ndarray, shape (n, n)
        Symmetric stabilizing solution.
    G_half : ndarray, shape (n, m)
        ``B G^-T`` with ``R = G G^T`` (the scaled input matrix).
    R_chol : ndarray, shape (m, m)
        Lower Cholesky factor ``G`` of ``R``.
    info : RiccatiInfo

    Raises
    ------
    ValueError
        For malformed arguments or an unknown ``method``.
    RiccatiError
        When no method gives a solution that passes the residual, stability,
        definiteness (for ``Q >= 0``) and error-bound checks.

    See Also
    --------
    lqr : The regulator, with ``Q >= 0`` required and the gain formed.
    kalman : The filter (the dual equation).
    check_solution : The same checks for a solution from elsewhere.
    scipy.linalg.solve_continuous_are : The extended-pencil solver, one of the chain's methods.

    References
    ----------
    Laub, "A Schur method for solving algebraic Riccati equations", IEEE Trans. Autom. Control
    24(6), 913-921 (1979) (the Schur method of step 2); Arnold & Laub, "Generalized eigenproblem
    algorithms and software for algebraic Riccati equations", Proc. IEEE 72(12), 1746-1754 (1984);
    Benner, "Symplectic balancing of Hamiltonian matrices", SIAM J. Sci. Comput. 22(5), 1885-1904
    (2001) (the balancing); Kleinman, "On an iterative technique for Riccati equation computations",
    IEEE Trans. Autom. Control 13(1), 114-115 (1968) (the refinement); Kenney, Laub & Wette, "Error
    bounds for Newton refinement of solutions to algebraic Riccati equations", Math. Control Signals
    Systems 3(3), 211-224 (1990) (the error bound); Abels & Benner, "CAREX - a collection of
    benchmark examples for continuous-time algebraic Riccati equations (version 2.0)", SLICOT
    Working Note 1999-14 (1999) (the test set, indefinite ``Q`` included).

    Examples
    --------
    The double integrator with ``Q = I``, ``R = 1`` has ``P = [[sqrt(3), 1], [1, sqrt(3)]]``:

    >>> import numpy as np
    >>> A = np.array([[0.0, 1.0], [0.0, 0.0]]); B = np.array([[0.0], [1.0]])
    >>> P, Bs, Rc, info = care(A, B, np.eye(2), 1.0)
    >>> np.allclose(P, [[np.sqrt(3), 1.0], [1.0, np.sqrt(3)]]), info.method
    (True, 'schur')
    """
    return _care(A, B, Q, R, residual_tol, correction_tol, name, method, error_tol, False, extended)


def _care(A, B, Q, R, residual_tol, correction_tol, name, method, error_tol, q_psd, extended):
    _check_method(method)
    check_tolerances(residual_tol=residual_tol, correction_tol=correction_tol, error_tol=error_tol)
    A, Bs, Q, Rc = validated(A, B, Q, R, q_psd=q_psd)
    psd = q_psd or bool(min_eigvalsh(Q) >= -1e-12 * max(1.0, np.abs(Q).max()))
    tols = (residual_tol, correction_tol, error_tol)
    P, info = verified_solve(A, Bs, Q, tols, name, method, Unscaled(B, R), psd, extended)
    return P, Bs, Rc, info


def _check_method(method: str) -> None:
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}, got {method!r}")


def lqr(
    A,
    B,
    Q,
    R,
    *,
    residual_tol: float = DEFAULT_RESIDUAL_TOL,
    correction_tol: float = DEFAULT_CORRECTION_TOL,
    method: str = "schur",
    error_tol: float = DEFAULT_ERROR_TOL,
    extended: bool = False,
):
    """Infinite-horizon LQR gain, ``u = -K x``: minimises ``int x^T Q x + u^T R u dt`` for
    ``xdot = A x + B u``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        State weight, symmetric ``>= 0`` (seed Eq. 4: ``Cz^T Cz``), the LQR contract: an
        indefinite ``Q`` raises ``ValueError`` (:func:`care` accepts it).
    R : array_like, shape (m, m) or scalar
        Input weight, symmetric ``> 0`` (seed Eq. 4: ``rho I``).
    residual_tol : float, optional
        Bound on the normalised residual (default ``1e-10``).
    correction_tol : float, optional
        Bound on the last refinement step ``info.correction`` (default ``1e-6``).
    method : {"schur", "scipy", "slycot", "sb02od", "pencil"}, optional
        The initial solve (see :func:`care`); every method gets the same refinement and checks.
    error_tol : float, optional
        Bound on ``info.error_bound``, the estimated relative forward error of ``P`` (default
        ``1e-4``, :data:`DEFAULT_ERROR_TOL`).
    extended : bool, optional
        Refine further with an exact or extended-precision residual (as :func:`care` does by
        default); off by default so that :func:`~gncrepro.lq.riccati.sweep.lqr_sweep` gives
        the same bits as one call per weight.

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

    See Also
    --------
    kalman : The dual (estimator) problem.
    care : The general equation (``Q`` may be indefinite).
    gncrepro.lq.riccati.sweep.lqr_sweep : The same over many input weights.
    control.lqr : python-control's, with the same sign convention ``u = -K x``.

    References
    ----------
    Campbell & Crawley (the seed's second note), Eqs. 3-6 (the cost, the weights, the gain, the
    ARE); Kwakernaak & Sivan, *Linear Optimal Control Systems*, Wiley-Interscience (1972); Laub, "A
    Schur method for solving algebraic Riccati equations", IEEE Trans. Autom. Control 24(6), 913-921
    (1979).

    Examples
    --------
    The double integrator with ``Q = I``, ``R = 1``: ``K = [1, sqrt(3)]``:

    >>> import numpy as np
    >>> A = np.array([[0.0, 1.0], [0.0, 0.0]]); B = np.array([[0.0], [1.0]])
    >>> K, P, info = lqr(A, B, np.eye(2), 1.0)
    >>> np.allclose(K, [[1.0, np.sqrt(3)]]), bool(info.residual < 1e-12)
    (True, True)
    """
    P, Bs, Rc, info = _care(
        A, B, Q, R, residual_tol, correction_tol, "lqr", method, error_tol, True, extended
    )
    # K = R^-1 B^T P = Rc^-T (Bs^T P)
    K = solve_triangular(Rc.T, Bs.T @ P, lower=False)
    return K, P, info


def kalman(
    A,
    Bw,
    C,
    W,
    V,
    *,
    residual_tol: float = DEFAULT_RESIDUAL_TOL,
    correction_tol: float = DEFAULT_CORRECTION_TOL,
    method: str = "schur",
    error_tol: float = DEFAULT_ERROR_TOL,
    extended: bool = False,
):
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
    residual_tol : float, optional
        Bound on the normalised residual (default ``1e-10``).
    correction_tol : float, optional
        Bound on the last refinement step ``info.correction`` (default ``1e-6``).
    method : {"schur", "scipy", "slycot", "sb02od", "pencil"}, optional
        The initial solve (see :func:`care`).
    error_tol : float, optional
        Bound on ``info.error_bound`` of ``S`` (default ``1e-4``, see :func:`lqr`).
    extended : bool, optional
        The exact or extended-precision refinement, as :func:`lqr` (off by default).

    Returns
    -------
    L : ndarray, shape (n, p)
        ``L = S C^T V^-1``; the estimator error matrix is ``A - L C``.  The seed's ``H``.
    S : ndarray, shape (n, n)
        Stabilizing solution of ``A S + S A^T + Bw W Bw^T - S C^T V^-1 C S = 0``.
    info : RiccatiInfo

    See Also
    --------
    lqr : The dual (regulator) problem.
    gncrepro.lq.riccati.sweep.kalman_sweep : The same over many sensor-noise intensities.
    control.lqe : python-control's estimator gain.

    References
    ----------
    Campbell & Crawley (the seed's second note), Eq. 7 and the dual ARE after it; Kalman & Bucy,
    "New results in linear filtering and prediction theory", J. Basic Eng. 83(1), 95-108 (1961);
    Laub, "A Schur method for solving algebraic Riccati equations", IEEE Trans. Autom. Control
    24(6), 913-921 (1979).

    Examples
    --------
    ``xdot = -x + w``, ``y = x + v`` with unit intensities: ``S^2 + 2 S - 1 = 0``, so
    ``L = S = sqrt(2) - 1``:

    >>> import numpy as np
    >>> L, S, info = kalman(-1.0, 1.0, 1.0, 1.0, 1.0)
    >>> bool(abs(L[0, 0] - (np.sqrt(2) - 1)) < 1e-12)
    True
    """
    # the filter's own argument names in every message (the dual problem is solved below)
    A = as_matrix("A", A)
    n = A.shape[0]
    check_square("A", A, n)
    Bw = as_matrix("Bw", Bw)
    C = as_matrix("C", C)
    W = as_matrix("W", W)
    V = as_matrix("V", V)
    if Bw.shape[0] != n:
        raise ValueError(f"Bw must have {n} rows (the number of states), got shape {Bw.shape}")
    if C.shape[1] != n:
        raise ValueError(f"C must have {n} columns (the number of states), got shape {C.shape}")
    if W.shape != (Bw.shape[1], Bw.shape[1]):
        raise ValueError(f"W must have shape ({Bw.shape[1]}, {Bw.shape[1]}), got {W.shape}")
    if V.shape != (C.shape[0], C.shape[0]):
        raise ValueError(f"V must have shape ({C.shape[0]}, {C.shape[0]}), got {V.shape}")
    check_symmetric("W", W)
    check_symmetric("V", V)
    wmin = min_eigvalsh(0.5 * (W + W.T))
    if wmin < 0 and wmin < -1e-12 * max(1.0, np.abs(W).max()):
        raise ValueError(f"W must be positive semidefinite, smallest eigenvalue {wmin:.3e}")
    if min_eigvalsh(0.5 * (V + V.T)) <= 0:
        raise ValueError("V must be positive definite (e.g. theta > 0)")
    Qf = Bw @ W @ Bw.T
    Qf = 0.5 * (Qf + Qf.T)
    # The dual problem (A^T, C^T, Qf, V) for care(); its arguments are checked above except Qf,
    # which can overflow: as_matrix's check of it, then care's own checks (checked()).
    _check_method(method)
    check_tolerances(residual_tol=residual_tol, correction_tol=correction_tol, error_tol=error_tol)
    if not np.isfinite(Qf).all():
        raise ValueError("Bw W Bw^T must be finite (it overflows: NaN or infinite entries)")
    At, Cs, Qf, Vc = checked(A.T, C.T, Qf, V)
    tols = (residual_tol, correction_tol, error_tol)
    S, info = verified_solve(At, Cs, Qf, tols, "kalman", method, Unscaled(C.T, V), True, extended)
    L = solve_triangular(Vc.T, Cs.T @ S, lower=False).T
    return L, S, info
