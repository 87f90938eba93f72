"""``frequency_grid``'s documented contract, counted point by point (mutation kills).

For eigenvalue magnitudes ``m_min .. m_max`` the grid is the ``points``-point log grid from
``m_min / 100`` to ``m_max * 100``, plus each eigenvalue's ``|imag|`` and magnitude inside that
range, plus ``0`` when ``zero``; sorted and unique.  ``1e-3 .. 1e3`` when every eigenvalue is 0.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.loop_margins import frequency_grid


def _expected(ev, points, zero):
    ev = np.asarray(ev, dtype=complex).ravel()
    mags = np.abs(ev)[np.abs(ev) > 0]
    lo, hi = (mags.min() / 100, mags.max() * 100) if mags.size else (1e-3, 1e3)
    base = np.logspace(np.log10(lo), np.log10(hi), points)
    extra = [x for x in np.concatenate([np.abs(ev.imag), np.abs(ev)]) if lo < x < hi]
    return base, extra, lo, hi


def test_default_grid_of_one_lightly_damped_pair_and_a_real_pole():
    ev = [-0.01 + 2j, -0.01 - 2j, -0.5]
    w = frequency_grid(ev)
    base, extra, lo, hi = _expected(ev, 1500, True)
    # lo = 0.5 / 100, hi = |-0.01 + 2j| * 100 (two decades beyond: the docstring)
    assert lo == pytest.approx(0.005, rel=1e-15) and hi == pytest.approx(200.0025, rel=1e-6)
    assert w[0] == 0.0  # zero=True by default
    # the log grid's ends (rounding of logspace's power: 1e-14 relative)
    assert w[1] == pytest.approx(lo, rel=1e-14) and w[-1] == pytest.approx(hi, rel=1e-14)
    # the features: 2 (the imaginary part), |-0.01 + 2j| and 0.5 (magnitudes), exactly
    for x in (2.0, abs(-0.01 + 2j), 0.5):
        assert x in w
    assert np.all(np.diff(w) > 0)  # sorted, unique
    # 1500 log points, the three features (0.5 is the log grid's first point / 100 * 100:
    # not a log point), and 0: counted
    assert w.size == np.unique(np.concatenate([base, extra, [0.0]])).size
    assert 1500 + 1 <= w.size <= 1500 + 1 + 3


@pytest.mark.parametrize("points", [7, 40])
def test_points_and_zero_options(points):
    ev = np.array([[-1.0 + 3.0j], [-1.0 - 3.0j]])  # any shape: raveled
    w = frequency_grid(ev, points=points, zero=False)
    base, extra, lo, hi = _expected(ev, points, False)
    assert w[0] > 0 and 0.0 not in w
    np.testing.assert_array_equal(w, np.unique(np.concatenate([base, extra])))
    assert np.isin(base, w).all() and 3.0 in w and abs(-1 + 3j) in w


def test_two_sets_set_the_range_together():
    w = frequency_grid([-0.1], [-50.0 + 0j], points=30)
    # range from both sets: 0.1 / 100 .. 50 * 100 (logspace ends: 1e-14 relative)
    assert w[1] == pytest.approx(1e-3, rel=1e-14) and w[-1] == pytest.approx(5e3, rel=1e-14)
    assert 0.1 in w and 50.0 in w


def test_zero_eigenvalues_are_ignored_for_the_range():
    w = frequency_grid([0.0, -2.0], points=20)
    assert w[1] == pytest.approx(0.02, rel=1e-14) and w[-1] == pytest.approx(200.0, rel=1e-14)
    w0 = frequency_grid([0.0, 0.0], points=20)  # every eigenvalue 0: 1e-3 .. 1e3
    assert w0[0] == 0.0 and w0.size == 21
    assert w0[1] == pytest.approx(1e-3, rel=1e-14) and w0[-1] == pytest.approx(1e3, rel=1e-14)


def test_real_eigenvalues_add_no_zero_frequency_when_zero_is_false():
    w = frequency_grid([-0.4, -2.0 + 1.0j, -2.0 - 1.0j], points=10, zero=False)
    # the real eigenvalue's imaginary part (0) is below the range: not a feature
    assert w[0] > 0 and 0.0 not in w
    assert w[0] == pytest.approx(0.004, rel=1e-14)  # 0.4 / 100


def test_single_precision_eigenvalues_give_the_double_grid():
    ev32 = np.array([-0.3 + 1.7j, -0.3 - 1.7j, -0.07], dtype=np.complex64)
    r32 = np.array([-0.3, -0.07], dtype=np.float32)
    # documented complex conversion (dtype=complex): the grid of the same numbers in double
    np.testing.assert_array_equal(frequency_grid(ev32), frequency_grid(ev32.astype(complex)))
    np.testing.assert_array_equal(frequency_grid(r32), frequency_grid(r32.astype(complex)))
    assert frequency_grid(r32).dtype == np.float64
