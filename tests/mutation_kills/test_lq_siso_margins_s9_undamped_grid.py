"""``siso_margins`` with an undamped plant mode keeps the rest of its safety-net grid: only
the points within ``1e-12 * scale`` of the mode's frequency leave it (``jwI - A`` singular
there), so a crossing that only the grid finds is still found next to the mode.

The loop ``L = n(s) / d(s)``, ``d = (s^2 + 2.25)(s + 1)^4`` (an undamped mode at 1.5 rad/s),
is built so that ``|L(jw)|^2 - 1 = -(nu - 1)^5 (nu - 3) / D(nu)`` exactly (``nu = w^2``,
``D = |d(jw)|^2``, ``|n(jw)|^2 = D - (nu - 1)^5 (nu - 3) > 0``, ``n`` its stable spectral
factor): gain crossovers at ``w = 1`` (five-fold: the Hamiltonian's eigenvalues there are
``eps^(1/5)`` off the axis, so only the grid's sign change finds it) and at ``w = sqrt 3``
(simple: a candidate). As in test_lq_siso_margins_multiple_crossing.py.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the refinement: here at collection, not in a test)
from _siso_loops import companion, stable_numerator
from numpy.polynomial import Polynomial

from gncrepro.lq.loop_margins import siso_margins

W0 = 1.5  # the undamped mode


def _loop():
    den = np.polymul([1.0, 0.0, W0 * W0], np.poly([-1.0] * 4))
    D = Polynomial([-W0 * W0, 1.0]) ** 2 * Polynomial([1.0, 1.0]) ** 4
    N = D - Polynomial([-1.0, 1.0]) ** 5 * Polynomial([-3.0, 1.0])  # degree 5 in nu
    num = stable_numerator(N)
    A, B, C = companion(num, den)
    return A, B, C, num, den


@pytest.fixture(scope="module")
def loop():
    return _loop()


def test_the_construction(loop):
    A, B, C, num, den = loop
    w = np.array([0.3, 0.8, 1.2, 2.0, 2.5])
    L = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
    nu = w * w
    D = (nu - W0 * W0) ** 2 * (nu + 1.0) ** 4
    np.testing.assert_allclose(np.abs(L) ** 2 - 1, -((nu - 1) ** 5) * (nu - 3) / D, rtol=1e-9)
    assert np.max(np.roots(np.polyadd(den, num)).real) < 0  # the closed loop is stable


def test_a_grid_only_crossing_beside_an_undamped_mode_is_found(loop):
    A, B, C, num, den = loop
    m = siso_margins(A, B, C)
    assert m.stable
    wc = np.array(m.gain_crossover_w)
    near1 = wc[np.abs(wc - 1.0) <= 2e-3]  # the five-fold crossing, to eps^(1/5) ~ 1e-3
    assert 1 <= near1.size <= 2  # found (possibly twice within its own rounding zone)
    assert wc.size == near1.size + 1
    assert wc[-1] == pytest.approx(np.sqrt(3.0), rel=1e-9)  # the simple one
    # the phase margin: the smaller of the two, 180 - |angle L| at sqrt(3) (139.3 deg; at
    # w = 1 it is 172.9 deg)
    L3 = np.polyval(num, 1j * np.sqrt(3.0)) / np.polyval(den, 1j * np.sqrt(3.0))
    assert m.phase_margin_deg == pytest.approx(180 - abs(np.degrees(np.angle(L3))), rel=1e-9)
