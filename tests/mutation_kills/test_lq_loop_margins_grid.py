"""``loop_margins`` (margins from a loop response on a grid) on responses whose crossings are
known exactly (mutation kills).

``loop_margins`` interpolates ``log|L|`` and the unwrapped phase linearly in ``omega`` between
grid points, so for a loop with ``log|L| = c - d omega`` and phase ``-omega`` the interpolation
is exact and the crossings are closed forms: phase crossovers (phase ``-pi``, ``-3 pi``) at
``omega = pi, 3 pi`` with ``|L| = exp(c - d omega)``, the gain crossover at ``omega = c / d``.
The grid is geometric (not uniform) and ends just after ``3 pi``, so the last crossing lies in
the last interval.  Responses on the unit circle's exact points (``1, -1j, -1, 1j`` times a
power of two) give crossings whose magnitude, hence gain factor, is exact: equal factors at two
crossings and a factor of exactly 1.
"""

from __future__ import annotations

import numpy as np
import pytest

# siso_margins imports scipy.optimize on first use: done here, at collection, so that the test's
# own time is its work (the mutation run leaves out tests over 0.5 s)
import scipy.optimize  # noqa: F401

from gncrepro.lq.loop_margins import LoopMargins, loop_margins
from gncrepro.lq.margins import FeedbackMargins, state_feedback_margins

OMEGA = np.geomspace(0.5, 9.5, 80)  # omega[-2] = 9.15 < 3 pi = 9.42 < 9.5


def _linear_loop(c, d, omega=OMEGA):
    return np.exp(c - d * omega) * np.exp(-1j * omega)


def _wrapped_deg(phase):
    return np.degrees(np.angle(np.exp(1j * phase)))


@pytest.mark.parametrize("conjugate", [False, True], ids=["phase-down", "phase-up"])
def test_crossings_of_a_loop_with_linear_log_magnitude_and_phase(conjugate):
    c, d = 1.5, 0.3
    L = _linear_loop(c, d)
    if conjugate:  # the phase increasing through pi, 3 pi: the same crossings and margins
        L = L.conj()
    m = loop_margins(OMEGA, L)
    # exact interpolation of linear functions: rounding only (phases ~10 rad); 1e-12 relative
    tol = 1e-12
    np.testing.assert_allclose(m.phase_crossover_w, [np.pi, 3 * np.pi], rtol=tol)
    # |L(pi)| > 1: the crossing bounds the gain from below; |L(3 pi)| < 1: from above
    assert m.gain_margin_down == pytest.approx(np.exp(d * np.pi - c), rel=tol)
    assert m.omega_gain_margin_down == pytest.approx(np.pi, rel=tol)
    assert m.gain_margin_up == pytest.approx(np.exp(3 * d * np.pi - c), rel=tol)
    assert m.omega_gain_margin_up == pytest.approx(3 * np.pi, rel=tol)
    np.testing.assert_allclose(m.gain_crossover_w, [c / d], rtol=tol)
    assert m.phase_margin_deg == pytest.approx(180.0 - abs(_wrapped_deg(-c / d)), rel=tol)
    assert m.stable is True  # the grid version cannot tell: documented True
    assert all(type(w) is float for w in m.gain_crossover_w + m.phase_crossover_w)


def test_the_smallest_factor_above_one_is_the_upper_margin():
    """Factors 1.5 then 1.8: the upper margin is 1.5 (at pi); nothing bounds from below."""
    d = np.log(1.8 / 1.5) / (2 * np.pi)
    c = d * np.pi - np.log(1.5)
    m = loop_margins(OMEGA, _linear_loop(c, d))
    tol = 1e-12  # exact interpolation, rounding only
    assert m.gain_margin_up == pytest.approx(1.5, rel=tol)
    assert m.omega_gain_margin_up == pytest.approx(np.pi, rel=tol)
    assert m.gain_margin_down == 0.0 and m.omega_gain_margin_down is None
    assert m.gain_crossover_w == [] and m.phase_margin_deg == np.inf


_CIRCLE = np.array([1.0, -1j, -1.0, 1j] * 2)  # phases 0, -pi/2, ..., -7 pi/2 (unwrapped)


