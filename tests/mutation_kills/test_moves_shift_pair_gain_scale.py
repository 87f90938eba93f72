"""The pair move's least-gain choice (gncrepro.lq.poles.moves.shift_pair) does not depend on
the scale of ``BtW``: it enters only the gains ``||BtW P~||_F``, which a factor ``c`` scales
uniformly, so the same ``P~, Q~`` must come back for ``BtW`` times any power of two, also where
the gains themselves would underflow (``1e-300``) or overflow (``1e300``) when squared; and the
scale of ``G~`` alone (``BtW`` unchanged: a weight ``R`` that is not in ``BtW``) scales the move
as ``1 / s``.  (Two fixes of this session scaled ``G~`` and ``BtW`` together, or ``G~``
alone; each failed the other's case.)"""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])
MU = np.array([-3 + 1j, -3 - 1j])
G0 = np.array([[1.0, 0.2], [0.2, 0.7]])  # full rank, not isotropic: the conic search
BTW = np.array([[1.0, 0.3], [-0.4, 0.8]])


@pytest.fixture(scope="module")
def unit_move():
    return ps.shift_pair(LAM, G0, MU, BTW)


@pytest.mark.parametrize("c", [2.0**-1000, 2.0**-200, 2.0**200, 2.0**1000])
def test_the_scale_of_btw_leaves_the_move_unchanged(unit_move, c):
    P1, Q1 = unit_move
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow or underflow warnings
        Pt, Qt = ps.shift_pair(LAM, G0, MU, c * BTW)
    # the same search on gains scaled by a power of two: the same point, to the last bits
    np.testing.assert_allclose(Pt, P1, rtol=0, atol=1e-12 * np.abs(P1).max())
    np.testing.assert_allclose(Qt, Q1, rtol=0, atol=1e-12 * np.abs(Q1).max())


@pytest.mark.parametrize("e", [-540, 540])
def test_the_scale_of_g_alone_scales_the_move(unit_move, e):
    P1, Q1 = unit_move
    s = 2.0**e
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Pt, Qt = ps.shift_pair(LAM, s * G0, MU, BTW)
    np.testing.assert_allclose(s * Pt, P1, rtol=0, atol=1e-12 * np.abs(P1).max())
    np.testing.assert_allclose(s * Qt, Q1, rtol=0, atol=1e-12 * np.abs(Q1).max())
    # the move places the targets (eig(Lam - G~ P~) = mu, 1e-12 of |mu|)
    ach = np.sort_complex(np.linalg.eigvals(LAM - (s * G0) @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(MU), rtol=0, atol=1e-12 * 3.2)
