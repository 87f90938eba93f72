"""The closed loop, written once: real-time C/GMRES feedback on a plant.

:func:`simulate` starts a solver (:func:`make_solver`: compiled or the numpy reference), runs
``round(t_final / dt)`` updates, applies each update's first input to the plant over ``dt``
(zero-order hold) and returns a :class:`ClosedLoopRun`.  The default plant is the problem's own
``f`` integrated by classical RK4; :class:`InputPlant` adds an input gain and saturation (kept
inside the compiled loop); any callable ``plant(x, u, dt) -> x_next`` replaces it (run from
Python).
"""

from __future__ import annotations

from collections.abc import Callable
from time import perf_counter

import numpy as np

from gncrepro.rhc.cgmres import CGMRES, CGMRESDiverged
from gncrepro.rhc.closed_loop import (
    ClosedLoopRun,
    InputPlant,
    _euler,
    _rk4,
    closed_loop_cost,
    received_limits,
    receiver,
)
from gncrepro.rhc.loop_args import (
    _default_u0,
    _edges,
    python_plant,
    run_steps,
)
from gncrepro.rhc.settings import CGMRESSettings
from gncrepro.rhc.solvers import BACKENDS, make_solver
from gncrepro.validation import real_array

__all__ = [
    "BACKENDS",
    "STARTS",
    "ClosedLoopRun",
    "InputPlant",
    "closed_loop_cost",
    "make_solver",
    "simulate",
    "simulate_law",
    "start_solver",
]

#: How the unknowns are set before the first update (see :func:`simulate`).
STARTS = ("given", "newton", "continuation")  # the initial guess of the first solve


def start_solver(solver: CGMRES, x0, u0=None, start: str = "given") -> float:
    """Set ``solver.U`` before the first update at ``t = 0``; returns ``||F||`` there.

    ``start="given"``: every step's unknowns from ``u0`` (:meth:`OCP.step_unknowns`), as
    given; ``"newton"``: then solved by dense Newton at the horizon ``T(0)`` (``1e-12`` if
    zero; at most 50 iterations, to ``||F|| < 1e-12``); ``"continuation"``: the optimum at
    ``T(0) > 0`` by the stabilized continuation in the horizon length from ``T = 0`` and Newton
    polishing (:func:`gncrepro.rhc.open_loop.open_loop_optimum`).

    Raises
    ------
    ValueError
        An unknown ``start``, a bad ``u0``, or ``"continuation"`` with ``T(0) = 0``.
    CGMRESDiverged
        If the start solve fails (Newton above 1e-8, or a broken-down continuation).

    See Also
    --------
    gncrepro.rhc.open_loop.open_loop_optimum : The ``"continuation"`` start.
    simulate : Its caller.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Kokubun, Anazawa & Fujii (the seed's third note),
    Introduction.
    """
    ocp = solver.problem
    if start not in STARTS:
        raise ValueError(f"start must be one of {STARTS}, got {start!r}")
    x0 = np.asarray(x0, dtype=float)
    if u0 is None:
        u0 = _default_u0(ocp)
    w0 = ocp.step_unknowns(u0)
    T0 = solver.horizon(0.0)
    solver.U = np.tile(w0, solver.N)
    solver.Udot = np.zeros_like(solver.U)
    if start == "newton":
        r = solver.newton_dense(x0, T0 if T0 > 0 else 1e-12, solver.U, iters=50, tol=1e-12)
        if not r["norm_F"] < 1e-8:
            raise CGMRESDiverged(
                f"initial Newton solve at t = 0 left ||F|| = {r['norm_F']:.2e}",
                norm_F=float(r["norm_F"]),
            )
        solver.U = r["U"]
    elif start == "continuation":
        if not T0 > 0:
            raise ValueError(
                "start='continuation' needs a horizon > 0 at t = 0 (settings.alpha <= 0, or "
                "the fixed-final-time mode)"
            )
        from gncrepro.rhc.open_loop import open_loop_optimum

        try:
            open_loop_optimum(solver, x0, T0, w0)
        except RuntimeError as exc:
            raise CGMRESDiverged(f"start by continuation in the horizon, t = 0: {exc}") from exc
    return float(np.linalg.norm(solver.residual(solver.U, x0, 0.0)))


