"""Points, outputs and their checks, shared by the structure families of
:mod:`gncrepro.models.structures` (beam) and :mod:`gncrepro.models.plates` (plate).

A value must be a real number (a boolean, a string, an object or a complex value is refused
by name, as :func:`gncrepro.models.modal.modal_model` refuses it).  A point must lie strictly
inside the structure and off the nodal lines of every included mode
(``|phi| <= NODAL_TOL * max |phi|``); the model is assembled in the modal form of seed Eq. 1 by
:func:`gncrepro.models.modal.modal_model`.  The helpers are internal to the two families
(their public callers check and document the arguments).
"""

from __future__ import annotations

import numpy as np

from gncrepro.models.modal import ModalModel, modal_model
from gncrepro.validation import refuse_non_numbers

__all__ = ["NODAL_TOL", "KINDS"]

#: A point where a mode shape is below this fraction of its peak is on a nodal line.
NODAL_TOL = 1e-6
#: Output kinds of sensors and performance points.
KINDS = ("position", "rate")


def _real_numbers(name: str, value) -> None:
    """Refuse booleans, strings, objects and complex values by name (numpy would read ``True``
    as 1.0 and ``"0.3"`` as 0.3, and drop an imaginary part with only a warning)."""
    refuse_non_numbers(name, value)
    try:
        complex_value = np.iscomplexobj(value)
    except (TypeError, ValueError):  # ragged: the caller's conversion names it
        complex_value = False
    if complex_value:
        raise ValueError(f"{name} must be real, got {value!r}")


def _check_points(name: str, points, dim: int, extent) -> np.ndarray:
    _real_numbers(name, points)
    form = "positions x" if dim == 1 else "points [x, y]"
    try:
        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError):  # ragged (numpy's message names no argument)
        raise ValueError(f"{name} must be a non-empty list of {form}, got {points!r}") from None
    if dim == 1:
        arr = np.atleast_1d(arr)
        ok_shape = arr.ndim == 1
    else:
        arr = np.atleast_2d(arr)
        ok_shape = arr.ndim == 2 and arr.shape[1] == 2
    if not ok_shape or arr.shape[0] == 0:
        raise ValueError(f"{name} must be a non-empty list of {form}, got {points!r}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {points!r}")
    coords = arr[:, None] if dim == 1 else arr
    for c, (hi, label) in enumerate(extent):
        bad = (coords[:, c] <= 0) | (coords[:, c] >= hi)
        if bad.any():
            p = int(np.nonzero(bad)[0][0])
            raise ValueError(
                f"{name}[{p}] = {arr[p].tolist()}: {label} must lie strictly inside (0, {hi:g}) "
                "(on an edge every mode shape vanishes)"
            )
    return arr


def _check_nodal(name: str, located, labels: list[str], what: str, peak: float):
    """Refuse a point on a nodal line of an included mode.

    ``located = (shapes, points)``: shapes (modes, points) at the points; ``peak`` is every mode
    shape's largest amplitude over the structure.
    """
    shapes, points = located
    bad = np.argwhere(np.abs(shapes) <= NODAL_TOL * peak)
    if bad.size:
        mode, p = (int(v) for v in bad[0])
        raise ValueError(
            f"{name}[{p}] = {points[p].tolist()} lies on a nodal line of mode "
            f"{labels[mode]} (|phi| = {abs(shapes[mode, p]):.1e}): {what}; move it off the "
            f"nodal lines of the first {shapes.shape[0]} modes (a rational position p/q is "
            "nodal for every mode that is a multiple of q)"
        )


def _outputs(shapes: np.ndarray, kind: str, name: str) -> tuple[np.ndarray, np.ndarray]:
    if kind not in KINDS:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, KINDS))}, got {kind!r}")
    zero = np.zeros_like(shapes.T)
    return (shapes.T, zero) if kind == "position" else (zero, shapes.T)


def _assemble(
    omega,
    zeta,
    shape_at,
    peak,
    labels,
    actuators,
    sensors,
    sensor,
    disturbances,
    performance,
    performance_output,
    name,
) -> ModalModel:
    n = omega.size
    _real_numbers("zeta", zeta)
    zeta_arr = np.asarray(zeta, dtype=float)
    if zeta_arr.ndim == 0:
        zeta_arr = np.full(n, float(zeta_arr))
    # the sign of the values given (an extended-precision -1e-400 rounds to -0.0 in float64)
    if zeta_arr.shape != (n,) or not np.all(np.isfinite(zeta_arr)) or np.any(np.asarray(zeta) < 0):
        raise ValueError(f"zeta must be a damping ratio >= 0 (one, or one per mode), got {zeta!r}")
    loc_u = shape_at("actuators", actuators)
    _check_nodal("actuators", loc_u, labels, "the actuator cannot move that mode", peak)
    loc_w = loc_u if disturbances is None else shape_at("disturbances", disturbances)
    _check_nodal("disturbances", loc_w, labels, "the disturbance cannot excite that mode", peak)
    loc_y = shape_at("sensors", sensors)
    _check_nodal("sensors", loc_y, labels, "the sensor cannot see that mode", peak)
    loc_z = loc_y if performance is None else shape_at("performance", performance)
    _check_nodal("performance", loc_z, labels, "the performance output cannot see that mode", peak)
    phi_u, phi_w, phi_y, phi_z = loc_u[0], loc_w[0], loc_y[0], loc_z[0]
    c_yq, c_yqd = _outputs(phi_y, sensor, "sensor")
    c_zq, c_zqd = _outputs(phi_z, performance_output, "performance_output")
    return modal_model(
        omega, zeta_arr, phi_u, phi_w, c_zq=c_zq, c_zqd=c_zqd, c_yq=c_yq, c_yqd=c_yqd, name=name
    )


def _check_count(n_modes) -> int:
    if isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer) or n_modes < 1:
        raise ValueError(f"n_modes must be an integer >= 1, got {n_modes!r}")
    return int(n_modes)


def _check_positive(name: str, value) -> float:
    _real_numbers(name, value)
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return v
