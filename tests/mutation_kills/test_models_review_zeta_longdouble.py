"""The damping ratios of ``pinned_beam`` and ``plate`` are checked as given, also in extended
precision (``numpy.longdouble``; a review of tests/equivalent_mutants.md, which argued that
their float64 conversion makes no difference, and the defect it found).

- A negative damping ratio is refused by name even where float64 rounds it to ``-0.0``
  (``longdouble(-1e-400)``: before the fix it was accepted, a damping ratio of ``-0.0``);
- one beyond float64's range (``longdouble(1e400)``, finite in extended precision) is refused
  by the same check, with the same message, as an infinite one;
- longdouble values that are float64 numbers give the float64 model.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.models.structures import pinned_beam, plate

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)
MESSAGE = r"^zeta must be a damping ratio >= 0 \(one, or one per mode\)"


def _beam(zeta):
    return pinned_beam(2, zeta=zeta, actuators=[0.3], sensors=[0.3])


def _plate(zeta):
    return plate(2, aspect=1.3, zeta=zeta, actuators=[[0.3, 0.4]], sensors=[[0.3, 0.4]])


@pytest.mark.parametrize("build", [_beam, _plate])
def test_longdouble_damping_ratios(build):
    for zeta in (LD("-1e-400"), [0.01, LD("-1e-400")], np.array([0.01, LD("-1e-400")])):
        with pytest.raises(ValueError, match=MESSAGE):
            build(zeta)
    with np.errstate(over="ignore"):  # the cast of 1e400 to float64 overflows (to inf)
        for zeta in ([0.01, LD("1e400")], np.array([LD("1e400"), 0.02])):
            with pytest.raises(ValueError, match=MESSAGE):
                build(zeta)
    got, ref = build(np.array([0.01, 0.02], dtype=LD)), build(np.array([0.01, 0.02]))
    assert got.zeta.dtype == np.float64
    np.testing.assert_array_equal(got.zeta, ref.zeta)
    np.testing.assert_array_equal(got.A, ref.A)
    np.testing.assert_array_equal(build(0.0).zeta, [0.0, 0.0])  # zero damping is admitted
