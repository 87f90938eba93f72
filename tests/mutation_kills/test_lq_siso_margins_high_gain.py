"""``siso_margins`` on loops with closed-form margins that the earlier tests did not reach: a
high-gain conditionally stable loop (a lower gain margin of 5e-7), a loop with a zero at the
origin, a closed-loop pole exactly at 0, and vectors for ``B`` and ``C`` (mutation kills).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the refinement: here at collection, not in a test)

from gncrepro.lq.loop_margins import siso_margins

# L = K (s + a)^2 / s^3 (a triple integrator with a double-zero lead): the closed loop
# s^3 + K s^2 + 2 a K s + a^2 K is stable for K > a / 2 (Routh) and unstable below a / (2K)
# times K: L(j w) = K (a + j w)^2 j / w^3 has phase 180 deg at w = a, where |L| = 2 K / a
K_HIGH, A_ZERO = 1e6, 1.0
A3 = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
B3 = np.array([[0.0], [0.0], [1.0]])
C3 = K_HIGH * np.array([[A_ZERO**2, 2 * A_ZERO, 1.0]])


def test_high_gain_conditionally_stable_loop():
    m = siso_margins(A3, B3, C3)
    assert m.stable
    # the refined phase crossover leaves Im L ~ |dL/dw| xtol ~ 1e-9 at |L| = 2e6: still a
    # crossing (1e-6 relative), and the factor a / (2 K) to the refinement's 1e-12
    np.testing.assert_allclose(m.phase_crossover_w, [A_ZERO], rtol=1e-12)
    assert m.gain_margin_down == pytest.approx(A_ZERO / (2 * K_HIGH), rel=1e-12)
    assert m.omega_gain_margin_down == pytest.approx(A_ZERO, rel=1e-12)
    assert m.gain_margin_up == np.inf and m.omega_gain_margin_up is None


def test_vectors_for_b_and_c_are_the_column_and_the_row():
    ref = siso_margins(A3, B3, C3)
    got = siso_margins(A3, B3[:, 0], C3[0])
    assert got == ref


def test_a_zero_at_the_origin_is_no_phase_crossover():
    # L = s / (s + 1)^2: L(0) = 0 is real but not negative; Re L(jw) = 2 w^2 / |.|^2 >= 0
    m = siso_margins([[0.0, 1.0], [-1.0, -2.0]], [0.0, 1.0], [0.0, 1.0])
    assert m.stable and m.phase_crossover_w == []
    assert m.gain_margin_up == np.inf and m.gain_margin_down == 0.0
    assert m.phase_margin_deg == np.inf  # |L| <= 1/2 everywhere: no gain crossover


def test_a_closed_loop_pole_at_zero_is_not_stable():
    # A - B C = 0: a pole exactly at 0 (not asymptotically stable): margins nan
    m = siso_margins([[0.0]], [[1.0]], [[0.0]])
    assert not m.stable
    assert np.isnan(m.gain_margin_up) and np.isnan(m.gain_margin_down)
    assert np.isnan(m.phase_margin_deg)
