"""Kill test (docs/mutation.md) and the fix of ``loop_args._default_u0`` for bounds near the
largest float: the default start of a bounded input that does not hold zero strictly inside is
the midpoint of its bounds, an interior point (the dummy input needs one: ``OCP.step_unknowns``
refuses a point on a bound).  ``0.5 (lo + hi)`` overflows to infinity when ``lo + hi`` exceeds
the largest float, and the start then fell back to ``lo``, on the bound."""

import types

import numpy as np
import pytest

from gncrepro.rhc.loop_args import _default_u0

HUGE = [(1e308, 1.7e308), (-1.7e308, -1e308), (1.5e308, np.finfo(float).max)]


@pytest.mark.parametrize("b", HUGE)
def test_the_start_of_huge_bounds_is_their_midpoint(b):
    u = _default_u0(types.SimpleNamespace(nu=2, u_bounds=[None, b]))
    lo, hi = b
    assert u[0] == 0.0 and lo < u[1] < hi  # strictly inside
    # the midpoint, lo + (hi - lo) / 2 (no overflow: lo and hi have one sign), to rounding
    assert u[1] == pytest.approx(lo + (hi - lo) / 2, rel=1e-15)
