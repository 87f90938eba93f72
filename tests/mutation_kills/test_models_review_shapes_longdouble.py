"""The closed-form mode shapes of the beam and the plate take extended-precision
(``numpy.longdouble``) positions as the float64 positions of the same values (mutation kills,
review of tests/equivalent_mutants.md).

``beam_shapes`` and ``plate_shapes`` convert the positions to float64, so a longdouble array
holding float64 values gives the float64 shapes bit for bit (left unconverted, the sines would
be evaluated in extended precision and returned as longdouble). The values are checked against
the closed forms evaluated by ``math.sin`` too.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gncrepro.models.structures import beam_shapes, plate_shapes

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)


def test_beam_shapes_of_longdouble_positions():
    x = np.linspace(0.03, 0.97, 11)
    got = beam_shapes(4, x.astype(LD))
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, beam_shapes(4, x))
    ref = [[math.sqrt(2.0) * math.sin(i * math.pi * xi) for xi in x] for i in range(1, 5)]
    # the same formula in another library: a few ulps of the sine's argument
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-14)


def test_plate_shapes_of_longdouble_points():
    aspect = 1.7
    jk = np.array([[1, 1], [2, 1], [1, 2], [3, 2]])
    pts = np.column_stack([np.linspace(0.05, 0.9, 7), np.linspace(0.1, 1.6, 7)])
    got = plate_shapes(jk, aspect, pts.astype(LD))
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, plate_shapes(jk, aspect, pts))
    ref = [
        [
            2.0 / math.sqrt(aspect) * math.sin(j * math.pi * x) * math.sin(k * math.pi * y / aspect)
            for x, y in pts
        ]
        for j, k in jk
    ]
    # the same formula in another library: a few ulps of the sines' arguments
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-14)
