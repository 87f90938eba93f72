"""The compiled C/GMRES, written once for every problem (numba; the template of
:mod:`gncrepro.rhc.codegen`).

This file is a template: :func:`gncrepro.rhc.codegen.compile_problem` writes a module that
starts with one problem's generated functions (the block between the ``<problem>`` markers
below is replaced) followed by the code of this file after the markers, and imports it, so
that numba compiles the algorithm with the problem's functions inlined and caches the machine
code beside the generated file.  The placeholders below only document the interface.

The algorithm is :class:`gncrepro.rhc.cgmres.CGMRES` (the numpy reference; see its module
docstring for the equations): Euler prediction over ``N`` steps, backward costates, stacked
``F = [H_w(x_i, w_i, lam_{i+1})]``, ``dF/dt = -zeta F`` by forward differences of step ``h``,
``kmax`` GMRES iterations (modified Gram-Schmidt, Givens rotations) from the previous
``dU/dt``, and ``U <- U + dt dU/dt``.

Arrays: ``U``, ``Udot`` (N NW,) the unknowns of all steps and their rate; ``p`` (NP,) the
problem's parameters; ``cfg`` (9,) the settings ``[mode, T_f, alpha, zeta, h, kmax, f_bound,
N, kcap]`` (mode 0: receding, 1: fixed final time; ``kcap >= kmax`` the Krylov dimension the
workspace holds); ``ws`` one flat workspace of :func:`workspace_size` floats.
"""

import math

import numpy as np
from numba import njit

# <problem>
NX = 1  # states
NU = 1  # physical inputs (the first NU unknowns of a step)
NW = 1  # unknowns per horizon step (inputs, then multipliers / dummy inputs)
NP = 0  # parameters
PROJECT = False  # map dummy inputs and their multipliers to their minimising branch


# Flat arrays addressed by offsets (no views): the state is x[xo : xo + NX], the step's
# unknowns w[wo : wo + NW]; hw is written at hw[wo : wo + NW].
def prob_f(x, xo, w, wo, p, out):  # out[:NX] = f(x, u; p), u = w[wo : wo + NU]
    raise NotImplementedError


def prob_hxu(x, xo, w, wo, lam, p, hx, hw):  # hx[:NX] = H_x, hw[wo : wo + NW] = H_w rows
    raise NotImplementedError


def prob_phix(x, xo, p, out):  # out[:NX] = phi_x(x; p)
    raise NotImplementedError


def prob_project(U):  # in place, only if PROJECT
    raise NotImplementedError


# </problem>


def workspace_size(N, kcap):
    """Floats of the workspace for ``N`` steps and Krylov dimensions up to ``kcap`` (plain
    Python: called once per solver)."""
    n = N * NW
    k = min(kcap, n)
    return (N + 1) * NX + 6 * NX + 7 * n + (k + 1) * n + (k + 1) * k + 4 * k + 2


@njit(cache=True)
def _views(ws, N, kmax):
    n = N * NW
    k = min(kmax, n)
    o = 0
    xs = ws[o : o + (N + 1) * NX]  # flat: state i at xs[i NX : (i + 1) NX]
    o += (N + 1) * NX
    fv = ws[o : o + NX]
    o += NX
    lam = ws[o : o + NX]
    o += NX
    hxv = ws[o : o + NX]
    o += NX
    xdot = ws[o : o + NX]
    o += NX
    xh = ws[o : o + NX]
    o += NX
    xt = ws[o : o + NX]
    o += NX
    F = ws[o : o + n]
    o += n
    Fxh = ws[o : o + n]
    o += n
    Ftmp = ws[o : o + n]
    o += n
    b = ws[o : o + n]
    o += n
    Uh = ws[o : o + n]
    o += n
    newdot = ws[o : o + n]
    o += n
    wbuf = ws[o : o + n]
    o += n
    V = ws[o : o + (k + 1) * n].reshape((k + 1, n))
    o += (k + 1) * n
    Hm = ws[o : o + (k + 1) * k].reshape((k + 1, k))
    o += (k + 1) * k
    cs = ws[o : o + k]
    o += k
    sn = ws[o : o + k]
    o += k
    g = ws[o : o + k + 1]
    o += k + 1
    y = ws[o : o + k + 1]
    return xs, fv, lam, hxv, xdot, xh, xt, F, Fxh, Ftmp, b, Uh, newdot, wbuf, V, Hm, cs, sn, g, y


