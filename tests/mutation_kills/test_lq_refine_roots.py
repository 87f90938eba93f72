"""``loop_margins._refine_roots`` on functions with known roots (mutation kills).

Its docstring's contract: the roots of a real ``f(w)`` at the sign changes of ``f`` on the grid
and near the candidates (bracketed within a relative 1e-9, 1e-6 or 1e-3 window, refined by
Brent's method), a candidate ``<= 0`` standing for ``w = 0`` (a root there if ``|f(0)| <= 1e-9``,
none if ``f`` raises ``LinAlgError`` there), an unbracketed candidate kept as a tangency if
``|f(w0)| <= 1e-9``; duplicates within ``1e-9 max(1, |w|)`` merged; sorted floats.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.loop_margins import _refine_roots

XTOL = 1e-12  # brentq's xtol=1e-14, rtol=1e-13 on roots of order 1-10: 1e-12 covers it


def _poly(*roots):
    def f(w):
        w = np.asarray(w, dtype=float)
        out = np.ones_like(w)
        for r in roots:
            out = out * (w - r)
        return out

    return f


def test_sign_changes_on_the_grid():
    f = _poly(1.0, 3.0)
    got = _refine_roots(f, [], np.array([0.5, 2.0, 5.0]))
    assert all(type(r) is float for r in got)
    np.testing.assert_allclose(got, [1.0, 3.0], rtol=0, atol=XTOL)


@pytest.mark.parametrize("offset", [3e-10, 3e-7, 3e-4])
def test_a_candidate_is_bracketed_in_its_window(offset):
    root = 1.2345
    f = _poly(root)
    grid = np.array([2.0, 3.0])  # no sign change there
    got = _refine_roots(f, [root * (1 + offset)], grid)
    assert len(got) == 1
    assert got[0] == pytest.approx(root, abs=XTOL)


def test_a_candidate_outside_every_window_is_not_a_root():
    f = _poly(1.2345)
    assert _refine_roots(f, [1.2345 * 1.01], np.array([2.0, 3.0])) == []


def test_duplicates_are_merged_and_the_result_sorted():
    f = _poly(4.0, 1.5)
    grid = np.array([1.0, 2.0, 3.0, 5.0])
    got = _refine_roots(f, [4.0 * (1 + 1e-7), 1.5 * (1 - 1e-5)], grid)
    np.testing.assert_allclose(got, [1.5, 4.0], rtol=0, atol=XTOL)
    assert len(got) == 2


def test_close_distinct_roots_are_kept_and_near_duplicates_merged():
    f = _poly(1.0, 1.0 + 1e-7)  # 1e-7 apart: more than the 1e-9 merge tolerance
    got = _refine_roots(f, [], np.array([0.5, 1.0 + 5e-8, 2.0]))
    assert len(got) == 2
    # roots found from two grid brackets: merge tolerance is absolute 1e-9 below |w| = 1
    g = _poly(1e-3)
    got = _refine_roots(g, [1e-3 * (1 + 4e-7)], np.array([1e-4, 1e-2]))
    assert len(got) == 1 and got[0] == pytest.approx(1e-3, abs=1e-15)


def test_candidates_at_or_below_zero_stand_for_w_equal_zero():
    f = _poly(0.0, 2.0)  # a root at 0
    got = _refine_roots(f, [0.0, -1.0], np.array([1.0, 3.0]))
    assert got[0] == 0.0 and got[1] == pytest.approx(2.0, abs=XTOL) and len(got) == 2
    g = _poly(2.0)  # f(0) = -2: no root at 0
    got = _refine_roots(g, [0.0], np.array([1.0, 3.0]))
    np.testing.assert_allclose(got, [2.0], rtol=0, atol=XTOL)

    def singular_at_zero(w):
        w = np.asarray(w, dtype=float)
        if np.any(w == 0):
            raise np.linalg.LinAlgError("singular")
        return w - 2.0

    got = _refine_roots(singular_at_zero, [0.0], np.array([1.0, 3.0]))
    np.testing.assert_allclose(got, [2.0], rtol=0, atol=XTOL)


def test_a_tangency_is_kept_only_on_the_curve():
    f = _poly(2.0, 2.0)  # touches zero at 2 without a sign change
    grid = np.array([1.0, 3.0])
    assert _refine_roots(f, [2.0], grid) == [2.0]
    assert _refine_roots(f, [2.0 * (1 + 1e-3)], grid) == []  # f = 4e-6 > 1e-9 there
    # a candidate within the smallest window of a tangency: f(w0) <= 1e-9 keeps w0 itself
    w0 = 2.0 + 1e-5
    assert _refine_roots(f, [w0], grid) == [w0]


def test_a_small_positive_candidate_is_refined_not_taken_for_zero():
    f = _poly(0.5)
    got = _refine_roots(f, [0.5 * (1 + 1e-7)], np.array([2.0, 3.0]))
    assert len(got) == 1 and got[0] == pytest.approx(0.5, abs=XTOL)


def test_the_root_at_zero_tolerance_is_one_e_minus_nine():
    grid = np.array([2.0, 3.0])
    # |f(0)| = 1e-9 exactly (the documented bound, inclusive): a root at 0; f > 0 on (0, 1]
    assert _refine_roots(lambda w: np.asarray(w) ** 2 + 1e-9, [0.0], grid) == [0.0]
    assert _refine_roots(lambda w: np.asarray(w) ** 2 + 5e-10, [0.0], grid) == [0.0]
    # |f(0)| = 0.5: none (and the other root, 0.5, is not bracketed from w = 0)
    assert _refine_roots(_poly(0.5), [0.0], grid) == []


def test_candidates_after_a_zero_candidate_are_still_refined():
    f = _poly(0.0, 1.2345)  # f > 0 on the grid: no sign change there
    got = _refine_roots(f, [0.0, 1.2345 * (1 + 1e-7)], np.array([2.0, 3.0]))
    assert got[0] == 0.0 and len(got) == 2
    assert got[1] == pytest.approx(1.2345, abs=XTOL)


def test_the_window_is_symmetric_about_the_candidate():
    """Roots 1 and 1.5; a candidate 1e-10 above 1: the smallest window ``w0 (1 -+ 1e-9)``
    brackets 1 alone and Brent's method returns it to ``xtol``, not the candidate itself."""
    f = _poly(1.0, 1.5)
    got = _refine_roots(f, [1.0 + 1e-10], np.array([5.0, 6.0]))
    assert len(got) == 1 and abs(got[0] - 1.0) <= XTOL
