"""The return-difference minimum's user grid (gncrepro.lq.margins.return_difference_minimum):
a scalar is a grid of one point, and a grid with nothing to evaluate is refused by name."""

import numpy as np
import pytest

from gncrepro.lq.margins import return_difference_minimum

# undamped oscillator at 1 rad/s, u = -K x with K = [1, 1]
A = np.array([[0.0, 1.0], [-1.0, 0.0]])
B = np.array([[0.0], [1.0]])
K = np.array([[1.0, 1.0]])


def _sigma_closed_form(w):
    # SISO return difference |1 + K (jwI - A)^-1 B| = |1 + (1 + jw)/(1 - w^2)|
    return abs(1 + (1 + 1j * w) / (1 - w**2))


def test_a_scalar_frequency_is_a_grid_of_one_point():
    sigma, w, _, _ = return_difference_minimum(A, B, K, omega=2.0, n_refine=0)
    # one point: the minimum is the closed form there (to rounding of a 2 x 2 solve)
    assert w == 2.0
    assert sigma == pytest.approx(_sigma_closed_form(2.0), rel=1e-12)


def test_a_grid_of_only_undamped_mode_frequencies_is_refused_by_name():
    with pytest.raises(ValueError, match="omega holds no frequency"):
        return_difference_minimum(A, B, K, omega=[1.0])


def test_a_two_dimensional_grid_is_refused_by_name():
    with pytest.raises(ValueError, match="omega must be 1-D"):
        return_difference_minimum(A, B, K, omega=np.ones((2, 2)))
