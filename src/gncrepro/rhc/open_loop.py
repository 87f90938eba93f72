"""The optimum of one discretised horizon, found without the real-time iteration.

:func:`open_loop_optimum` solves the horizon problem that C/GMRES tracks (the same
discretisation, the same unknowns) at one state by the stabilized continuation in the horizon
length from ``T = 0`` (an initial-value problem in ``T``) and Newton polishing.  It starts a
closed loop (``simulate(..., start="continuation")``) and serves as the reference a real-time
solution is checked against.  Works with any solver of the :class:`gncrepro.rhc.cgmres.Problem`
protocol's family (the numpy reference or the compiled kernel).
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

__all__ = ["open_loop_optimum"]


#: Optima already found in this process, by their exact inputs (:func:`_optimum_key`): runs
#: that start at the same point (a sweep of GMRES iteration counts, rounding probes) solve the
#: start once.  The values are those a new solve gives (the solve is deterministic).
_OPTIMA: OrderedDict = OrderedDict()
_OPTIMA_KEPT = 32


def _optimum_key(solver, x0, T, w_guess, steps) -> tuple:
    """Everything :func:`open_loop_optimum` depends on: the solver kind, the problem (its
    expressions and parameter values), ``N``, the finite-difference step, the state, the
    horizon, the guess and the steps (the continuation's Krylov dimension is ``min(60, N nw)``
    whatever ``kmax``)."""
    from gncrepro.rhc.codegen import problem_key

    ocp = solver.problem
    return (type(solver).__name__, problem_key(ocp.spec), np.asarray(ocp.p, float).tobytes(),
            solver.N, float(solver.h), x0.tobytes(), float(T),
            np.asarray(w_guess, float).tobytes(), int(steps))  # fmt: skip


def open_loop_optimum(solver, x0, T: float, w_guess, steps: int = 400) -> dict:
    """Optimal input sequence of the discretised horizon of length ``T`` at ``x0``, by the
    stabilized continuation in the horizon length from ``T = 0`` (an initial-value problem) and
    Newton polishing (``solver.newton``: at most 40 iterations, to ``||F|| < 1e-10``).  Sets
    ``solver.U`` to it (``solver.Udot`` to zero).  A start already solved in this process with
    the same inputs is reused (:data:`_OPTIMA`).

    Returns
    -------
    dict
        ``U`` (N nu,), ``norm_F`` (after Newton), ``continuation_norm_F`` (before it) and the
        predicted states ``x`` (N + 1, nx).

    Raises
    ------
    RuntimeError
        If the continuation breaks down (a singular Krylov system) or Newton does not bring
        ``||F||`` below 1e-8.

    See Also
    --------
    gncrepro.rhc.simulate.start_solver : Starts a closed loop from it.
    gncrepro.rhc.cgmres.CGMRES : Its ``continuation_in_horizon`` and ``newton``.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Kokubun, Anazawa & Fujii (the seed's third note),
    Introduction (the continuation turns the two-point boundary-value problem into an initial-value
    problem, its Refs. 5-6).
    """
    x0 = np.asarray(x0, float)
    key = _optimum_key(solver, x0, T, w_guess, steps)
    if key not in _OPTIMA:
        _OPTIMA[key] = _solve_optimum(solver, x0, T, w_guess, steps)
        while len(_OPTIMA) > _OPTIMA_KEPT:
            _OPTIMA.popitem(last=False)
    out = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in _OPTIMA[key].items()}
    solver.U = out["U"].copy()
    solver.Udot = np.zeros_like(out["U"])
    return out


def _solve_optimum(solver, x0, T, w_guess, steps) -> dict:
    try:
        with np.errstate(all="ignore"):
            nf_cont = solver.continuation_in_horizon(x0, T, w_guess, steps=steps)
            U, nf = solver.newton(x0, T, solver.U, iters=40, tol=1e-10)
    except np.linalg.LinAlgError as exc:
        raise RuntimeError(f"the continuation in the horizon broke down ({exc})") from exc
    if not nf < 1e-8:
        raise RuntimeError(
            f"Newton after the continuation in the horizon left ||F|| = {nf:.2e} "
            f"(continuation alone: {nf_cont:.2e})"
        )
    return {"U": U, "norm_F": nf, "continuation_norm_F": nf_cont,
            "x": solver.predicted(U, x0, T)}  # fmt: skip
