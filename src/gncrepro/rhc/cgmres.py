"""Continuation/GMRES (C/GMRES) for receding-horizon optimal control (Ohtsuka, Automatica 2004):
the numpy reference implementation.

The horizon ``T`` is split into ``N`` steps of ``dtau = T / N``.  For the current state ``x`` and
the stacked unknowns ``U = [w_0, ..., w_{N-1}]`` (inputs, multipliers and dummy inputs of each
step, :mod:`gncrepro.rhc.ocp`), states are predicted forward by Euler,
``x_{i+1} = x_i + dtau f(x_i, u_i)``, costates backward, ``lam_N = phi_x(x_N)``,
``lam_i = lam_{i+1} + dtau H_x(x_i, w_i, lam_{i+1})``, and the stationarity residual is
``F = [H_w(x_i, w_i, lam_{i+1})]_i``.  Instead of solving ``F = 0`` at every instant, ``dU/dt``
is chosen so that ``dF/dt = -zeta F`` (the stabilized continuation): with forward differences
of step ``h``,

    A v = [F(U + h v, x + h xdot, t + h) - F(U, x + h xdot, t + h)] / h,
    b   = (1/h - zeta) F(U, x, t) - F(U, x + h xdot, t + h) / h,

``A Udot = b`` is solved by a fixed number ``kmax`` of GMRES iterations (no restart, started from
the previous ``Udot``), and ``U <- U + dt Udot``.

The horizon follows :class:`gncrepro.rhc.settings.CGMRESSettings` (receding or fixed final
time).  The same continuation run in the horizon length at a frozen state, from ``T = 0``
(:meth:`CGMRES.continuation_in_horizon`), turns the two-point boundary-value problem into an
initial-value problem: it gives the optimal ``U`` from which a run can start.

:class:`gncrepro.rhc.compiled.CompiledCGMRES` runs the same algorithm compiled; this class is
the reference the tests compare it with.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from gncrepro.rhc.gmres import gmres_fixed
from gncrepro.rhc.settings import CGMRESSettings
from gncrepro.validation import real_array

__all__ = ["Problem", "CGMRES", "CGMRESDiverged", "gmres_fixed"]


class Problem(Protocol):
    """What the reference solver needs of a problem (all arrays 1-D); :class:`OCP` has it.

    See Also
    --------
    gncrepro.rhc.ocp.OCP : The problem class that implements it.
    CGMRES : The solver that needs it.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """

    nx: int
    nu: int  # physical inputs: the first nu unknowns of a step
    nw: int  # unknowns per horizon step

    # t: the time (step i of a prediction from the time t0 at t0 + i dtau)
    def f(self, x: np.ndarray, w: np.ndarray, t: float = 0.0) -> np.ndarray: ...

    def hx(self, x: np.ndarray, w: np.ndarray, lam: np.ndarray, t: float = 0.0) -> np.ndarray: ...

    def hu(self, x: np.ndarray, w: np.ndarray, lam: np.ndarray, t: float = 0.0) -> np.ndarray: ...

    def phix(self, x: np.ndarray, t: float = 0.0) -> np.ndarray: ...

    def project(self, U: np.ndarray) -> np.ndarray: ...


class CGMRESDiverged(RuntimeError):
    """||F|| grew past its bound or became NaN, or a start could not be solved.

    Parameters
    ----------
    message : str
    t : float, optional
        The time at which ``||F||`` passed its bound (``None``: the start at ``t = 0``
        failed, or the raiser does not know).
    norm_F : float, optional
        The residual norm ``||F||`` then (NaN when it was not finite).

    Attributes
    ----------
    t, norm_F : float or None
        As given.

    See Also
    --------
    gncrepro.rhc.simulate.simulate : Raises it with ``t`` and ``norm_F``.
    gncrepro.rhc.settings.CGMRESSettings : Its ``f_bound``.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """

    def __init__(self, message: str, *, t: float | None = None, norm_F: float | None = None):
        super().__init__(message)
        self.t = t
        self.norm_F = norm_F

    def __reduce__(self):  # picklable with its data (multiprocessing, a Snakemake job's error)
        return (_diverged_again, (str(self), self.t, self.norm_F))


def _diverged_again(message, t, norm_F):
    return CGMRESDiverged(message, t=t, norm_F=norm_F)


class CGMRES:
    """The C/GMRES solver for one problem (numpy reference).

    Parameters
    ----------
    problem : Problem
        Usually an :class:`gncrepro.rhc.ocp.OCP`.
    settings : CGMRESSettings

    Attributes
    ----------
    U : ndarray, shape (N nw,)
        The unknowns of every horizon step (set it, or start with :meth:`continuation_in_horizon`
        or :meth:`newton`); ``U[:nu]`` is the input applied at the next update.
    Udot : ndarray, shape (N nw,)
        Its rate from the last update (GMRES starts from it).

    See Also
    --------
    gncrepro.rhc.compiled.CompiledCGMRES : The same algorithm compiled.
    gncrepro.rhc.simulate.simulate : The closed loop that runs it.
    gncrepro.rhc.settings.CGMRESSettings : Its settings.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Saad & Schultz, "GMRES: a generalized minimal
    residual algorithm for solving nonsymmetric linear systems", SIAM J. Sci. Stat. Comput. 7(3),
    856-869 (1986).

    Kokubun, Anazawa & Fujii (the seed's third note), Introduction: Ohtsuka & Fujii's stabilized
    continuation (its Refs. 5-6) with receding horizon control as a real-time optimal state
    feedback.
    """

    #: Up to this many unknowns, :meth:`newton` forms the Jacobian (see there).
    DENSE_NEWTON_MAX = 400

    def __init__(self, problem: Problem, settings: CGMRESSettings):
        if not isinstance(settings, CGMRESSettings):
            raise TypeError(f"settings must be a CGMRESSettings, got {type(settings).__name__}")
        self.problem = problem
        self.settings = settings
        self.N = settings.N
        self.h = settings.fd_step
        n = self.N * problem.nw
        self.U = np.zeros(n)
        self.Udot = np.zeros(n)

    def set_params(self, **values) -> None:
        """Change parameter values between updates without a rebuild (``self.problem``
        becomes ``problem.with_params(**values)``, an :class:`gncrepro.rhc.ocp.OCP`); ``U``
        and ``Udot`` (the warm start) are kept."""
        if not hasattr(self.problem, "with_params"):
            raise TypeError(f"{type(self.problem).__name__} has no parameters (with_params)")
        self.problem = self.problem.with_params(**values)

    # ----------------------------------------------------------------------------------------
    def horizon(self, t: float) -> float:
        """Horizon length at time ``t``."""
        return self.settings.horizon_at(t)

    def residual_T(self, U: np.ndarray, x: np.ndarray, T: float, t: float = 0.0) -> np.ndarray:
        """Stacked stationarity residual ``F`` (N nw,) for horizon length ``T`` at the time
        ``t`` (step ``i`` of the prediction at ``t + i dtau``)."""
        p, N, nw = self.problem, self.N, self.problem.nw
        dtau = T / N
        Us = np.asarray(U, dtype=float).reshape(N, nw)
        xs = self.predicted(U, x, T, t)
        lam = p.phix(xs[N], t + N * dtau)
        F = np.empty((N, nw))
        for i in range(N - 1, -1, -1):
            ti = t + i * dtau
            F[i] = p.hu(xs[i], Us[i], lam, ti)
            lam = lam + dtau * p.hx(xs[i], Us[i], lam, ti)
        return F.ravel()

    def residual(self, U, x, t):
        return self.residual_T(U, x, self.horizon(t), t)

    def predicted(self, U: np.ndarray, x: np.ndarray, T: float, t: float = 0.0) -> np.ndarray:
        """Predicted states along the horizon (N + 1, nx) from the time ``t``."""
        p, N = self.problem, self.N
        dtau = T / N
        Us = np.asarray(U, dtype=float).reshape(N, p.nw)
        xs = np.empty((N + 1, p.nx))
        xs[0] = x
        for i in range(N):
            xs[i + 1] = xs[i] + dtau * p.f(xs[i], Us[i], t + i * dtau)
        return xs

    # ----------------------------------------------------------------------------------------
    def newton(
        self, x: np.ndarray, T: float, U0: np.ndarray, iters: int = 50, tol: float = 1e-10,
        t: float = 0.0,
    ) -> tuple[np.ndarray, float]:  # fmt: skip
        """Solve ``F(U, x, T) = 0`` (at the time ``t``) by Newton-GMRES (to convergence);
        returns ``(U, ||F||)``.

        Each step is damped (halved up to 30 times) until ``||F||`` decreases; the step is
        taken anyway if no halving decreases it.  The Newton step minimises
        ``||F + J dU||`` for the forward-difference Jacobian ``J`` of step ``h``: up to
        :attr:`DENSE_NEWTON_MAX` unknowns from ``J`` formed column by column (``n`` residuals)
        and solved by least squares, above by ``min(n, 60)`` GMRES iterations on the same
        directional differences (the same step when ``n <= 60``, computed without ``n^2``
        small vector operations in Python: 20-50 times faster on the tether's 40 unknowns).
        """
        U = np.array(U0, dtype=float)
        n = U.size
        F = self.residual_T(U, x, T, t)
        nf = float(np.linalg.norm(F))
        for _ in range(iters):
            if not nf >= tol:  # converged (or NaN: nothing to gain)
                break

            if n <= self.DENSE_NEWTON_MAX:
                J = self.jacobian_T(U, x, T, h=self.h, F=F, t=t)
                dU = np.linalg.lstsq(J, -F, rcond=None)[0]
            else:

                def mv(v, U=U, F=F):
                    return (self.residual_T(U + self.h * v, x, T, t) - F) / self.h

                dU = gmres_fixed(mv, -F, np.zeros(n), min(n, 60))
            step = 1.0
            for _ in range(30):
                Ut = U + step * dU
                Ft = self.residual_T(Ut, x, T, t)
                nt = float(np.linalg.norm(Ft))
                if nt < nf:
                    break
                step *= 0.5
            U, F, nf = Ut, Ft, nt
        return U, nf

    def jacobian_T(
        self, U: np.ndarray, x: np.ndarray, T: float, h: float = 1e-7, F: np.ndarray | None = None,
        t: float = 0.0,
    ) -> np.ndarray:  # fmt: skip
        """Dense ``dF/dU`` (N nw, N nw) by central differences of step ``h`` (error ~ h^2), or,
        given ``F = F(U, x, T)``, by forward differences (``n`` residuals instead of ``2 n``;
        error ~ h)."""
        n = U.size
        J = np.empty((n, n))
        for j in range(n):
            e = np.zeros(n)
            e[j] = h
            if F is None:
                J[:, j] = (self.residual_T(U + e, x, T, t) - self.residual_T(U - e, x, T, t)) / (
                    2 * h
                )
            else:
                J[:, j] = (self.residual_T(U + e, x, T, t) - F) / h
        return J

    def newton_dense(
        self, x: np.ndarray, T: float, U0: np.ndarray, iters: int = 30, tol: float = 1e-11,
        t: float = 0.0,
    ) -> dict:  # fmt: skip
        """Solve ``F(U, x, T) = 0`` (at the time ``t``) by Newton with a dense Jacobian and LU
        solves.

        Independent of GMRES: used to check the real-time solution at sampled instants.

        Returns
        -------
        dict
            ``U`` (N nw,), ``norm_F`` (final), ``iterations``, ``inv_jacobian_norm``
            (``||J^-1||_2`` at the start point, the first-order bound on ``||U - U*||`` is
            ``||J^-1|| ||F(U0)||``) and ``converged``.
        """
        U = np.array(U0, dtype=float)
        J0 = self.jacobian_T(U, x, T, t=t)
        inv_norm = float(1.0 / np.linalg.svd(J0, compute_uv=False)[-1])
        F = self.residual_T(U, x, T, t)
        k = 0
        for k in range(1, iters + 1):
            J = J0 if k == 1 else self.jacobian_T(U, x, T, t=t)
            U = U - np.linalg.solve(J, F)
            F = self.residual_T(U, x, T, t)
            if not np.linalg.norm(F) >= tol:
                break
        nf = float(np.linalg.norm(F))
        return {
            "U": U,
            "norm_F": nf,
            "iterations": k,
            "inv_jacobian_norm": inv_norm,
            "converged": bool(nf < tol * 10),
        }

    def continuation_in_horizon(
        self, x: np.ndarray, T_target: float, w_guess: np.ndarray, steps: int = 200,
        inner: int = 60,
    ) -> float:  # fmt: skip
        """Stabilized continuation in the horizon length at a frozen state and the time 0 (the
        seed's device).

        From ``T = 0``, where the stationarity conditions decouple and are solved by Newton
        from ``w_guess`` (one step's unknowns, tiled), march ``T`` to ``T_target`` choosing
        ``dU/dT`` so that ``dF/dT = -zeta_T F`` (``zeta_T = steps / T_target``), by GMRES
        (``inner`` iterations per step); no iteration on a two-point boundary-value problem.
        Sets ``U`` (``Udot`` to zero) and returns the final ``||F||`` (before any polishing).
        """
        w = real_array("w_guess", w_guess, ndim=1)
        if w.size != self.problem.nw:
            raise ValueError(
                f"w_guess must hold one step's {self.problem.nw} unknowns, got {w.size}"
            )
        guess = np.tile(w, self.N)
        U, _ = self.newton(x, 1e-12, guess)
        dT = T_target / steps
        zeta_T = 1.0 / dT
        n = U.size
        Udot = np.zeros(n)
        T = 1e-12
        for _ in range(steps):
            F = self.residual_T(U, x, T)
            Fh = self.residual_T(U, x, T + self.h)

            def mv(v, U=U, T=T, Fh=Fh):
                return (self.residual_T(U + self.h * v, x, T + self.h) - Fh) / self.h

            b = -zeta_T * F - (Fh - F) / self.h
            Udot = gmres_fixed(mv, b, Udot, min(n, inner))
            U = U + dT * Udot
            T = T + dT
        self.U = U
        self.Udot = np.zeros_like(U)
        return float(np.linalg.norm(self.residual_T(U, x, T_target)))

    def update(self, x: np.ndarray, t: float, dt: float) -> tuple[np.ndarray, float]:
        """One real-time update: returns the input ``u`` (nu,) to apply now and ``||F||``.

        ``U`` is advanced by ``dt Udot`` after the GMRES solve.

        Raises
        ------
        CGMRESDiverged
            If ``||F||`` is NaN or above ``settings.f_bound`` (naming the time).
        """
        p = self.problem
        h = self.h
        xdot = p.f(x, self.U[: p.nw], t)
        xh = x + h * xdot
        F = self.residual(self.U, x, t)
        nf = float(np.linalg.norm(F))
        if not nf <= self.settings.f_bound:
            raise CGMRESDiverged(
                f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self.settings.f_bound:.1e})",
                t=float(t),
                norm_F=nf,
            )
        Fxh = self.residual(self.U, xh, t + h)
        # dF/dt = -zeta F with forward differences; GMRES starts from the previous Udot.
        b = (1.0 / h - self.settings.zeta) * F - Fxh / h

        def mv(v):
            return (self.residual(self.U + h * v, xh, t + h) - Fxh) / h

        self.Udot = gmres_fixed(mv, b, self.Udot, self.settings.kmax)
        u_now = self.U[: p.nu].copy()
        self.U = p.project(self.U + dt * self.Udot)
        return u_now, nf
