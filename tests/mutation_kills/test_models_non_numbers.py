"""The structure families refuse a boolean, a string, an object or a complex value where a real
number is meant, by the argument's name, as :func:`gncrepro.models.modal.modal_model` does
(numpy would read ``True`` as 1.0 and ``"0.3"`` as 0.3 and drop an imaginary part: before the
fix ``pinned_beam(3, zeta=True, ...)`` built a plant with a damping ratio of 1, string positions
were read as numbers and complex ones lost their imaginary part with only a warning)."""

from __future__ import annotations

import pytest

from gncrepro.models.structures import pinned_beam, plate

BEAM = {"zeta": 0.01, "actuators": [0.3137], "sensors": [0.4519]}
PLATE = {"aspect": 1.3, "zeta": 0.01, "actuators": [[0.3137, 0.4519]], "sensors": [[0.618, 0.2]]}


@pytest.mark.parametrize(
    "name, value",
    [
        ("zeta", True),
        ("zeta", [True, False, True]),
        ("zeta", "0.01"),
        ("actuators", ["0.3137"]),
        ("sensors", [True]),
        ("disturbances", ["0.25"]),
        ("performance", [None]),
        ("omega_1", "2"),
        ("omega_1", True),
        ("zeta", [0.01 + 0.5j] * 3),
        ("zeta", 0.01 + 0j),
        ("actuators", [0.3137 + 0.2j]),
        ("performance", [0.25 + 0j]),
        ("omega_1", 2 + 1j),
    ],
)
def test_beam_refuses_a_non_number_by_name(name, value):
    with pytest.raises(ValueError, match=f"^{name} must (hold real numbers|be real, got)"):
        pinned_beam(3, **{**BEAM, name: value})


@pytest.mark.parametrize(
    "name, value",
    [
        ("aspect", True),
        ("aspect", "1.3"),
        ("aspect", 1.3 + 0j),
        ("actuators", [["0.3", "0.4"]]),
        ("sensors", [[0.618 + 0j, 0.2]]),
        ("zeta", [True] * 3),
    ],
)
def test_plate_refuses_a_non_number_by_name(name, value):
    with pytest.raises(ValueError, match=f"^{name} must (hold real numbers|be real, got)"):
        plate(3, **{**PLATE, name: value})
