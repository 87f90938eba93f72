"""The structure families refuse a boolean, a string or an object where a number is meant, by
the argument's name, as :func:`gncrepro.models.modal.modal_model` does (numpy would read
``True`` as 1.0 and ``"0.3"`` as 0.3: before the fix ``pinned_beam(3, zeta=True, ...)`` built a
plant with a damping ratio of 1, and string positions were read as numbers)."""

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
    ],
)
def test_beam_refuses_a_non_number_by_name(name, value):
    with pytest.raises(ValueError, match=f"^{name} must hold real numbers"):
        pinned_beam(3, **{**BEAM, name: value})


@pytest.mark.parametrize(
    "name, value",
    [("aspect", True), ("aspect", "1.3"), ("actuators", [["0.3", "0.4"]]), ("zeta", [True] * 3)],
)
def test_plate_refuses_a_non_number_by_name(name, value):
    with pytest.raises(ValueError, match=f"^{name} must hold real numbers"):
        plate(3, **{**PLATE, name: value})
