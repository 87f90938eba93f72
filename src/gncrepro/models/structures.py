"""Structure families with any number of modes: a pinned-pinned beam and a simply supported plate.

Both are returned as :class:`gncrepro.models.modal.ModalModel` (seed Eq. 1, modal coordinates
with unit modal mass), with point force actuators and disturbances, point sensors and point
performance outputs that measure displacement (``"position"``) or velocity (``"rate"``).

Beam (Euler-Bernoulli, pinned at both ends, length 1, ``x`` in (0, 1))::

    phi_i(x) = sqrt(2) sin(i pi x),          omega_i = omega_1 i^2,          i = 1, 2, ...

widely spaced: the spacing of mode ``i`` from its neighbours grows as ``2 i omega_1`` while its
half-power bandwidth is ``2 zeta omega_1 i^2``, so the spacing in half-power bandwidths falls as
``1 / (zeta i)`` but stays large for light damping.

Plate (Kirchhoff, simply supported on all four edges, sides ``1`` along ``x`` and ``aspect``
along ``y``)::

    phi_jk(x, y) = (2 / sqrt(aspect)) sin(j pi x) sin(k pi y / aspect),
    omega_jk = omega_1 (j^2 + (k / aspect)^2) / (1 + 1 / aspect^2),

the ``n`` lowest ``(j, k)`` in frequency order (ties by ``j``, then ``k``).  Near a square
(``aspect`` close to 1) the pairs ``(j, k)``, ``(k, j)`` are nearly repeated: modally dense,
the regime where the block-diagonal gramian of Eq. 13 ("the modal spacing is large") fails.

A point on a nodal line of an included mode (``|phi| <= NODAL_TOL * max |phi|``) is refused:
an actuator there cannot move the mode, a sensor or performance point cannot see it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gncrepro.models.modal import ModalModel, modal_model

__all__ = [
    "NODAL_TOL",
    "KINDS",
    "beam_frequencies",
    "beam_shapes",
    "plate_modes",
    "plate_shapes",
    "pinned_beam",
    "plate",
    "structure_from_dict",
]

#: A point where a mode shape is below this fraction of its peak is on a nodal line.
NODAL_TOL = 1e-6
#: Output kinds of sensors and performance points.
KINDS = ("position", "rate")


def beam_frequencies(n_modes: int, omega_1: float = 1.0) -> np.ndarray:
    """``omega_i = omega_1 i^2``, shape (n_modes,)."""
    i = np.arange(1, n_modes + 1, dtype=float)
    return omega_1 * i**2


def beam_shapes(n_modes: int, x) -> np.ndarray:
    """Mode shapes ``sqrt(2) sin(i pi x)`` at the points ``x``, shape (n_modes, points)."""
    i = np.arange(1, n_modes + 1, dtype=float)[:, None]
    return np.sqrt(2.0) * np.sin(i * np.pi * np.atleast_1d(np.asarray(x, dtype=float))[None, :])


def plate_modes(n_modes: int, aspect: float, omega_1: float = 1.0):
    """The ``n_modes`` lowest modes of the plate: ``(jk, omega)``, shapes (n, 2) and (n,)."""
    m = n_modes  # j, k <= n_modes always contains the n lowest
    j, k = np.meshgrid(np.arange(1, m + 1), np.arange(1, m + 1), indexing="ij")
    j, k = j.ravel(), k.ravel()
    lam = (j**2 + (k / aspect) ** 2) / (1.0 + 1.0 / aspect**2)
    order = np.lexsort((k, j, lam))[:n_modes]
    return np.column_stack([j[order], k[order]]), omega_1 * lam[order]


def plate_shapes(jk: np.ndarray, aspect: float, points) -> np.ndarray:
    """Mode shapes at the points ``[(x, y), ...]``, shape (modes, points)."""
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    j = jk[:, 0][:, None].astype(float)
    k = jk[:, 1][:, None].astype(float)
    return (
        2.0
        / np.sqrt(aspect)
        * np.sin(j * np.pi * pts[None, :, 0])
        * np.sin(k * np.pi * pts[None, :, 1] / aspect)
    )


def _check_points(name: str, points, dim: int, extent) -> np.ndarray:
    arr = np.asarray(points, dtype=float)
    if dim == 1:
        arr = np.atleast_1d(arr)
        ok_shape = arr.ndim == 1
    else:
        arr = np.atleast_2d(arr)
        ok_shape = arr.ndim == 2 and arr.shape[1] == 2
    if not ok_shape or arr.shape[0] == 0:
        form = "positions x" if dim == 1 else "points [x, y]"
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
    zeta_arr = np.asarray(zeta, dtype=float)
    if zeta_arr.ndim == 0:
        zeta_arr = np.full(n, float(zeta_arr))
    if zeta_arr.shape != (n,) or not np.all(np.isfinite(zeta_arr)) or np.any(zeta_arr < 0):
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
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return v


def pinned_beam(
    n_modes: int,
    *,
    zeta,
    actuators: Sequence[float],
    sensors: Sequence[float],
    sensor: str = "rate",
    disturbances: Sequence[float] | None = None,
    performance: Sequence[float] | None = None,
    performance_output: str = "rate",
    omega_1: float = 1.0,
    name: str = "beam",
) -> ModalModel:
    """A pinned-pinned Euler-Bernoulli beam of length 1 with point inputs and outputs.

    Parameters
    ----------
    n_modes : int
        Number of modes (>= 1); ``omega_i = omega_1 i^2``.
    zeta : float or array_like, shape (n_modes,)
        Modal damping ratio(s), ``>= 0``.
    actuators, sensors : sequence of float
        Positions ``x`` in (0, 1) of the point force actuators (inputs ``u``) and of the sensors
        (outputs ``y``).
    sensor : {"rate", "position"}
        What the sensors measure (velocity or displacement at their points).
    disturbances : sequence of float, optional
        Positions of the point disturbance forces ``w`` (default: at the actuators).
    performance : sequence of float, optional
        Positions of the performance outputs ``z`` (default: at the sensors).
    performance_output : {"rate", "position"}
        What the performance outputs measure.
    omega_1 : float
        Fundamental frequency (rad/s).
    name : str

    Returns
    -------
    ModalModel
        ``b_u[i, a] = phi_i(x_a)``, ``c_yqd[s, i] = phi_i(x_s)`` (rate) etc.

    Raises
    ------
    ValueError
        Naming the argument: a position outside (0, 1) or on a nodal point of an included mode,
        a bad count, damping or output kind.
    """
    n = _check_count(n_modes)
    omega = beam_frequencies(n, _check_positive("omega_1", omega_1))
    labels = [str(i + 1) for i in range(n)]

    def shape_at(arg, pts):
        pts = _check_points(arg, pts, 1, [(1.0, "x")])
        return beam_shapes(n, pts), pts

    return _assemble(
        omega,
        zeta,
        shape_at,
        np.sqrt(2.0),
        labels,
        actuators,
        sensors,
        sensor,
        disturbances,
        performance,
        performance_output,
        name,
    )


def plate(
    n_modes: int,
    *,
    aspect: float,
    zeta,
    actuators,
    sensors,
    sensor: str = "rate",
    disturbances=None,
    performance=None,
    performance_output: str = "rate",
    omega_1: float = 1.0,
    name: str = "plate",
) -> ModalModel:
    """A simply supported rectangular plate (sides 1 and ``aspect``) with point inputs/outputs.

    Parameters
    ----------
    n_modes : int
        Number of modes (>= 1): the lowest in frequency (module docstring).
    aspect : float
        Side ratio ``b / a`` (> 0); close to 1 gives nearly repeated frequencies.
    zeta : float or array_like, shape (n_modes,)
        Modal damping ratio(s), ``>= 0``.
    actuators, sensors, disturbances, performance : sequence of [x, y]
        Points with ``0 < x < 1``, ``0 < y < aspect`` (disturbances default to the actuators,
        performance points to the sensors).
    sensor, performance_output : {"rate", "position"}
    omega_1 : float
        Fundamental frequency (rad/s), that of mode (1, 1).
    name : str

    Returns
    -------
    ModalModel
        Modes in frequency order; ``name`` carries no mode labels (see :func:`plate_modes`).

    Raises
    ------
    ValueError
        As :func:`pinned_beam`, with the mode named ``(j, k)``.
    """
    n = _check_count(n_modes)
    aspect = _check_positive("aspect", aspect)
    jk, omega = plate_modes(n, aspect, _check_positive("omega_1", omega_1))
    labels = [f"({j}, {k})" for j, k in jk]

    def shape_at(arg, pts):
        pts = _check_points(arg, pts, 2, [(1.0, "x"), (aspect, "y")])
        return plate_shapes(jk, aspect, pts), pts

    return _assemble(
        omega,
        zeta,
        shape_at,
        2.0 / np.sqrt(aspect),
        labels,
        actuators,
        sensors,
        sensor,
        disturbances,
        performance,
        performance_output,
        name,
    )


def structure_from_dict(spec: dict, n_modes: int, name: str = "") -> ModalModel:
    """Build a family member from a config entry (``kind: beam`` or ``kind: plate``).

    Parameters
    ----------
    spec : dict
        ``kind`` plus the keyword arguments of :func:`pinned_beam` or :func:`plate` (without
        ``n_modes`` and ``name``).
    n_modes : int
    name : str
    """
    spec = dict(spec)
    kind = spec.pop("kind", None)
    spec.pop("description", None)
    builders = {"beam": pinned_beam, "plate": plate}
    if kind not in builders:
        raise ValueError(f"kind must be 'beam' or 'plate', got {kind!r}")
    return builders[kind](n_modes, name=name or kind, **spec)
