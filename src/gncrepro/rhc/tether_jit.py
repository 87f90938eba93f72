"""Compiled C/GMRES for the tether problem (numba, cached): the same algorithm as
:class:`gncrepro.rhc.cgmres.CGMRES` with :class:`gncrepro.rhc.tether_ocp.TetherOCP`, written
out for speed.

The generic numpy solver stays the reference: ``tests/test_tether_jit.py`` checks that both
give the same input sequence along a run.  Compiled functions are cached on disk
(``cache=True``), so a pipeline job reuses the machine code of an earlier job instead of
recompiling.

Layout of the problem parameters ``p`` (18,): ``x_f`` (4), ``S_f`` (4), ``Q`` (4), ``R``,
``T_ref``, ``T_max``, ``r_v``, the bound method (0: Fischer-Burmeister, 1: dummy input) and the
Fischer-Burmeister smoothing ``eps``.  Unknowns per horizon step: ``[That, mu_lo, mu_hi]``
(``"fb"``) or ``[That, v, mu]`` (``"dummy"``), as :class:`TetherOCP`.  Horizon mode ``0``: receding,
``T(t) = T_f (1 - exp(-alpha t))`` (``alpha <= 0``: ``T_f``); mode ``1``: fixed final time,
``T(t) = max(T_f - t, 0)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.tether_ocp import TetherOCP

__all__ = ["TetherCGMRES", "chunk_edges", "ocp_params", "residual", "simulate"]  # noqa: RUF022

_MODES = {"receding": 0, "fixed_final_time": 1}


def ocp_params(ocp: TetherOCP) -> np.ndarray:
    """The parameter vector ``p`` (18,) of a :class:`TetherOCP` (layout in the module doc)."""
    method = 0.0 if ocp.bound == "fb" else 1.0
    return np.concatenate(
        [ocp.x_target, ocp.S_f, ocp.Q, [ocp.R, ocp.T_ref, ocp.T_max, ocp.r_v, method, ocp.fb_eps]]
    ).astype(float)


@njit(cache=True)
def _horizon(t, mode, Tf, alpha):
    if mode == 1:
        return max(Tf - t, 0.0)
    if alpha <= 0.0:
        return Tf
    return Tf * (1.0 - math.exp(-alpha * t))


@njit(cache=True)
def _f(x, T, out):
    lam, th, dlam, dth = x[0], x[1], x[2], x[3]
    c = math.cos(th)
    s = math.sin(th)
    out[0] = dlam
    out[1] = dth
    out[2] = lam * dth * dth + 2.0 * lam * dth + 3.0 * lam * c * c - T
    out[3] = -2.0 * (dlam / lam) * (dth + 1.0) - 3.0 * s * c


@njit(cache=True)
def residual(U, x, Tlen, N, p, xs, F):
    """Stacked stationarity residual ``F`` (3 N,) into ``F``; ``xs`` (N + 1, 4) is workspace.

    Euler prediction of the states, backward costates from ``lam_N = S_f (x_N - x_f)``,
    ``F_i = H_u(x_i, U_i, lam_{i+1})`` (as :meth:`CGMRES.residual_T`).
    """
    dtau = Tlen / N
    R, Tref, Tmax, rv = p[12], p[13], p[14], p[15]
    for j in range(4):
        xs[0, j] = x[j]
    for i in range(N):
        T = U[3 * i]
        lam, th, dlam, dth = xs[i, 0], xs[i, 1], xs[i, 2], xs[i, 3]
        c = math.cos(th)
        s = math.sin(th)
        xs[i + 1, 0] = lam + dtau * dlam
        xs[i + 1, 1] = th + dtau * dth
        xs[i + 1, 2] = dlam + dtau * (lam * dth * dth + 2.0 * lam * dth + 3.0 * lam * c * c - T)
        xs[i + 1, 3] = dth + dtau * (-2.0 * (dlam / lam) * (dth + 1.0) - 3.0 * s * c)
    l0 = p[4] * (xs[N, 0] - p[0])
    l1 = p[5] * (xs[N, 1] - p[1])
    l2 = p[6] * (xs[N, 2] - p[2])
    l3 = p[7] * (xs[N, 3] - p[3])
    for i in range(N - 1, -1, -1):
        T = U[3 * i]
        v = U[3 * i + 1]
        mu = U[3 * i + 2]
        if p[16] == 0.0:  # Fischer-Burmeister: v, mu are the lower and upper multipliers
            e2 = p[17] * p[17]
            g = Tmax - T
            F[3 * i] = R * (T - Tref) - l2 - v + mu
            F[3 * i + 1] = v + T - math.sqrt(v * v + T * T + e2)
            F[3 * i + 2] = mu + g - math.sqrt(mu * mu + g * g + e2)
        else:
            F[3 * i] = R * (T - Tref) - l2 + mu * (2.0 * T - Tmax)
            F[3 * i + 1] = -rv + 2.0 * mu * v
            F[3 * i + 2] = T * (T - Tmax) + v * v
        lam, th, dlam, dth = xs[i, 0], xs[i, 1], xs[i, 2], xs[i, 3]
        c = math.cos(th)
        s = math.sin(th)
        # H_x = Q (x - x_f) + f_x^T lam, with f_x as in gncrepro.models.tether.jacobians
        h0 = p[8] * (lam - p[0]) + (dth * dth + 2.0 * dth + 3.0 * c * c) * l2
        h0 += 2.0 * dlam * (dth + 1.0) / (lam * lam) * l3
        h1 = p[9] * (th - p[1]) - 6.0 * lam * s * c * l2 - 3.0 * (c * c - s * s) * l3
        h2 = p[10] * (dlam - p[2]) + l0 - 2.0 * (dth + 1.0) / lam * l3
        h3 = p[11] * (dth - p[3]) + l1 + (2.0 * lam * dth + 2.0 * lam) * l2
        h3 += -2.0 * dlam / lam * l3
        l0 += dtau * h0
        l1 += dtau * h1
        l2 += dtau * h2
        l3 += dtau * h3


@njit(cache=True)
def _gmres(U, xh, Th, N, p, h, Fxh, b, x0, kmax, xs, Ftmp, V, Hm, out):
    """``kmax`` GMRES iterations on ``A v = b``, ``A v = (F(U + h v, xh, Th) - Fxh) / h``,
    from ``x0``; Givens rotations for the small least-squares problem.  Result in ``out``."""
    n = b.size
    Uh = np.empty(n)
    # r0 = b - A x0
    for i in range(n):
        Uh[i] = U[i] + h * x0[i]
    residual(Uh, xh, Th, N, p, xs, Ftmp)
    beta = 0.0
    for i in range(n):
        r = b[i] - (Ftmp[i] - Fxh[i]) / h
        V[0, i] = r
        beta += r * r
    beta = math.sqrt(beta)
    for i in range(n):
        out[i] = x0[i]
    if beta == 0.0:
        return
    k = min(kmax, n)
    for i in range(n):
        V[0, i] /= beta
    cs = np.zeros(k)
    sn = np.zeros(k)
    g = np.zeros(k + 1)
    g[0] = beta
    used = k
    for j in range(k):
        for i in range(n):
            Uh[i] = U[i] + h * V[j, i]
        residual(Uh, xh, Th, N, p, xs, Ftmp)
        w = V[j + 1]
        for i in range(n):
            w[i] = (Ftmp[i] - Fxh[i]) / h
        for m in range(j + 1):
            hij = 0.0
            for i in range(n):
                hij += w[i] * V[m, i]
            Hm[m, j] = hij
            for i in range(n):
                w[i] -= hij * V[m, i]
        nw = 0.0
        for i in range(n):
            nw += w[i] * w[i]
        nw = math.sqrt(nw)
        Hm[j + 1, j] = nw
        # apply the previous rotations to column j, then make a new one
        for m in range(j):
            tmp = cs[m] * Hm[m, j] + sn[m] * Hm[m + 1, j]
            Hm[m + 1, j] = -sn[m] * Hm[m, j] + cs[m] * Hm[m + 1, j]
            Hm[m, j] = tmp
        den = math.sqrt(Hm[j, j] ** 2 + Hm[j + 1, j] ** 2)
        if den == 0.0:
            used = j
            break
        cs[j] = Hm[j, j] / den
        sn[j] = Hm[j + 1, j] / den
        Hm[j, j] = den
        Hm[j + 1, j] = 0.0
        g[j + 1] = -sn[j] * g[j]
        g[j] = cs[j] * g[j]
        if nw <= 1e-14 * beta:
            used = j + 1
            break
        for i in range(n):
            w[i] /= nw
    # back substitution
    y = np.zeros(used)
    for m in range(used - 1, -1, -1):
        acc = g[m]
        for q in range(m + 1, used):
            acc -= Hm[m, q] * y[q]
        y[m] = acc / Hm[m, m]
    for m in range(used):
        for i in range(n):
            out[i] += y[m] * V[m, i]


@njit(cache=True)
def _update(U, Udot, x, t, dt, N, p, mode, Tf, alpha, zeta, h, kmax, ws, project, bound):
    """One C/GMRES update in place (``U``, ``Udot``); returns ``||F||`` before the update
    (if it is NaN or above ``bound`` nothing is changed)."""
    xs, F, Fxh, Ftmp, b, V, Hm, xdot, xh, newdot = ws
    n = U.size
    T = _horizon(t, mode, Tf, alpha)
    Th = _horizon(t + h, mode, Tf, alpha)
    _f(x, U[0], xdot)
    for j in range(4):
        xh[j] = x[j] + h * xdot[j]
    residual(U, x, T, N, p, xs, F)
    nf = 0.0
    for i in range(n):
        nf += F[i] * F[i]
    nf = math.sqrt(nf)
    if not (nf <= bound):  # NaN, inf or past the bound: leave U alone, the caller raises
        return nf
    residual(U, xh, Th, N, p, xs, Fxh)
    for i in range(n):
        b[i] = (1.0 / h - zeta) * F[i] - Fxh[i] / h
    _gmres(U, xh, Th, N, p, h, Fxh, b, Udot, kmax, xs, Ftmp, V, Hm, newdot)
    for i in range(n):
        Udot[i] = newdot[i]
        U[i] += dt * newdot[i]
    if project:
        _project_branch(U)
    return nf


@njit(cache=True)
def _project_branch(U):
    """Keep the dummy input and its multiplier on the minimising branch ``v > 0, mu > 0``."""
    for i in range(U.size // 3):
        U[3 * i + 1] = abs(U[3 * i + 1])
        U[3 * i + 2] = abs(U[3 * i + 2])


def _workspace(N: int, kmax: int):
    n = 3 * N
    k = min(kmax, n)
    return (
        np.empty((N + 1, 4)),
        np.empty(n),
        np.empty(n),
        np.empty(n),
        np.empty(n),
        np.empty((k + 1, n)),
        np.zeros((k + 1, k)),
        np.empty(4),
        np.empty(4),
        np.empty(n),
    )


@njit(cache=True)
def _rk4(x, T, dt, k1, k2, k3, k4, tmp, out):
    _f(x, T, k1)
    for j in range(4):
        tmp[j] = x[j] + 0.5 * dt * k1[j]
    _f(tmp, T, k2)
    for j in range(4):
        tmp[j] = x[j] + 0.5 * dt * k2[j]
    _f(tmp, T, k3)
    for j in range(4):
        tmp[j] = x[j] + dt * k3[j]
    _f(tmp, T, k4)
    for j in range(4):
        out[j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True)
def _simulate(
    U, Udot, X, T, NF, k0, k1, dt, N, p, mode, Tf, alpha, zeta, h, kmax, gain, bound, ws, project
):
    """Closed loop from step ``k0`` to ``k1`` (RK4 plant, zero-order hold).

    Returns the first step whose ``||F||`` is NaN or above ``bound`` (``-1``: none)."""
    k1v, k2v, k3v, k4v, tmp = np.empty(4), np.empty(4), np.empty(4), np.empty(4), np.empty(4)
    for k in range(k0, k1):
        u0 = U[0]
        nf = _update(
            U, Udot, X[k], k * dt, dt, N, p, mode, Tf, alpha, zeta, h, kmax, ws, project, bound
        )
        NF[k] = nf
        if not (nf <= bound):
            return k
        T[k] = u0
        # the plant: a tether cannot push, whatever the controller commands
        _rk4(X[k], max(gain * u0, 0.0), dt, k1v, k2v, k3v, k4v, tmp, X[k + 1])
    return -1


def simulate(
    solver: TetherCGMRES,
    x0,
    t_final: float,
    dt: float,
    actuator_gain: float = 1.0,
    progress=None,
    chunks: int = 10,
    snapshots: list | None = None,
    snapshot_steps=None,
):
    """Closed loop of the compiled solver from its current ``U`` (call ``initialise`` first).

    The run is done in compiled pieces; after each of ``chunks`` equal parts
    ``progress(message)`` is called (if given).  If ``snapshots`` is a list, ``(k, x_k, U)`` is
    appended before the updates ``k`` in ``snapshot_steps`` (default: the chunk starts).

    Returns ``(t (n + 1,), X (n + 1, 4), T (n,), NF (n,))``: times, states, commanded tensions
    (the plant receives ``max(actuator_gain T, 0)``: a tether cannot push) and ``||F||`` before
    each update.

    Raises
    ------
    CGMRESDiverged
        ``||F||`` NaN or above ``solver.f_bound``; the message names the time.
    """
    n = int(round(t_final / dt))
    X = np.empty((n + 1, 4))
    X[0] = x0
    T = np.empty(n)
    NF = np.empty(n)
    prog, snap, edges = chunk_edges(n, chunks, snapshot_steps)
    for k0, k1 in zip(edges[:-1], edges[1:], strict=True):
        if snapshots is not None and k0 in snap:
            snapshots.append((int(k0), X[k0].copy(), solver.U.copy()))
        bad = _simulate(
            solver.U, solver.Udot, X, T, NF, int(k0), int(k1), dt, solver.N, solver.p,
            solver.mode_code, solver.Tf, solver.alpha, solver.zeta, solver.h, solver.kmax,
            float(actuator_gain), solver.f_bound, solver.ws, solver.project,
        )  # fmt: skip
        if bad >= 0:
            raise CGMRESDiverged(
                f"||F|| = {NF[bad]:.3e} at t = {bad * dt:.4f} "
                f"({bad * dt / (2 * np.pi):.3f} orbits; bound {solver.f_bound:.1e})"
            )
        if progress is not None and k1 in prog:
            progress(f"t = {k1 * dt / (2 * np.pi):.2f} orbits, ||F|| = {NF[k1 - 1]:.2e}")
    return dt * np.arange(n + 1), X, T, NF


def chunk_edges(n: int, chunks: int, snapshot_steps):
    """Progress points, snapshot steps and all piece boundaries of an ``n``-step run."""
    prog = set(np.linspace(0, n, max(chunks, 1) + 1).astype(int).tolist()) - {0}
    if snapshot_steps is None:
        snap = (prog | {0}) - {n}
    else:
        snap = {int(k) for k in snapshot_steps if 0 <= k < n}
    return prog, snap, sorted(prog | snap | {0, n})


class TetherCGMRES(CGMRES):
    """:class:`CGMRES` for a :class:`TetherOCP` with compiled residual and update.

    Same parameters and results as the generic solver (to rounding); ``newton`` and
    ``continuation_in_horizon`` are inherited and use the compiled residual.
    """

    def __post_init__(self):
        if not isinstance(self.problem, TetherOCP):
            raise TypeError("TetherCGMRES needs a TetherOCP problem")
        super().__post_init__()
        self.p = ocp_params(self.problem)
        self.project = self.problem.bound == "dummy" and self.problem.project_dummy
        self.mode_code = _MODES[self.mode]
        self.ws = _workspace(self.N, self.kmax)
        self._xs = np.empty((self.N + 1, 4))

    def residual_T(self, U, x, T):
        F = np.empty(3 * self.N)
        residual(
            np.ascontiguousarray(U, dtype=float),
            np.ascontiguousarray(x, dtype=float),
            float(T),
            self.N,
            self.p,
            self._xs,
            F,
        )
        return F

    def update(self, x, t, dt):
        u_now = self.U[:3].copy()
        nf = _update(
            self.U, self.Udot, np.ascontiguousarray(x, dtype=float), float(t), float(dt),
            self.N, self.p, self.mode_code, self.Tf, self.alpha, self.zeta, self.h, self.kmax,
            self.ws, self.project, self.f_bound,
        )  # fmt: skip
        if not np.isfinite(nf) or nf > self.f_bound:
            raise CGMRESDiverged(f"||F|| = {nf:.3e} at t = {t:.4f} (bound {self.f_bound:.1e})")
        return u_now, nf
