"""``loop_margins._imag_axis``'s documented test, ``|Re v| <= tol max(scale, |v|)`` with the
default ``tol = 1e-6``, at its boundary and on both sides of the ``max`` (mutation kills)."""

from __future__ import annotations

import numpy as np

from gncrepro.lq.loop_margins import _imag_axis


def test_the_axis_test_and_its_default_tolerance():
    # |v| = 1e-6 < scale = 1: the threshold is 1e-6 * 1 exactly, inclusive
    np.testing.assert_array_equal(_imag_axis(np.array([1e-6 + 0j]), 1.0), [0.0])
    # scale 10 > |v|: threshold 1e-5, so Re = 2e-6 is on the axis
    np.testing.assert_array_equal(_imag_axis(np.array([2e-6 + 3j]), 10.0), [3.0])
    # |v| = 10 > scale = 1: threshold 1e-6 * |v| ~ 1e-5
    np.testing.assert_array_equal(_imag_axis(np.array([5e-6 - 10j]), 1.0), [10.0])
    # far from the axis, for the default tolerance; and non-finite values dropped
    v = np.array([0.5 + 1j, -2e-6 + 1j, np.inf + 1j, np.nan + 0j, -1e-7 - 2j])
    np.testing.assert_array_equal(_imag_axis(v, 1.0), [2.0])
    # an explicit tolerance
    np.testing.assert_array_equal(_imag_axis(np.array([0.5 + 1j]), 1.0, tol=0.5), [1.0])
