"""``siso_margins`` refuses a loop with more than one input or output by name (a defect found by
the mutation run: a ``B`` of shape (n, 2) or a ``C`` of shape (2, n) passed the row/column
checks and failed later in numpy's ``matmul`` with a message naming neither)."""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.loop_margins import siso_margins

A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, -2.0, -3.0]])  # s^3 + 3 s^2 + 2 s
B = np.array([[0.0], [0.0], [1.0]])
C = np.array([[2.0, 0.0, 0.0]])


@pytest.mark.parametrize(
    ("b", "c"),
    [(np.ones((3, 2)), C), (B, np.ones((2, 3))), (np.ones((3, 2)), np.ones((2, 3)))],
)
def test_more_than_one_input_or_output_is_refused_by_name(b, c):
    with pytest.raises(ValueError, match=r"^B must be \(3, 1\) and C \(1, 3\)"):
        siso_margins(A, b, c)


def test_the_single_loop_is_still_accepted():
    m = siso_margins(A, B, C)
    # L = 2 / (s (s + 1) (s + 2)): gain margin 6 / 2 (Routh), to the root refinement's 1e-9
    assert m.stable and m.gain_margin_up == pytest.approx(3.0, rel=1e-9)


@pytest.mark.parametrize("omega", [None, np.array([0.5, 50.0]), np.array([3.0])])
def test_the_crossings_do_not_depend_on_the_safety_net_grid(omega):
    """The gain crossovers (imaginary Hamiltonian eigenvalues) and phase crossovers (the
    Rosenbrock pencil's imaginary zeros) are exact; the grid only adds sign changes. A grid of
    two points, or one, gives the closed-form margins of ``L = 2 / (s (s + 1) (s + 2))``: phase
    crossover ``sqrt(2)``, gain margin 3, gain crossover from ``w^2 (1 + w^2) (4 + w^2) = 4``."""
    m = siso_margins(A, B, C, omega=omega)
    # closed forms located by the root refinement: 1e-9 relative
    assert m.gain_margin_up == pytest.approx(3.0, rel=1e-9)
    np.testing.assert_allclose(m.phase_crossover_w, [np.sqrt(2.0)], rtol=1e-9)
    assert m.omega_gain_margin_up == pytest.approx(np.sqrt(2.0), rel=1e-9)
    assert len(m.gain_crossover_w) == 1
    wc = m.gain_crossover_w[0]
    assert wc**2 * (1 + wc**2) * (4 + wc**2) == pytest.approx(4.0, rel=1e-9)
    Lc = 2.0 / (1j * wc * (1j * wc + 1) * (1j * wc + 2))
    assert m.phase_margin_deg == pytest.approx(180 - abs(np.degrees(np.angle(Lc))), rel=1e-9)
