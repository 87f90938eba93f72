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

The bound ``0 <= That <= T_max`` (a tether cannot push) enters through a dummy input ``v``:
``That (That - T_max) + v^2 = 0`` with multiplier ``mu`` and the small linear cost ``-r_v v``.
Unknowns per step: ``[That, v, mu]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gncrepro.models.tether import dynamics, equilibrium_tension, jacobians

__all__ = ["TetherOCP"]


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
        Dummy-input cost (> 0, small).
    """

    x_target: np.ndarray
    S_f: np.ndarray
    Q: np.ndarray
    R: float = 1.0
    formulation: str = "deviation"
    T_max: float = 10.0
    r_v: float = 0.01
    nx: int = 4
    nu: int = 3

    def __post_init__(self):
        self.x_target = np.asarray(self.x_target, dtype=float)
        self.S_f = np.asarray(self.S_f, dtype=float)
        self.Q = np.asarray(self.Q, dtype=float)
        if self.x_target[0] <= 0:
            raise ValueError("x_target[0] (the target length) must be > 0")
        if self.R <= 0 or self.T_max <= 0 or self.r_v <= 0:
            raise ValueError("R, T_max and r_v must be > 0")
        if self.formulation not in ("eq3", "deviation"):
            raise ValueError(f"formulation must be 'eq3' or 'deviation', got {self.formulation!r}")
        self.T_ref = (
            0.0 if self.formulation == "eq3" else equilibrium_tension(float(self.x_target[0]))
        )

    def f(self, x, u):
        return dynamics(x, u[0])

    def hx(self, x, u, lam):
        fx, _ = jacobians(x, u[0])
        return self.Q * (x - self.x_target) + fx.T @ lam

    def hu(self, x, u, lam):
        T, v, mu = u
        # df/dT = [0, 0, -1, 0]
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
        barrier-like term added to the stage cost."""
        T = np.asarray(T, dtype=float)
        return -self.r_v * np.sqrt(np.clip(T * (self.T_max - T), 0.0, None))

    def optimal_tension(self, lam3):
        """Tension minimising the Hamiltonian for the costate component ``lam3`` (vectorised).

        With the dummy input eliminated, ``H_u = 0`` reads
        ``R (T - T_ref) - lam3 + r_v (2 T - T_max) / (2 sqrt(T (T_max - T))) = 0``, strictly
        increasing in ``T`` on ``(0, T_max)``: one root, found by bisection (60 halvings, to
        ``T_max 2^-60``).
        """
        lam3 = np.asarray(lam3, dtype=float)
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
        """``[That, v, mu]`` consistent with the constraint at tension ``T0`` (0 < T0 < T_max)."""
        T0 = float(np.clip(T0, 1e-3, self.T_max - 1e-3))
        v = np.sqrt(max(T0 * (self.T_max - T0), 1e-12))
        return np.array([T0, v, self.r_v / (2 * v)])
