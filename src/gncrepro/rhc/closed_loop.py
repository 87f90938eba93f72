"""What a closed loop of :func:`gncrepro.rhc.simulate.simulate` runs on and returns: the
plant's input treatment (:class:`InputPlant`: gain and saturation, kept inside the compiled
loop; :func:`received_limits`: with the problem's input bounds applied to what the plant
receives), the plant's integrators (RK4, forward Euler), the record of a run
(:class:`ClosedLoopRun`) and its cost (:func:`closed_loop_cost`)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "METHODS",
    "InputPlant",
    "ClosedLoopRun",
    "bound_violation",
    "closed_loop_cost",
    "received_limits",
    "receiver",
]

#: How an :class:`InputPlant` integrates the problem's ``f`` over each ``dt``: classical RK4,
#: or one forward-Euler step (as the C++ peer's examples integrate their plants).
METHODS = ("rk4", "euler")


@dataclass(frozen=True)
class InputPlant:
    """The problem's own dynamics over each ``dt`` (``method``: :data:`METHODS`, RK4 by
    default), with the input ``clip(gain u, low, high)`` held (``low``/``high``: a number for
    every input, a list per input, or ``None`` for no limit); run inside the compiled loop.

    See Also
    --------
    gncrepro.rhc.simulate.simulate : Runs a closed loop on it.
    received_limits : What it lets through.

    References
    ----------
    Butcher, *Numerical Methods for Ordinary Differential Equations*, 3rd ed., Wiley (2016) (RK4,
    forward Euler); Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed.,
    Addison-Wesley (1998) (the zero-order hold); The C++ C/GMRES of Ohtsuka's lab,
    ohtsukalab/autogenu-jupyter (commit dc157e7, MIT licence) (forward-Euler plants).
    """

    gain: float = 1.0
    low: float | list | None = None
    high: float | list | None = None
    method: str = "rk4"

    def __post_init__(self):
        if self.method not in METHODS:
            raise ValueError(f"InputPlant: method must be one of {METHODS}, got {self.method!r}")
        g = self.gain
        if isinstance(g, bool) or not isinstance(g, (int, float, np.number)) or not np.isfinite(g):
            raise ValueError(f"InputPlant: gain must be a finite number, got {g!r}")
        for name in ("low", "high"):
            v = getattr(self, name)
            if v is None:
                continue
            try:
                kind = np.asarray(v).dtype.kind
                a = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"InputPlant: {name} must be a number, a list of numbers "
                                 f"(one per input) or None, got {v!r}") from None  # fmt: skip
            wrong_inf = np.inf if name == "low" else -np.inf  # low = +inf, high = -inf
            # booleans, strings, bytes convert to floats ("1" -> 1.0): not numbers, refused
            # as the gain's are
            if kind in "bUS" or a.ndim > 1 or np.isnan(a).any() or np.any(a == wrong_inf):
                raise ValueError(f"InputPlant: {name} must be a number, a list of numbers "
                                 f"(one per input) or None, got {v!r}")  # fmt: skip
        if self.low is not None and self.high is not None:
            lo, hi = np.broadcast_arrays(np.asarray(self.low, float), np.asarray(self.high, float))
            if np.any(lo > hi):
                raise ValueError(f"InputPlant: low must be <= high for every input, got "
                                 f"low = {self.low!r}, high = {self.high!r}")  # fmt: skip

    def limits(self, nu: int) -> np.ndarray:
        """``[gain, low_0, high_0, low_1, ...]`` for the compiled loop.

        Raises
        ------
        ValueError
            If ``low`` or ``high`` is a list whose length is not ``nu``.
        """

        def per_input(name, v, default):
            if v is None:
                return [default] * nu
            a = np.asarray(v, dtype=float)
            if a.ndim == 1 and a.size != nu:
                raise ValueError(f"InputPlant: {name} has {a.size} values for {nu} input(s)")
            v = np.broadcast_to(a, (nu,))
            return [default if not np.isfinite(a) else float(a) for a in v]

        lo, hi = per_input("low", self.low, -np.inf), per_input("high", self.high, np.inf)
        return np.array([float(self.gain), *[c for pair in zip(lo, hi, strict=True) for c in pair]])

    def applied(self, u: np.ndarray) -> np.ndarray:
        """The input the plant receives for commands ``u`` (..., nu)."""
        u = np.asarray(u, dtype=float)
        lim = self.limits(u.shape[-1])
        return np.clip(lim[0] * u, lim[1::2], lim[2::2])


def received_limits(plant: InputPlant, u_bounds, clip: bool) -> np.ndarray:
    """``[gain, low_0, high_0, ...]`` of what the plant receives: ``plant``'s own limits and,
    if ``clip``, the problem's bounds ``u_bounds`` (per input ``None`` or ``(low, high)``,
    either side ``None``), so that the plant receives ``clip(gain u, low_j, high_j)`` with
    the tighter of each pair.

    Raises
    ------
    ValueError
        If a plant limit and a bound leave no input (``InputPlant(low=2)`` with ``u <= 1``).

    See Also
    --------
    receiver : Applies them.
    InputPlant : The plant's own limits.

    References
    ----------
    Kokubun, Anazawa & Fujii (the seed's third note), assumption 4 (the tension is the only
    control) and Introduction (inequality constraints on it, its Ref. 4); Ohtsuka, "A
    continuation/GMRES method for fast computation of nonlinear receding horizon control",
    Automatica 40(4), 563-574 (2004) (bounds met only as well as the iteration tracks the
    optimum).
    """
    nu = len(u_bounds)
    lim = plant.limits(nu)
    if not clip:
        return lim
    for j, b in enumerate(u_bounds):
        if b is None:
            continue
        lo, hi = b
        if lo is not None:
            lim[1 + 2 * j] = max(lim[1 + 2 * j], float(lo))
        if hi is not None:
            lim[2 + 2 * j] = min(lim[2 + 2 * j], float(hi))
        if lim[1 + 2 * j] > lim[2 + 2 * j]:
            raise ValueError(
                f"the plant's limits on input {j} and u_bounds[{j}] = {b} leave no input "
                f"(low {lim[1 + 2 * j]:g} > high {lim[2 + 2 * j]:g}); pass clip_to_bounds=False "
                "or widen one of them"
            )
    return lim


def receiver(lim: np.ndarray):
    """``received(u) = clip(lim[0] u, lim[1::2], lim[2::2])`` for inputs ``u`` (..., nu), as
    the compiled loop computes it; the identity (a copy) when there is nothing to apply, and
    cheap per call (a Python loop pays it every step).

    See Also
    --------
    received_limits : The limits it applies.

    References
    ----------
    Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., Addison-Wesley (1998)
    (the zero-order hold).
    """
    gain, lo, hi = float(lim[0]), np.array(lim[1::2]), np.array(lim[2::2])
    if gain == 1.0 and np.all(lo == -np.inf) and np.all(hi == np.inf):
        return lambda u: np.array(u, dtype=float)
    if gain == 1.0:
        return lambda u: np.asarray(u, dtype=float).clip(lo, hi)
    return lambda u: (gain * np.asarray(u, dtype=float)).clip(lo, hi)


def bound_violation(u: np.ndarray, u_bounds) -> float:
    """Largest amount by which the inputs ``u`` (steps, nu) leave their bounds (0 inside).

    See Also
    --------
    ClosedLoopRun : Its ``summary()`` reports it.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the dummy input meets a bound only as the iteration
    tracks the optimum).
    """
    worst = 0.0
    u = np.asarray(u, dtype=float)
    for j, b in enumerate(u_bounds):
        if b is None or u.size == 0:
            continue
        if b[0] is not None:
            worst = max(worst, float(np.max(b[0] - u[:, j])))
        if b[1] is not None:
            worst = max(worst, float(np.max(u[:, j] - b[1])))
    return worst


@dataclass(frozen=True)
class ClosedLoopRun:
    """A closed-loop run.

    Attributes
    ----------
    t : ndarray, shape (steps + 1,)
    x : ndarray, shape (steps + 1, nx)
        States (``x[0]`` the initial state).
    u : ndarray, shape (steps, nu)
        The solver's raw first input of each update (the command), held over
        ``[t_k, t_k + dt)``: C/GMRES satisfies its bounds only as well as it tracks the
        optimum, so it may lie outside them.
    residual_norm : ndarray, shape (steps,)
        ``||F||`` at each update, before it.
    start_residual_norm : float
        ``||F||`` of the starting unknowns at ``t = 0``.
    snapshots : tuple
        ``(k, x_k, U)`` before the updates ``k`` asked for (``snapshot_steps``).
    u_applied : ndarray, shape (steps, nu), or None
        What the plant received: ``u`` through the plant's gain and limits and (by default,
        ``clip_to_bounds``) the problem's ``u_bounds``.
    u_bounds : tuple
        The problem's bounds (per input ``None`` or ``(low, high)``), for the summary.
    seconds_per_update : float or None
        Wall time of the loop divided by its updates (the solver's update and the plant step;
        the start solve excluded).

    See Also
    --------
    gncrepro.rhc.simulate.simulate : Returns it.
    closed_loop_cost : Its cost.
    gncrepro.rhc.verify.newton_checks : Checks its snapshots.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Kokubun, Anazawa & Fujii (the seed's third note).
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    residual_norm: np.ndarray
    start_residual_norm: float
    snapshots: tuple = field(default=(), repr=False)
    u_applied: np.ndarray | None = field(default=None, repr=False)
    u_bounds: tuple = ()
    seconds_per_update: float | None = None

    def summary(self) -> dict:
        """Final state, input range per input (raw and received), the raw input's largest
        violation of ``u_bounds`` (``max_bound_violation``, 0 inside), largest and final
        ``||F||``, and the time per update."""
        ua = self.u if self.u_applied is None else self.u_applied
        return {
            "steps": int(self.u.shape[0]),
            "final_state": self.x[-1].tolist(),
            "min_u": self.u.min(axis=0).tolist(),
            "max_u": self.u.max(axis=0).tolist(),
            "min_u_applied": ua.min(axis=0).tolist(),
            "max_u_applied": ua.max(axis=0).tolist(),
            "max_bound_violation": bound_violation(self.u, self.u_bounds),
            "max_residual_norm": float(np.max(self.residual_norm)),
            "final_residual_norm": float(self.residual_norm[-1]),
            "start_residual_norm": float(self.start_residual_norm),
            "seconds_per_update": self.seconds_per_update,
        }

    def to_dict(self, every: int = 1) -> dict:
        """JSON-ready arrays, every ``every``-th sample (the summary from every sample)."""
        return {
            "t": self.t[::every],
            "x": self.x[::every],
            "u": self.u[::every],
            "u_applied": (self.u if self.u_applied is None else self.u_applied)[::every],
            "residual_norm": self.residual_norm[::every],
            "summary": self.summary(),
        }


def _euler(ocp, x, u, dt, t=0.0):
    """One forward-Euler step of ``ocp.f`` over ``dt`` from the time ``t`` (numpy)."""
    return x + dt * ocp.f(x, u, t)


def _rk4(ocp, x, u, dt, t=0.0):
    """Classical RK4 of ``ocp.f`` over ``dt`` from the time ``t`` with ``u`` held (numpy)."""
    k1 = ocp.f(x, u, t)
    k2 = ocp.f(x + 0.5 * dt * k1, u, t + 0.5 * dt)
    k3 = ocp.f(x + 0.5 * dt * k2, u, t + 0.5 * dt)
    k4 = ocp.f(x + dt * k3, u, t + dt)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def closed_loop_cost(ocp, run: ClosedLoopRun, plant: InputPlant | None = None,
                     dummy: bool = False) -> float:  # fmt: skip
    """Cost of a sampled run: ``l`` at the applied input held over each step, trapezoidal in
    the state (exact in a piecewise-constant input term, error O(dt^2) in the state term),
    plus ``phi(x_final)``; ``dummy`` adds the dummy inputs' ``-r_v v``
    (:meth:`OCP.dummy_cost`).  The applied input is ``plant.applied(run.u)`` if ``plant`` is
    given, else what the run's plant received (``run.u_applied``, or ``run.u``).

    See Also
    --------
    gncrepro.rhc.ocp.OCP : Its ``stage_cost``, ``terminal_cost`` and ``dummy_cost``.
    gncrepro.rhc.simulate.simulate : The run it prices.

    References
    ----------
    Kokubun, Anazawa & Fujii (the seed's third note), Eq. 3 (a cost of this form); Ohtsuka, "A
    continuation/GMRES method for fast computation of nonlinear receding horizon control",
    Automatica 40(4), 563-574 (2004) (the dummy input's ``-r_v v``).
    """
    if plant is not None:
        ua = plant.applied(run.u)
    else:
        ua = run.u if run.u_applied is None else run.u_applied
    dt = float(run.t[1] - run.t[0])
    left = ocp.stage_cost(run.x[:-1], ua, run.t[:-1])
    right = ocp.stage_cost(run.x[1:], ua, run.t[1:])
    J = float(np.sum(0.5 * (left + right)) * dt)
    if dummy:
        J += float(np.sum(ocp.dummy_cost(ua)) * dt)
    return J + ocp.terminal_cost(run.x[-1], float(run.t[-1]))
