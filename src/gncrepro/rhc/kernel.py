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

The entry points take one float array ``mem`` holding, in order, the settings ``cfg`` (9,)
``[mode, T_f, alpha, zeta, h, kmax, f_bound, N, kcap]`` (mode 0: receding, 1: fixed final
time; ``kcap >= kmax`` the Krylov dimension the workspace holds), the parameters ``p`` (NP,),
the unknowns ``U`` and their rate ``Udot`` (N NW each) and the workspace ``ws``
(:func:`memory_size` floats in all), plus the Krylov basis ``V`` (kcap + 1, N NW) and a scratch
``aux`` (2, N NW) as arrays of their own (the compiler then knows they do not overlap ``mem``):
few arguments, so a call from Python is cheap.  Inside, every vector is addressed in its array
by an offset (as C would use pointers): the loops make no views and touch no reference
counts.  Everything is compiled with numpy's error model: a zero divisor gives inf or NaN
(no branch per division), which the divergence check (``||F||`` NaN or above the bound)
reports.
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
NQ = 0  # values the forward step stores per step for the costate step (shared sin, 1/x...)


# Flat arrays addressed by offsets: the state is x[xo : xo + NX], the step's unknowns
# w[wo : wo + NW] (its inputs the first NU); states and costates travel as NX-tuples.
def prob_load(x, xo):  # the tuple (x[xo], ..., x[xo + NX - 1])
    raise NotImplementedError


def prob_store(xt, out, oo):  # out[oo : oo + NX] = xt
    raise NotImplementedError


def prob_f(x, xo, w, wo, p, out, oo):  # out[oo : oo + NX] = f(x, u; p)
    raise NotImplementedError


def prob_euler(xt, w, wo, p, dtau, cq, co):
    # the tuple xt + dtau f(xt, u; p); stores the NQ shared values at cq[co : co + NQ]
    raise NotImplementedError


def prob_costate(x, xo, w, wo, lt, p, dtau, hw, ho, cq, co):
    # hw[ho : ho + NW] = the stationarity rows H_w(x, w, lam); returns lam + dtau H_x(x, w, lam)
    # for the costate tuple lt = lam, reading the forward step's shared values at cq[co :]
    raise NotImplementedError


def prob_phix(xt, p):  # the tuple phi_x(xt; p)
    raise NotImplementedError


def prob_project(U, uo, n):  # in place on U[uo : uo + n], only if PROJECT
    raise NotImplementedError


# </problem>


@njit(cache=True, error_model="numpy")
def layout(N, kcap):
    """Offsets in the workspace: states along the horizon, f, costate, H_x, xdot, x + h xdot,
    an RK4 state and its four stages, F, F(x + h xdot), a residual, b, U + h v, the new dU/dt,
    a plant input, the Krylov basis V, the Hessenberg matrix, Givens cosines and sines, the
    rotated right-hand side, the small solution, the forward pass's shared values; the last
    entry is the size."""
    n = N * NW
    k = min(kcap, n)
    oxs = N - N  # 0, typed as a run-time integer (see _zero)
    ofv = oxs + (N + 1) * NX
    olam = ofv + NX
    ohx = olam + NX
    oxdot = ohx + NX
    oxh = oxdot + NX
    oxt = oxh + NX
    ok = oxt + NX
    oF = ok + 4 * NX
    oFxh = oF + n
    oFt = oFxh + n
    ob = oFt + n
    oUh = ob + n
    onew = oUh + n
    ow = onew + n
    oV = ow + NW
    oH = oV + (k + 1) * n
    ocs = oH + (k + 1) * k
    osn = ocs + k
    og = osn + k
    oy = og + k + 1
    oq = oy + k + 1
    end = oq + N * NQ
    return (oxs, ofv, olam, ohx, oxdot, oxh, oxt, ok, oF, oFxh, oFt, ob, oUh, onew, ow, oV, oH,
            ocs, osn, og, oy, oq, end)  # fmt: skip


@njit(cache=True, error_model="numpy")
def _zero(N):
    """0 as a run-time integer: a literal 0 passed to a jitted function makes numba compile a
    specialisation of its own, so offsets are never passed as literals."""
    return N - N


def memory_size(N, kcap):
    """Floats of ``mem`` for ``N`` steps and Krylov dimensions up to ``kcap``."""
    return 9 + NP + 2 * N * NW + int(layout.py_func(N, kcap)[-1])


