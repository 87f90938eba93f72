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

The plate family lives in :mod:`gncrepro.models.plates`, the points' checks and the assembly
shared by both families in :mod:`gncrepro.models.structure_points`; their public names are
re-exported here.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gncrepro.models.modal import ModalModel
from gncrepro.models.plates import plate, plate_modes, plate_shapes
from gncrepro.models.structure_points import (
    KINDS,
    NODAL_TOL,
    _assemble,
    _check_count,
    _check_points,
    _check_positive,
)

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


def beam_frequencies(n_modes: int, omega_1: float = 1.0) -> np.ndarray:
    """Natural frequencies of the pinned-pinned beam, ``omega_i = omega_1 i^2``.

    Parameters
    ----------
    n_modes : int
    omega_1 : float
        Fundamental frequency (rad/s).

    Returns
    -------
    ndarray, shape (n_modes,)

    See Also
    --------
    beam_shapes, pinned_beam

    References
    ----------
    Blevins, *Formulas for Natural Frequency and Mode Shape* (1979), the pinned-pinned
    Euler-Bernoulli beam.

    Examples
    --------
    >>> beam_frequencies(3, 2.0).tolist()
    [2.0, 8.0, 18.0]
    """
    i = np.arange(1, n_modes + 1, dtype=float)
    return omega_1 * i**2


def beam_shapes(n_modes: int, x) -> np.ndarray:
    """Mode shapes ``sqrt(2) sin(i pi x)`` of the pinned-pinned beam (unit modal mass).

    Parameters
    ----------
    n_modes : int
    x : float or array_like, shape (points,)
        Positions along the beam (length 1).

    Returns
    -------
    ndarray, shape (n_modes, points)

    See Also
    --------
    beam_frequencies, pinned_beam

    References
    ----------
    Blevins, *Formulas for Natural Frequency and Mode Shape* (1979).

    Examples
    --------
    The midpoint is a node of every even mode:

    >>> import numpy as np
    >>> phi = beam_shapes(2, [0.5])
    >>> bool(np.isclose(phi[0, 0], np.sqrt(2))), bool(abs(phi[1, 0]) < 1e-15)
    (True, True)
    """
    i = np.arange(1, n_modes + 1, dtype=float)[:, None]
    return np.sqrt(2.0) * np.sin(i * np.pi * np.atleast_1d(np.asarray(x, dtype=float))[None, :])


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
    actuators, sensors : sequence of float, lengths (inputs,), (sensors,)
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
        ``b_u[i, a] = phi_i(x_a)``, ``c_yqd[s, i] = phi_i(x_s)`` (rate) etc.; ``A`` of shape
        (2 n_modes, 2 n_modes), ``Bu`` (2 n_modes, inputs), ``Cy`` (sensors, 2 n_modes).

    Raises
    ------
    ValueError
        Naming the argument: a position outside (0, 1) or on a nodal point of an included mode,
        a bad count, damping or output kind, a value that is not a real number (a boolean, a
        string, a complex value: numpy would read ``True`` as 1.0 and ``"0.3"`` as 0.3, and drop
        an imaginary part).

    See Also
    --------
    plate : The modally dense family.
    structure_from_dict : From a config entry.
    gncrepro.models.modal.modal_model : The modal form it fills in.

    References
    ----------
    Campbell & Crawley, Eq. 1 (the 2x2 block modal form) and Section II ("stable, lightly
    damped, and modally dense"); Blevins (1979) for the beam's modes.

    Examples
    --------
    >>> import numpy as np
    >>> m = pinned_beam(3, zeta=0.01, actuators=[0.3], sensors=[0.3])
    >>> m.omega.tolist(), m.A.shape, m.Bu.shape, m.Cy.shape
    ([1.0, 4.0, 9.0], (6, 6), (6, 1), (1, 6))
    >>> bool(np.allclose(m.b_u[:, 0], np.sqrt(2) * np.sin(np.arange(1, 4) * np.pi * 0.3)))
    True

    A sensor at the midpoint cannot see mode 2:

    >>> pinned_beam(3, zeta=0.01, actuators=[0.3], sensors=[0.5])
    Traceback (most recent call last):
    ...
    ValueError: sensors[0] = 0.5 lies on a nodal line of mode 2 ...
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


def structure_from_dict(spec: dict, n_modes: int, name: str = "") -> ModalModel:
    """Build a family member from a config entry (``kind: beam`` or ``kind: plate``).

    Parameters
    ----------
    spec : dict
        ``kind`` plus the keyword arguments of :func:`pinned_beam` or :func:`plate` (without
        ``n_modes`` and ``name``); a ``description`` key is ignored.
    n_modes : int
    name : str
        Default: the ``kind``.

    Returns
    -------
    ModalModel

    Raises
    ------
    ValueError
        ``kind`` missing or not ``'beam'`` / ``'plate'``, or as the builder.
    TypeError
        A key the builder does not take.

    See Also
    --------
    pinned_beam, plate
    gncrepro.models.modal.model_from_dict : A plant given by its modal coefficients.

    References
    ----------
    Campbell & Crawley, Eq. 1 (the form of the model it builds).

    Examples
    --------
    >>> m = structure_from_dict({"kind": "beam", "zeta": 0.01, "actuators": [0.3],
    ...                          "sensors": [0.3]}, 2)
    >>> m.name, m.omega.tolist()
    ('beam', [1.0, 4.0])
    """
    spec = dict(spec)
    kind = spec.pop("kind", None)
    spec.pop("description", None)
    builders = {"beam": pinned_beam, "plate": plate}
    if kind not in builders:
        raise ValueError(f"kind must be 'beam' or 'plate', got {kind!r}")
    return builders[kind](n_modes, name=name or kind, **spec)
