"""The numpy evaluation of an :class:`gncrepro.rhc.ocp.OCP`'s expressions (``sympy.lambdify``),
made once per problem in a process.

An OCP evaluates ``f``, ``H_x``, the stationarity rows, ``phi_x``, ``l``, ``phi`` and the dummy
inputs' ``v`` through functions lambdified from its :class:`~gncrepro.rhc.ocp_spec.ProblemSpec`,
with the parameter values passed as an argument.  Problems that differ in their parameter
values only (the tether's formulations, its weights) have equal specs and so the same
functions: :func:`numeric_functions` makes them for the first and hands them to the others
(about 10 ms a function).  A spec is frozen and its sympy expressions immutable; equal specs
are the same expression trees (sympy's ``==`` is structural: ``Float(2.0) != Integer(2)``), so
the functions are the ones a new ``lambdify`` would print.
"""

from __future__ import annotations

__all__ = ["numeric_functions"]

#: The functions made in this process, by spec (the last few problems).
_MADE: dict = {}
_KEPT = 32


def numeric_functions(spec, lambdify) -> dict:
    """``{"f", "hx", "hw", "phix", "l", "phi", "v"}``: the lambdified functions of ``spec``
    (:meth:`gncrepro.rhc.ocp.OCP._numeric`'s), made once per equal spec.

    Parameters
    ----------
    spec : ProblemSpec
        The problem in canonical symbols.
    lambdify : callable
        ``sympy.lambdify`` (the caller's, which holds sympy already).

    Returns
    -------
    dict
        ``f(x, w, p, t)``, ``hx(x, w, lam, p, t)``, ``hw(...)``, ``phix(x, p, t)`` (lists,
        ``math`` then ``numpy`` functions), ``l(x, u, p, t)``, ``phi(x, p, t)``, ``v(u, p)``
        (``scipy`` then ``numpy``: vectorised, where ``math``'s functions take scalars only).

    See Also
    --------
    gncrepro.rhc.ocp.OCP : Its caller (``OCP._numeric``).
    sympy.lambdify : What makes each function.

    References
    ----------
    Meurer et al., "SymPy: symbolic computing in Python", PeerJ Computer Science 3:e103 (2017)
    (``lambdify``; structural equality of expressions).
    """
    try:
        made = _MADE.get((spec, lambdify))
    except TypeError:  # an unhashable spec: made for it alone
        return _lambdified(spec, lambdify)
    if made is None:
        made = _lambdified(spec, lambdify)
        if len(_MADE) >= _KEPT:
            _MADE.clear()
        _MADE[spec, lambdify] = made
    return dict(made)


def _lambdified(s, lambdify) -> dict:
    args = (s.x, s.w, s.lam, s.p, s.t)
    mods = ["math", "numpy"]  # the rows: one point at a time
    vec = ["scipy", "numpy"]  # the costs, vectorised: scipy.special's erf, gamma take arrays
    return {
        "f": lambdify((s.x, s.w, s.p, s.t), list(s.f), mods),
        "hx": lambdify(args, list(s.hx), mods),
        "hw": lambdify(args, list(s.hw), mods),
        "phix": lambdify((s.x, s.p, s.t), list(s.phix), mods),
        "l": lambdify((s.x, s.w[: s.nu], s.p, s.t), s.stage, vec),
        "phi": lambdify((s.x, s.p, s.t), s.phi, vec),
        "v": lambdify((s.w[: s.nu], s.p), list(s.v_exprs), vec),
    }
