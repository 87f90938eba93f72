"""``loop_margins._refine_roots``: an end at which ``f`` is exactly 0 counts as a bracket (the
documented contract since commit 3233a27), also when the other end is positive and the zero
end is the last grid point or the outer end of a candidate's window; and the merge tolerance
``1e-9 max(1, |q|)`` includes its bound (mutation kills).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.loop_margins import _refine_roots


def test_a_zero_at_the_last_grid_point_after_a_positive_value_is_a_root():
    # f = 2 - w on the grid [1, 2]: f(1) = 1 > 0, f(2) = 0 exactly; the only cell has a zero
    # end, so it is a bracket and w = 2 a root (no candidate, no later cell to catch it)
    def f(w):
        return 2.0 - np.asarray(w, dtype=float)

    assert _refine_roots(f, [], np.array([1.0, 2.0])) == [2.0]


def test_a_zero_at_the_outer_end_of_a_window_is_a_root():
    # f = max(r - w, 0) with r = w0 (1 + 1e-9) exactly, the outer end of the first window:
    # f > 0 at its inner end and 0 at r, so the first window is a bracket and brentq stops at
    # the zero end r; f(w0) = 2e-9 > 1e-9 rules out the tangency branch, and f > 0 on the grid
    w0 = 2.0
    r = w0 * (1 + 1e-9)

    def f(w):
        return np.maximum(r - np.asarray(w, dtype=float), 0.0)

    got = _refine_roots(f, [w0], np.array([0.5, 0.6]))
    assert len(got) == 1
    assert abs(got[0] - r) <= 1e-14 + 1e-13 * r  # brentq's tolerance on a root of the window


def test_roots_exactly_the_merge_tolerance_apart_are_one():
    # f = w (w - 1e-9) is exactly 0 at the grid points 0 and 1e-9, both roots; their distance
    # 1e-9 is the documented merge tolerance 1e-9 max(1, |q|) at q = 0 (inclusive): one root
    def f(w):
        w = np.asarray(w, dtype=float)
        return w * (w - 1e-9)

    assert _refine_roots(f, [], np.array([0.0, 1e-9, 1.0])) == [0.0]
