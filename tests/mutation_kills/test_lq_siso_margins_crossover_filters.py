"""``siso_margins``: which phase crossovers set which gain margin, on loops with closed-form
margins (mutation kills).  Loops are companion realisations of ``num / den``; the reference
margins are Routh bounds, ``-1 / Re L(jw)`` at crossovers found from the polynomials by
``np.roots``, and closed-loop eigenvalues of ``A - k B C`` just inside and outside the interval.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (paid at collection: the code imports it lazily)

from gncrepro.lq.loop_margins import siso_margins


def _companion(num, den):
    """``(A, B, C)`` of ``num(s) / den(s)`` (highest power first; ``den`` monic, longer)."""
    den = np.asarray(den, dtype=float)
    num = np.asarray(num, dtype=float)
    n = den.size - 1
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1] = -den[::-1][:-1]
    B = np.zeros((n, 1))
    B[-1, 0] = 1.0
    C = np.zeros((1, n))
    C[0, : num.size] = num[::-1]
    return A, B, C


def _max_real(A, B, C, k):
    return np.linalg.eigvals(A - k * B @ C).real.max()


@pytest.fixture(scope="module")
def two_crossings():
    # L = 200 / ((s + 1)^5 (s^2 + 3e-4 s + 100)): the lags cross -180 deg at tan(36 deg) with
    # |L| ~ 0.70, the lightly damped pair takes the phase through -540 deg just above 10 rad/s
    # with |L| ~ 0.57: two crossovers with factors 1 < k1 < k2 < 2, none left of -1
    den = np.polymul(np.poly([-1.0] * 5), [1.0, 3e-4, 100.0])
    return _companion([200.0], den), den


def test_the_smaller_of_two_factors_above_one_is_the_upper_margin(two_crossings):
    (A, B, C), den = two_crossings
    m = siso_margins(A, B, C)
    # reference: the frequencies where Im L = 0, i.e. Im den(jw) = 0 (num is real)
    w = _phase_crossovers(den)
    k = [-np.real(np.polyval(den, 1j * wi)) / 200.0 for wi in w]  # -1 / Re L = -Re den / 200
    assert len(w) == 2 and 1 < k[0] < k[1] < 2
    np.testing.assert_allclose(m.phase_crossover_w, w, rtol=1e-9)  # simple roots, refined
    assert m.gain_margin_up == pytest.approx(k[0], rel=1e-9)
    assert m.omega_gain_margin_up == pytest.approx(w[0], rel=1e-9)
    # no factor below 1 ends the interval: 0 and None (documented), and the closed loop is
    # stable at a small k and loses stability at k1 (eigenvalues just inside and outside)
    assert m.gain_margin_down == 0.0 and m.omega_gain_margin_down is None
    assert _max_real(A, B, C, 1e-3) < 0
    assert _max_real(A, B, C, k[0] * (1 - 1e-6)) < 0 < _max_real(A, B, C, k[0] * (1 + 1e-6))


def _phase_crossovers(den):
    """Positive ``w`` with ``Im den(jw) = 0`` and ``Re den(jw) < 0``: for a positive constant
    numerator, where ``L(jw)`` is real and negative (the odd part's roots, by ``np.roots``)."""
    n = den.size - 1
    # den(jw) = sum a_i (jw)^(n - i): the imaginary part as a polynomial in w
    coeffs = np.zeros(n + 1)
    for i, a in enumerate(den):
        p = n - i
        if p % 2 == 1:
            coeffs[i] = a * (-1) ** ((p - 1) // 2)
    r = np.roots(coeffs)
    r = np.sort(r[(np.abs(r.imag) < 1e-9) & (r.real > 1e-9)].real)
    return [w for w in r if np.real(np.polyval(den, 1j * w)) < 0]


def test_an_integrating_loop_keeps_a_phase_crossover_below_one_rad_s():
    # L = 0.002 / (s (s + 0.1) (s + 0.2)): Im L = 0 at w = sqrt(0.1 * 0.2) where
    # L = -0.002 / (0.1 * 0.2 * 0.3); Routh on s^3 + 0.3 s^2 + 0.02 s + k: stable for
    # k < 0.006, so the upper margin is 3 (the integrator makes L(0) infinite, w = 0 no root)
    A, B, C = _companion([0.002], [1.0, 0.3, 0.02, 0.0])
    m = siso_margins(A, B, C)
    assert m.gain_margin_up == pytest.approx(3.0, rel=1e-9)
    assert m.omega_gain_margin_up == pytest.approx(np.sqrt(0.02), rel=1e-9)
    np.testing.assert_allclose(m.phase_crossover_w, [np.sqrt(0.02)], rtol=1e-9)
    assert m.gain_margin_down == 0.0


def test_a_tiny_unstable_pole_sets_the_lower_margin():
    # A = [[a]], B = C = 1: L = 1 / (s - a), real and negative at w = 0 (L(0) = -1 / a); the
    # closed loop a - k is stable exactly for k > a: gain_margin_down = a, at w = 0.
    # a = 1.5e-12 is 1.5 times the singularity threshold 1e-12 * scale (scale = 1 here)
    a = 1.5e-12
    m = siso_margins([[a]], [[1.0]], [[1.0]])
    assert m.gain_margin_down == pytest.approx(a, rel=1e-9)
    assert m.omega_gain_margin_down == 0.0
    assert m.gain_margin_up == np.inf


def test_the_pole_of_an_undamped_mode_is_not_a_phase_crossover():
    # L = (s + 1) / (s^2 + 1): Im L = w / (1 - w^2) changes sign only through the pole at
    # w = 1 (where L is not real); closed loop s^2 + k s + 1 + k stable for every k > 0, so
    # the margins are inf and 0; |L| = 1 at w = sqrt(3), where L = -(1 + j sqrt 3) / 2:
    # phase margin 60 deg.  The grid avoids w = 1 itself (jI - A is singular there).
    A, B, C = _companion([1.0, 1.0], [1.0, 0.0, 1.0])
    m = siso_margins(A, B, C, omega=np.logspace(-2, 2, 300))
    assert m.phase_crossover_w == []
    assert m.gain_margin_up == np.inf and m.gain_margin_down == 0.0
    assert m.omega_gain_margin_up is None and m.omega_gain_margin_down is None
    assert m.phase_margin_deg == pytest.approx(60.0, rel=1e-9)
