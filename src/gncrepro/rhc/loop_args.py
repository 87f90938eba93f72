"""The checks of a closed loop's arguments (:func:`gncrepro.rhc.simulate.simulate` and
:func:`~gncrepro.rhc.simulate.simulate_law`), and a user's plant wrapped so that it can
neither corrupt the record nor return something that is not a state; the default initial guess
and the piece boundaries of a run.

All raise ``ValueError`` naming the argument and what is allowed, before any work.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np

__all__ = [
    "RunLengthWarning",
    "checked_chunks",
    "checked_snapshots",
    "plant_name",
    "python_plant",
    "run_steps",
]

#: ``t_final / dt`` may differ from a whole number by this much relative to it (rounding of
#: ``n * dt / dt``), and is then ``n`` updates.
STEP_RTOL = 1e-9


def run_steps(t_final, dt) -> int:
    """The number of updates ``n = round(t_final / dt)`` of a run.

    The loop runs whole sampling intervals only: a ``t_final`` that is not a whole number of
    steps ``dt`` (beyond :data:`STEP_RTOL`, e.g. ``2 pi`` at ``dt = 0.01``) runs ``n`` updates,
    to ``n dt`` (the run's ``t[-1]``), and a :class:`RunLengthWarning` says so.

    Raises
    ------
    ValueError
        If ``t_final`` or ``dt`` is not a finite number > 0, or ``t_final < dt / 2``.

    See Also
    --------
    RunLengthWarning : When ``t_final`` is rounded.
    gncrepro.rhc.simulate.simulate : Its caller.

    References
    ----------
    Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., Addison-Wesley (1998)
    (the zero-order hold).
    """
    for name, v in (("t_final", t_final), ("dt", dt)):
        if isinstance(v, bool) or not isinstance(v, (int, float, np.number)):
            raise ValueError(f"{name} must be a number > 0, got {v!r}")
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a finite number > 0, got {v!r}")
    ratio = float(t_final) / float(dt)
    n = round(ratio)
    if n < 1:
        raise ValueError(f"t_final / dt must be at least 1 update, got {ratio:g}")
    if abs(ratio - n) > STEP_RTOL * n:
        warnings.warn(
            f"t_final = {t_final!r} is not a whole number of steps dt = {dt!r} "
            f"(t_final / dt = {ratio:.6g}): the run is {n} updates, to t = {n * dt:.10g}",
            RunLengthWarning,
            stacklevel=3,
        )
    return n


class RunLengthWarning(UserWarning):
    """A run's ``t_final`` was rounded to a whole number of sampling intervals.

    See Also
    --------
    run_steps : Issues it.

    References
    ----------
    Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., Addison-Wesley (1998)
    (the zero-order hold).
    """


def checked_chunks(chunks) -> int:
    """``chunks`` (progress messages per run) as an integer >= 1.

    See Also
    --------
    gncrepro.rhc.simulate.simulate : Its ``chunks``.

    References
    ----------
    The project's conventions, ``docs/design.md`` (a bad argument is a ``ValueError`` naming it and
    the allowed values, before any work).
    """
    if isinstance(chunks, bool) or not isinstance(chunks, (int, np.integer)) or chunks < 1:
        raise ValueError(f"chunks must be an integer >= 1, got {chunks!r}")
    return int(chunks)


def checked_snapshots(snapshot_steps, n: int) -> set:
    """The updates ``0 <= k < n`` before which a snapshot is taken (``None``: none).

    See Also
    --------
    gncrepro.rhc.verify.newton_checks : Reads the snapshots.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the real-time iterate against the optimum it
    tracks); The project's conventions, ``docs/design.md`` (a bad argument is a ``ValueError``
    naming it and the allowed values, before any work).
    """
    if snapshot_steps is None:
        return set()
    try:
        steps = list(snapshot_steps)
    except TypeError:
        raise ValueError(
            f"snapshot_steps must be a list of integers, got {snapshot_steps!r}"
        ) from None
    out = set()
    for k in steps:
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)):
            raise ValueError(f"snapshot_steps must hold integers, got {k!r}")
        if not 0 <= k < n:
            raise ValueError(
                f"snapshot_steps holds {int(k)}, outside the run's updates 0 .. {n - 1}"
            )
        out.add(int(k))
    return out


def plant_name(plant) -> str:
    """A name for ``plant`` in messages (its qualified name, else its type).

    See Also
    --------
    python_plant : Names the plant with it.

    References
    ----------
    The project's conventions, ``docs/design.md`` (a bad argument is a ``ValueError`` naming it and
    the allowed values, before any work).
    """
    return getattr(plant, "__qualname__", None) or type(plant).__name__


def python_plant(plant: Callable, nx: int, dt: float) -> Callable:
    """``step(k, x, u) -> x_next`` (``k`` the update, unused) calling ``plant(x, u, dt)`` on
    copies of ``x`` and ``u`` (a plant that updates its arguments in place cannot change the
    recorded trajectory or inputs) and checking what it returns.

    Raises (when called)
    --------------------
    ValueError
        If the plant returns ``None``, a scalar, a non-numeric value or an array that is not
        of shape ``(nx,)``, naming the plant.

    See Also
    --------
    gncrepro.rhc.simulate.simulate : Runs it in the Python loop.
    gncrepro.rhc.closed_loop.InputPlant : The plant run in the compiled loop.

    References
    ----------
    Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., Addison-Wesley (1998)
    (the zero-order hold); The project's conventions, ``docs/design.md`` (a bad argument is a
    ``ValueError`` naming it and the allowed values, before any work).
    """
    if not callable(plant):
        raise ValueError(f"plant must be an InputPlant or a callable plant(x, u, dt), got "
                         f"{plant!r}")  # fmt: skip
    name = plant_name(plant)

    def step(k, x, u):
        out = plant(np.array(x, dtype=float), np.array(u, dtype=float), dt)
        if out is None:
            raise ValueError(f"plant {name} returned None; it must return the next state, "
                             f"shape ({nx},)")  # fmt: skip
        try:
            a = np.asarray(out, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(
                f"plant {name} returned {type(out).__name__} {out!r:.60}, not an array of "
                f"{nx} numbers (the next state)"
            ) from None
        if a.shape != (nx,):
            raise ValueError(f"plant {name} returned shape {a.shape}; it must return the next "
                             f"state, shape ({nx},)")  # fmt: skip
        return a

    return step


def _default_u0(ocp) -> np.ndarray:
    """Zero, or for a bounded input the point of its bounds nearest zero (the midpoint when
    zero is not strictly inside and the dummy input needs an interior point; halves added, as
    ``lo + hi`` overflows for bounds near the largest float)."""
    u = np.zeros(ocp.nu)
    for j, b in enumerate(ocp.u_bounds):
        if b is None:
            continue
        lo, hi = (-np.inf if b[0] is None else b[0]), (np.inf if b[1] is None else b[1])
        if not lo < 0.0 < hi:
            both = np.isfinite(lo) and np.isfinite(hi)
            u[j] = 0.5 * lo + 0.5 * hi if both else (lo if np.isfinite(lo) else hi)
    return u


def _edges(n: int, chunks: int, snapshot_steps) -> tuple[set, set, list]:
    """Progress points, snapshot steps and all piece boundaries of an ``n``-step run
    (``chunks`` and ``snapshot_steps`` checked by :func:`checked_chunks` and
    :func:`checked_snapshots`)."""
    prog = set(np.linspace(0, n, checked_chunks(chunks) + 1).astype(int).tolist()) - {0}
    snap = checked_snapshots(snapshot_steps, n)
    return prog, snap, sorted(prog | snap | {0, n})
