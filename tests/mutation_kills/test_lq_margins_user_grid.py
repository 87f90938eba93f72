"""A user's frequency grid (gncrepro.lq.loop_margins.user_grid) in siso_margins and
return_difference_minimum: refused by name when it is not a grid of finite frequencies >= 0,
used when it is."""

import numpy as np
import pytest

from gncrepro.lq.loop_margins import siso_margins, user_grid
from gncrepro.lq.margins import return_difference_minimum

# double integrator with PD state feedback K = [1, 1]: L = (1 + s)/s^2 (the docstring's example)
A = [[0.0, 1.0], [0.0, 0.0]]
B = [[0.0], [1.0]]
C = [[1.0, 1.0]]


@pytest.mark.parametrize(
    "omega, match",
    [
        ([np.nan, 1.0], "omega must be finite"),
        ([np.inf], "omega must be finite"),
        ([[1.0, 2.0], [3.0, 4.0]], "omega must be 1-D"),
        ("abc", "omega"),
        ([-1.0, 1.0], "omega must hold frequencies >= 0"),
        ([True, 2.0], "omega"),
    ],
)
def test_a_grid_that_is_not_finite_frequencies_is_refused_by_name(omega, match):
    with pytest.raises(ValueError, match=match):
        siso_margins(A, B, C, omega=omega)
    with pytest.raises(ValueError, match=match):
        return_difference_minimum(A, B, C, omega=omega)


def test_a_users_safety_net_grid_leaves_the_exact_margins_unchanged():
    # the crossovers come from the Hamiltonian and the Rosenbrock pencil; the grid is only a
    # safety net: w_c solves w^4 = 1 + w^2, PM = atan(w_c) (closed form)
    wc = np.sqrt((1 + np.sqrt(5)) / 2)
    for omega in (None, [], 2.0, np.linspace(0.0, 10.0, 7)):
        m = siso_margins(A, B, C, omega=omega)
        assert m.gain_crossover_w[0] == pytest.approx(wc, rel=1e-12)
        assert m.phase_margin_deg == pytest.approx(np.degrees(np.arctan(wc)), rel=1e-12)


def test_w_zero_of_a_users_grid_leaves_it_when_a_is_singular():
    # jwI - A is singular at w = 0 for the double integrator; the minimum over the rest of the
    # grid is the closed form |1 + (1 + jw)/(jw)^2| at the grid point that minimises it
    w = np.array([0.0, 0.5, 1.0, 2.0])
    sigma, wmin, grid, curve = return_difference_minimum(A, B, C, omega=w, n_refine=0)
    closed = np.abs(1 + (1 + 1j * w[1:]) / (1j * w[1:]) ** 2)
    assert list(grid) == [0.5, 1.0, 2.0]
    np.testing.assert_allclose(curve, closed, rtol=1e-12)
    assert sigma == pytest.approx(min(1.0, closed.min()), rel=1e-12)


def test_user_grid_promotes_a_scalar_and_refuses_an_empty_grid_unless_allowed():
    assert user_grid(3.0).tolist() == [3.0]
    assert user_grid([], allow_empty=True).shape == (0,)
    with pytest.raises(ValueError, match="omega must not be empty"):
        user_grid([])
