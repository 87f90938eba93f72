"""Baselines for the tether: classical tension laws and the open-loop optimum.

* :func:`lqr_tension_law`: LQR about stationkeeping at the commanded length (in the spirit of
  Bainum & Kumar), ``That = 3 Lc - K (x - x_c)``, clipped at 0.
* :func:`length_rate_law`: a Kissel/Rupp-type length and length-rate feedback,
  ``That = 3 Lc + k_p (Lambda - Lc) + k_d Lambda'``, clipped at 0.
* :func:`open_loop_optimum`: the optimum of the *same discretised* horizon problem that C/GMRES
  solves (continued in the horizon length from ``T = 0``, then Newton);
* :func:`open_loop_optimum_bvp`: the continuous two-point boundary-value problem of the same
  cost, solved independently by ``scipy.integrate.solve_bvp`` (unbounded tension, or the bound
  as the problem treats it).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_bvp

from gncrepro.lq.riccati import lqr
from gncrepro.models.tether import dynamics, equilibrium_tension, jacobians, linearisation

__all__ = ["lqr_tension_law", "length_rate_law", "open_loop_optimum", "open_loop_optimum_bvp"]


def lqr_tension_law(length: float, q=(1.0, 1.0, 1.0, 1.0), r: float = 1.0):
    """LQR gain about stationkeeping at ``length``; returns ``law(x) -> That``."""
    A, b = linearisation(length)
    K, _, _ = lqr(A, b[:, None], np.diag(q), r)
    xc = np.array([length, 0.0, 0.0, 0.0])
    T0 = equilibrium_tension(length)

    def law(x):
        return max(T0 - float(K[0] @ (np.asarray(x) - xc)), 0.0)

    law.K = K
    return law


def length_rate_law(length: float, kp: float = 6.0, kd: float = 4.0):
    """``That = 3 Lc + kp (Lambda - Lc) + kd Lambda'``, clipped at 0; returns ``law(x)``.

    With ``kp > 3`` the length loop is stable at constant libration; the libration itself is
    only damped through the Coriolis coupling (slowly), as is known of such laws.
    """
    T0 = equilibrium_tension(length)

    def law(x):
        return max(T0 + kp * (x[0] - length) + kd * x[2], 0.0)

    return law


def open_loop_optimum(solver, x0, T: float, U_guess, steps: int = 400) -> dict:
    """Optimal input sequence of the discretised horizon of length ``T`` at ``x0``, by the
    stabilized continuation in the horizon length from ``T = 0`` (an initial-value problem) and
    Newton polishing.  Sets ``solver.U`` to it (``solver.Udot`` to zero).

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
    """
    x0 = np.asarray(x0, float)
    try:
        with np.errstate(all="ignore"):
            nf_cont = solver.continuation_in_horizon(x0, T, U_guess, steps=steps)
            U, nf = solver.newton(x0, T, solver.U, iters=40, tol=1e-10)
    except np.linalg.LinAlgError as exc:
        raise RuntimeError(f"the continuation in the horizon broke down ({exc})") from exc
    if not nf < 1e-8:
        raise RuntimeError(
            f"Newton after the continuation in the horizon left ||F|| = {nf:.2e} "
            f"(continuation alone: {nf_cont:.2e})"
        )
    solver.U = U
    solver.Udot = np.zeros_like(U)
    return {"U": U, "norm_F": nf, "continuation_norm_F": nf_cont, "x": solver.predicted(U, x0, T)}


def open_loop_optimum_bvp(
    ocp, x0, t_final: float, n_nodes: int = 400, tol: float = 1e-8, bound: bool = False
):
    """The continuous Euler-Lagrange two-point BVP of the same cost, by ``solve_bvp``.

    Boundary conditions ``x(0) = x0``, ``lam(t_f) = S_f (x(t_f) - x_f)``.  Tension:
    ``bound=False``, unconstrained, ``That = T_ref + lam_3 / R``; ``bound=True``, the same
    bounded problem C/GMRES solves (the dummy input eliminated,
    :meth:`TetherOCP.optimal_tension`), whose cost then includes ``-r_v v``.

    Returns
    -------
    dict
        ``t``, ``x`` (4, n), ``That`` (n,), ``cost`` (with the dummy term when ``bound``),
        ``physical_cost`` (without it), ``x_final``, ``success``, ``message``.
    """
    x0 = np.asarray(x0, dtype=float)

    def tension(lam3):
        return ocp.optimal_tension(lam3) if bound else ocp.T_ref + lam3 / ocp.R

    def rhs(t, y):
        x, lam = y[:4], y[4:]
        T = tension(lam[2])
        dx = dynamics(x.T, T).T
        dlam = np.empty_like(lam)
        for k in range(y.shape[1]):
            fx, _ = jacobians(x[:, k], T[k])
            dlam[:, k] = -(ocp.Q * (x[:, k] - ocp.x_target) + fx.T @ lam[:, k])
        return np.vstack([dx, dlam])

    def bc(ya, yb):
        return np.concatenate([ya[:4] - x0, yb[4:] - ocp.S_f * (yb[:4] - ocp.x_target)])

    t = np.linspace(0.0, t_final, n_nodes)
    y = np.zeros((8, t.size))
    s = t / t_final
    y[0] = x0[0] + (ocp.x_target[0] - x0[0]) * (3 * s**2 - 2 * s**3)
    sol = solve_bvp(rhs, bc, t, y, tol=tol, max_nodes=200000)
    tt = np.linspace(0.0, t_final, 2001)
    yy = sol.sol(tt)
    T = tension(yy[6])
    run = np.trapezoid(ocp.stage_cost(yy[:4].T, T), tt) + ocp.terminal_cost(yy[:4, -1])
    dummy = np.trapezoid(ocp.dummy_cost(T), tt) if bound else 0.0
    return {
        "t": tt,
        "x": yy[:4],
        "That": T,
        "cost": float(run + dummy),
        "physical_cost": float(run),
        "x_final": yy[:4, -1],
        "success": bool(sol.success),
        "message": sol.message,
    }
