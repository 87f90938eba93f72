"""The tether optimal-control problem (seed Eq. 3) in the form C/GMRES needs.

Cost over a horizon (``x_f`` the target state, ``S_f`` the terminal weight, seed Eq. 3's
``c_x``)::

    J = 1/2 (x_N - x_f)^T S_f (x_N - x_f) + int 1/2 R (That - T_ref)^2 + 1/2 (x - x_f)^T Q (x - x_f)
        - r_v v  dtau,

with two formulations of the tension term:

* ``"eq3"``: ``T_ref = 0``, the cost as printed (penalises all tension, including the
  ``3 Lambda`` that holds the tether at rest: under a receding horizon the tether then settles
  short of the target, where less tension is needed);
* ``"deviation"``: ``T_ref = 3 Lambda_f``, the tension's deviation from its stationkeeping
  value at the target (the fix).

The bound ``0 <= That <= T_max`` (a tether cannot push) enters in one of two ways (``bound``):

* ``"fb"`` (default): multipliers ``mu_lo, mu_hi >= 0`` of ``-That <= 0`` and
  ``That - T_max <= 0`` with the complementarity conditions written as (smoothed)
  Fischer-Burmeister equations, ``mu + g - sqrt(mu^2 + g^2 + eps^2) = 0`` with ``g`` the slack
  (``That`` or ``T_max - That``): exact (no barrier term), and regular where a bound is active.
  Unknowns per step ``[That, mu_lo, mu_hi]``; ``H_That = R (That - T_ref) - lam_3 - mu_lo +
  mu_hi``.
* ``"dummy"``: Ohtsuka's dummy input ``v``: ``That (That - T_max) + v^2 = 0`` with multiplier
  ``mu`` and the small linear cost ``-r_v v``.  Unknowns ``[That, v, mu]``; the Hamiltonian is
  ``H = L - r_v v + lam^T f(x, That) + mu (That (That - T_max) + v^2)``.  Its stationarity
  conditions have two branches, ``(v, mu)`` and ``(-v, -mu)``; only ``v > 0, mu > 0`` is a
  minimum in ``v`` (the other pulls the tension towards the bounds).  The iterate can cross onto
  it when the tension passes through a bound (``v = 0``, where the equations are singular), so
  with ``project_dummy`` the solver maps ``(v, mu) -> (|v|, |mu|)`` after every update.  The
  dummy cost ``-r_v v`` biases the optimum (by about ``r_v / R`` in tension).

``hx``/``hu`` are the Hamiltonian's gradients (``H = L + lam^T f + multiplier terms``), the
costate convention of :mod:`gncrepro.rhc.cgmres`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gncrepro.models.tether import dynamics, equilibrium_tension, jacobians

__all__ = ["TetherOCP", "BOUNDS"]

#: Ways the tension bound enters the problem (see the module docstring).
BOUNDS = ("fb", "dummy")


@dataclass
class TetherOCP:
    """Parameters of the tether problem (see module docstring).

    Attributes
    ----------
    x_target : ndarray, shape (4,)
    S_f : ndarray, shape (4,)
        Terminal weight (diagonal).
    Q : ndarray, shape (4,)
        Stage state weight (diagonal; zeros in Eq. 3 as printed).
    R : float
        Tension weight (> 0).
    formulation : {"eq3", "deviation"}
    T_max : float
        Upper tension bound (> 0); the lower bound is 0.
    r_v : float
        Dummy-input cost (> 0, small; ``bound="dummy"`` only).
    bound : {"fb", "dummy"}
        How the tension bound enters (module docstring).
    fb_eps : float
        Smoothing of the Fischer-Burmeister function (>= 0).
    project_dummy : bool
        Map every step's ``(v, mu)`` to ``(|v|, |mu|)`` after each real-time update (see the
        module docstring).

    The parameters are read when a solver is built (the compiled one copies them): build a new
    solver after changing them.
    """

    x_target: np.ndarray
    S_f: np.ndarray
    Q: np.ndarray
    R: float = 1.0
    formulation: str = "deviation"
    T_max: float = 10.0
    r_v: float = 0.01
    bound: str = "fb"
    fb_eps: float = 1e-8
    project_dummy: bool = True
    nx: int = field(default=4, init=False)
    nu: int = field(default=3, init=False)

    def __post_init__(self):
        self.x_target = np.asarray(self.x_target, dtype=float)
        self.S_f = np.asarray(self.S_f, dtype=float)
        self.Q = np.asarray(self.Q, dtype=float)
        for name in ("x_target", "S_f", "Q"):
            if getattr(self, name).shape != (4,):
                raise ValueError(f"{name} must have shape (4,), got {getattr(self, name).shape}")
        if np.any(self.S_f < 0) or np.any(self.Q < 0):
            raise ValueError("S_f and Q must be >= 0")
        if self.x_target[0] <= 0:
            raise ValueError("x_target[0] (the target length) must be > 0")
        if self.R <= 0 or self.T_max <= 0 or self.r_v <= 0:
            raise ValueError("R, T_max and r_v must be > 0")
        if self.bound not in BOUNDS:
            raise ValueError(f"bound must be one of {BOUNDS}, got {self.bound!r}")
        if self.fb_eps < 0:
            raise ValueError("fb_eps must be >= 0")
        if self.formulation not in ("eq3", "deviation"):
            raise ValueError(f"formulation must be 'eq3' or 'deviation', got {self.formulation!r}")
        self.T_ref = (
            0.0 if self.formulation == "eq3" else equilibrium_tension(float(self.x_target[0]))
        )

    def project(self, U):
        """``U`` (N nu,) with every step's ``(v, mu)`` mapped to ``(|v|, |mu|)`` (if
        ``project_dummy``; else unchanged)."""
        if self.bound != "dummy" or not self.project_dummy:
            return U
        U = np.array(U, dtype=float)
        U[1::3] = np.abs(U[1::3])
        U[2::3] = np.abs(U[2::3])
        return U

    def f(self, x, u):
        return dynamics(x, u[0])

    def hx(self, x, u, lam):
        fx, _ = jacobians(x, u[0])
        return self.Q * (x - self.x_target) + fx.T @ lam

    def hu(self, x, u, lam):
        # df/dT = [0, 0, -1, 0]
        if self.bound == "fb":
            T, ml, mh = u
            e2 = self.fb_eps**2
            g = self.T_max - T
            return np.array(
                [
                    self.R * (T - self.T_ref) - lam[2] - ml + mh,
                    ml + T - np.sqrt(ml * ml + T * T + e2),
                    mh + g - np.sqrt(mh * mh + g * g + e2),
                ]
            )
        T, v, mu = u
        return np.array(
            [
                self.R * (T - self.T_ref) - lam[2] + mu * (2 * T - self.T_max),
                -self.r_v + 2 * mu * v,
                T * (T - self.T_max) + v * v,
            ]
        )

    def phix(self, x):
        return self.S_f * (x - self.x_target)

    def stage_cost(self, x, T):
        """Running cost of the physical trajectory (without the dummy term)."""
        e = x - self.x_target
        return 0.5 * self.R * (T - self.T_ref) ** 2 + 0.5 * np.sum(self.Q * e * e, axis=-1)

    def dummy_cost(self, T):
        """The dummy input's cost ``-r_v v`` with ``v = sqrt(That (T_max - That))`` (0 outside
        the bounds), vectorised: with ``v`` and ``mu`` eliminated the bound acts as this
        barrier-like term added to the stage cost.  Zero with ``bound="fb"``."""
        T = np.asarray(T, dtype=float)
        if self.bound != "dummy":
            return np.zeros_like(T)
        return -self.r_v * np.sqrt(np.clip(T * (self.T_max - T), 0.0, None))

    def optimal_tension(self, lam3):
        """Tension minimising the Hamiltonian for the costate component ``lam3`` (vectorised).

        ``bound="fb"``: ``clip(T_ref + lam3 / R, 0, T_max)``.  ``bound="dummy"``: with the
        dummy input eliminated, ``H_u = 0`` reads
        ``R (T - T_ref) - lam3 + r_v (2 T - T_max) / (2 sqrt(T (T_max - T))) = 0``, strictly
        increasing in ``T`` on ``(0, T_max)``: one root, found by bisection (60 halvings, to
        ``T_max 2^-60``).
        """
        lam3 = np.asarray(lam3, dtype=float)
        if self.bound == "fb":  # exact bounds: the unconstrained minimiser, clipped
            return np.clip(self.T_ref + lam3 / self.R, 0.0, self.T_max)
        lo = np.zeros_like(lam3)
        hi = np.full_like(lam3, self.T_max)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            g = (
                self.R * (mid - self.T_ref)
                - lam3
                + self.r_v * (2 * mid - self.T_max) / (2 * np.sqrt(mid * (self.T_max - mid)))
            )
            up = g > 0
            hi = np.where(up, mid, hi)
            lo = np.where(up, lo, mid)
        return 0.5 * (lo + hi)

    def terminal_cost(self, x):
        e = x - self.x_target
        return 0.5 * float(np.sum(self.S_f * e * e))

    def initial_guess(self, T0: float) -> np.ndarray:
        """One step's unknowns consistent with the bound at tension ``T0`` (0 < T0 < T_max):
        ``[T0, 0, 0]`` (``"fb"``: both bounds inactive) or ``[T0, v, mu]`` (``"dummy"``)."""
        T0 = float(np.clip(T0, 1e-3, self.T_max - 1e-3))
        if self.bound == "fb":
            return np.array([T0, 0.0, 0.0])
        v = np.sqrt(max(T0 * (self.T_max - T0), 1e-12))
        return np.array([T0, v, self.r_v / (2 * v)])
