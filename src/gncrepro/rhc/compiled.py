"""The compiled C/GMRES for any :class:`gncrepro.rhc.ocp.OCP` (numba, cached on disk).

:class:`CompiledCGMRES` is :class:`gncrepro.rhc.cgmres.CGMRES` with the residual, the update and
the closed loop running in the problem's compiled module (:mod:`gncrepro.rhc.codegen`, the
algorithm of :mod:`gncrepro.rhc.kernel`); ``newton``, ``newton_dense`` and
``continuation_in_horizon`` are inherited and run on the compiled residual.
"""

from __future__ import annotations

import numpy as np

from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.settings import CGMRESSettings

__all__ = ["CompiledCGMRES"]


#: Krylov dimension the workspace holds beyond ``kmax``: the continuation in the horizon
#: length uses up to 60 GMRES iterations per step.
KRYLOV_CAP = 60


class CompiledCGMRES(CGMRES):
    """C/GMRES compiled for ``problem`` (an :class:`gncrepro.rhc.ocp.OCP`).

    Same parameters, attributes and results as :class:`CGMRES` (to rounding).  The parameter
    values are copied when the solver is built: build a new solver after
    :meth:`OCP.with_params`.
    """

    def __init__(self, problem, settings: CGMRESSettings):
        super().__init__(problem, settings)
        self.mod = problem.compiled
        s = settings
        self.cfg = np.array(
            [
                0.0 if s.mode == "receding" else 1.0,
                s.horizon, s.alpha, s.zeta, s.fd_step, s.kmax, s.f_bound, s.N,
                max(s.kmax, KRYLOV_CAP),
            ],
            dtype=float,
        )  # fmt: skip
        self.p = np.ascontiguousarray(problem.p, dtype=float)
        self.ws = np.zeros(self.mod.workspace_size(self.N, max(s.kmax, KRYLOV_CAP)))
        self._nu = problem.nu

    def residual_T(self, U, x, T):
        F = np.empty(self.N * self.problem.nw)
        self.mod.residual_into(
            np.ascontiguousarray(U, dtype=float), np.ascontiguousarray(x, dtype=float),
            float(T), self.N, self.p, self.ws, int(self.cfg[8]), F,
        )  # fmt: skip
        return F

    def update(self, x, t, dt):
        u_now = self.U[: self._nu].copy()
        nf = self.mod.update(self.U, self.Udot, x, t, dt, self.p, self.cfg, self.ws)
        if not nf <= self.cfg[6]:
            raise CGMRESDiverged(f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self.cfg[6]:.1e})")
        return u_now, nf

    def continuation_in_horizon(self, x, T_target, w_guess, steps=200, inner=60):
        if inner > self.cfg[8]:
            return super().continuation_in_horizon(x, T_target, w_guess, steps, inner)
        x = np.ascontiguousarray(x, dtype=float)
        guess = np.tile(np.asarray(w_guess, dtype=float), self.N)
        U, _ = self.newton(x, 1e-12, guess)
        U = np.ascontiguousarray(U)
        self.mod.continuation(U, x, float(T_target), int(steps), int(inner), self.p, self.cfg,
                              self.ws)  # fmt: skip
        self.U = U
        self.Udot = np.zeros_like(U)
        return float(np.linalg.norm(self.residual_T(U, x, T_target)))

    continuation_in_horizon.__doc__ = CGMRES.continuation_in_horizon.__doc__