@njit(cache=True)
def horizon_at(t, cfg):
    """``T(t)``: receding ``T_f (1 - exp(-alpha t))`` (``alpha <= 0``: ``T_f``), or
    ``max(t_f - t, 0)`` in the fixed-final-time mode."""
    if cfg[0] == 1.0:
        return max(cfg[1] - t, 0.0)
    if cfg[2] <= 0.0:
        return cfg[1]
    return cfg[1] * (1.0 - math.exp(-cfg[2] * t))


@njit(cache=True)
def residual(U, x, T, N, p, xs, fv, lam, hxv, F):
    """Stacked stationarity residual ``F`` (N NW,) into ``F`` for horizon length ``T``
    (``xs`` flat, (N + 1) NX)."""
    dtau = T / N
    for j in range(NX):
        xs[j] = x[j]
    for i in range(N):
        prob_f(xs, i * NX, U, i * NW, p, fv)
        for j in range(NX):
            xs[(i + 1) * NX + j] = xs[i * NX + j] + dtau * fv[j]
    prob_phix(xs, N * NX, p, lam)
    for i in range(N - 1, -1, -1):
        prob_hxu(xs, i * NX, U, i * NW, lam, p, hxv, F)
        for j in range(NX):
            lam[j] += dtau * hxv[j]


@njit(cache=True)
def residual_into(U, x, T, N, p, ws, kcap, F):
    """:func:`residual` with the workspace of :func:`workspace_size`, result in ``F``."""
    xs, fv, lam, hxv = _views(ws, N, kcap)[:4]
    residual(U, x, T, N, p, xs, fv, lam, hxv, F)


@njit(cache=True)
def _gmres(U, xh, Th, N, p, h, Fxh, b, x0, kmax, vw, out):
    """``kmax`` GMRES iterations on ``A v = b``, ``A v = (F(U + h v, xh, Th) - Fxh) / h``,
    from ``x0``; result in ``out``."""
    xs, fv, lam, hxv = vw[0], vw[1], vw[2], vw[3]
    Ftmp, Uh, V, Hm, cs, sn, g, y = vw[9], vw[11], vw[14], vw[15], vw[16], vw[17], vw[18], vw[19]
    n = b.size
    for i in range(n):
        Uh[i] = U[i] + h * x0[i]
    residual(Uh, xh, Th, N, p, xs, fv, lam, hxv, Ftmp)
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
    for m in range(k + 1):
        g[m] = 0.0
    g[0] = beta
    used = k
    for j in range(k):
        for i in range(n):
            Uh[i] = U[i] + h * V[j, i]
        residual(Uh, xh, Th, N, p, xs, fv, lam, hxv, Ftmp)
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
        for m in range(j):  # the previous rotations on column j, then a new one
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
        if nw <= 1e-14 * beta:  # breakdown: the Krylov space holds the solution
            used = j + 1
            break
        for i in range(n):
            w[i] /= nw
    for m in range(used - 1, -1, -1):  # back substitution
        acc = g[m]
        for q in range(m + 1, used):
            acc -= Hm[m, q] * y[q]
        y[m] = acc / Hm[m, m]
    for m in range(used):
        for i in range(n):
            out[i] += y[m] * V[m, i]


@njit(cache=True)
def update(U, Udot, x, t, dt, p, cfg, ws):
    """One real-time update in place (``U``, ``Udot``); returns ``||F||`` before it.  If that is
    NaN or above ``cfg[6]`` nothing is changed (the caller raises)."""
    N = int(cfg[7])
    kmax = int(cfg[5])
    h = cfg[4]
    zeta = cfg[3]
    vw = _views(ws, N, int(cfg[8]))
    xs, fv, lam, hxv, xdot, xh = vw[0], vw[1], vw[2], vw[3], vw[4], vw[5]
    F, Fxh, b, newdot = vw[7], vw[8], vw[10], vw[12]
    n = U.size
    T = horizon_at(t, cfg)
    Th = horizon_at(t + h, cfg)
    prob_f(x, 0, U, 0, p, xdot)
    for j in range(NX):
        xh[j] = x[j] + h * xdot[j]
    residual(U, x, T, N, p, xs, fv, lam, hxv, F)
    nf = 0.0
    for i in range(n):
        nf += F[i] * F[i]
    nf = math.sqrt(nf)
    if not (nf <= cfg[6]):
        return nf
    residual(U, xh, Th, N, p, xs, fv, lam, hxv, Fxh)
    for i in range(n):
        b[i] = (1.0 / h - zeta) * F[i] - Fxh[i] / h
    _gmres(U, xh, Th, N, p, h, Fxh, b, Udot, kmax, vw, newdot)
    for i in range(n):
        Udot[i] = newdot[i]
        U[i] += dt * newdot[i]
    if PROJECT:
        prob_project(U)
    return nf


