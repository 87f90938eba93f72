"""The structure families: frequencies, shapes, modal form and refused positions."""

import numpy as np
import pytest

from gncrepro.linsys import modal_spacing
from gncrepro.models.structures import pinned_beam, plate, plate_modes, structure_from_dict


def test_beam_frequencies_and_coefficients_are_the_closed_form():
    m = pinned_beam(7, zeta=0.01, actuators=[0.3137], sensors=[0.4519], omega_1=2.0)
    i = np.arange(1, 8)
    np.testing.assert_allclose(m.omega, 2.0 * i**2, rtol=0, atol=0)  # exact: i^2 times 2
    np.testing.assert_allclose(m.b_u[:, 0], np.sqrt(2) * np.sin(i * np.pi * 0.3137), rtol=1e-15)
    # rate sensor: velocity coefficients only; performance defaults to the sensor (rate)
    np.testing.assert_array_equal(m.c_yq, 0.0)
    np.testing.assert_allclose(m.c_yqd[0], np.sqrt(2) * np.sin(i * np.pi * 0.4519), rtol=1e-15)
    np.testing.assert_array_equal(m.c_zqd, m.c_yqd)
    # disturbances default to the actuators
    np.testing.assert_array_equal(m.b_w, m.b_u)


def test_beam_spacing_in_half_power_bandwidths_is_one_over_zeta_i():
    # nearest neighbour of mode i (i >= 2) is i - 1: spacing (2i - 1), bandwidth 2 zeta i^2
    m = pinned_beam(50, zeta=0.005, actuators=[0.3137], sensors=[0.4519])
    i = np.arange(2, 51)
    np.testing.assert_allclose(modal_spacing(m.omega, m.zeta)[1:], (2 * i - 1) / (0.01 * i**2))


def test_plate_modes_are_sorted_and_nearly_repeated_near_a_square():
    jk, w = plate_modes(30, aspect=1.1)
    assert np.all(np.diff(w) >= 0) and tuple(jk[0]) == (1, 1) and w[0] == 1.0
    # (1, 2) and (2, 1): j^2 + (k/1.1)^2 over the fundamental's 1 + 1/1.21
    lam = lambda j, k: (j**2 + (k / 1.1) ** 2) / (1 + 1 / 1.21)  # noqa: E731
    assert w[1] == pytest.approx(lam(1, 2), rel=1e-15) and w[2] == pytest.approx(lam(2, 1))
    p = plate(100, aspect=1.1, zeta=0.005, actuators=[[0.3137, 0.4519]], sensors=[[0.618, 0.2361]])
    assert np.min(modal_spacing(p.omega, p.zeta)) < 0.2  # modally dense at 100 modes


def test_plate_shape_is_normalised_to_unit_modal_mass():
    # 2/sqrt(aspect) sin(j pi x) sin(k pi y / aspect) squared integrates to 1 over the plate
    aspect = 1.3
    x = (np.arange(400) + 0.5) / 400
    y = aspect * (np.arange(400) + 0.5) / 400
    X, Y = np.meshgrid(x, y, indexing="ij")
    phi = 2 / np.sqrt(aspect) * np.sin(2 * np.pi * X) * np.sin(3 * np.pi * Y / aspect)
    assert np.sum(phi**2) * (1 / 400) * (aspect / 400) == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"actuators": [0.31]}, r"actuators\[0\] = 0.31 lies on a nodal line of mode 100"),
        ({"sensors": [0.5]}, r"sensors\[0\] = 0.5 lies on a nodal line of mode 2"),
        ({"actuators": [1.0]}, r"actuators\[0\] = 1.0: x must lie strictly inside"),
        ({"sensors": [-0.2]}, r"sensors\[0\].*strictly inside"),
        ({"sensor": "acceleration"}, "sensor must be one of 'position', 'rate'"),
        ({"zeta": -0.1}, "zeta must be a damping ratio"),
    ],
)
def test_bad_beam_parameters_are_named(kwargs, match):
    args = {"zeta": 0.005, "actuators": [0.3137], "sensors": [0.4519], **kwargs}
    with pytest.raises(ValueError, match=match):
        pinned_beam(200, **args)


def test_plate_nodal_line_names_the_mode_pair():
    with pytest.raises(ValueError, match=r"nodal line of mode \(2, 1\)"):
        plate(10, aspect=1.1, zeta=0.01, actuators=[[0.3137, 0.4519]], sensors=[[0.5, 0.3]])
    with pytest.raises(ValueError, match="y must lie strictly inside"):
        plate(10, aspect=1.1, zeta=0.01, actuators=[[0.3, 1.2]], sensors=[[0.618, 0.2361]])


def test_structure_from_dict_rejects_an_unknown_kind():
    with pytest.raises(ValueError, match="kind must be 'beam' or 'plate'"):
        structure_from_dict({"kind": "shell", "zeta": 0.01}, 5)


@pytest.mark.parametrize(
    "build, name",
    [
        (lambda pts: pinned_beam(3, zeta=0.01, actuators=pts, sensors=[0.3]), "actuators"),
        (
            lambda pts: plate(3, aspect=1.3, zeta=0.01, actuators=[[0.3, 0.4]], sensors=pts),
            "sensors",
        ),
    ],
)
@pytest.mark.parametrize("points", [[[0.1], [0.2, 0.3]], [0.1, [0.2]]])
def test_ragged_points_are_refused_by_name(build, name, points):
    # numpy's own message ("inhomogeneous shape") names no argument
    with pytest.raises(ValueError, match=rf"^{name} must be a non-empty list of"):
        build(points)
