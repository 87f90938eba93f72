"""Optimal-control problems from sympy expressions, in the form C/GMRES needs.

A problem over a horizon of length ``T`` (Euler-discretised by the solver into ``N`` steps)::

    minimise  phi(x(T), t + T) + int_0^T l(x, u, t + tau) dtau
    subject to  x' = f(x, u, t + tau),  low_j <= u_j <= high_j  for the bounded inputs j,

at the current time ``t`` (a problem given a time symbol, ``from_sympy(..., t=...)``, sees the
prediction's own time ``t + tau``; most problems do not use it),

with Hamiltonian ``H = l + lam^T f`` (plus the bound terms below) and the costate convention
of :mod:`gncrepro.rhc.cgmres` (``lam_N = phi_x``, ``lam_i = lam_{i+1} + dtau H_x``).  The
unknowns of one horizon step, ``w``, are the inputs ``u`` followed by two auxiliary unknowns per
bounded input, by the treatment ``bound``:

* ``"fb"`` (Fischer-Burmeister): the multipliers ``mu_lo, mu_hi >= 0`` of ``low - u <= 0`` and
  ``u - high <= 0``; ``H_u`` gains ``-mu_lo + mu_hi`` and the complementarity conditions are the
  (smoothed) equations ``mu + g - sqrt(mu^2 + g^2 + eps^2) = 0`` with the slack ``g``
  (``u - low`` or ``high - u``): exact, and regular where a bound is active.  A side given as
  ``None`` has no multiplier (its unknown is held at zero by the equation ``mu = 0``).
* ``"dummy"`` (Ohtsuka's dummy input): ``v`` and its multiplier ``mu`` with the equality
  ``(u - low)(u - high) + v^2 = 0`` and the small linear cost ``-r_v v`` (``dummy_weight``),
  ``H += mu ((u - low)(u - high) + v^2) - r_v v``.  The stationarity conditions have two
  branches, ``(v, mu)`` and ``(-v, -mu)``; only ``v, mu > 0`` minimises in ``v``, so the solver
  maps ``(v, mu) -> (|v|, |mu|)`` after every update (``project_dummy``).  The dummy cost biases
  the optimum (by about ``r_v / R`` in a quadratic input cost ``R u^2 / 2``).

The stationarity rows of a step are ``H_u`` (one per input), then per bounded input its two
auxiliary equations.  Derivatives are taken by sympy once per problem; the compiled solver
(:mod:`gncrepro.rhc.codegen`) and the numpy reference (:class:`gncrepro.rhc.cgmres.CGMRES`,
through ``sympy.lambdify``) evaluate the same expressions.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from gncrepro.rhc.constraints import checked_constraints
from gncrepro.rhc.ocp_spec import BOUNDS, ProblemSpec, canonical_spec, checked_problem

__all__ = ["OCP", "ProblemSpec", "BOUNDS"]


class OCP:
    """An optimal-control problem for C/GMRES; build it with :meth:`from_sympy`.

    Attributes
    ----------
    nx, nu, nw : int
        States, physical inputs, unknowns per horizon step (``nu`` plus two per bounded
        input).
    params : dict
        Parameter name -> value (a copy; change values with :meth:`with_params`).
    bound : {"fb", "dummy"}
    u_bounds : list
        Per input ``None`` or ``(low, high)`` as numbers (at the current parameter values).
    spec : ProblemSpec

    See Also
    --------
    gncrepro.rhc.cgmres.CGMRES : Solves it.
    gncrepro.rhc.simulate.simulate : Runs its closed loop.
    gncrepro.rhc.constraints.Constraints : Its equality and inequality constraints.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the discretised optimality conditions, the dummy
    input); Fischer, "A special Newton-type optimization method", Optimization 24(3-4), 269-284
    (1992); Bryson & Ho, *Applied Optimal Control*, Hemisphere (1975) (the Hamiltonian and the
    costates); Kokubun, Anazawa & Fujii (the seed's third note), Eq. 3 (the tether's cost, one such
    problem).
    """

    def __init__(self, spec, param_names, param_values, bound, bounds_exprs, cache_dir=None):
        self.spec = spec
        self.nx = len(spec.x)
        self.nu = spec.nu
        self.nw = len(spec.w)
        self.bound = bound
        self._param_names = tuple(param_names)
        self._bounds_exprs = bounds_exprs
        self._cache_dir = cache_dir
        self.p = np.asarray(param_values, dtype=float)
        self._num = None
        self._mod = None
        self.u_bounds = self._numeric_bounds()

    # ------------------------------------------------------------------------------------
    @classmethod
    def from_sympy(
        cls,
        x,
        u,
        f,
        l,  # noqa: E741  (the conventional name of the stage cost)
        phi,
        u_bounds=None,
        bound: str = "fb",
        params: dict | None = None,
        fb_eps: float = 1e-8,
        dummy_weight: float = 0.01,
        project_dummy: bool = True,
        cache_dir=None,
        t=None,
        eq=None,
        ineq=None,
        ineq_eps: float = 1e-8,
    ) -> OCP:
        """Build a problem from sympy expressions.

        Parameters
        ----------
        x : list of sympy.Symbol, length nx
            States.
        u : list of sympy.Symbol, length nu
            Inputs.
        f : list of sympy expressions, length nx
            State derivatives ``x' = f(x, u, t)`` (sympy expressions or numbers; strings are
            refused, as are ``nan``, ``oo``, ``zoo``, ``I``, undefined functions:
            :func:`gncrepro.rhc.cexpr.check_expression`).
        l : sympy expression
            Stage cost ``l(x, u, t)``.
        phi : sympy expression
            Terminal cost ``phi(x, t)`` (at the end of the horizon, ``t + T``).
        u_bounds : None or list of (None or (low, high)), length nu
            Input bounds; ``None`` for no bound (one unknown per input per step).  ``low``,
            ``high`` are numbers or expressions in the parameters, ``low < high``; with
            ``bound="fb"`` either side may be ``None`` (one-sided).
        bound : {"fb", "dummy"}
            Treatment of the bounds (module docstring).
        params : dict of sympy.Symbol -> float, optional
            Symbols of ``f``, ``l``, ``phi`` or the bounds that are parameters, with their
            values.  Values change without recompiling (:meth:`with_params`).
        fb_eps : float or list of float
            Smoothing of the Fischer-Burmeister function (>= 0); a list: one per bounded
            input, in input order.
        dummy_weight : float or list of float
            ``r_v`` of the dummy input's cost ``-r_v v`` (> 0); a list: one per bounded input.
        project_dummy : bool
            Map ``(v, mu)`` to ``(|v|, |mu|)`` after each update (``bound="dummy"``).
        cache_dir : path, optional
            Where the compiled module is kept (:func:`gncrepro.rhc.codegen.cache_dir`).
        t : sympy.Symbol, optional
            The time, if ``f``, ``l`` or ``phi`` use it: inside the prediction it is the
            horizon's own time ``t + tau`` (``tau`` from 0 to ``T``); in a closed loop ``t`` is
            the run's time ``k dt``.
        eq : list of sympy expressions, optional
            Equality constraints ``C(x, u, t) = 0`` (one multiplier each,
            :mod:`gncrepro.rhc.constraints`).
        ineq : list of sympy expressions, optional
            Inequality constraints ``g(x, u, t) <= 0`` on states and inputs (a multiplier
            ``mu >= 0`` each, by the smoothed Fischer-Burmeister equation).
        ineq_eps : float or list of float
            The smoothing of each inequality's Fischer-Burmeister equation (>= 0).

        Raises
        ------
        ValueError
            Naming the argument and what is allowed, before any derivative is taken.

        Examples
        --------
        A lightly damped mode with a quadratic cost:

        >>> import sympy as sp
        >>> from gncrepro.rhc import OCP
        >>> q, v, u = sp.symbols("q v u")
        >>> ocp = OCP.from_sympy([q, v], [u], [v, -q - 0.02 * v + u],
        ...                      (q**2 + v**2 + u**2) / 2, 5 * (q**2 + v**2))
        >>> ocp.nx, ocp.nu, ocp.nw
        (2, 1, 1)
        """
        xs, us, fl, l_, phi_, params, bexprs = checked_problem(
            x, u, f, l, phi, u_bounds, bound, params, fb_eps, dummy_weight, t
        )
        nb = sum(b is not None for b in bexprs)
        allowed = set(xs) | set(us) | set(params) | (set() if t is None else {t})
        cons = checked_constraints(eq, ineq, ineq_eps, fb_eps, dummy_weight, nb, allowed)
        spec, pnames, bcanon = canonical_spec(xs, us, fl, l_, phi_, params, bexprs, bound,
                                              project_dummy, t, cons)  # fmt: skip

        def shared(v):  # a per-bound list leaves the shared value unused: its first entry
            return float(v) if np.ndim(v) == 0 else float(list(v)[0] if len(v) else 0.0)

        values = [float(v) for v in params.values()] + cons.param_values()
        values += [shared(fb_eps), shared(dummy_weight)]
        return cls(spec, pnames, values, bound, bcanon, cache_dir)

    # ------------------------------------------------------------------------------------
    @property
    def params(self) -> dict:
        """Parameter name -> value (the bound treatment's ``_fb_eps``, ``_dummy_weight``
        included)."""
        return dict(zip(self._param_names, self.p.tolist(), strict=True))

    def with_params(self, **values) -> OCP:
        """A copy with some parameter values changed; shares the compiled code."""
        unknown = set(values) - set(self._param_names)
        if unknown:
            raise ValueError(
                f"unknown parameter(s) {sorted(unknown)}; the problem's parameters are "
                f"{list(self._param_names)}"
            )
        new = object.__new__(OCP)
        new.__dict__.update(self.__dict__)
        p = self.p.copy()
        for k, v in values.items():
            p[self._param_names.index(k)] = float(v)
        new.p = p
        new.u_bounds = new._numeric_bounds()
        return new

    def _numeric_bounds(self):
        sub = dict(zip(self.spec.p, self.p.tolist(), strict=True))
        out = []
        for j, b in enumerate(self._bounds_exprs):
            if b is None:
                out.append(None)
                continue
            lo, hi = (None if s is None else float(s.xreplace(sub)) for s in b)
            if lo is not None and hi is not None and not lo < hi:
                raise ValueError(f"u_bounds[{j}]: low = {lo} must be < high = {hi}")
            out.append((lo, hi))
        return out

    @property
    def bounded(self) -> list[int]:
        """Indices of the bounded inputs."""
        return [j for j, b in enumerate(self.u_bounds) if b is not None]

    def dummy_weights(self) -> list[float]:
        """``r_v`` of each bounded input, in input order (the shared ``dummy_weight`` or its
        own)."""
        p = self.params
        return [p.get(f"_dummy_weight_u{j}", p["_dummy_weight"]) for j in self.bounded]

    # ------------------------------------------------------------------------------------
    @property
    def compiled(self):
        """The compiled module (:mod:`gncrepro.rhc.codegen`), generated and loaded on first
        use."""
        if self._mod is None:
            from gncrepro.rhc.codegen import compile_problem

            self._mod = compile_problem(self.spec, self._cache_dir)
        return self._mod

    @property
    def uses_time(self) -> bool:
        """Whether ``f``, ``l`` or ``phi`` depend on the time (``from_sympy(..., t=...)``)."""
        return self.spec.uses_time

    def _numeric(self):
        if self._num is None:  # the lambdified functions, shared by equal problems
            from gncrepro.rhc.ocp_numeric import numeric_functions

            self._num = numeric_functions(self.spec, sp.lambdify)
        return self._num

    # the numpy evaluation (the reference solver's problem protocol), one point at a time;
    # ``t`` is the time (read only by problems that use it)
    def f(self, x, w, t: float = 0.0) -> np.ndarray:
        """``f(x, u, t)`` (nx,) for a step's unknowns ``w`` (only the inputs are read)."""
        w = np.asarray(w, dtype=float)
        wf = np.zeros(self.nw)
        wf[: w.size] = w
        return np.array(self._numeric()["f"](x, wf, self.p, t), dtype=float)

    def hx(self, x, w, lam, t: float = 0.0) -> np.ndarray:
        """``H_x`` (nx,)."""
        return np.array(self._numeric()["hx"](x, w, lam, self.p, t), dtype=float)

    def hu(self, x, w, lam, t: float = 0.0) -> np.ndarray:
        """The stationarity rows of one step (nw,): ``H_u`` then the bound equations."""
        return np.array(self._numeric()["hw"](x, w, lam, self.p, t), dtype=float)

    def phix(self, x, t: float = 0.0) -> np.ndarray:
        """``phi_x`` (nx,)."""
        return np.array(self._numeric()["phix"](x, self.p, t), dtype=float)

    def project(self, U: np.ndarray) -> np.ndarray:
        """``U`` (N nw,) with each step's dummy inputs and multipliers made >= 0 (if
        ``project_dummy``; else unchanged)."""
        if not self.spec.project:
            return U
        U = np.array(U, dtype=float).reshape(-1, self.nw)
        U[:, list(self.spec.project)] = np.abs(U[:, list(self.spec.project)])
        return U.ravel()

    def stage_cost(self, x, u, t=0.0) -> np.ndarray:
        """``l(x, u, t)`` vectorised: ``x`` (..., nx), ``u`` (..., nu), ``t`` a number or
        (...,)."""
        x, u = np.asarray(x, dtype=float), np.asarray(u, dtype=float)
        if u.ndim == x.ndim - 1 and self.nu == 1:
            u = u[..., None]
        xs = [x[..., i] for i in range(self.nx)]
        us = [u[..., j] for j in range(self.nu)]
        value = self._numeric()["l"](xs, us, self.p, t)
        return np.broadcast_to(value, x.shape[:-1]).astype(float)

    def terminal_cost(self, x, t: float = 0.0) -> float:
        """``phi(x, t)``."""
        return float(self._numeric()["phi"](np.asarray(x, dtype=float), self.p, t))

    def dummy_cost(self, u) -> np.ndarray:
        """``-r_v sum_j v_j`` with the dummy inputs eliminated, ``v_j = sqrt(-(u_j - low_j)
        (u_j - high_j))`` (0 outside the bounds), vectorised over ``u`` (..., nu); zero for
        ``bound="fb"``."""
        u = np.asarray(u, dtype=float)
        if u.ndim == 0 or (self.nu == 1 and u.shape[-1:] != (1,)):
            u = u[..., None]
        if self.bound != "dummy" or not self.bounded:
            return np.zeros(u.shape[:-1])
        us = [u[..., j] for j in range(self.nu)]
        vs = self._numeric()["v"](us, self.p)
        rvs = self.dummy_weights()
        if len(set(rvs)) == 1:  # one weight: factored out (as the tether's tables were made)
            return -rvs[0] * sum(np.broadcast_to(v, u.shape[:-1]) for v in vs)
        return -sum(r * np.broadcast_to(v, u.shape[:-1]) for r, v in zip(rvs, vs, strict=True))

    def step_unknowns(self, u) -> np.ndarray:
        """One step's unknowns (nw,) for the inputs ``u`` (nu,), with the auxiliary unknowns
        where their equations hold at ``u``: ``"fb"``, zero multipliers (exact for interior
        ``u`` up to ``fb_eps``); ``"dummy"``, ``v = sqrt(-(u - low)(u - high))`` and
        ``mu = r_v / (2 v)``, which needs ``u`` strictly inside its bounds.

        Raises
        ------
        ValueError
            If ``u`` has the wrong length, or (dummy input) is not strictly inside a bound.
        """
        u = np.atleast_1d(np.asarray(u, dtype=float))
        if u.shape != (self.nu,):
            raise ValueError(f"u0 must have shape ({self.nu},) (one value per input), got "
                             f"{u.shape}")  # fmt: skip
        w = np.zeros(self.nw)
        w[: self.nu] = u
        k = self.nu
        rvs = iter(self.dummy_weights())
        for j, b in enumerate(self.u_bounds):
            if b is None:
                continue
            rv = next(rvs)
            if self.bound == "dummy":
                lo, hi = b
                if not lo < u[j] < hi:
                    raise ValueError(
                        f"u0[{j}] = {u[j]:g} must lie strictly inside its bounds ({lo:g}, "
                        f"{hi:g}) for bound='dummy' (v = 0 there: its multiplier is undefined)"
                    )
                v = np.sqrt((u[j] - lo) * (hi - u[j]))
                w[k], w[k + 1] = v, rv / (2 * v)
            k += 2
        return w

    def condensed_cost(self, useq, x0, T: float, t: float = 0.0) -> float:
        """The discretised horizon cost as a function of the inputs alone (``useq`` (N, nu)),
        Euler over ``N`` steps of ``T / N`` from ``x0`` at the time ``t``, with the dummy
        inputs eliminated (:meth:`dummy_cost`): written without costates, to check the costate
        recursion."""
        useq = np.asarray(useq, dtype=float).reshape(-1, self.nu)
        N = useq.shape[0]
        dtau = T / N
        x = np.asarray(x0, dtype=float).copy()
        J = 0.0
        num = self._numeric()
        stage, dyn, p, nu = num["l"], num["f"], self.p, self.nu
        # dummy_cost is zero without dummy inputs: its 0.0 added as it would be (same bits)
        dummy = self.dummy_cost if self.bound == "dummy" and self.bounded else None
        w = np.zeros(self.nw)
        for i, u in enumerate(useq):
            ti = t + i * dtau
            J += dtau * (float(stage(x, u, p, ti)) + (0.0 if dummy is None else float(dummy(u))))
            w[:nu] = u
            x = x + dtau * np.array(dyn(x, w, p, ti), dtype=float)
        return J + self.terminal_cost(x, t + N * dtau)
