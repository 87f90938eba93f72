"""A gain crossover of multiplicity five, which only the safety-net grid finds, and a sign change
through exact zeros on that grid (a defect found by the mutation run, fixed in
``loop_margins._refine_roots``).

The loops are built so that ``|L(jw)|^2 - 1 = -(w^2 - 1)^5 / D(w^2)`` exactly: ``L = n(s) /
d(s)`` with ``D(nu) = |d(j w)|^2`` and ``|n(j w)|^2 = D(nu) - (nu - 1)^5`` (``nu = w^2``), ``n``
its stable spectral factor. ``|L|`` crosses 1 at ``w = 1`` (an odd multiplicity, a sign
change) but the Hamiltonian's five-fold eigenvalue pair at ``+-j`` is computed ``eps^(1/5) ~
1e-3`` off the axis, too far for the candidates' ``1e-6``: the crossing is found only from the
grid's sign changes. Near a five-fold root ``|L| - 1`` is below rounding within ``6e-4`` of
``w = 1``, so the grid values there are 0 exactly, or noise: with ``d = s (s + 1)^4`` the values
around 1 are ``+6e-13, 0, 0, -1e-16, -1e-12``, a sign change through two exact zeros, which
the strict ``sign * sign < 0`` test missed (phase margin ``inf`` for a true 137.5 deg).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize  # noqa: F401  (imported by the refinement: here at collection, not in a test)
from _siso_loops import companion, stable_numerator
from numpy.polynomial import Polynomial

from gncrepro.lq.loop_margins import _refine_roots, siso_margins


def _loop(den_roots):
    den = np.poly(den_roots)
    D = Polynomial([1.0])
    for r in den_roots:  # |j w - r|^2 = w^2 + r^2 for a real root r
        D = D * Polynomial([r * r, 1.0])
    N = D - Polynomial([-1.0, 1.0]) ** 5  # |n(jw)|^2 in nu = w^2, > 0 on nu >= 0
    num = stable_numerator(N)
    A, B, C = companion(num, den)
    L1 = np.polyval(num, 1j) / np.polyval(den, 1j)
    return A, B, C, 180.0 - abs(np.degrees(np.angle(L1)))


@pytest.mark.parametrize(
    ("den_roots", "omega"),
    [
        ([-1.0] * 5, None),
        ([-1.0] * 5, np.array([0.5, 2.0])),  # a given grid: its one cell brackets w = 1
        ([0.0] + [-1.0] * 4, None),  # an integrator: the grid's exact zeros around w = 1
        ([0.0] + [-1.0] * 4, np.array([0.5, 2.0])),
    ],
)
def test_a_five_fold_gain_crossover_is_found(den_roots, omega):
    A, B, C, pm_true = _loop(den_roots)
    w = np.array([0.5, 2.0])
    L = C @ np.linalg.solve(1j * w[:, None, None] * np.eye(5) - A, np.broadcast_to(B, (2, 5, 1)))
    D = np.prod([x**2 + r**2 for r in den_roots for x in [w]], axis=0)
    # the construction: |L|^2 - 1 = -(w^2 - 1)^5 / D to rounding
    np.testing.assert_allclose(np.abs(L[:, 0, 0]) ** 2 - 1, -((w**2 - 1) ** 5) / D, rtol=1e-10)
    m = siso_margins(A, B, C, omega=omega)
    assert m.stable
    # one crossing (possibly found twice within its own rounding zone), located to the
    # eps^(1/5) ~ 1e-3 to which rounding leaves a five-fold root; the phase there is smooth
    # (|d angle / dw| < 10 deg per rad/s): 0.05 deg
    assert 1 <= len(m.gain_crossover_w) <= 2
    np.testing.assert_allclose(m.gain_crossover_w, 1.0, atol=2e-3)
    assert m.phase_margin_deg == pytest.approx(pm_true, abs=0.05)


def test_a_zero_at_a_grid_point_is_a_root():
    def f(w):
        return np.asarray(w, dtype=float) - 1.0

    # no candidates: f = -1, 0, 1 on the grid, a sign change through the zero at w = 1
    assert _refine_roots(f, [], np.array([0.0, 1.0, 2.0])) == [1.0]

    # and through two zeros in a row (g = 0 on [1, 2]: both ends of the middle cell)
    def g(w):
        w = np.asarray(w, dtype=float)
        return np.where(w < 1.0, w - 1.0, np.where(w > 2.0, w - 2.0, 0.0))

    assert _refine_roots(g, [], np.array([0.0, 1.0, 2.0, 3.0])) == [1.0, 2.0]
