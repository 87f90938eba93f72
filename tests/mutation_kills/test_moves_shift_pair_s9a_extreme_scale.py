"""The pair move (gncrepro.lq.poles.moves.shift_pair) at extreme input-weight scales.

Defect found by the surviving mutants of the conic's degeneracy test (``lin``, s9movA): the
conic's coefficients scale as ``|G~|^2`` (``c2 = det D``, ``D = -G~ E``, and
``||D||_F^2``), so for ``|G~| >~ 1e154`` they overflowed: ``G~ = 1e155 G0`` returned a move
whose poles missed the targets by 14.7 (no refusal), ``1e154 G0`` was refused, and
``lqr_pole_assignment(..., method="stepwise")`` refused the feasible request for
``R = 1e-154 I`` .. ``1e-157 I`` and ``1e160 I``, ``1e165 I`` (``1e-160 G0`` missed by 2e-4,
``<= 1e-165 G0`` was refused). Now a far-from-unit ``G~`` (exponent beyond +-100) is solved
scaled by a power of two (exact), with ``P~, Q~ -> c P~, c Q~`` for ``G~ -> G~ / c`` (the
Riccati equation's invariance; the least-gain point is the same point of the scaled conic)."""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles import lqr_pole_assignment
from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])
MU = np.array([-3 + 1j, -3 - 1j])
G0 = np.array([[1.0, 0.2], [0.2, 0.7]])  # full rank, not isotropic: the conic search


@pytest.fixture(scope="module")
def unit_move():
    return ps.shift_pair(LAM, G0, MU, np.eye(2))


@pytest.mark.parametrize("s", [1e-300, 1e-160, 1e154, 1e155, 1e300])
def test_extreme_input_weight_scales_the_move(unit_move, s):
    P1, Q1 = unit_move
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow warnings either
        Pt, Qt = ps.shift_pair(LAM, s * G0, MU, s * np.eye(2))
    # eig(Lam - G~ P~) = mu: 1e-12 of |mu| (a well-conditioned 2x2 placement; 14.7 before)
    ach = np.sort_complex(np.linalg.eigvals(LAM - (s * G0) @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(MU), rtol=0, atol=1e-12 * 3.2)
    # P~, Q~ scale with 1 / s: 1e-8 relative (each is a least-gain search's point, found to
    # about 2e-10 on a flat minimum, as test_poles_pair_scaling's 1e-9 for moderate scales)
    np.testing.assert_allclose(s * Pt, P1, rtol=1e-8, atol=1e-8 * np.abs(P1).max())
    np.testing.assert_allclose(s * Qt, Q1, rtol=1e-8, atol=1e-8 * np.abs(Q1).max())


@pytest.mark.parametrize("r", [1e-155, 1e160])
def test_stepwise_assignment_with_an_extreme_input_weight(r):
    # B B^T = G0, R = r I: K = R^-1 B^T P is that of R = I (P = r P(R = I)), so the same
    # poles; refused before the fix ("missed the targets")
    B = np.linalg.cholesky(G0)
    _, K1, _ = lqr_pole_assignment(LAM, B, MU, R=np.eye(2), method="stepwise")
    _, Kr, _ = lqr_pole_assignment(LAM, B, MU, R=r * np.eye(2), method="stepwise")
    np.testing.assert_allclose(Kr, K1, rtol=1e-8, atol=1e-8 * np.abs(K1).max())
    ach = np.sort_complex(np.linalg.eigvals(LAM - B @ Kr))
    np.testing.assert_allclose(ach, np.sort_complex(MU), atol=1e-9 * 3.2)  # the pole check
