"""The baseline tension laws' runs of a manoeuvre, made once per process.

The ``tether_run`` study makes every manoeuvre in each formulation (``"deviation"``,
``"eq3"``, :func:`gncrepro.papers.tether.model.tether_ocp`), and each formulation's table holds
the same two baseline runs (:func:`gncrepro.papers.tether.cases.run_law`): a formulation
changes the cost only, and a law's closed loop reads the dynamics, the input bounds, the start
and the law.  :func:`shared_baselines` keeps the runs by exactly those (:func:`baseline_key`)
and hands the second formulation the first one's runs: the same numbers, made once.
"""

from __future__ import annotations

from collections import OrderedDict

__all__ = ["baseline_key", "shared_baselines"]

#: The runs made in this process, by :func:`baseline_key` (the last few manoeuvres).
_RUNS: OrderedDict = OrderedDict()
_KEPT = 8


def baseline_key(ocp, x0, target: float, cfg: dict) -> tuple:
    """Everything a baseline run depends on: the dynamics (``ocp.f``'s expressions in the
    problem's symbols and the values of the parameters they use), the input bounds, the start
    ``x0`` (nx,), the target length, the run's step and length and the laws' settings
    (``cfg["baselines"]``), not the cost.

    Parameters
    ----------
    ocp : OCP
        The manoeuvre's problem (:func:`gncrepro.papers.tether.cases.tether_problem`).
    x0 : ndarray, shape (nx,)
    target : float
    cfg : dict
        The tether config (``dt``, ``orbits``, ``baselines``).

    Returns
    -------
    tuple
        Hashable; equal for two problems whose baseline runs are the same computation.
    """
    spec = ocp.spec
    used = set().union(*(e.free_symbols for e in spec.f))
    p_used = tuple(float(v) for s, v in zip(spec.p, ocp.p, strict=True) if s in used)
    run = (float(cfg["dt"]), float(cfg["orbits"]), repr(sorted(cfg["baselines"].items())))
    return (spec.f, spec.x, spec.w, p_used, tuple(ocp.u_bounds), x0.tobytes(), float(target), run)


def shared_baselines(ocp, x0, target: float, cfg: dict, laws: dict, run_law) -> dict:
    """``{name: run_law(lambda k, x: law(x), ocp, x0, target, cfg)}`` for the ``laws``
    (``{name: x -> That}``, made from ``target`` and ``cfg["baselines"]``), or the runs of an
    earlier call with the same :func:`baseline_key` and law names (the runs are read, never
    changed, by the tables).

    See Also
    --------
    gncrepro.papers.tether.cases.tether_case : Its caller.
    """
    key = (baseline_key(ocp, x0, target, cfg), tuple(laws))
    if key not in _RUNS:
        _RUNS[key] = {k: run_law(lambda k_, x, law=law: law(x), ocp, x0, target, cfg)
                      for k, law in laws.items()}  # fmt: skip
        while len(_RUNS) > _KEPT:
            _RUNS.popitem(last=False)
    return dict(_RUNS[key])
