"""``loop_margins._refine_roots``: the accuracy of the refinement, the tangency bound and the
relative merge tolerance, on functions with known roots (mutation kills; the contract is stated
in ``test_lq_refine_roots.py``).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.loop_margins import _refine_roots


def test_roots_are_refined_to_brents_tolerance():
    # f = cbrt(w - r): Brent's interpolation steps gain little on it, so the result's error
    # is of the order of the stopping tolerance xtol + rtol |r| = 1e-14 + 1e-13 / 3
    r = 1.0 / 3.0

    def f(w):
        return np.cbrt(np.asarray(w, dtype=float) - r)

    for grid in ([0.0, 1.0], [0.1, 0.9], [0.3, 2.0]):
        got = _refine_roots(f, [], np.array(grid))
        assert len(got) == 1
        assert abs(got[0] - r) <= 1e-14 + 1e-13 * r


def test_a_tangency_at_the_bound_is_kept():
    # f = (w - 2)^2 + 1e-9 > 0: no sign change anywhere; f(2) = 1e-9 exactly, the
    # documented bound (inclusive): the candidate itself is kept
    def f(w):
        return (np.asarray(w, dtype=float) - 2.0) ** 2 + 1e-9

    assert _refine_roots(f, [2.0], np.array([1.0, 3.0])) == [2.0]


def _two_roots(r1, r2):
    def f(w):
        w = np.asarray(w, dtype=float)
        return (w - r1) * (w - r2)

    return f


def test_merge_tolerance_is_relative_above_one_and_absolute_below():
    # roots 5e-7 apart at 1000: within 1e-9 * 1000, merged into one
    r1, r2 = 1000.0, 1000.0 + 5e-7
    got = _refine_roots(_two_roots(r1, r2), [], np.array([999.0, r1 + 2.5e-7, 1001.0]))
    assert len(got) == 1 and abs(got[0] - r1) < 1e-9
    # roots 1.5e-9 apart at 0.5: more than the absolute 1e-9 there, both kept
    r1, r2 = 0.5, 0.5 + 1.5e-9
    got = _refine_roots(_two_roots(r1, r2), [], np.array([0.4, r1 + 0.75e-9, 0.6]))
    assert len(got) == 2
    # refined to brentq's 1e-14 + 1e-13 |r| (a simple root of a quadratic)
    np.testing.assert_allclose(got, [r1, r2], rtol=0, atol=2e-13)
