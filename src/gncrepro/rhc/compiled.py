"""The compiled C/GMRES for any :class:`gncrepro.rhc.ocp.OCP` (C, built and cached on disk).

:class:`CompiledCGMRES` is :class:`gncrepro.rhc.cgmres.CGMRES` with the residual, the update and
the closed loop running in the problem's compiled library (:mod:`gncrepro.rhc.codegen`, the
algorithm of ``gncrepro/rhc/kernel.c``); ``newton`` and ``newton_dense`` are inherited and run
on the compiled residual.
"""

from __future__ import annotations

import numpy as np

from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.closed_loop import METHODS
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
    (``kernel.c``); assigning them copies into it.

    See Also
    --------
    gncrepro.rhc.cgmres.CGMRES : The numpy reference it matches to rounding.
    gncrepro.rhc.codegen.compile_problem : Builds its library.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Saad & Schultz, "GMRES: a generalized minimal
    residual algorithm for solving nonsymmetric linear systems", SIAM J. Sci. Stat. Comput. 7(3),
    856-869 (1986).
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
        # the per-call path: the arrays' addresses once, the state copied into a fixed buffer
        self._x = np.zeros(problem.nx)
        self._update = mod.lib.gnc_update
        self._args = (self.mem.ctypes.data, self.VA.ctypes.data, self.VA.shape[0])
        self._xp = self._x.ctypes.data
        # residual_T's per-call path: U and x copied into fixed buffers of known addresses (the
        # checks of CompiledProblem.residual_into hold for them by construction)
        self._residual = mod.lib.gnc_residual_into
        self._rU, self._rF = np.zeros(n), np.zeros(n)
        self._rUp, self._rFp = self._rU.ctypes.data, self._rF.ctypes.data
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

    def residual_T(self, U, x, T, t=0.0):
        rU = self._rU
        arrays = type(U) is np.ndarray and type(x) is np.ndarray
        if arrays and U.shape == rU.shape and x.shape == self._x.shape:
            # the common call: copies into the buffers instead of four checked addresses
            rU[:] = U
            self._x[:] = x
            self._residual(self._args[0], self._rUp, self._xp, float(T), float(t), self._rFp)
            return self._rF.copy()
        F = np.empty(self._Uv.size)
        U, x = np.ascontiguousarray(U, dtype=float), np.ascontiguousarray(x, dtype=float)
        if U.size != F.size or x.size != self._x.size:  # as the reference, which refuses them
            raise ValueError(f"U and x must hold {F.size} and {self._x.size} values, "
                             f"they hold {U.size} and {x.size}")  # fmt: skip
        self.mod.residual_into(self.mem, U, x, float(T), F, float(t))
        return F

    def update(self, x, t, dt):
        u_now = self._u_now.copy()
        self._x[:] = x
        nf = self._update(*self._args, self._xp, t, dt)
        if not nf <= self._bound:
            raise CGMRESDiverged(
                f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self._bound:.1e})", t=float(t), norm_F=nf
            )
        return u_now, nf

    update.__doc__ = CGMRES.update.__doc__

    def closed_loop(self, X, Ucmd, NF, k0: int, k1: int, dt: float, limits,
                    method: str = "rk4") -> int:  # fmt: skip
        """Updates ``k0 .. k1 - 1`` of a closed loop inside the compiled kernel: ``Ucmd[k]``
        the commanded first input, ``NF[k]`` ``||F||``, ``X[k + 1]`` by ``method`` (``"rk4"``
        or ``"euler"``, :data:`gncrepro.rhc.closed_loop.METHODS`) of the problem's ``f`` with
        the input ``clip(limits[0] u, limits[1 + 2 j], limits[2 + 2 j])`` held
        (:meth:`gncrepro.rhc.simulate.InputPlant.limits`).  Returns the first step whose
        ``||F||`` is NaN or above the bound (``-1``: none)."""
        plant = self._plant(limits, method)
        return int(
            self.mod.closed_loop(self.mem, self.VA, X, Ucmd, NF, int(k0), int(k1), float(dt), plant)
        )

    def _plant(self, limits, method: str) -> np.ndarray:
        """The compiled loop's plant settings: the input limits, then the integrator's index."""
        return np.append(np.asarray(limits, dtype=float)[: 1 + 2 * self._nu],
                         float(METHODS.index(method)))  # fmt: skip

    def set_params(self, **values) -> None:
        """Change parameter values between updates without a rebuild: ``self.problem``
        becomes ``problem.with_params(**values)`` and the kernel's copy of the parameters is
        overwritten; ``U`` and ``Udot`` (the warm start) are kept.

        Raises
        ------
        ValueError
            An unknown parameter name (:meth:`gncrepro.rhc.ocp.OCP.with_params`).
        """
        super().set_params(**values)
        p = np.asarray(self.problem.p, dtype=float)
        self.mem[9 : 9 + p.size] = p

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
    """Build (or find in the cache) ``ocp``'s compiled library, so that later processes only
    load it; returns the problem's name (:func:`gncrepro.rhc.codegen.compile_problem`).

    See Also
    --------
    gncrepro.rhc.codegen.compile_problem : What it calls.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """
    return ocp.compiled.__name__