@njit(cache=True, error_model="numpy")
def unpack(mem):
    """Views ``(cfg, p, U, Udot, ws)`` of ``mem``."""
    n = int(mem[7]) * NW
    o = 9 + NP
    return mem[:9], mem[9:o], mem[o : o + n], mem[o + n : o + 2 * n], mem[o + 2 * n :]


@njit(cache=True, error_model="numpy")
def _split(VA):
    """The Krylov basis ``V`` (all rows but the last two) and the scratch ``aux`` (the last
    two) of the one array ``VA`` the entry points take."""
    m = VA.shape[0] - 2
    return VA[:m], VA[m:]


@njit(cache=True, error_model="numpy")
def horizon_at(t, cfg):
    """``T(t)``: receding ``T_f (1 - exp(-alpha t))`` (``alpha <= 0``: ``T_f``), or
    ``max(t_f - t, 0)`` in the fixed-final-time mode."""
    if cfg[0] == 1.0:
        return max(cfg[1] - t, 0.0)
    if cfg[2] <= 0.0:
        return cfg[1]
    return cfg[1] * (1.0 - math.exp(-cfg[2] * t))


@njit(cache=True, error_model="numpy")
def residual(U, uo, x, xo, T, N, p, ws, L, F, fo):
    """Stacked stationarity residual ``F[fo : fo + N NW]`` of the unknowns ``U[uo : ...]`` at
    the state ``x[xo : xo + NX]`` for horizon length ``T`` (``L``: :func:`layout`)."""
    oxs, oq = L[0], L[21]
    dtau = T / N
    xt = prob_load(x, xo)
    prob_store(xt, ws, oxs)
    for i in range(N):  # x_{i+1} = x_i + dtau f(x_i, u_i)
        xt = prob_euler(xt, U, uo + i * NW, p, dtau, ws, oq + i * NQ)
        prob_store(xt, ws, oxs + (i + 1) * NX)
    lt = prob_phix(xt, p)  # lam_N = phi_x(x_N)
    for i in range(N - 1, -1, -1):  # F_i = H_w(x_i, w_i, lam_{i+1}), lam_i = lam_{i+1} + dtau H_x
        lt = prob_costate(ws, oxs + i * NX, U, uo + i * NW, lt, p, dtau, F, fo + i * NW, ws,
                          oq + i * NQ)  # fmt: skip


@njit(cache=True, error_model="numpy")
def residual_into(mem, U, x, T, F):
    """:func:`residual` of ``U`` (any unknowns) at ``x`` into the array ``F`` (N NW,)."""
    cfg, p, _, _, ws = unpack(mem)
    N = int(cfg[7])
    z = _zero(N)
    residual(U, z, x, z, T, N, p, ws, layout(N, int(cfg[8])), F, z)


@njit(cache=True, error_model="numpy")
def _matvec(U, ws, L, xh, xho, Th, N, p, h, src, Uh, Ft):
    """``Ft = (F(U + h v, xh, Th) - F(U, xh, Th)) / h`` for ``v = src`` (``F(U, xh, Th)`` is at
    ``ws[L[9] :]``; ``Uh`` is scratch)."""
    n = N * NW
    oFxh = L[9]
    for i in range(n):
        Uh[i] = U[i] + h * src[i]
    z = _zero(N)
    residual(Uh, z, xh, xho, Th, N, p, ws, L, Ft, z)
    ih = 1.0 / h
    for i in range(n):
        Ft[i] = (Ft[i] - ws[oFxh + i]) * ih


