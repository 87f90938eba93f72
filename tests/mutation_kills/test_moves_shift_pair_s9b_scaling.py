"""Scale equivariance of the pair move (gncrepro.lq.poles.moves.shift_pair).

The conic problem is homogeneous in the input weight: with ``G~ -> s G~`` the same closed
loop is reached by ``P~ -> P~ / s`` and ``Q~ -> Q~ / s`` (``Q~ = P~ G~ P~ - Lam^T P~ - P~ Lam``),
and the least-gain choice is unchanged (every gain ``||BtW P~||_F`` scales by ``1 / s``).  For
``s`` a power of two every floating-point operation of the search scales exactly, so the move
of the scaled request must be the unscaled one divided by ``s``.  The search's feasibility
test ``min eig(Q~) / ||Q~|| >= -1e-12`` is relative: a test made absolute (a floor of 1 on
``||Q~||``, or ``min eig(Q~)`` times ``||Q~||``) accepts infeasible points when ``Q~`` is
small (a strong input, ``s = 2^60``) and breaks the equivariance.
"""

import warnings

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps


def _request(i):
    """Draw ``i`` of the feasible-by-construction requests of test_poles_moves_feasible_pairs
    (``Lam``, ``B`` and ``Q0`` at random, targets the closed loop of the LQR for ``Q0``)."""
    rng = np.random.default_rng(0)
    for j in range(i + 1):
        L = rng.normal(size=(2, 2))
        B = rng.normal(size=(2, 2))
        h = rng.normal(size=(2, 2))
        Q0 = h @ h.T * (0.01 if j % 3 == 0 else 1.0)
        if j % 4 == 1:
            Q0 = np.outer(h[0], h[0])
        P0 = solve_continuous_are(L, B, Q0, np.eye(2))
        mu = np.linalg.eigvals(L - B @ B.T @ P0)
        rng.choice([3, 8, 64])
    return L, B, mu


@pytest.fixture(scope="module")
def base_moves():
    out = {}
    for i in (0, 2):
        L, B, mu = _request(i)
        out[i] = (L, B, mu, ps.shift_pair(L, B @ B.T, mu, B.T, n_angles=64))
    return out


@pytest.mark.parametrize("i", [0, 2])
@pytest.mark.parametrize("e", [60, -60])
def test_power_of_two_input_scale_scales_the_move_exactly(base_moves, i, e):
    L, B, mu, (P1, Q1) = base_moves[i]
    s = 2.0**e
    Pt, Qt = ps.shift_pair(L, s * (B @ B.T), mu, B.T, n_angles=64)
    # exact in binary floating point (every operation scales by a power of two); 1e-12
    # relative leaves room for a different BLAS summation order only
    np.testing.assert_allclose(s * Pt, P1, rtol=0, atol=1e-12 * np.abs(P1).max())
    np.testing.assert_allclose(s * Qt, Q1, rtol=0, atol=1e-12 * np.abs(Q1).max())


@pytest.mark.parametrize("i", [0, 2])
def test_strong_input_move_is_the_riccati_solution_of_a_nonnegative_weight(base_moves, i):
    L, B, mu, _ = base_moves[i]
    s = 2.0**60
    Pt, Qt = ps.shift_pair(L, s * (B @ B.T), mu, B.T, n_angles=64)
    w = np.linalg.eigvalsh(s * Qt)
    assert w[0] >= -1e-12 * w[1]  # Q~ >= 0 (clipped at rounding)
    # s P~ is scipy's stabilizing solution for (Lam, B, s Q~) (the unscaled problem), 1e-7
    # relative (the 2x2 equation's conditioning on these draws)
    Pref = solve_continuous_are(L, B, s * Qt, np.eye(2))
    np.testing.assert_allclose(s * Pt, Pref, rtol=0, atol=1e-7 * np.abs(Pref).max())
    ach = np.sort_complex(np.linalg.eigvals(L - B @ B.T @ (s * Pt)))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-7 * np.abs(mu).max())


@pytest.mark.parametrize("e", [540, -540])
def test_extreme_input_scale_places_the_pair_without_overflow(base_moves, e):
    # a defect found here: for ||G~|| ~ 2^+-520 the quadratic's coefficients (~ ||G~||^2)
    # overflowed or underflowed, lines counted as degenerate and the move missed the targets
    # by O(1) (with numpy's overflow warnings); the search now runs on G~ scaled by a power
    # of two, so the move is the unit-scale one divided by s (exact, 1e-12 as above)
    L, B, mu, (P1, Q1) = base_moves[0]
    s = 2.0**e
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning of numpy fails the test
        Pt, Qt = ps.shift_pair(L, s * (B @ B.T), mu, B.T, n_angles=64)
    np.testing.assert_allclose(s * Pt, P1, rtol=0, atol=1e-12 * np.abs(P1).max())
    np.testing.assert_allclose(s * Qt, Q1, rtol=0, atol=1e-12 * np.abs(Q1).max())
