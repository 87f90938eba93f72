"""Extended-precision (``numpy.longdouble``) real arguments are the same numbers as their float64
values: the results do not depend on the container's dtype (mutation kills, review of
tests/equivalent_mutants.md).

These functions convert their real arguments to float64 before the arithmetic, so a
``longdouble`` array holding float64 values gives the float64 results bit for bit. Arithmetic
left in extended precision would round twice (to 64 bits, then to 53 when stored), which
changes last bits: ``siso_response`` on a grid (most frequencies), the Lyapunov weight of
``feedback_performance``, and the damping entry ``-2 zeta omega`` of ``modal_state_matrices``
(correctly rounded: checked against exact rational arithmetic).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from gncrepro.lq.closed_loop_batch import modal_state_matrices
from gncrepro.lq.feedback_costs import feedback_performance
from gncrepro.lq.lqg_responses import siso_response

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)


def test_siso_response_of_a_longdouble_grid_is_the_float64_one():
    rng = np.random.default_rng(1)
    A = rng.standard_normal((6, 6))
    b, c = rng.standard_normal(6), rng.standard_normal(6)
    w = np.linspace(0.1, 10.0, 200)
    got = siso_response(A, b, c, w.astype(LD))
    assert got.dtype == np.complex128
    np.testing.assert_array_equal(got, siso_response(A, b, c, w))
    direct = np.array([c @ np.linalg.solve(1j * x * np.eye(6) - A, b) for x in w[::20]])
    # backward-stable solves of the same systems (none near an eigenvalue of A): rounding level
    np.testing.assert_allclose(got[::20], direct, rtol=1e-9)


def test_feedback_performance_with_a_longdouble_weight_is_the_float64_one():
    A = np.array(
        [[0.0, 1.0, 0.0, 0.0], [-4.0, -0.08, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0, 0, -9.0, -0.3]],
        dtype=float,
    )
    B = np.array([[0.0, 0.0], [1.0, 0.3], [0.0, 0.0], [-0.4, 1.2]])
    K = np.array([[0.5, 0.9, 0.1, 0.2], [-0.2, 0.1, 0.3, 0.7]])
    Q = np.diag([1.0, 0.5, 2.0, 0.25])
    X0 = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, 0.0], [0.0, -1.0]])
    rng = np.random.default_rng(3)
    for _ in range(2):
        M = rng.standard_normal((2, 2))
        R = M @ M.T + np.eye(2)
        for r in (R, R[:1, :1]):
            cost, damping = feedback_performance(A, B, Q, r.astype(LD), K, X0)
            cost64, damping64 = feedback_performance(A, B, Q, r, K, X0)
            assert cost == cost64
            np.testing.assert_array_equal(damping, damping64)


# (zeta, omega) whose product rounded once (float64) and twice (80-bit, then float64) differ
PAIRS = [(0.022, 4.219668174589351), (0.0112, 3.951708200990494)]


@pytest.mark.parametrize(("zeta", "omega"), PAIRS)
def test_modal_damping_entry_is_correctly_rounded(zeta, omega):
    exact = float(-2 * Fraction(zeta) * Fraction(omega))  # Fraction -> float rounds correctly
    for z in (zeta, LD(zeta)):
        A = modal_state_matrices([omega], np.array([z]))
        assert A.dtype == np.float64
        assert A[1, 1] == exact
        assert A[1, 0] == float(-(Fraction(omega) ** 2))
