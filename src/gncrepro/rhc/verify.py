"""Checks of the real-time solution against independent computations, for any OCP.

At sampled instants of a run (:attr:`ClosedLoopRun.snapshots`) the C/GMRES iterate ``U`` is
compared with a converged dense-Newton solve of the same discretised horizon
(:meth:`CGMRES.newton_dense`, no GMRES), and the optimum is checked to be a minimum:

* the condensed cost (the horizon cost as a function of the inputs alone, written without
  costates: :meth:`OCP.condensed_cost`) has a positive definite Hessian in the inputs off their
  bounds;
* its gradient from the costate recursion (``dtau H_u``) equals central differences of it;
* where a bound is active (``bound="fb"``), L-BFGS-B on the condensed cost with the bounds as
  box constraints, started from the optimum, finds nothing lower.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "check_steps",
    "discrete_lq_inputs",
    "newton_checks",
    "on_manifold",
    "summarise_checks",
]


def check_steps(n: int, uniform: int = 10) -> list[int]:
    """Updates at which to sample an ``n``-step run: densely through the start-up (steps 1, 2,
    4, ..., 64), where ``||F||`` is largest, then ``uniform`` evenly.

    See Also
    --------
    newton_checks : Checks the sampled updates.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the residual is largest while the horizon grows).
    """
    early = [2**j for j in range(7) if 2**j < n]
    even = np.linspace(0, n, uniform + 2).astype(int)[1:-1].tolist()
    return sorted(set(early) | set(even))


def on_manifold(ocp, useq) -> np.ndarray:
    """``U`` (N nw,) for the inputs ``useq`` (N, nu) with the auxiliary unknowns where their
    equations vanish (``"fb"``: zero multipliers, exact for interior inputs up to ``fb_eps``;
    ``"dummy"``: ``v = sqrt(-(u - low)(u - high))``, ``mu = r_v / (2 v)``), so that
    ``dtau H_u`` is the condensed cost's gradient.

    See Also
    --------
    newton_checks : Uses it for the condensed cost's gradient.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the dummy input); Fischer, "A special Newton-type
    optimization method", Optimization 24(3-4), 269-284 (1992).
    """
    useq = np.asarray(useq, dtype=float).reshape(-1, ocp.nu)
    W = np.zeros((useq.shape[0], ocp.nw))
    W[:, : ocp.nu] = useq
    if ocp.bound == "dummy":
        rvs = iter(ocp.dummy_weights())
        k = ocp.nu
        for j, b in enumerate(ocp.u_bounds):
            if b is None:
                continue
            rv = next(rvs)
            v = np.sqrt(np.clip((useq[:, j] - b[0]) * (b[1] - useq[:, j]), 0.0, None))
            W[:, k], W[:, k + 1] = v, rv / (2 * v)
            k += 2
    return W.ravel()


def _interior(ocp, useq, frac):
    """Inputs moved at least ``frac`` of their bound interval inside it."""
    out = np.array(useq, dtype=float)
    for j, b in enumerate(ocp.u_bounds):
        if b is None or b[0] is None or b[1] is None:
            continue
        span = b[1] - b[0]
        out[:, j] = np.clip(out[:, j], b[0] + frac * span, b[1] - frac * span)
    return out


def _scale(ocp):
    """Per input: its bound interval (or 1 when unbounded): the size of the probes."""
    return np.array(
        [1.0 if b is None or None in b else b[1] - b[0] for b in ocp.u_bounds], dtype=float
    )


def newton_checks(solver, snapshots, dt: float) -> list[dict]:
    """The real-time ``U`` at sampled instants against a converged dense-Newton solve.

    Parameters
    ----------
    solver : CGMRES
        A solver of the run's problem and settings (its ``U`` is not changed).
    snapshots : sequence of (k, x_k, U)
        From :attr:`ClosedLoopRun.snapshots`.
    dt : float
        The run's update interval (``t = k dt``).

    Returns
    -------
    list of dict
        One row per instant with a positive horizon: ``t``, ``horizon``, ``norm_F``
        (C/GMRES), ``norm_F_newton``, ``newton_iterations``, ``converged``, ``rel_dU``
        (``||U - U*|| / ||U*||``), ``dU0`` (largest applied-input difference from the
        optimum's), ``bound_ratio`` (``||U - U*||`` over its first-order bound
        ``||J^-1|| ||F(U)||``), ``min_aux`` (smallest auxiliary unknown: >= 0 on the minimising
        branch; ``None`` without bounds), ``min_u``, ``adjoint_rel_error``,
        ``hessian_min_ratio`` (smallest over largest eigenvalue of the condensed Hessian in
        the inputs off their bounds, > 0: a strict local minimum; ``None`` when not formed),
        ``active_steps`` and, where a bound is active (``"fb"``), ``bounded_cost_excess``
        (L-BFGS-B's relative improvement: > 0 would mean a lower cost) and
        ``bounded_input_diff``.

    See Also
    --------
    summarise_checks : Its worst cases.
    gncrepro.rhc.cgmres.CGMRES : Its ``newton_dense``, the independent solve.
    scipy.optimize.minimize : L-BFGS-B, the check of an active bound.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Nocedal & Wright, *Numerical Optimization*, 2nd ed.,
    Springer (2006), Chapter 12 (second-order conditions); Byrd, Lu, Nocedal & Zhu, "A limited
    memory algorithm for bound constrained optimization", SIAM J. Sci. Comput. 16(5), 1190-1208
    (1995).
    """
    ocp = solver.problem
    nu, N = ocp.nu, solver.N
    rows = []
    for k, x, U in snapshots:
        t = k * dt
        T = solver.horizon(t)
        if T <= 0:
            continue
        nf = float(np.linalg.norm(solver.residual_T(U, x, T, t)))
        r = solver.newton_dense(x, T, U, t=t)
        Us = r["U"].reshape(N, ocp.nw)
        dU = float(np.linalg.norm(U - r["U"]))
        row = {
            "t": k * dt,
            "horizon": T,
            "norm_F": nf,
            "norm_F_newton": r["norm_F"],
            "newton_iterations": r["iterations"],
            "converged": r["converged"],
            "rel_dU": dU / float(np.linalg.norm(r["U"])),
            "dU0": float(np.max(np.abs(U[:nu] - r["U"][:nu]))),
            "bound_ratio": dU / (r["inv_jacobian_norm"] * nf) if nf > 0 else 0.0,
            "min_aux": float(Us[:, nu:].min()) if ocp.nw > nu else None,
            "min_u": float(Us[:, :nu].min()),
        }
        row.update(_minimum_checks(solver, x, T, U, Us[:, :nu], t))
        rows.append(row)
    return rows


def _minimum_checks(solver, x, T: float, U, ustar, t: float = 0.0) -> dict:
    ocp = solver.problem
    N, nu = solver.N, ocp.nu
    dtau = T / N
    rows_u = np.add.outer(np.arange(N) * ocp.nw, np.arange(nu)).ravel()

    def grad(useq):  # dtau H_u from the costate recursion, (N nu,)
        return dtau * solver.residual_T(on_manifold(ocp, useq), x, T, t)[rows_u]

    # adjoint gradient vs finite differences of the condensed cost, at interior inputs
    rng = np.random.default_rng(0)
    scale = _scale(ocp)
    us = _interior(ocp, U.reshape(N, ocp.nw)[:, :nu], 0.05)
    us = us + 0.01 * scale * rng.uniform(-1, 1, (N, nu))
    g_adj = grad(us)
    h = 1e-6
    flat = us.ravel()
    g_fd = np.array(
        [
            (ocp.condensed_cost(flat + h * e, x, T, t) - ocp.condensed_cost(flat - h * e, x, T, t))
            / (2 * h)
            for e in np.eye(flat.size)
        ]
    )
    out = {
        "adjoint_rel_error": float(np.linalg.norm(g_adj - g_fd) / np.linalg.norm(g_fd)),
        "hessian_min_ratio": None,
    }
    # inputs off their bounds
    margin = 1e-6 * scale
    free_mask = np.ones((N, nu), dtype=bool)
    for j, b in enumerate(ocp.u_bounds):
        if b is None:
            continue
        if b[0] is not None:
            free_mask[:, j] &= ustar[:, j] > b[0] + margin[j]
        if b[1] is not None:
            free_mask[:, j] &= ustar[:, j] < b[1] - margin[j]
    free = np.nonzero(free_mask.ravel())[0]
    smooth = ocp.bound == "fb" or free.size == N * nu
    if smooth and free.size:
        H = np.empty((free.size, free.size))
        base = ustar.ravel()
        for c, j in enumerate(free):
            e = np.zeros(N * nu)
            e[j] = 1e-6
            H[:, c] = ((grad(base + e) - grad(base - e)) / 2e-6)[free]
        ev = np.linalg.eigvalsh(0.5 * (H + H.T))
        out["hessian_min_ratio"] = float(ev[0] / np.abs(ev).max())
    out["active_steps"] = int(N * nu - free.size)
    if ocp.bound == "fb" and free.size < N * nu:
        out.update(_bounded_minimum_check(ocp, x, T, ustar, t))
    return out


def _bounded_minimum_check(ocp, x, T: float, ustar, t: float = 0.0) -> dict:
    """The bounded optimum against L-BFGS-B on :meth:`OCP.condensed_cost` with the bounds as
    box constraints (finite-difference gradients; at most 500 iterations), started from it."""
    from scipy.optimize import minimize

    N = ustar.shape[0]
    box = [b if b is not None else (None, None) for b in ocp.u_bounds] * N
    start = ustar.ravel()
    lo = np.array([-np.inf if b[0] is None else b[0] for b in box])
    hi = np.array([np.inf if b[1] is None else b[1] for b in box])
    J0 = ocp.condensed_cost(start, x, T, t)
    res = minimize(
        lambda us: ocp.condensed_cost(us, x, T, t),
        np.clip(start, lo, hi),
        method="L-BFGS-B",
        bounds=box,
        options={"ftol": 1e-15, "gtol": 1e-10, "maxiter": 500},
    )
    return {
        "bounded_cost_excess": float((J0 - res.fun) / abs(res.fun)),
        "bounded_input_diff": float(np.max(np.abs(res.x - start))),
    }


def summarise_checks(rows: list[dict]) -> dict:
    """Worst cases of :func:`newton_checks` rows (a missing Hessian counts as -1: not shown to
    be a minimum).

    See Also
    --------
    newton_checks : The rows it summarises.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004).
    """
    hess = [r.get("hessian_min_ratio") for r in rows]
    excess = [r["bounded_cost_excess"] for r in rows if r.get("bounded_cost_excess") is not None]
    aux = [r["min_aux"] for r in rows if r["min_aux"] is not None]
    return {
        "samples": len(rows),
        "first_sample_t": rows[0]["t"] if rows else None,
        "all_converged": all(r["converged"] for r in rows),
        "max_norm_F": max(r["norm_F"] for r in rows),
        "max_norm_F_newton": max(r["norm_F_newton"] for r in rows),
        "max_bound_ratio": max(r["bound_ratio"] for r in rows),
        "max_rel_dU": max(r["rel_dU"] for r in rows),
        "max_abs_dU0": max(r["dU0"] for r in rows),
        "min_aux": min(aux) if aux else None,
        "min_hessian_ratio": min((-1.0 if h is None else h) for h in hess),
        "active_bound_samples": len(excess),
        "max_bounded_cost_excess": max(excess, default=0.0),
        "max_bounded_input_diff": max(
            [r["bounded_input_diff"] for r in rows if "bounded_input_diff" in r], default=0.0
        ),
        "max_adjoint_rel_error": max(r["adjoint_rel_error"] for r in rows),
    }


def discrete_lq_inputs(A, B, Q, R, S, x0, T: float, N: int) -> tuple[np.ndarray, np.ndarray]:
    """Optimal inputs of the Euler-discretised linear-quadratic horizon by the discrete Riccati
    recursion (an algorithm independent of C/GMRES, for its checks).

    The problem C/GMRES discretises: ``x_{i+1} = (I + dtau A) x_i + dtau B u_i``, cost
    ``sum_i dtau (x_i^T Q x_i + u_i^T R u_i) / 2 + x_N^T S x_N / 2``, ``dtau = T / N``.
    ``P_N = S``, ``K_i = (dtau R + Bd^T P_{i+1} Bd)^-1 Bd^T P_{i+1} Ad``,
    ``P_i = dtau Q + Ad^T P_{i+1} (Ad - Bd K_i)``, ``u_i = -K_i x_i``.

    Returns
    -------
    u : ndarray, shape (N, nu)
        The optimal inputs from ``x0``.
    K0 : ndarray, shape (nu, nx)
        The first step's gain (``u_0 = -K0 x0``).

    See Also
    --------
    newton_checks : The nonlinear check it complements.
    gncrepro.lq.riccati.lqr : The continuous-time, infinite-horizon limit.

    References
    ----------
    Lewis, Vrabie & Syrmos, *Optimal Control*, 3rd ed., Wiley (2012), Chapter 2 (the discrete
    Riccati recursion); Bryson & Ho, *Applied Optimal Control*, Hemisphere (1975).
    """
    A, B = np.atleast_2d(A).astype(float), np.atleast_2d(B).astype(float)
    Q, R, S = np.atleast_2d(Q), np.atleast_2d(R), np.atleast_2d(S)
    dtau = T / N
    Ad = np.eye(A.shape[0]) + dtau * A
    Bd = dtau * B
    P = S.astype(float)
    gains = []
    for _ in range(N):
        K = np.linalg.solve(dtau * R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
        P = dtau * Q + Ad.T @ P @ (Ad - Bd @ K)
        P = 0.5 * (P + P.T)
        gains.append(K)
    gains = gains[::-1]
    x = np.asarray(x0, dtype=float)
    u = np.empty((N, B.shape[1]))
    for i, K in enumerate(gains):
        u[i] = -K @ x
        x = Ad @ x + Bd @ u[i]
    return u, gains[0]
