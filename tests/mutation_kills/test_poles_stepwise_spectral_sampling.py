"""single_input_spectral_factor (gncrepro.lq.poles.stepwise): the coefficients of ``D(s)`` it
keeps, and the accuracy of its ``n`` sample points, on the closed-loop poles of scipy's CARE at
the returned weight ``Q = h h^T``, ``R = 1``.

- The rotation ``A = [[0, w], [-w, 0]]``, ``b = (0, 1)`` with targets ``-a +- jc``,
  ``c^2 = w^2 + a^2``: ``sum Re t^2 = 2 (a^2 - c^2) = -2 w^2 = sum Re lambda^2``, so the
  ``s^2`` coefficient of ``D`` vanishes in exact arithmetic and rounding leaves a residue of
  ~1e-16 of ``max|D|``; ``D`` is then the constant ``|Delta_cl(0)|^2 - |Delta(0)|^2 =
  (a^2 + c^2)^2 - w^4 >= 0``: a feasible request (``Q = h h^T`` with ``h`` of
  one nonzero component).  The residue must be dropped (relative to ``max|D|``), not taken as
  a degree-2 term of the wrong sign.
- The chain of 7 integrators to ``-1, ..., -7``: poles placed to 1e-8 relative, the default
  ``pole_tol`` of ``lqr_pole_assignment`` (which uses this closed form for one input)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.stepwise import single_input_spectral_factor


def _miss(A, b, Q, tg):
    b = b.reshape(-1, 1)
    P = solve_continuous_are(A, b, Q, np.eye(1))
    ev = np.linalg.eigvals(A - b @ b.T @ P)
    d = np.abs(ev[:, None] - np.asarray(tg)[None, :])
    return max(d.min(axis=0).max(), d.min(axis=1).max()) / max(1.0, np.abs(tg).max())


@pytest.mark.parametrize(("w", "a"), [(13.0, 7.5), (1.3, 0.75), (40.0, 3.0)])
def test_rotation_with_zero_high_frequency_term_is_placed(w, a):
    A = np.array([[0.0, w], [-w, 0.0]])
    b = np.array([0.0, 1.0])
    c = np.sqrt(w**2 + a**2)
    tg = np.array([-a + 1j * c, -a - 1j * c])
    Q, h = single_input_spectral_factor(A, b, tg)
    assert _miss(A, b, Q, tg) <= 1e-12
    # closed form: N(s) = h^T adj(sI - A) b is the constant sqrt(D) = sqrt((a^2+c^2)^2 - w^4)
    # (degree 0: k = 0), so h^T adj(sI - A) b = h1 w + h2 s has h2 = 0, h1 w = sqrt(D)
    D0 = (a**2 + c**2) ** 2 - w**4
    np.testing.assert_allclose(abs(h[0]) * w, np.sqrt(D0), rtol=1e-10)
    assert abs(h[1]) <= 1e-10 * abs(h[0])


def test_chain_of_seven_integrators_to_the_default_pole_tolerance():
    n = 7
    A = np.diag(np.ones(n - 1), 1)
    b = np.zeros(n)
    b[-1] = 1.0
    tg = -np.arange(1.0, n + 1)
    Q, h = single_input_spectral_factor(A, b, tg)
    assert _miss(A, b, Q, tg) <= 1e-8
    assert np.linalg.eigvalsh(Q).min() >= -1e-12 * np.abs(Q).max()  # h h^T >= 0