@njit(cache=True, error_model="numpy")
def _gmres(U, ws, V, aux, L, xh, xho, Th, N, p, h, x0, kmax):
    """``kmax`` GMRES iterations (modified Gram-Schmidt, Givens rotations) on ``A v = b``
    (``b`` at ``ws[L[11] :]``, ``A`` by :func:`_matvec`) from ``x0``; the result at
    ``ws[L[13] :]``.  ``V`` (kcap + 1, n) holds the Krylov basis and ``aux`` (2, n) scratch:
    arrays of their own, so the compiler knows they do not overlap the workspace."""
    n = N * NW
    ob, onew, oH, ocs, osn, og, oy = L[11], L[13], L[16], L[17], L[18], L[19], L[20]
    Uh, Ft = aux[0], aux[1]
    k = min(kmax, n)
    _matvec(U, ws, L, xh, xho, Th, N, p, h, x0, Uh, Ft)
    beta = 0.0
    for i in range(n):
        r = ws[ob + i] - Ft[i]
        V[0, i] = r
        beta += r * r
    beta = math.sqrt(beta)
    for i in range(n):
        ws[onew + i] = x0[i]
    if beta == 0.0:
        return
    ib = 1.0 / beta
    for i in range(n):
        V[0, i] *= ib
    for m in range(k + 1):
        ws[og + m] = 0.0
    ws[og] = beta
    used = k
    for j in range(k):
        _matvec(U, ws, L, xh, xho, Th, N, p, h, V[j], Uh, Ft)
        for i in range(n):
            V[j + 1, i] = Ft[i]
        for m in range(j + 1):
            hij = 0.0
            for i in range(n):
                hij += V[j + 1, i] * V[m, i]
            ws[oH + m * k + j] = hij
            for i in range(n):
                V[j + 1, i] -= hij * V[m, i]
        nw = 0.0
        for i in range(n):
            nw += V[j + 1, i] * V[j + 1, i]
        nw = math.sqrt(nw)
        ws[oH + (j + 1) * k + j] = nw
        for m in range(j):  # the previous rotations on column j, then a new one
            a, b = ws[oH + m * k + j], ws[oH + (m + 1) * k + j]
            ws[oH + m * k + j] = ws[ocs + m] * a + ws[osn + m] * b
            ws[oH + (m + 1) * k + j] = -ws[osn + m] * a + ws[ocs + m] * b
        a, b = ws[oH + j * k + j], ws[oH + (j + 1) * k + j]
        den = math.sqrt(a * a + b * b)
        if den == 0.0:
            used = j
            break
        ws[ocs + j] = a / den
        ws[osn + j] = b / den
        ws[oH + j * k + j] = den
        ws[oH + (j + 1) * k + j] = 0.0
        ws[og + j + 1] = -ws[osn + j] * ws[og + j]
        ws[og + j] = ws[ocs + j] * ws[og + j]
        if nw <= 1e-14 * beta:  # breakdown: the Krylov space holds the solution
            used = j + 1
            break
        inw = 1.0 / nw
        for i in range(n):
            V[j + 1, i] *= inw
    for m in range(used - 1, -1, -1):  # back substitution
        acc = ws[og + m]
        for q in range(m + 1, used):
            acc -= ws[oH + m * k + q] * ws[oy + q]
        ws[oy + m] = acc / ws[oH + m * k + m]
    for m in range(used):
        ym = ws[oy + m]
        for i in range(n):
            ws[onew + i] += ym * V[m, i]


@njit(cache=True, error_model="numpy")
def _update(U, Udot, x, xo, t, dt, p, cfg, ws, V, aux, L):
    N = int(cfg[7])
    h = cfg[4]
    oF, oFxh, ob, onew, oxdot, oxh = L[8], L[9], L[11], L[13], L[4], L[5]
    n = N * NW
    T = horizon_at(t, cfg)
    Th = horizon_at(t + h, cfg)
    prob_f(x, xo, U, 0, p, ws, oxdot)
    for j in range(NX):
        ws[oxh + j] = x[xo + j] + h * ws[oxdot + j]
    z = _zero(N)
    residual(U, z, x, xo, T, N, p, ws, L, ws, oF)
    nf = 0.0
    for i in range(n):
        nf += ws[oF + i] * ws[oF + i]
    nf = math.sqrt(nf)
    if not (nf <= cfg[6]):
        return nf
    residual(U, z, ws, oxh, Th, N, p, ws, L, ws, oFxh)
    ih = 1.0 / h
    c = ih - cfg[3]
    for i in range(n):
        ws[ob + i] = c * ws[oF + i] - ws[oFxh + i] * ih
    _gmres(U, ws, V, aux, L, ws, oxh, Th, N, p, h, Udot, int(cfg[5]))
    for i in range(n):
        Udot[i] = ws[onew + i]
        U[i] += dt * ws[onew + i]
    if PROJECT:
        prob_project(U, 0, n)
    return nf


