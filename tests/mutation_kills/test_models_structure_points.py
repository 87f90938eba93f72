"""The structure families' points, outputs and refusals (mutation kills): each bad argument is
refused by name with the builder's own message, a point is refused on a nodal line exactly when
``|phi| <= NODAL_TOL * max |phi|`` (the documented rule, with the families' peaks ``sqrt(2)``
and ``2 / sqrt(aspect)``), and position or rate outputs fill the documented coefficients.

References: the closed forms in :mod:`gncrepro.models.structures` (Blevins 1979); the refusal
rule and the messages in :mod:`gncrepro.models.structure_points`.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.models.structure_points import NODAL_TOL, _check_nodal
from gncrepro.models.structures import pinned_beam, plate

BEAM = {"zeta": 0.01, "actuators": [0.3137], "sensors": [0.4519]}
PLATE = {"aspect": 1.3, "zeta": 0.01, "actuators": [[0.3137, 0.4519]], "sensors": [[0.618, 0.2]]}
NODAL = r"\[0\] = 0\.5 lies on a nodal line of mode 2 \(\|phi\| = [^)]*\): "


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"actuators": []}, r"^actuators must be a non-empty list of positions x, got \[\]"),
        ({"actuators": [0.0]}, r"^actuators\[0\] = 0\.0: x must lie strictly inside \(0, 1\)"),
        # the position is quoted as the float it was read as
        ({"sensors": [2]}, r"^sensors\[0\] = 2\.0: x must lie strictly inside \(0, 1\)"),
        ({"disturbances": [1.2]}, r"^disturbances\[0\] = 1\.2: x must lie strictly inside"),
        ({"performance": [1.2]}, r"^performance\[0\] = 1\.2: x must lie strictly inside"),
        ({"actuators": [0.5]}, "^actuators" + NODAL + "the actuator cannot move that mode; "),
        (
            {"disturbances": [0.5]},
            "^disturbances" + NODAL + "the disturbance cannot excite that mode; ",
        ),
        ({"sensors": [0.5]}, "^sensors" + NODAL + "the sensor cannot see that mode; "),
        (
            {"performance": [0.5]},
            "^performance" + NODAL + "the performance output cannot see that mode; ",
        ),
        (
            {"performance_output": "accel"},
            r"^performance_output must be one of 'position', 'rate', got 'accel'",
        ),
        ({"zeta": [0.01, 0.02]}, r"^zeta must be a damping ratio >= 0 \(one, or one per mode\)"),
        ({"zeta": [0.01, np.nan, 0.01]}, r"^zeta must be a damping ratio >= 0"),
        ({"omega_1": 0.0}, r"^omega_1 must be a finite number > 0, got 0\.0"),
        ({"n_modes": 0}, r"^n_modes must be an integer >= 1, got 0"),
        ({"n_modes": True}, r"^n_modes must be an integer >= 1, got True"),
    ],
)
def test_bad_beam_arguments_are_refused_by_name(kwargs, match):
    args = {"n_modes": 3, **BEAM, **kwargs}
    with pytest.raises(ValueError, match=match):
        pinned_beam(args.pop("n_modes"), **args)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (
            {"actuators": [[0.3, 0.4, 0.5]]},
            r"^actuators must be a non-empty list of points \[x, y\], got \[\[0\.3, 0\.4, 0\.5\]\]",
        ),
        ({"actuators": [[1.5, 0.5]]}, r"^actuators\[0\] = \[1\.5, 0\.5\]: x must lie strictly"),
        ({"sensors": [[0.5, 1.4]]}, r"^sensors\[0\] = \[0\.5, 1\.4\]: y must lie strictly inside"),
        ({"aspect": 0.0}, r"^aspect must be a finite number > 0, got 0\.0"),
        ({"omega_1": -1.0}, r"^omega_1 must be a finite number > 0, got -1\.0"),
    ],
)
def test_bad_plate_arguments_are_refused_by_name(kwargs, match):
    with pytest.raises(ValueError, match=match):
        plate(3, **{**PLATE, **kwargs})


def test_the_tolerance_itself_is_nodal():
    # |phi| <= NODAL_TOL * peak is nodal, the boundary included
    with pytest.raises(ValueError, match="nodal line of mode 1"):
        _check_nodal("p", (np.array([[NODAL_TOL * 2.0]]), np.array([0.1])), ["1"], "w", 2.0)
    above = NODAL_TOL * 2.0 * (1 + 1e-12)
    _check_nodal("p", (np.array([[above]]), np.array([0.1])), ["1"], "w", 2.0)


def _x_near(r):
    """x near the pinned edge with sin(pi x) = r."""
    return float(np.arcsin(r) / np.pi)


# r = |phi| / peak: 10 % either side of NODAL_TOL (sin and arcsin round at 1e-16 relative)
@pytest.mark.parametrize("ratio", [0.9, 1.1])
def test_beam_point_is_nodal_below_the_tolerance_of_its_peak(ratio):
    # one-mode beam, peak sqrt(2): sqrt(2) sin(pi x) = sqrt(2) r
    args = {"zeta": 0.01, "actuators": [_x_near(ratio * NODAL_TOL)], "sensors": [0.5]}
    if ratio < 1:
        with pytest.raises(ValueError, match=r"actuators\[0\].*nodal line of mode 1"):
            pinned_beam(1, **args)
    else:
        m = pinned_beam(1, **args)
        np.testing.assert_allclose(m.b_u[0, 0], np.sqrt(2) * ratio * NODAL_TOL, rtol=1e-9)


@pytest.mark.parametrize("ratio", [0.9, 1.1])
def test_plate_point_is_nodal_below_the_tolerance_of_its_peak(ratio):
    # one-mode plate of aspect 4, peak 2 / sqrt(4) = 1, at y = 2: phi = sin(pi x) = r
    args = {"aspect": 4.0, "zeta": 0.01, "sensors": [[0.5, 2.0]]}
    args["actuators"] = [[_x_near(ratio * NODAL_TOL), 2.0]]
    if ratio < 1:
        with pytest.raises(ValueError, match=r"actuators\[0\].*nodal line of mode \(1, 1\)"):
            plate(1, **args)
    else:
        p = plate(1, **args)
        np.testing.assert_allclose(p.b_u[0, 0], ratio * NODAL_TOL, rtol=1e-9)


@pytest.mark.parametrize("n", [1, 3])
def test_position_and_rate_outputs_fill_the_documented_coefficients(n):
    i = np.arange(1, n + 1)[:, None]
    phi = lambda x: np.sqrt(2) * np.sin(i * np.pi * np.asarray(x)[None, :])  # noqa: E731
    s, p = [0.4519, 0.2713], [0.618]
    m = pinned_beam(
        n, zeta=0.01, actuators=[0.3137], sensors=s, sensor="position", performance=p,
        performance_output="position",
    )  # fmt: skip
    # a position output reads q only: c_q = phi at the point (closed form, a few ulps)
    np.testing.assert_allclose(m.c_yq, phi(s).T, rtol=1e-14)
    np.testing.assert_array_equal(m.c_yqd, 0.0)
    np.testing.assert_allclose(m.c_zq, phi(p).T, rtol=1e-14)
    np.testing.assert_array_equal(m.c_zqd, 0.0)
    assert m.Cy.shape == (2, 2 * n) and m.Cz.shape == (1, 2 * n)
    r = pinned_beam(n, zeta=0.01, actuators=[0.3137], sensors=s, performance=p)  # rate defaults
    np.testing.assert_array_equal(r.c_yq, 0.0)
    np.testing.assert_allclose(r.c_yqd, phi(s).T, rtol=1e-14)
    np.testing.assert_array_equal(r.c_zq, 0.0)
    np.testing.assert_allclose(r.c_zqd, phi(p).T, rtol=1e-14)
