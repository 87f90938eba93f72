"""Continuation/GMRES (C/GMRES) for receding-horizon optimal control (Ohtsuka, Automatica 2004).

The horizon ``T`` is split into ``N`` steps of ``dtau = T / N``.  For the current state ``x`` and
the stacked unknowns ``U = [U_0, ..., U_{N-1}]`` (inputs, dummy inputs and multipliers of each
step), states are predicted forward by Euler, ``x_{i+1} = x_i + dtau f(x_i, U_i)``, costates
backward, ``lam_N = phi_x(x_N)``, ``lam_i = lam_{i+1} + dtau H_x(x_i, U_i, lam_{i+1})``, and the
stationarity residual is ``F = [H_u(x_i, U_i, lam_{i+1})]_i``.  Instead of solving ``F = 0`` at
every instant, ``dU/dt`` is chosen so that ``dF/dt = -zeta F`` (the stabilized continuation):
with forward differences of step ``h``,

    A v = [F(U + h v, x + h xdot, t + h) - F(U, x + h xdot, t + h)] / h,
    b   = (1/h - zeta) F(U, x, t) - F(U, x + h xdot, t + h) / h,

``A Udot = b`` is solved by a fixed number ``kmax`` of GMRES iterations (no restart, started from
the previous ``Udot``), and ``U <- U + dt Udot``.

Horizon modes: ``"receding"``, ``T(t) = T_f (1 - exp(-alpha t))`` (``alpha <= 0``: fixed
``T_f``); ``"fixed_final_time"``, ``T(t) = t_f - t`` (a manoeuvre that ends at ``t_f``).  The
same continuation run in the horizon length at a frozen state, from ``T = 0`` to ``T_f``
(:meth:`CGMRES.continuation_in_horizon`), turns the two-point boundary-value problem into an
initial-value problem: it gives the optimal ``U`` from which a fixed-final-time run starts.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

__all__ = ["Problem", "CGMRES", "CGMRESDiverged", "gmres_fixed"]


class Problem(Protocol):
    """What the solver needs of an optimal-control problem (all arrays 1-D)."""

    nx: int
    nu: int  # unknowns per horizon step (inputs, dummy inputs, multipliers)

    def f(self, x: np.ndarray, u: np.ndarray) -> np.ndarray: ...

    def hx(self, x: np.ndarray, u: np.ndarray, lam: np.ndarray) -> np.ndarray: ...

    def hu(self, x: np.ndarray, u: np.ndarray, lam: np.ndarray) -> np.ndarray: ...

    def phix(self, x: np.ndarray) -> np.ndarray: ...

    # optional: ``project(U) -> U`` applied after every real-time update (see TetherOCP)


class CGMRESDiverged(RuntimeError):
    """||F|| grew past its bound or became NaN."""


def gmres_fixed(matvec, b: np.ndarray, x0: np.ndarray, kmax: int) -> np.ndarray:
    """``kmax`` iterations of GMRES (Arnoldi with modified Gram-Schmidt, no restart).

    Returns the iterate minimising ``||b - A x||`` over ``x0 + K_k`` (stops early on a
    breakdown, i.e. an exact solution).
    """
    r0 = b - matvec(x0)
    beta = np.linalg.norm(r0)
    if beta == 0.0 or kmax <= 0:
        return x0
    n = b.size
    k = min(kmax, n)
    V = np.zeros((k + 1, n))
    Hm = np.zeros((k + 1, k))
    V[0] = r0 / beta
    j_used = k
    for j in range(k):
        w = matvec(V[j])
        for i in range(j + 1):
            Hm[i, j] = w @ V[i]
            w = w - Hm[i, j] * V[i]
        Hm[j + 1, j] = np.linalg.norm(w)
        if Hm[j + 1, j] <= 1e-14 * beta:
            j_used = j + 1
            break
        V[j + 1] = w / Hm[j + 1, j]
    e1 = np.zeros(j_used + 1)
    e1[0] = beta
    y, *_ = np.linalg.lstsq(Hm[: j_used + 1, :j_used], e1, rcond=None)
    return x0 + V[:j_used].T @ y


@dataclass
class CGMRES:
    """The C/GMRES solver for one problem.

    Parameters
    ----------
    problem : Problem
    N : int
        Horizon steps (>= 1).
    Tf : float
        Final horizon length (receding mode) or final time ``t_f`` (fixed-final-time mode), > 0.
    mode : {"receding", "fixed_final_time"}
    alpha : float
        Horizon growth rate of the receding mode (``<= 0``: fixed ``Tf``).
    zeta : float
        Stabilisation gain of ``dF/dt = -zeta F`` (> 0; about ``1/dt`` is usual).
    h : float
        Forward-difference step (> 0).
    kmax : int
        GMRES iterations per update (>= 1).
    f_bound : float
        ``||F||`` above which an update raises :class:`CGMRESDiverged`.
    """

    problem: Problem
    N: int
    Tf: float
    mode: str = "receding"
    alpha: float = 0.5
    zeta: float = 100.0
    h: float = 1e-6
    kmax: int = 5
    f_bound: float = 1e6
    U: np.ndarray = field(init=False, repr=False)
    Udot: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        if self.N < 1:
            raise ValueError(f"N must be >= 1, got {self.N}")
        if self.Tf <= 0:
            raise ValueError(f"Tf must be > 0, got {self.Tf}")
        if self.zeta <= 0 or self.h <= 0 or self.kmax < 1:
            raise ValueError("zeta and h must be > 0 and kmax >= 1")
        if self.mode not in ("receding", "fixed_final_time"):
            raise ValueError(f"mode must be 'receding' or 'fixed_final_time', got {self.mode!r}")
        n = self.N * self.problem.nu
        self.U = np.zeros(n)
        self.Udot = np.zeros(n)

    # ----------------------------------------------------------------------------------------
    def horizon(self, t: float) -> float:
        """Horizon length at time ``t``."""
        if self.mode == "fixed_final_time":
            return max(self.Tf - t, 0.0)
        if self.alpha <= 0:
            return self.Tf
        return self.Tf * (1.0 - np.exp(-self.alpha * t))

    def residual_T(self, U: np.ndarray, x: np.ndarray, T: float) -> np.ndarray:
        """Stacked stationarity residual ``F`` (N nu,) for horizon length ``T``."""
        p, N, nu = self.problem, self.N, self.problem.nu
        dtau = T / N
        Us = U.reshape(N, nu)
        xs = np.empty((N + 1, p.nx))
        xs[0] = x
        for i in range(N):
            xs[i + 1] = xs[i] + dtau * p.f(xs[i], Us[i])
        lam = p.phix(xs[N])
        F = np.empty((N, nu))
        for i in range(N - 1, -1, -1):
            F[i] = p.hu(xs[i], Us[i], lam)
            lam = lam + dtau * p.hx(xs[i], Us[i], lam)
        return F.ravel()

    def residual(self, U, x, t):
        return self.residual_T(U, x, self.horizon(t))

    def predicted(self, U: np.ndarray, x: np.ndarray, T: float) -> np.ndarray:
        """Predicted states along the horizon (N + 1, nx)."""
        p, N = self.problem, self.N
        dtau = T / N
        Us = U.reshape(N, p.nu)
        xs = np.empty((N + 1, p.nx))
        xs[0] = x
        for i in range(N):
            xs[i + 1] = xs[i] + dtau * p.f(xs[i], Us[i])
        return xs

    # ----------------------------------------------------------------------------------------
    def newton(
        self, x: np.ndarray, T: float, U0: np.ndarray, iters: int = 50, tol: float = 1e-10
    ) -> tuple[np.ndarray, float]:
        """Solve ``F(U, x, T) = 0`` by Newton-GMRES (to convergence); returns ``(U, ||F||)``.

        Each step is damped (halved up to 30 times) until ``||F||`` decreases; the step is
        taken anyway if no halving decreases it.
        """
        U = U0.copy()
        n = U.size
        F = self.residual_T(U, x, T)
        nf = float(np.linalg.norm(F))
        for _ in range(iters):
            if not nf >= tol:  # converged (or NaN: nothing to gain)
                break

            def mv(v, U=U, F=F):
                return (self.residual_T(U + self.h * v, x, T) - F) / self.h

            dU = gmres_fixed(mv, -F, np.zeros(n), min(n, 60))
            step = 1.0
            for _ in range(30):
                Ut = U + step * dU
                Ft = self.residual_T(Ut, x, T)
                nt = float(np.linalg.norm(Ft))
                if nt < nf:
                    break
                step *= 0.5
            U, F, nf = Ut, Ft, nt
        return U, nf

    def jacobian_T(self, U: np.ndarray, x: np.ndarray, T: float, h: float = 1e-7) -> np.ndarray:
        """Dense ``dF/dU`` (N nu, N nu) by central differences of step ``h`` (error ~ h^2)."""
        n = U.size
        J = np.empty((n, n))
        for j in range(n):
            e = np.zeros(n)
            e[j] = h
            J[:, j] = (self.residual_T(U + e, x, T) - self.residual_T(U - e, x, T)) / (2 * h)
        return J

    def newton_dense(
        self, x: np.ndarray, T: float, U0: np.ndarray, iters: int = 30, tol: float = 1e-11
    ) -> dict:
        """Solve ``F(U, x, T) = 0`` by Newton with a dense Jacobian and LU solves.

        Independent of GMRES: used to check the real-time solution at sampled instants.

        Returns
        -------
        dict
            ``U`` (N nu,), ``norm_F`` (final), ``iterations``, ``inv_jacobian_norm``
            (``||J^-1||_2`` at the start point, the first-order bound on ``||U - U*||`` is
            ``||J^-1|| ||F(U0)||``) and ``converged``.
        """
        U = np.array(U0, dtype=float)
        J0 = self.jacobian_T(U, x, T)
        inv_norm = float(1.0 / np.linalg.svd(J0, compute_uv=False)[-1])
        F = self.residual_T(U, x, T)
        k = 0
        for k in range(1, iters + 1):
            J = J0 if k == 1 else self.jacobian_T(U, x, T)
            U = U - np.linalg.solve(J, F)
            F = self.residual_T(U, x, T)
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

    def initialise(self, x0: np.ndarray, t0: float, U_guess: np.ndarray) -> float:
        """Set ``U`` by a (dense) Newton solve at ``t0`` from ``U_guess`` (one step's unknowns,
        tiled); returns the final ``||F||``."""
        guess = np.tile(np.asarray(U_guess, dtype=float), self.N)
        T = self.horizon(t0)
        r = self.newton_dense(x0, T if T > 0 else 1e-12, guess, iters=50, tol=1e-12)
        self.U = r["U"]
        self.Udot = np.zeros_like(self.U)
        return r["norm_F"]

    def continuation_in_horizon(
        self, x: np.ndarray, T_target: float, U_guess: np.ndarray, steps: int = 200, inner: int = 60
    ) -> float:
        """Stabilized continuation in the horizon length at a frozen state (the seed's point).

        From ``T = 0``, where the stationarity conditions decouple and are solved by Newton,
        march ``T`` to ``T_target`` choosing ``dU/dT`` so that ``dF/dT = -zeta_T F``
        (``zeta_T = steps / T_target``), by GMRES (``inner`` iterations per step); no iteration
        on a two-point boundary-value problem.  Sets ``U`` and returns the final ``||F||``
        (before any polishing).
        """
        guess = np.tile(np.asarray(U_guess, dtype=float), self.N)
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
        """One real-time update: returns the input ``U_0`` (nu,) to apply now and ``||F||``.

        ``U`` is advanced by ``dt Udot`` after the GMRES solve.
        """
        p = self.problem
        xdot = p.f(x, self.U[: p.nu])
        h = self.h
        xh = x + h * xdot
        F = self.residual(self.U, x, t)
        nf = float(np.linalg.norm(F))
        if not np.isfinite(nf) or nf > self.f_bound:
            raise CGMRESDiverged(f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self.f_bound:.1e})")
        Fxh = self.residual(self.U, xh, t + h)
        # dF/dt = -zeta F with forward differences; GMRES starts from the previous Udot.
        b = (1.0 / h - self.zeta) * F - Fxh / h

        def mv(v):
            return (self.residual(self.U + h * v, xh, t + h) - Fxh) / h

        self.Udot = gmres_fixed(mv, b, self.Udot, self.kmax)
        u_now = self.U[: p.nu].copy()
        self.U = self.U + dt * self.Udot
        project = getattr(p, "project", None)
        if project is not None:  # e.g. keep dummy inputs on their minimising branch
            self.U = project(self.U)
        return u_now, nf
