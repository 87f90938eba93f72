"""``InputPlant`` refuses booleans, strings and bytes as limits, as its gain's check does (a
defect found by kill-checking: ``InputPlant(low="1")`` and ``InputPlant(low=True)`` were
accepted and silently converted to ``1.0``; the docstring allows a number, a list of numbers
or ``None``)."""

import numpy as np
import pytest

from gncrepro.rhc import InputPlant


@pytest.mark.parametrize("value", ["1", ["1", 2.0], True, [True, False], b"1", np.bool_(True)])
@pytest.mark.parametrize("name", ["low", "high"])
def test_limits_that_are_not_numbers_are_refused_by_name(name, value):
    with pytest.raises(ValueError, match=f"^InputPlant: {name} must be a number, a list of"):
        InputPlant(**{name: value})


def test_numbers_are_still_accepted():
    p = InputPlant(low=[0, np.float64(-1.5)], high=np.int64(3))
    np.testing.assert_array_equal(p.limits(2), [1.0, 0.0, 3.0, -1.5, 3.0])
