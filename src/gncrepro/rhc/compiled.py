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

__all__ = ["CompiledCGMRES", "precompile"]


#: Krylov dimension the workspace holds beyond ``kmax``: the continuation in the horizon
#: length uses up to 60 GMRES iterations per step.
KRYLOV_CAP = 60


class CompiledCGMRES(CGMRES):
    """C/GMRES compiled for ``problem`` (an :class:`gncrepro.rhc.ocp.OCP`).

    Same parameters, attributes and results as :class:`CGMRES` (to rounding).  The parameter
    values are copied when the solver is built: build a new solver after
    :meth:`OCP.with_params`.  ``U`` and ``Udot`` live in the kernel's memory
    (:mod:`gncrepro.rhc.kernel`); assigning them copies into it.
    """

    def __init__(self, problem, settings: CGMRESSettings):
        mod = problem.compiled
        s = settings
        kcap = max(s.kmax, KRYLOV_CAP)
        n = s.N * problem.nw
        p = np.asarray(problem.p, dtype=float)
        self.mem = np.zeros(mod.memory_size(s.N, kcap))
        cfg = [0.0 if s.mode == "receding" else 1.0, s.horizon, s.alpha, s.zeta, s.fd_step,
               s.kmax, s.f_bound, s.N, kcap]  # fmt: skip
        self.mem[:9] = cfg
        self.mem[9 : 9 + p.size] = p
        o = 9 + p.size
        self._Uv = self.mem[o : o + n]
        self._Udv = self.mem[o + n : o + 2 * n]
        self._u_now = self._Uv[: problem.nu]  # the input applied next (a view)
        self.VA = np.zeros((min(kcap, n) + 3, n))  # the Krylov basis, then two scratch rows
        self.mod = mod
        self.kcap = kcap
        self._nu = problem.nu
        self._bound = float(s.f_bound)
        self._update = mod.update  # the per-call path: few lookups, few arguments
        super().__init__(problem, settings)

    @property
    def U(self):
        return self._Uv

    @U.setter
    def U(self, value):
        self._Uv[:] = value

    @property
    def Udot(self):
        return self._Udv

    @Udot.setter
    def Udot(self, value):
        self._Udv[:] = value

    def residual_T(self, U, x, T):
        F = np.empty(self._Uv.size)
        self.mod.residual_into(self.mem, np.ascontiguousarray(U, dtype=float),
                               np.ascontiguousarray(x, dtype=float), float(T), F)  # fmt: skip
        return F

    def update(self, x, t, dt):
        u_now = self._u_now.copy()
        nf = self._update(self.mem, self.VA, x, t, dt)
        if not nf <= self._bound:
            raise CGMRESDiverged(f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self._bound:.1e})")
        return u_now, nf

    update.__doc__ = CGMRES.update.__doc__

    def closed_loop(self, X, Ucmd, NF, k0: int, k1: int, dt: float, limits) -> int:
        """Updates ``k0 .. k1 - 1`` of a closed loop inside the compiled kernel: ``Ucmd[k]``
        the commanded first input, ``NF[k]`` ``||F||``, ``X[k + 1]`` by RK4 of the problem's
        ``f`` with the input ``clip(limits[0] u, limits[1 + 2 j], limits[2 + 2 j])`` held
        (:meth:`gncrepro.rhc.simulate.InputPlant.limits`).  Returns the first step whose
        ``||F||`` is NaN or above the bound (``-1``: none)."""
        return int(self.mod.closed_loop(self.mem, self.VA, X, Ucmd, NF, int(k0),
                                        int(k1), float(dt), limits))  # fmt: skip

    def continuation_in_horizon(self, x, T_target, w_guess, steps=200, inner=60):
        if inner > self.kcap:
            return super().continuation_in_horizon(x, T_target, w_guess, steps, inner)
        x = np.ascontiguousarray(x, dtype=float)
        guess = np.tile(np.asarray(w_guess, dtype=float), self.N)
        U, _ = self.newton(x, 1e-12, guess)
        U = np.ascontiguousarray(U)
        self.mod.continuation(self.mem, self.VA, U, x, float(T_target), int(steps),
                              int(inner))  # fmt: skip
        self.U = U
        self.Udot = np.zeros_like(U)
        return float(np.linalg.norm(self.residual_T(U, x, T_target)))

    continuation_in_horizon.__doc__ = CGMRES.continuation_in_horizon.__doc__


def precompile(ocp) -> str:
    """Compile (or load from the cache) every entry point of ``ocp``'s module with the argument
    types the library uses, so that later processes only load machine code; returns the
    module's name.  Each entry point is called once on a tiny horizon at ``x = 1``; the values
    do not matter (numba compiles before it runs, so a run-time error there, such as a
    singular point of the dynamics, still leaves the machine code cached)."""
    from gncrepro.rhc.settings import CGMRESSettings
    from gncrepro.rhc.simulate import InputPlant, _default_u0

    s = CompiledCGMRES(ocp, CGMRESSettings(N=2, horizon=0.1, alpha=0.0, kmax=2, zeta=100.0))
    x0 = np.ones(ocp.nx)
    w0 = ocp.step_unknowns(_default_u0(ocp))
    calls = (
        lambda: s.residual_T(s.U, x0, 0.1),
        lambda: s.update(x0, 0.0, 0.01),
        lambda: s.closed_loop(
            np.ones((2, ocp.nx)),
            np.zeros((1, ocp.nu)),
            np.zeros(1),
            0,
            1,
            0.01,
            InputPlant().limits(ocp.nu),
        ),  # fmt: skip
        lambda: s.continuation_in_horizon(x0, 0.1, w0, steps=1, inner=2),
    )
    for call in calls:
        try:
            with np.errstate(all="ignore"):
                call()
        except (ArithmeticError, CGMRESDiverged):
            pass
    return ocp.compiled.__name__
