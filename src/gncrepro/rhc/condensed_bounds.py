"""C/GMRES with the input bounds' unknowns condensed out of GMRES
(``CGMRESSettings(condense_bounds=True)``): the numpy reference.

Each bounded input ``u_j`` brings two unknowns per horizon step, ``a = (a_1, a_2)`` (the
Fischer-Burmeister multipliers of its two sides, or the dummy input and its multiplier), and
two rows ``r(u_j, a) = 0`` of ``F`` that involve only that step's ``u_j`` and ``a`` (and the
parameters).  Their continuation ``dr/dt = -zeta r`` is then local:

    adot = -r_a^{-1} (zeta r + r_u udot_j),

a 2 x 2 solve per bound and step (``r_a``, ``r_u`` the rows' derivatives,
:func:`bound_blocks`).  So GMRES runs on the other unknowns ``z`` (inputs, constraint
multipliers: ``N (nw - 2 nb)`` of them, as in the C++ peer's treatment of its dummy inputs)
with ``adot`` expressed through ``udot``: with ``adot_0 = -zeta r_a^{-1} r``, ``U_b = U + h
adot_0`` and ``E v`` the full direction of a reduced one (``v`` in the ``z`` places,
``-r_a^{-1} r_u v_j`` in the ``a`` places),

    A v = [F_z(U_b + h E v, x + h xdot, t + h) - F_z(U_b, x + h xdot, t + h)] / h,
    b   = (1/h - zeta) F_z(U, x, t) - F_z(U_b, x + h xdot, t + h) / h,

``A zdot = b`` by ``kmax`` GMRES iterations from the previous ``zdot``, and ``Udot = E zdot +
adot_0``.  The same optimum as the uncondensed method (``F = 0``); a different Krylov space,
so the iterates differ by what ``kmax`` iterations leave.  It needs ``r_a`` regular: the
dummy input away from zero; a Fischer-Burmeister bound inactive (active, ``dr/dmu ~
fb_eps^2 / mu^2`` and the solve breaks down; the update then reports a NaN ``||F||``).

:class:`gncrepro.rhc.compiled_cb.CompiledCondensedBoundsCGMRES` runs it compiled
(``gncrepro/rhc/kernel_cb.c``).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged, gmres_fixed

__all__ = ["CondensedBoundsCGMRES", "bound_blocks", "free_indices"]


def bound_blocks(spec) -> list[tuple[int, int, list]]:
    """Per bounded input ``(j, k, [dr0/da1, dr0/da2, dr1/da1, dr1/da2, dr0/du, dr1/du])``:
    the input's index ``j`` in a step, its first own unknown ``k`` (rows and unknowns ``k``,
    ``k + 1``) and the six derivatives, sympy expressions of the step unknowns and parameters.

    Raises
    ------
    ValueError
        If a bound's rows involve anything else (the states, costates or time).

    See Also
    --------
    free_indices : the unknowns left to GMRES.
    CondensedBoundsCGMRES : the solver that uses the blocks.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """
    out = []
    allowed = set(spec.w) | set(spec.p)
    for i, j in enumerate(spec.bounded):
        k = spec.nu + 2 * i
        r0, r1 = spec.hw[k], spec.hw[k + 1]
        extra = (r0.free_symbols | r1.free_symbols) - allowed
        if extra:
            raise ValueError(f"the bound rows of input {j} involve {sorted(map(str, extra))}: "
                             "condense_bounds needs rows of the step's unknowns only")  # fmt: skip
        a1, a2, u = spec.w[k], spec.w[k + 1], spec.w[j]
        out.append((j, k, [sp.diff(r, v) for r in (r0, r1) for v in (a1, a2)]
                    + [sp.diff(r0, u), sp.diff(r1, u)]))  # fmt: skip
    return out


def free_indices(spec) -> list[int]:
    """The unknowns of a step GMRES runs on: all but the bounds' own.

    See Also
    --------
    bound_blocks : the condensed unknowns.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """
    own = {spec.nu + 2 * i + d for i in range(len(spec.bounded)) for d in (0, 1)}
    return [i for i in range(len(spec.w)) if i not in own]


def _solve2(J, r0, r1):
    """``[J0 J1; J2 J3] d = r`` by Cramer's rule (as kernel_cb.c)."""
    det = J[..., 0] * J[..., 3] - J[..., 1] * J[..., 2]
    return (J[..., 3] * r0 - J[..., 1] * r1) / det, (J[..., 0] * r1 - J[..., 2] * r0) / det


