"""``siso_margins`` of a type-one loop in a rotated realisation (mutation kills): with
``A = Q A0 Q^T`` for an orthogonal ``Q`` the integrator's eigenvalue comes out of ``eigvals`` as
``1e-17 .. 1e-15`` instead of 0 and ``jwI - A`` is no longer exactly singular at ``w = 0``, so
``L(0)`` is a rounding artefact (``~ -1e16``, any sign); the loop still has ``L(0)`` infinite,
and the margins are those of ``A0``.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (paid at collection: the code imports it lazily)

from gncrepro.lq.loop_margins import siso_margins

# L = 2 / (s (s + 1) (s + 2)): Routh on s^3 + 3 s^2 + 2 s + 2 k: stable exactly for
# 0 < k < 3; Im L = 0 at w = sqrt(2) only (L(0) is infinite)
A0 = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, -2.0, -3.0]])
B0 = np.array([[0.0], [0.0], [1.0]])
C0 = np.array([[2.0, 0.0, 0.0]])


@pytest.mark.parametrize("w0", [1.0, 1e3])
@pytest.mark.parametrize("seed", range(12))
def test_an_integrator_ends_no_interval_below_one(seed, w0):
    # A = w0 A0, C = w0 C0: the loop L0(s / w0), the same margins at w0 times the frequencies
    # (the rounded integrator eigenvalue grows with w0, as the code's 1e-12 scale does)
    Q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((3, 3)))
    m = siso_margins(Q @ (w0 * A0) @ Q.T, Q @ B0, w0 * C0 @ Q.T)
    # stable for every 0 < k <= 1: no factor below 1 (documented 0 and None), and w = 0,
    # where L is infinite, is no phase crossover
    assert m.gain_margin_down == 0.0 and m.omega_gain_margin_down is None
    assert 0.0 not in m.phase_crossover_w
    assert m.gain_margin_up == pytest.approx(3.0, rel=1e-9)  # Routh, refined root
    assert m.omega_gain_margin_up == pytest.approx(w0 * np.sqrt(2.0), rel=1e-9)
