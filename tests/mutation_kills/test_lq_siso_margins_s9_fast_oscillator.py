"""``siso_margins`` of a lead on a fast undamped oscillator, ``L = (k1 + k2 s) / (s^2 + w0^2)``
with ``k1 = w0^2 / 2``, ``k2 = 0.8 w0`` (closed forms in ``x = w / w0``): the margins must come
out, not ``LinAlgError``. A defect found with this file: the pole frequency ``w0`` is also a
zero of ``L(s) - L(-s)`` (``d(s) = d(-s)``), so it is a phase-crossover candidate, and its
refinement evaluated ``L`` at ``w0`` itself, where ``jwI - A`` is singular (``w0 = 3000`` in
companion form, ``w0 = 1000`` in rotated coordinates; at 1 rad/s the root bracketing never
landed on the pole exactly). ``_response`` now gives ``inf`` at a singular point, which the
phase-crossover loop skips (not finite).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the refinement: here at collection, not in a test)

from gncrepro.lq.loop_margins import _response, siso_margins


def _closed_forms():
    """Gain crossovers: ``|0.5 + 0.8 j x| = |1 - x^2|``, i.e. ``x^4 - 2.64 x^2 + 0.75 = 0``;
    ``Im L = k2 w / (w0^2 - w^2)`` vanishes only at ``w = 0`` (``L(0) = 1/2 > 0``): no phase
    crossover; the closed loop ``s^2 + k k2 s + w0^2 (1 + k/2)`` is stable for every ``k > 0``
    (gain margins ``inf`` and 0)."""
    x2 = np.roots([1.0, -2.64, 0.75])
    x = np.sort(np.sqrt(x2))
    L = (0.5 + 0.8j * x) / (1.0 - x * x)
    return x, float(np.min(180.0 - np.abs(np.degrees(np.angle(L)))))


ROTATION = np.array([[1.0, 0.3], [-0.7, 2.0]])


@pytest.mark.parametrize(("w0", "rotated"), [(3000.0, False), (1000.0, True), (1e4, True)])
def test_a_lead_on_a_fast_undamped_oscillator(w0, rotated):
    A = np.array([[0.0, 1.0], [-w0 * w0, 0.0]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[0.5 * w0 * w0, 0.8 * w0]])
    if rotated:
        T = ROTATION
        A, B, C = T @ A @ np.linalg.inv(T), T @ B, C @ np.linalg.inv(T)
    x, pm = _closed_forms()
    m = siso_margins(A, B, C)
    assert m.stable is True
    assert m.gain_margin_up == np.inf and m.gain_margin_down == 0.0
    assert m.phase_crossover_w == []
    # the crossovers to 1e-9 relative; the phase margin to 1e-6 deg (the rotation rounds A's
    # eigenvalues to about 1e-9 w0 off the axis, which moves the phase by about that much)
    np.testing.assert_allclose(m.gain_crossover_w, x * w0, rtol=1e-9)
    assert m.phase_margin_deg == pytest.approx(pm, abs=1e-6)


def test_the_response_is_infinite_at_a_pole_on_the_axis():
    A = np.array([[0.0, 1.0], [-9.0, 0.0]])  # poles +-3j exactly
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0]])  # L = 1 / (s^2 + 9)
    L = _response(A, B, C, np.array([1.0, 3.0, 4.0]))
    np.testing.assert_allclose(L[[0, 2]], [1 / 8, -1 / 7], rtol=1e-14)  # 1 / (9 - w^2)
    assert np.isinf(L[1])