def simulate(
    ocp,
    x0,
    t_final: float,
    dt: float,
    settings: CGMRESSettings,
    u0=None,
    plant: InputPlant | Callable | None = None,
    progress: Callable[[str], None] | None = None,
    *,
    backend: str = "compiled",
    start: str = "given",
    start_perturbation: float = 0.0,
    snapshot_steps=None,
    chunks: int = 10,
    clip_to_bounds: bool = True,
) -> ClosedLoopRun:
    """Closed loop of real-time C/GMRES feedback.

    Parameters
    ----------
    ocp : OCP
        The problem (:meth:`gncrepro.rhc.ocp.OCP.from_sympy`).
    x0 : array_like, shape (nx,)
    t_final, dt : float
        Run length and update (sampling) interval, finite and > 0: ``n = round(t_final /
        dt)`` updates, to ``n dt`` (a :class:`~gncrepro.rhc.loop_args.RunLengthWarning` when
        that is not ``t_final`` to rounding).
    settings : CGMRESSettings
    u0 : array_like, shape (nu,), optional
        Initial guess of the inputs of every horizon step, used as given (default zero, or
        the bound nearest zero); see ``start``.
    plant : InputPlant or callable, optional
        Default: RK4 of ``ocp``'s own ``f`` over ``dt`` with the input held.  A callable
        ``plant(x, u, dt) -> x_next`` (shape (nx,)) replaces it (the loop then runs in
        Python); it is given copies, so it may update ``x`` or ``u`` in place.
    progress : callable, optional
        Called with a message at ``chunks`` evenly spaced points of the run.
    backend : {"compiled", "numpy"}
    start : {"given", "newton", "continuation"}
        How the unknowns are set before the first update (:func:`start_solver`).
    start_perturbation : float
        Scale the starting unknowns by ``1 + start_perturbation`` (a rounding probe).
    snapshot_steps : iterable of int, optional
        Updates ``0 <= k < n`` before which ``(k, x_k, U)`` is recorded
        (:mod:`gncrepro.rhc.verify`).
    chunks : int
        Number of progress points (>= 1).
    clip_to_bounds : bool
        The plant receives the command clipped to ``ocp.u_bounds`` (after an
        :class:`InputPlant`'s gain, within its own limits): a bound is a bound on what the
        plant receives, as C/GMRES meets it only as well as it tracks the optimum.  The run
        records the raw command (``u``) beside it (``u_applied``) and ``summary()`` the raw
        command's largest violation.  ``False``: the raw loop (the plant receives the
        command through its own limits only).

    Returns
    -------
    ClosedLoopRun

    Raises
    ------
    ValueError
        Bad ``x0``, ``t_final``, ``dt``, ``backend``, ``start``, ``u0``, ``plant``,
        ``chunks`` or ``snapshot_steps``, before any work; a plant that returns something
        other than a state of shape (nx,), naming it.
    CGMRESDiverged
        ``||F||`` NaN or above ``settings.f_bound``; ``exc.t`` and ``exc.norm_F`` say when.

    See Also
    --------
    make_solver : The solver it runs.
    simulate_law : The same loop for a state-feedback law.
    closed_loop_cost : The cost of the run.
    gncrepro.rhc.verify.newton_checks : The checks of its snapshots.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Kokubun, Anazawa & Fujii (the seed's third note)
    (real-time optimal state feedback by the stabilized continuation and receding horizon control);
    Butcher, *Numerical Methods for Ordinary Differential Equations*, 3rd ed., Wiley (2016) (the RK4
    plant); Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed.,
    Addison-Wesley (1998) (the zero-order hold).

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> from gncrepro.rhc import OCP, CGMRESSettings, simulate
    >>> q, v, u = sp.symbols("q v u")
    >>> ocp = OCP.from_sympy([q, v], [u], [v, -q - 0.02 * v + u],
    ...                      (q**2 + v**2 + u**2) / 2, 5 * (q**2 + v**2))
    >>> s = CGMRESSettings(N=20, horizon=2.0, alpha=1.0, kmax=5, zeta=100.0)
    >>> run = simulate(ocp, [1.0, 0.0], 10.0, 0.01, s)
    >>> bool(abs(run.x[-1]).max() < 1e-2)
    True
    """
    x0 = real_array("x0", x0, allow_empty=True)
    if x0.shape != (ocp.nx,):
        raise ValueError(f"x0 must have shape ({ocp.nx},), got {x0.shape}")
    if u0 is not None:
        real_array("u0", u0)
    n = run_steps(t_final, dt)
    prog, snap, edges = _edges(n, chunks, snapshot_steps)
    if plant is None:
        plant = InputPlant()
    if not isinstance(plant, InputPlant):
        user_step = python_plant(plant, ocp.nx, dt)
    lim = received_limits(plant if isinstance(plant, InputPlant) else InputPlant(),
                          ocp.u_bounds, bool(clip_to_bounds))  # fmt: skip
    solver = make_solver(ocp, settings, backend)
    nf0 = start_solver(solver, x0, u0, start)
    if start_perturbation:
        solver.U = solver.U * (1.0 + start_perturbation)
    X = np.empty((n + 1, ocp.nx))
    X[0] = x0
    Uc = np.empty((n, ocp.nu))
    NF = np.empty(n)
    snaps = []
    compiled = backend == "compiled" and isinstance(plant, InputPlant)

    received = receiver(lim)
    if isinstance(plant, InputPlant):
        integrate = _rk4 if plant.method == "rk4" else _euler

        def step(k, x, u):
            return integrate(ocp, x, received(u), dt, k * dt)

    else:

        def step(k, x, u):
            return user_step(k, x, received(u))

    def solver_law(k, x):
        return solver.update(x, k * dt, dt)

    NF[:] = np.nan
    spent = 0.0
    for k0, k1 in zip(edges[:-1], edges[1:], strict=True):
        if k0 in snap:
            snaps.append((int(k0), X[k0].copy(), solver.U.copy()))
        t0 = perf_counter()
        if compiled:
            bad = _compiled_slices(solver, X, Uc, NF, k0, k1, dt, lim, plant.method)
            if bad >= 0:
                _diverged(NF[bad], bad * dt, settings.f_bound)
        else:
            try:
                _python_loop(solver_law, step, X, Uc, NF, k0, k1)
            except CGMRESDiverged:
                k = int(np.argmax(np.isnan(NF[k0:k1]))) + k0
                nf = float(np.linalg.norm(solver.residual(solver.U, X[k], k * dt)))
                _diverged(nf, k * dt, settings.f_bound)
        spent += perf_counter() - t0
        if progress is not None and k1 in prog:
            progress(f"t = {k1 * dt:.4g} of {n * dt:.4g}, ||F|| = {NF[k1 - 1]:.2e}")
    return ClosedLoopRun(
        t=dt * np.arange(n + 1), x=X, u=Uc, residual_norm=NF, start_residual_norm=nf0,
        snapshots=tuple(snaps), u_applied=received(Uc), u_bounds=tuple(ocp.u_bounds),
        seconds_per_update=spent / n,
    )  # fmt: skip