class CondensedBoundsCGMRES(CGMRES):
    """C/GMRES with the bounds' unknowns condensed (numpy reference; module docstring).

    Parameters, attributes and results as :class:`gncrepro.rhc.cgmres.CGMRES`; the problem
    must be an :class:`gncrepro.rhc.ocp.OCP` (its ``spec``).

    See Also
    --------
    gncrepro.rhc.cgmres.CGMRES : without the condensing.
    gncrepro.rhc.compiled_cb.CompiledCondensedBoundsCGMRES : compiled.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    The C++ C/GMRES of Ohtsuka's lab (ohtsukalab/autogenu-jupyter at dc157e7): its
    multiple-shooting solver and its condensing of the dummy inputs (read, not copied).
    """

    def __init__(self, problem, settings):
        super().__init__(problem, settings)
        spec = problem.spec
        blocks = bound_blocks(spec)
        self._bj = np.array([b[0] for b in blocks], dtype=int)
        self._bk = np.array([b[1] for b in blocks], dtype=int)
        self._g = np.array(free_indices(spec), dtype=int)
        exprs = [e for b in blocks for e in b[2]]
        # without bounds an empty list: (N, 0, 6) blocks, and the update is plain C/GMRES's
        self._jac = sp.lambdify((spec.w, spec.p), exprs, "numpy")

    def local_jacobians(self, U) -> np.ndarray:
        """``(N, nb, 6)``: :func:`bound_blocks`'s derivatives at each step of ``U``."""
        Us = np.asarray(U, dtype=float).reshape(self.N, -1)
        nb, p = self._bk.size, np.asarray(self.problem.p, dtype=float)
        out = np.empty((self.N, nb, 6))
        for i in range(self.N):
            out[i] = np.reshape(np.array(self._jac(Us[i], p), dtype=float), (nb, 6))
        return out

    def _expand(self, J, v) -> np.ndarray:
        """The full direction ``E v`` (N, nw) of a reduced one ``v`` (N, ng): the bounds'
        unknowns ``e v_j`` with ``e = -r_a^{-1} r_u``."""
        d = np.zeros((self.N, self.problem.nw))
        d[:, self._g] = v
        du = d[:, self._bj]
        e0, e1 = _solve2(J, -J[..., 4], -J[..., 5])
        d[:, self._bk], d[:, self._bk + 1] = e0 * du, e1 * du
        return d

    def update(self, x: np.ndarray, t: float, dt: float) -> tuple[np.ndarray, float]:
        """One real-time update (module docstring): returns the input ``u`` (nu,) to apply
        now and ``||F||`` before it.

        Raises
        ------
        CGMRESDiverged
            If ``||F||`` is NaN or above ``settings.f_bound`` (naming the time).
        """
        p, h, zeta, N = self.problem, self.h, self.settings.zeta, self.N
        nw, g = p.nw, self._g
        x = np.asarray(x, dtype=float)
        xh = x + h * p.f(x, self.U[:nw], t)
        F = self.residual(self.U, x, t)
        nf = float(np.linalg.norm(F))
        if not nf <= self.settings.f_bound:
            raise CGMRESDiverged(
                f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self.settings.f_bound:.1e})",
                t=float(t),
                norm_F=nf,
            )
        Fs = F.reshape(N, nw)
        J = self.local_jacobians(self.U)
        a0, a1 = _solve2(J, -zeta * Fs[:, self._bk], -zeta * Fs[:, self._bk + 1])
        A0 = np.zeros((N, nw))
        A0[:, self._bk], A0[:, self._bk + 1] = a0, a1
        Ub = self.U + h * A0.ravel()
        Fb = self.residual(Ub, xh, t + h).reshape(N, nw)[:, g]
        b = ((1.0 / h - zeta) * Fs[:, g] - Fb / h).ravel()

        def mv(v):
            d = self._expand(J, v.reshape(N, g.size)).ravel()
            return ((self.residual(Ub + h * d, xh, t + h).reshape(N, nw)[:, g] - Fb) / h).ravel()

        z = gmres_fixed(mv, b, self.Udot.reshape(N, nw)[:, g].ravel(), self.settings.kmax)
        self.Udot = (self._expand(J, z.reshape(N, g.size)) + A0).ravel()
        u_now = self.U[: p.nu].copy()
        self.U = p.project(self.U + dt * self.Udot)
        return u_now, nf
