"""The 2x2 pair move (gncrepro.lq.poles.moves.shift_pair) is covariant under scaling, as the
inverse LQR problem is: with ``G~ -> G~ / c`` (an input weight ``R -> c R``) the solution is
``P~ -> c P~``, ``Q~ -> c Q~`` (the Riccati equation ``Lam^T P + P Lam + Q - P G P = 0`` is
invariant, and the least gain ``||R^-1 B^T W P~||`` picks the same point of the conic); with
``Lam, mu -> s Lam, s mu`` it is ``P~ -> s P~``, ``Q~ -> s^2 Q~``.

Defect found by the mutation run (the surviving ``1e-300 -> 1.0`` mutant of the conic's
degeneracy test): the test treated a line as meeting the conic once when ``|c2| <= 1e-14
(|c1| + |c0|)``, which is not homogeneous (``c2 ~ |G~|^2``, ``c1 ~ |G~| |Lam|``, ``c0 ~
|Lam|^2``): for ``|G~| / |Lam| <~ 1e-7`` every line counted as degenerate, the linearised root
was taken, and the move missed the targets by 10 % (so the step-wise path of
``lqr_pole_assignment`` failed for ``R = 1e7`` on a request it solves for ``R = 1``). The test
is now ``|c2| <= 1e-14 ||D||_F^2`` (``c2 = det D``), homogeneous in both scalings."""

import numpy as np
import pytest

from gncrepro.lq.poles import lqr_pole_assignment
from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])
MU = np.array([-3 + 1j, -3 - 1j])
G0 = np.array([[1.0, 0.2], [0.2, 0.7]])  # full rank, not isotropic: the conic search


def _check_move(Lam, Gt, mu, BtW):
    Pt, Qt = ps.shift_pair(Lam, Gt, mu, BtW)
    # eig(Lam - G~ P~) = mu: 1e-12 relative to |mu| (a well-conditioned 2x2 placement; the
    # old test's linearised root missed by 0.3 / 3.2)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Gt @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-12 * np.abs(mu).max())
    return Pt, Qt


def test_unit_scale_move_places_the_pair():
    Pt, Qt = _check_move(LAM, G0, MU, np.eye(2))
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * w.max()  # Q~ >= 0 (clipped at rounding)
    # P~ solves the Riccati equation for Q~ (1e-12 of its terms' size, ||P~||^2 ||G~|| ~ 10)
    res = LAM.T @ Pt + Pt @ LAM + Qt - Pt @ G0 @ Pt
    assert np.abs(res).max() <= 1e-12 * 10


@pytest.mark.parametrize("c", [1e7, 1e8, 1e14])
def test_small_input_weight_scales_the_move(c):
    P1, Q1 = ps.shift_pair(LAM, G0, MU, np.eye(2))
    Pc, Qc = _check_move(LAM, G0 / c, MU, np.eye(2) / c)
    # P~ and Q~ scale with c: 1e-9 relative (the searches stop at xatol 1e-12 in the angle,
    # and the scaled problem rounds differently)
    np.testing.assert_allclose(Pc / c, P1, rtol=1e-9, atol=1e-9 * np.abs(P1).max())
    np.testing.assert_allclose(Qc / c, Q1, rtol=1e-9, atol=1e-9 * np.abs(Q1).max())


@pytest.mark.parametrize("s", [1e7, 1e8])
def test_fast_pair_scales_the_move(s):
    P1, Q1 = ps.shift_pair(LAM, G0, MU, np.eye(2))
    Ps, Qs = _check_move(s * LAM, G0, s * MU, np.eye(2))
    # P~ ~ s, Q~ ~ s^2: 1e-9 relative, as above
    np.testing.assert_allclose(Ps / s, P1, rtol=1e-9, atol=1e-9 * np.abs(P1).max())
    np.testing.assert_allclose(Qs / s**2, Q1, rtol=1e-9, atol=1e-9 * np.abs(Q1).max())


def test_stepwise_assignment_with_a_large_input_weight():
    # B B^T = G0; R = 1e7 I: Q = 1e7 Q(R = I), P = 1e7 P(R = I) and K = R^-1 B^T P unchanged
    # (the Riccati equation's invariance), found by the step-wise path alone
    B = np.linalg.cholesky(G0)
    Q1, K1, _ = lqr_pole_assignment(LAM, B, MU, R=np.eye(2), method="stepwise")
    Qc, Kc, _ = lqr_pole_assignment(LAM, B, MU, R=1e7 * np.eye(2), method="stepwise")
    # 1e-8 relative: both are verified by an independent Riccati solve (pole error ~1e-12)
    np.testing.assert_allclose(Qc / 1e7, Q1, rtol=1e-8, atol=1e-8 * np.abs(Q1).max())
    np.testing.assert_allclose(Kc, K1, rtol=1e-8, atol=1e-8 * np.abs(K1).max())
    ach = np.sort_complex(np.linalg.eigvals(LAM - B @ Kc))
    np.testing.assert_allclose(ach, np.sort_complex(MU), atol=1e-9 * 3.2)  # the pole check