#: Wall time of one compiled slice of the closed loop [s]: Python runs its signal handlers
#: (Ctrl-C, a scheduler's SIGINT) only between slices, so a run stops within about this long.
SLICE_SECONDS = 0.1


def _compiled_slices(solver, X, Uc, NF, k0: int, k1: int, dt: float, lim, method) -> int:
    """Steps ``k0 .. k1 - 1`` in the compiled kernel, in slices of about
    :data:`SLICE_SECONDS` each (the slice length adapts to the measured time per step, so the
    results do not depend on it: the kernel keeps its state between calls).  Returns the first
    diverged step, or ``-1``."""
    k, m = k0, 16
    while k < k1:
        kk = min(k + m, k1)
        t0 = perf_counter()
        bad = solver.closed_loop(X, Uc, NF, k, kk, dt, lim, method)
        if bad >= 0:
            return bad
        spent = perf_counter() - t0
        # next slice: aim at SLICE_SECONDS, at most 4x longer than this one
        per_step = max(spent, 1e-9) / (kk - k)
        m = int(min(4 * (kk - k), max(1.0, SLICE_SECONDS / per_step)))
        k = kk
    return -1


def _python_loop(law, step, X, Uc, NF, k0, k1):
    """Steps ``k0 .. k1 - 1``: ``Uc[k], NF[k] = law(k, X[k])``, ``X[k + 1] = step(k, X[k],
    Uc[k])`` (the one closed loop run from Python, for C/GMRES and for tension laws alike)."""
    for k in range(k0, k1):
        Uc[k], NF[k] = law(k, X[k].copy())  # a copy: a law cannot change the record
        X[k + 1] = step(k, X[k], Uc[k])


