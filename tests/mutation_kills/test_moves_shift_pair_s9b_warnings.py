"""The pair move (gncrepro.lq.poles.moves.shift_pair) lets no numpy warning escape from the
points of its grid that it masks on purpose.

With an isotropic input ``G~ = I`` on the real block ``[[s, w], [-w, s]]`` the linear
coefficient ``c1`` of the conic's quadratic vanishes on the line of the off-diagonal direction
(grid angle 0), and when the targets' imaginary part exceeds ``w`` the constant ``c0`` is
negative there: no real root, ``q = 0`` and the masked second root ``c0 / q`` is infinite, a
point of size ~1e308 whose weight ``Q~`` overflows (inf and NaN).  The search must ignore it
silently; here no conic point has ``Q~ >= 0`` (the independent dense sweep of
test_poles_pair_requests finds none on 20,000 lines), so the move is refused by name."""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])  # -1 +- 1j in real block form (w = 1)
MU = np.array([-3 + 2j, -3 - 2j])  # imaginary part 2 > w: c0 = w^2 - 2^2 < 0 at angle 0


@pytest.mark.parametrize("gain", [1.0, 0.5])
@pytest.mark.parametrize("n_angles", [4, 256])
def test_masked_overflowing_grid_points_raise_no_warning(gain, n_angles):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning of numpy fails the test
        with pytest.raises(ps.StepwiseFailure, match="finds no nonnegative weight"):
            ps.shift_pair(LAM, gain * np.eye(2), MU, np.eye(2), n_angles=n_angles)