@njit(cache=True, error_model="numpy")
def update(mem, VA, x, t, dt):
    """One real-time update in place (``U``, ``Udot`` in ``mem``) at the state ``x``; returns
    ``||F||`` before it.  If that is NaN or above the bound nothing is changed (the caller
    raises)."""
    cfg, p, U, Udot, ws = unpack(mem)
    N = int(cfg[7])
    V, aux = _split(VA)
    return _update(U, Udot, x, _zero(N), t, dt, p, cfg, ws, V, aux, layout(N, int(cfg[8])))


@njit(cache=True, error_model="numpy")
def _plant_step(X, k, u, dt, p, plant, ws, L):
    """``X[k + 1]`` from ``X[k]``: classical RK4 of the problem's own ``f`` over ``dt`` with
    the input held at ``clip(plant[0] u_j, plant[1 + 2j], plant[2 + 2j])``."""
    oxt, ok, ow = L[6], L[7], L[14]
    for j in range(NW):
        ws[ow + j] = 0.0
    for j in range(NU):
        ws[ow + j] = min(max(plant[0] * u[j], plant[1 + 2 * j]), plant[2 + 2 * j])
    for j in range(NX):
        ws[oxt + j] = X[k, j]
    for s in range(4):
        prob_f(ws, oxt, ws, ow, p, ws, ok + s * NX)
        if s < 3:
            c = dt if s == 2 else 0.5 * dt
            for j in range(NX):
                ws[oxt + j] = X[k, j] + c * ws[ok + s * NX + j]
    for j in range(NX):
        X[k + 1, j] = X[k, j] + dt / 6.0 * (
            ws[ok + j] + 2.0 * ws[ok + NX + j] + 2.0 * ws[ok + 2 * NX + j] + ws[ok + 3 * NX + j]
        )


@njit(cache=True, error_model="numpy")
def closed_loop(mem, VA, X, Ucmd, NF, k0, k1, dt, plant):
    """Closed loop from step ``k0`` to ``k1``: record the commanded first input ``Ucmd[k]``,
    update (``||F||`` into ``NF[k]``), then one plant step.  Returns the first step whose
    ``||F||`` is NaN or above the bound (``-1``: none)."""
    cfg, p, U, Udot, ws = unpack(mem)
    V, aux = _split(VA)
    L = layout(int(cfg[7]), int(cfg[8]))
    nx = X.shape[1]
    Xf = X.reshape(X.shape[0] * nx)
    for k in range(k0, k1):
        for j in range(NU):
            Ucmd[k, j] = U[j]
        nf = _update(U, Udot, Xf, k * nx, k * dt, dt, p, cfg, ws, V, aux, L)
        NF[k] = nf
        if not (nf <= cfg[6]):
            return k
        _plant_step(X, k, Ucmd[k], dt, p, plant, ws, L)
    return -1


@njit(cache=True, error_model="numpy")
def continuation(mem, VA, U, x, T_target, steps, inner):
    """Stabilized continuation in the horizon length at the frozen state ``x``, from
    ``T = 1e-12`` (``U`` solved there) to ``T_target`` in ``steps`` steps, ``dU/dT`` by
    ``inner`` GMRES iterations per step so that ``dF/dT = -(steps / T_target) F``; ``U`` in
    place (as :meth:`gncrepro.rhc.cgmres.CGMRES.continuation_in_horizon`)."""
    cfg, p, _, _, ws = unpack(mem)
    V, aux = _split(VA)
    N = int(cfg[7])
    h = cfg[4]
    L = layout(N, int(cfg[8]))
    oF, oFxh, ob, onew = L[8], L[9], L[11], L[13]
    n = U.size
    Udot = np.zeros(n)
    dT = T_target / steps
    zT = 1.0 / dT
    T = 1e-12
    k = min(inner, n, int(cfg[8]))
    z = _zero(N)
    for _ in range(steps):
        residual(U, z, x, z, T, N, p, ws, L, ws, oF)
        residual(U, z, x, z, T + h, N, p, ws, L, ws, oFxh)
        for i in range(n):
            ws[ob + i] = -zT * ws[oF + i] - (ws[oFxh + i] - ws[oF + i]) / h
        _gmres(U, ws, V, aux, L, x, z, T + h, N, p, h, Udot, k)
        for i in range(n):
            Udot[i] = ws[onew + i]
            U[i] += dT * ws[onew + i]
        T += dT
