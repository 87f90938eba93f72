"""``return_difference_minimum`` and ``state_feedback_margins`` (gncrepro.lq.margins) of a
plant with an undamped mode: the result must come out, not ``LinAlgError``. A defect found
with this file: the default grid holds the mode's frequency (``frequency_grid`` adds every
eigenvalue's imaginary part), where ``jwI - A`` is singular; ``siso_margins`` already dropped
those points, the return difference did not. Now they leave its grid too.

``A`` is an oscillator ``s^2 + w0^2``, ``K = [w0^2 / 2, 0.8 w0]``: ``1 + L = (s^2 + 0.8 w0 s +
1.5 w0^2) / (s^2 + w0^2)``, so with ``y = (w / w0)^2``
``|1 + L|^2 = ((1.5 - y)^2 + 0.64 y) / (1 - y)^2``, minimised here by scipy on that closed
form.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize

from gncrepro.lq.margins import return_difference_minimum, state_feedback_margins


def _closed_form_minimum():
    def g(y):
        return ((1.5 - y) ** 2 + 0.64 * y) / (1 - y) ** 2

    # g -> 9/4 at y = 0, +inf at y = 1, -> 1 from below as y -> inf: the minimum is beyond 1
    res = scipy.optimize.minimize_scalar(g, bounds=(1.5, 100.0), method="bounded",
                                         options={"xatol": 1e-12})  # fmt: skip
    return float(np.sqrt(res.fun)), float(np.sqrt(res.x))


@pytest.mark.parametrize("w0", [1.0, 3000.0])
def test_the_return_difference_of_an_undamped_oscillator(w0):
    A = np.array([[0.0, 1.0], [-w0 * w0, 0.0]])  # eigenvalues +-j w0 exactly
    B = np.array([[0.0], [1.0]])
    K = np.array([[0.5 * w0 * w0, 0.8 * w0]])
    sigma_true, x_true = _closed_form_minimum()
    sigma, w, omega, curve = return_difference_minimum(A, B, K)
    assert sigma == pytest.approx(sigma_true, rel=1e-9)
    assert w == pytest.approx(x_true * w0, rel=1e-4)  # a flat minimum: located to sqrt(1e-9)
    assert np.all(np.isfinite(curve)) and not np.any(omega == w0)  # the mode's point left out
    fm = state_feedback_margins(A, B, K)
    assert fm.sigma_min == pytest.approx(sigma_true, rel=1e-9)
    # the one loop: L = (k1 + k2 s) / (s^2 + w0^2), stable for every gain k > 0, no phase
    # crossover (Im L = 0 only at w = 0, where L = 1/2)
    (loop,) = fm.loops
    assert loop.stable and loop.gain_margin_up == np.inf and loop.gain_margin_down == 0.0
    assert loop.phase_crossover_w == []
