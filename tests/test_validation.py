"""The shared argument checks (src/gncrepro/validation.py): what numpy would coerce silently is
refused by the argument's name before any work."""

import numpy as np
import pytest

from gncrepro.validation import finite_values, real_array, refuse_non_numbers


@pytest.mark.parametrize(
    "value, kind",
    [
        (True, "booleans"),
        (np.True_, "booleans"),
        (np.array([True, False]), "booleans"),
        ([True, 2.0], "booleans"),  # numpy makes this [1.0, 2.0] without a word
        ([[1.0, 2.0], [np.False_, 3.0]], "booleans"),  # nested, numpy's own bool
        ((1.0, 2.0, (True,)), "booleans"),  # ragged as well
        ("1e3", "strings"),
        (["1", 2.0], "strings"),
        (b"1", "bytes"),
        (np.array([object()]), "objects"),
    ],
)
def test_booleans_strings_and_objects_are_refused_by_name(value, kind):
    with pytest.raises(ValueError, match=rf"^u_max must hold real numbers .* {kind}"):
        refuse_non_numbers("u_max", value)
    with pytest.raises(ValueError, match=r"^u_max "):
        real_array("u_max", value)


@pytest.mark.parametrize("value", [1, 2.5, [1, 2.0], ((1.0, 2), (3, 4.0)), np.arange(3), []])
def test_numbers_pass(value):
    refuse_non_numbers("x", value)  # no error
    np.testing.assert_array_equal(real_array("x", value, allow_empty=True), np.asarray(value))


@pytest.mark.parametrize("value", [[1.0, [2.0, 3.0]], [[1.0], [2.0, 3.0]]])
def test_a_ragged_value_is_refused_by_name_not_by_numpy(value):
    with pytest.raises(ValueError, match=r"^x must be a real numeric array"):
        real_array("x", value)


def test_a_complex_value_is_refused_by_name():
    with pytest.raises(ValueError, match=r"^x must be real, got a complex array"):
        real_array("x", [1.0, 2j])


def test_requested_poles_with_a_boolean_are_refused():
    with pytest.raises(ValueError, match=r"^poles must hold real numbers .* booleans"):
        finite_values("poles", [-1.0 + 1j, True])
    np.testing.assert_array_equal(finite_values("poles", [-1 + 1j, -2]), [-1 + 1j, -2])