def simulate_law(law, ocp, x0, t_final: float, dt: float, plant=None,
                 clip_to_bounds: bool = True) -> ClosedLoopRun:  # fmt: skip
    """Closed loop of a state-feedback law ``law(k, x) -> u`` (a number or (nu,)) on the same
    plant as :func:`simulate` (``plant``: :class:`InputPlant` or a callable; the input it
    receives clipped to ``ocp.u_bounds`` unless ``clip_to_bounds`` is false), for baselines
    and open-loop replays; ``residual_norm`` is zero.

    See Also
    --------
    simulate : The loop with C/GMRES feedback.
    gncrepro.papers.tether.baselines.lqr_tension_law : A law it runs.

    References
    ----------
    Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., Addison-Wesley (1998)
    (the zero-order hold); Butcher, *Numerical Methods for Ordinary Differential Equations*, 3rd
    ed., Wiley (2016).
    """
    x0 = real_array("x0", x0, allow_empty=True)
    if x0.shape != (ocp.nx,):
        raise ValueError(f"x0 must have shape ({ocp.nx},), got {x0.shape}")
    n = run_steps(t_final, dt)
    plant = plant or InputPlant()
    X = np.empty((n + 1, ocp.nx))
    X[0] = x0
    Uc = np.empty((n, ocp.nu))
    NF = np.zeros(n)
    lim = received_limits(plant if isinstance(plant, InputPlant) else InputPlant(),
                          ocp.u_bounds, bool(clip_to_bounds))  # fmt: skip

    received = receiver(lim)
    if isinstance(plant, InputPlant):
        integrate = _rk4 if plant.method == "rk4" else _euler

        def step(k, x, u):
            return integrate(ocp, x, received(u), dt, k * dt)

    else:
        user_step = python_plant(plant, ocp.nx, dt)

        def step(k, x, u):
            return user_step(k, x, received(u))

    t0 = perf_counter()
    _python_loop(lambda k, x: (law(k, x), 0.0), step, X, Uc, NF, 0, n)
    return ClosedLoopRun(t=dt * np.arange(n + 1), x=X, u=Uc, residual_norm=NF,
                         start_residual_norm=0.0, u_applied=received(Uc),
                         u_bounds=tuple(ocp.u_bounds),
                         seconds_per_update=(perf_counter() - t0) / n)  # fmt: skip


def _diverged(nf: float, t: float, bound: float):
    raise CGMRESDiverged(f"||F|| = {nf:.3e} at t = {t:.4f} (bound {bound:.1e})", t=t, norm_F=nf)
