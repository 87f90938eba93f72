"""The eigenvalues read off a real Schur form, and the damping ratios derived from them, against
numpy's eigenvalues (mutation kills of feedback_costs).

A standardised real Schur form (LAPACK ``dgees``, as scipy returns it) has 1x1 blocks for real
eigenvalues and 2x2 blocks ``[[a, b], [c, a]]``, ``b c < 0``, for a pair ``a +- i sqrt(-b c)``;
the matrices below mix both kinds, in both orders, with ``sqrt(-b c)`` far from 1. The damping
ratios are those of the eigenvalues with ``Im s > 0`` only (a real eigenvalue is no mode).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.feedback_costs import _schur_eigenvalues, feedback_performance, modal_damping


def _mixed(seed):
    # real eigenvalues -3, -0.5 and pairs -0.2 +- 4.5i, -1 +- 0.3i, mixed by an orthogonal basis
    pair1, pair2 = [[-0.2, 4.5], [-4.5, -0.2]], [[-1, 0.3], [-0.3, -1]]
    blocks = sla.block_diag([[-3.0]], pair1, [[-0.5]], pair2)
    Q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((6, 6)))
    return Q @ blocks @ Q.T


def _sorted(ev):
    return np.array(sorted(ev, key=lambda z: (round(z.real, 9), round(z.imag, 9))))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_schur_eigenvalues_are_the_eigenvalues(seed):
    M = _mixed(seed)
    T, _ = sla.schur(M, output="real")
    ev = _schur_eigenvalues(T)
    # both are backward stable: the eigenvalues (well separated, condition ~ 1) agree to
    # a few ulps of ||M|| ~ 5
    np.testing.assert_allclose(_sorted(ev), _sorted(np.linalg.eigvals(M)), atol=1e-12)
    # each pair in its 2x2 block: the upper-left entry has the + sign
    for i in np.nonzero(np.abs(np.diag(T, -1)) > 0)[0]:
        assert ev[i].imag > 0 and ev[i + 1] == np.conj(ev[i])


def test_damping_of_a_closed_loop_with_real_eigenvalues():
    # K = 0: the closed loop is M itself (stable); X0 = I, Q = I: cost trace(P) of A^T P + P A = -I
    M = _mixed(4)
    n = M.shape[0]
    eye, B, K = np.eye(n), np.ones((n, 1)), np.zeros((1, n))
    cost, zeta = feedback_performance(M, B, eye, 1.0, K, eye)
    # two oscillatory modes, in ascending damped frequency: -1 +- 0.3i then -0.2 +- 4.5i
    expected = [1 / np.hypot(1, 0.3), 0.2 / np.hypot(0.2, 4.5)]
    np.testing.assert_allclose(zeta, expected, rtol=1e-12)  # eigenvalues to rounding, cond ~ 1
    P = sla.solve_continuous_lyapunov(M.T, -np.eye(n))
    np.testing.assert_allclose(cost, np.trace(P), rtol=1e-12)  # two backward-stable solves
    w, z = modal_damping(M)
    np.testing.assert_allclose(w, [np.hypot(1, 0.3), np.hypot(0.2, 4.5)], rtol=1e-12)
    np.testing.assert_allclose(z, expected, rtol=1e-12)


def test_modes_of_equal_damped_frequency_keep_their_order():
    # eight modes with only two damped frequencies (ties in Im s), block diagonal: the
    # eigenvalues come out in block order and ties keep it (a stable sort), so the ratios of
    # the modes at frequency 2 come first, in block order, then those at frequency 3
    zetas = [0.05, 0.3, 0.1, 0.25, 0.02, 0.4, 0.15, 0.2]
    wd = [2.0, 3.0, 2.0, 3.0, 2.0, 3.0, 2.0, 3.0]
    blocks = []
    for z, d in zip(zetas, wd, strict=True):
        a = -z * d / np.sqrt(1 - z**2)  # Re s for damped frequency d and ratio z
        blocks.append([[a, d], [-d, a]])
    A = sla.block_diag(*blocks)
    expected = [z for z, d in zip(zetas, wd, strict=True) if d == 2.0]
    expected += [z for z, d in zip(zetas, wd, strict=True) if d == 3.0]
    _, z = modal_damping(A)
    np.testing.assert_allclose(z, expected, rtol=1e-12)  # -Re s / |s| of exact blocks
    n = A.shape[0]
    _, zf = feedback_performance(A, np.ones((n, 1)), np.eye(n), 1.0, np.zeros((1, n)), np.eye(n))
    np.testing.assert_allclose(zf, expected, rtol=1e-12)


def test_modal_damping_names_its_argument():
    with pytest.raises(ValueError, match=r"^A must be square"):
        modal_damping(np.ones((2, 3)))
