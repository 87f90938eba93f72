"""``return_difference_minimum``: the refined minimum of ``sigma_min(I + K (jwI - A)^-1 B)``
against a brute-force search of its closed form, and its edge cases (mutation kills)."""

from __future__ import annotations

import numpy as np
import pytest

# return_difference_minimum imports scipy.optimize on first use: done here, at collection, so
# that the test's own time is its work (the mutation run leaves out tests over 0.5 s)
import scipy.optimize  # noqa: F401

from gncrepro.lq.margins import return_difference_minimum

A = np.array([[0.0, 1.0], [-4.0, -0.04]])
B = np.array([[0.0], [1.0]])
K = np.array([[3.0, 0.1]])  # not an LQR gain: |1 + L| dips to ~0.12 near w = sqrt(7)


def test_refined_minimum_against_brute_force():
    best, wbest, omega, curve = return_difference_minimum(A, B, K)
    # |1 + L(jw)| = |(7 - w^2) + 0.14 j w| / |(4 - w^2) + 0.04 j w|, on 10^6 points around the dip
    w = np.linspace(2.5, 2.8, 1_000_001)
    f = np.abs((7 - w**2) + 0.14j * w) / np.abs((4 - w**2) + 0.04j * w)
    i = int(np.argmin(f))
    # the grid step 3e-7 puts the brute minimum within ~1e-13 of the true one (f'' ~ 1)
    assert best == pytest.approx(f[i], rel=1e-10)
    # the minimiser's xatol (1e-10 in log w) against the grid step: 2e-6 leaves room
    assert abs(wbest - w[i]) < 2e-6
    assert best <= curve.min() and omega[0] == 0.0  # A nonsingular: the grid starts at 0


def test_unit_return_difference_is_reported_at_infinity():
    """``K = 0``: sigma_min = 1 at every frequency; the minimum is the high-frequency limit 1."""
    Z = np.zeros((2, 2))
    best, wbest, omega, curve = return_difference_minimum(Z, np.eye(2), Z)
    assert (best, wbest) == (1.0, np.inf)
    np.testing.assert_array_equal(curve, 1.0)  # I + 0: exactly 1
    assert omega.min() > 0.0 and omega.min() < 0.01  # A singular: w = 0 left out, low w kept


def test_decoupled_integrators_stay_above_one():
    """``A = 0``, ``K = I``: sigma_min = |1 + 1/(jw)| = sqrt(1 + 1/w^2) > 1, the infimum at
    infinity."""
    best, wbest, omega, curve = return_difference_minimum(np.zeros((2, 2)), np.eye(2), np.eye(2))
    assert (best, wbest) == (1.0, np.inf)
    # 2x2 solves and SVDs: rounding level; 1e-12
    np.testing.assert_allclose(curve, np.sqrt(1 + 1 / omega**2), rtol=1e-12)