@njit(cache=True)
def plant_step(x, u, dt, p, plant, ws, N, kcap, out):
    """Classical RK4 of the problem's own ``f`` over ``dt`` with the input held at
    ``clip(plant[0] u, plant[1 + 2j], plant[2 + 2j])`` per input ``j``."""
    vw = _views(ws, N, kcap)
    k1, xt, wb = vw[1], vw[6], vw[13]
    for j in range(NU):
        wb[j] = min(max(plant[0] * u[j], plant[1 + 2 * j]), plant[2 + 2 * j])
    k = np.empty((4, NX))
    for j in range(NX):
        xt[j] = x[j]
    for s in range(4):
        prob_f(xt, 0, wb, 0, p, k1)
        for j in range(NX):
            k[s, j] = k1[j]
        c = dt if s == 2 else 0.5 * dt
        if s < 3:
            for j in range(NX):
                xt[j] = x[j] + c * k1[j]
    for j in range(NX):
        out[j] = x[j] + dt / 6.0 * (k[0, j] + 2.0 * k[1, j] + 2.0 * k[2, j] + k[3, j])


@njit(cache=True)
def closed_loop(U, Udot, X, Ucmd, NF, k0, k1, dt, p, cfg, ws, plant):
    """Closed loop from step ``k0`` to ``k1``: update, record the commanded first input
    ``Ucmd[k]`` and ``||F||`` ``NF[k]``, then :func:`plant_step`.  Returns the first step whose
    ``||F||`` is NaN or above the bound (``-1``: none)."""
    N = int(cfg[7])
    kcap = int(cfg[8])
    for k in range(k0, k1):
        for j in range(NU):
            Ucmd[k, j] = U[j]
        nf = update(U, Udot, X[k], k * dt, dt, p, cfg, ws)
        NF[k] = nf
        if not (nf <= cfg[6]):
            return k
        plant_step(X[k], Ucmd[k], dt, p, plant, ws, N, kcap, X[k + 1])
    return -1


@njit(cache=True)
def continuation(U, x, T_target, steps, inner, p, cfg, ws):
    """Stabilized continuation in the horizon length at the frozen state ``x``, from
    ``T = 1e-12`` (``U`` solved there) to ``T_target`` in ``steps`` steps, ``dU/dT`` by
    ``inner`` GMRES iterations per step so that ``dF/dT = -(steps / T_target) F``; ``U`` in
    place (as :meth:`gncrepro.rhc.cgmres.CGMRES.continuation_in_horizon`)."""
    N = int(cfg[7])
    h = cfg[4]
    vw = _views(ws, N, int(cfg[8]))
    xs, fv, lam, hxv = vw[0], vw[1], vw[2], vw[3]
    F, Fh, b, newdot = vw[7], vw[8], vw[10], vw[12]
    n = U.size
    Udot = np.zeros(n)
    dT = T_target / steps
    zT = 1.0 / dT
    T = 1e-12
    k = min(inner, n, int(cfg[8]))
    for _ in range(steps):
        residual(U, x, T, N, p, xs, fv, lam, hxv, F)
        residual(U, x, T + h, N, p, xs, fv, lam, hxv, Fh)
        for i in range(n):
            b[i] = -zT * F[i] - (Fh[i] - F[i]) / h
        _gmres(U, x, T + h, N, p, h, Fh, b, Udot, k, vw, newdot)
        for i in range(n):
            Udot[i] = newdot[i]
            U[i] += dT * newdot[i]
        T += dT
