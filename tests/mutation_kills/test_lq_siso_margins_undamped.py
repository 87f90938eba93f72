"""``siso_margins`` of loops whose plant has an undamped mode (a pole of ``L`` on the imaginary
axis): the default grid holds the mode's frequency, where ``jwI - A`` is singular; the margins
must come out (closed forms), not ``LinAlgError`` (a defect fixed with this file: the grid
points at undamped modes are dropped, as ``w = 0`` is for an integrator).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from gncrepro.lq.loop_margins import siso_margins

A = np.array([[0.0, 1.0], [-1.0, 0.0]])  # s^2 + 1: eigenvalues exactly +-1j
B = np.array([[0.0], [1.0]])


def _margins_of_pd_on_the_oscillator(k1, k2):
    """Closed forms for ``L = (k1 + k2 s) / (s^2 + 1)``: the gain crossovers solve
    ``w^4 - (2 + k2^2) w^2 + 1 - k1^2 = 0``; ``Im L = k2 w / (1 - w^2)`` vanishes only at
    ``w = 0`` (``L(0) = k1 > 0``), so no phase crossover; the closed loop
    ``s^2 + k k2 s + 1 + k k1`` is stable for every ``k > 0``."""
    w2 = np.roots([1.0, -(2.0 + k2**2), 1.0 - k1**2])
    wc = np.sort(np.sqrt(w2[w2 > 0].real))
    L = (k1 + 1j * k2 * wc) / (1.0 - wc**2)
    return wc, np.min(180.0 - np.abs(np.degrees(np.angle(L))))


def test_a_lead_on_an_undamped_oscillator():
    # L = (1 + s) / (s^2 + 1): |L| = 1 at w = sqrt(3) (and at w = 0, L(0) = 1), where
    # L = -(1 + j sqrt 3) / 2: phase margin 60 deg
    m = siso_margins(A, B, [[1.0, 1.0]])
    assert m.stable is True
    assert m.phase_margin_deg == pytest.approx(60.0, rel=1e-9)
    assert m.gain_margin_up == np.inf and m.gain_margin_down == 0.0
    assert m.phase_crossover_w == []
    assert m.gain_crossover_w[-1] == pytest.approx(np.sqrt(3.0), rel=1e-9)


def test_lqr_of_an_undamped_oscillator():
    # u = -K x with the LQR gain of (A, B, Q = I, R = 1): L = (k1 + k2 s) / (s^2 + 1)
    P = scipy.linalg.solve_continuous_are(A, B, np.eye(2), np.eye(1))
    K = B.T @ P
    m = siso_margins(A, B, K)
    wc, pm = _margins_of_pd_on_the_oscillator(K[0, 0], K[0, 1])
    np.testing.assert_allclose(m.gain_crossover_w, wc, rtol=1e-9)  # closed form above
    assert m.phase_margin_deg == pytest.approx(pm, rel=1e-9)
    # Safonov & Athans: an LQR keeps an infinite upper margin and at least 60 deg
    assert m.gain_margin_up == np.inf and m.gain_margin_down == 0.0
    assert m.phase_margin_deg >= 60.0
