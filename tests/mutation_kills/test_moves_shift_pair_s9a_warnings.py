"""The pair move (gncrepro.lq.poles.moves.shift_pair) on a grid line where the conic's
linear coefficient ``c1`` is exactly zero, without numpy warnings.

With ``G~ = I`` the plane's null space is spanned by ``E1 = [[0, 1], [1, 0]]`` (the first
null vector of numpy's SVD of ``(1, 0, 1)``) and ``E2``; for ``Lam = [[x, b], [-b, x]]`` the
grid line at angle 0 has ``c1 = tr(adj(M0) D1) = M0[0, 1] + M0[1, 0] = b - b = 0`` exactly,
with ``M0 = Lam - P0``, ``P0 = (tau / 2) I`` and ``c0 = det(M0) - mu1 mu2``. The batch
sweep then divides by zero on purpose (``-c0 / c1``, ``c0 / q``) and masks the results: these
must not surface as numpy RuntimeWarnings (the project treats them as failures, as
test_poles_moves_edges does). Closed form: ``M0 = [[Re mu, b], [-b, Re mu]]``, so for
``Im mu = b`` the point ``P0`` itself is on the conic (``c0 = 0``) and is the least-gain
move for ``BtW = I`` (the least ``||P||_F`` with ``tr P = tau`` is ``(tau / 2) I``), with
``Q~ = p^2 I - p (Lam + Lam^T) = (p^2 - 2 p x) I``, ``p = tau / 2 = x - Re mu``."""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps


def _move_without_warnings(Lam, mu):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning of numpy fails the test
        return ps.shift_pair(Lam, np.eye(2), mu, np.eye(2))


def test_zero_over_zero_on_the_first_grid_line_is_masked():
    # x = 0.5, b = 1, mu = -1 +- 1j: c0 = det([[-1, 1], [-1, -1]]) - 2 = 0 exactly and c1 = 0
    # at angle 0, so -c0 / c1 and c0 / q are 0 / 0 there (numpy's "invalid")
    Lam = np.array([[0.5, 1.0], [-1.0, 0.5]])
    mu = np.array([-1 + 1j, -1 - 1j])
    Pt, Qt = _move_without_warnings(Lam, mu)
    # the closed form P~ = 1.5 I, Q~ = (2.25 - 1.5) I = 0.75 I; 1e-9: the refinement stops
    # within xatol 1e-12 of the angle, and the cost is flat (quadratic) at P0
    np.testing.assert_allclose(Pt, 1.5 * np.eye(2), rtol=0, atol=1e-9)
    np.testing.assert_allclose(Qt, 0.75 * np.eye(2), rtol=0, atol=1e-9)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-9)


def test_division_by_zero_on_the_first_grid_line_is_masked():
    # x = -1, b = 1, mu = -3 +- 1j: c0 = det([[-3, 1], [-1, -3]]) - 10 is 1.8e-15 (numpy's
    # LU rounding) and c1 = 0 at angle 0, so -c0 / c1 divides a nonzero by zero
    Lam = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    mu = np.array([-3 + 1j, -3 - 1j])
    Pt, Qt = _move_without_warnings(Lam, mu)
    # the closed form P~ = 2 I, Q~ = (4 + 4) I = 8 I; 1e-6: the rounding 1.8e-15 of c0 moves
    # the conic's point near P0 by about its square root (4e-8)
    np.testing.assert_allclose(Pt, 2.0 * np.eye(2), rtol=0, atol=1e-6)
    np.testing.assert_allclose(Qt, 8.0 * np.eye(2), rtol=0, atol=1e-6 * 8)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-9 * 3.2)


def test_infinite_masked_root_times_a_zero_direction_is_masked():
    # x = -1, b = 1, mu = -3 +- 3j: c0 = 2 - 18 = -8 < 0 and c2 = det(-E1) = -1, so at angle
    # 0 the line misses the conic (disc = -4 c2 c0 < 0), q = -0.0 and c0 / q = +inf; that
    # masked root times the zero entries of E1 is inf * 0 (numpy's "invalid")
    Lam = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    mu = np.array([-3 + 3j, -3 - 3j])
    # the step's outcome, a verified move or the named refusal, must come without warnings
    try:
        Pt, Qt = _move_without_warnings(Lam, mu)
    except ps.StepwiseFailure as exc:
        assert "no nonnegative weight" in str(exc)
        return
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * abs(w).max()
    ach = np.sort_complex(np.linalg.eigvals(Lam - Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-9 * 4.3)


@pytest.mark.parametrize("x", [-0.5, 0.0])
def test_stable_and_marginal_pairs_with_the_point_p0_on_the_conic(x):
    # the same closed form for x = -0.5 (p = 0.5, Q~ = 0.75 I) and x = 0 (p = 1, Q~ = I)
    Lam = np.array([[x, 1.0], [-1.0, x]])
    mu = np.array([-1 + 1j, -1 - 1j])
    p = x + 1.0
    Pt, Qt = _move_without_warnings(Lam, mu)
    np.testing.assert_allclose(Pt, p * np.eye(2), rtol=0, atol=1e-9)
    np.testing.assert_allclose(Qt, (p * p - 2 * p * x) * np.eye(2), rtol=0, atol=1e-9)