@pytest.mark.parametrize(
    ("scale", "up", "w_up", "down", "w_down"),
    [
        (0.5, 2.0, "first", 0.0, None),  # factors exactly 2 at both crossings: the first kept
        (2.0, np.inf, None, 0.5, "first"),  # factors exactly 0.5 at both: the first kept
        (1.0, np.inf, None, 1.0, "first"),  # a factor of exactly 1 bounds from below (<= 1)
    ],
)
def test_exact_factors_on_the_unit_circle(scale, up, w_up, down, w_down):
    omega = np.arange(1.0, 9.0)
    m = loop_margins(omega, scale * _CIRCLE)
    # the magnitudes are powers of two: the factors are exact, compared with ==
    assert m.gain_margin_up == up and m.gain_margin_down == down
    assert len(m.phase_crossover_w) == 2  # phases -pi and -3 pi, each crossed once
    first = m.phase_crossover_w[0]
    assert 2.0 <= first <= 4.0 and 6.0 <= m.phase_crossover_w[1] <= 8.0
    assert m.omega_gain_margin_up == (first if w_up else None)
    assert m.omega_gain_margin_down == (first if w_down else None)


def test_a_single_precision_grid_is_read_as_float():
    """A float32 grid gives the float64 grid's result (the documented ``dtype=float``): in
    float32, ``omega[j + 1] - omega[j]`` of the last, wide interval would round (996.70013
    for 996.70012212)."""
    w = np.array([0.5, 3.0000001, 3.3, 1000.0001], dtype=np.float32)
    L = np.array([2.0, 2.0 * np.exp(-2.5j), 0.3 * np.exp(-2.9j), 0.1 * np.exp(-3.5j)])
    m32 = loop_margins(w, L)
    m64 = loop_margins(w.astype(float), L)
    # the same float64 numbers give the same interpolation, to the last bit
    assert m32.to_dict() == m64.to_dict()
    assert 3.3 < m64.phase_crossover_w[0] < 1000.0001  # the crossing is in the wide interval


def test_feedback_margins_to_dict_has_the_fields_by_name():
    A = np.array([[0.0, 1.0], [-4.0, -0.04]])
    B = np.array([[0.0], [1.0]])
    # not an LQR gain: |1 + L(jw)| = |s^2 + 0.14 s + 7| / |s^2 + 0.04 s + 4| dips to ~0.12
    # near w = sqrt(7), inside the grid
    K = np.array([[3.0, 0.1]])
    grid = np.geomspace(0.1, 100.0, 200)
    fm = state_feedback_margins(A, B, K, omega=grid)
    assert isinstance(fm, FeedbackMargins)
    np.testing.assert_array_equal(fm.omega, grid)  # the grid given is the one used

    def direct(x):  # |1 + K (jxI - A)^-1 B|, one input: its only singular value
        return abs(1 + (K @ np.linalg.solve(1j * x * np.eye(2) - A, B))[0, 0])

    # 2x2 complex solves: rounding level; 1e-10 relative
    np.testing.assert_allclose(fm.sigma_curve[::20], [direct(x) for x in grid[::20]], rtol=1e-10)
    # the refined minimum: where it is attained, and its value there (the same solves)
    assert abs(fm.omega_sigma_min - np.sqrt(7.0)) < 0.01  # the dip is at sqrt(7 - 0.0x)
    assert fm.sigma_min == pytest.approx(direct(fm.omega_sigma_min), rel=1e-10)
    assert fm.sigma_min <= fm.sigma_curve.min()
    d = fm.to_dict()
    assert set(d) == {"sigma_min", "omega_sigma_min", "omega", "sigma_curve", "loops"}
    assert d["sigma_min"] == fm.sigma_min and d["omega_sigma_min"] == fm.omega_sigma_min
    assert d["omega"] is fm.omega and d["sigma_curve"] is fm.sigma_curve
    assert len(d["loops"]) == 1 and isinstance(fm.loops[0], LoopMargins)
    assert d["loops"][0] == fm.loops[0].to_dict()
