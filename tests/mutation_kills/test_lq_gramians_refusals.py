"""Seed Eq. 13's block-diagonal gramian against the exact single-mode gramian, and the
documented refusals of undamped modes and unstable matrices (mutation kills of gramians and
asymptotes).

The exact single-mode gramian (scipy's Lyapunov solver here) differs from Eq. 13's block in
the terms the docstring names: ``p12 = ||c_zq||^2 / (2 omega^2)`` and ``p11`` larger by
``zeta ||c_zq||^2 / omega - c_zq . c_zqd``; with those added back the two agree to rounding.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.asymptotes import crossover_parameter, expensive_gain_damped, expensive_weight
from gncrepro.lq.gramians import gramian_block_diagonal, observability_gramian
from gncrepro.models.modal import modal_model

OMEGA = np.array([2.0, 5.0, 0.7])
ZETA = np.array([0.05, 0.02, 0.3])
C_ZQ = np.array([[1.5, -0.4, 0.8], [0.3, 0.9, -1.2]])
C_ZQD = np.array([[0.2, 0.6, -0.5], [-0.7, 0.1, 0.4]])


def test_block_diagonal_gramian_is_the_exact_one_less_the_dropped_terms():
    m = modal_model(OMEGA, ZETA, [1.0, 0.5, 2.0], c_zq=C_ZQ, c_zqd=C_ZQD)
    P13 = gramian_block_diagonal(m)
    assert P13.shape == (6, 6)
    np.testing.assert_array_equal(P13, np.diag(np.diag(P13)))  # diagonal
    for i, (w, z) in enumerate(zip(OMEGA, ZETA, strict=True)):
        cq, cqd = C_ZQ[:, i], C_ZQD[:, i]
        Ai = np.array([[0.0, 1.0], [-(w**2), -2 * z * w]])
        Ci = np.column_stack([cq, cqd])
        P = sla.solve_continuous_lyapunov(Ai.T, -Ci.T @ Ci)
        p11 = P[0, 0] - z * (cq @ cq) / w + cq @ cqd
        # a 2x2 Lyapunov solve of a well-conditioned mode (zeta >= 0.02): rounding level
        np.testing.assert_allclose(P13[2 * i, 2 * i], p11, rtol=1e-10)
        np.testing.assert_allclose(P13[2 * i + 1, 2 * i + 1], P[1, 1], rtol=1e-10)
        np.testing.assert_allclose(P[0, 1], (cq @ cq) / (2 * w**2), rtol=1e-10)


def test_eq13_and_eq14_refuse_an_undamped_mode():
    m = modal_model(OMEGA, [0.05, 0.0, 0.3], [1.0, 0.5, 2.0], c_zq=C_ZQ, c_zqd=C_ZQD)
    with pytest.raises(ValueError, match="zeta > 0"):
        gramian_block_diagonal(m)
    with pytest.raises(ValueError, match="zeta > 0"):
        expensive_gain_damped(m, 1e4)
    # the crossover parameter of the undamped mode is inf, silently (documented)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        kappa = crossover_parameter(m, 1e4)
    assert np.isinf(kappa[1]) and np.all(np.isfinite(kappa[[0, 2]]))


def test_expensive_weight_refuses_a_zero_kappa():
    m = modal_model(OMEGA, ZETA, [1.0, 0.5, 2.0], c_zq=C_ZQ, c_zqd=C_ZQD)
    with pytest.raises(ValueError, match="kappa must be > 0"):
        expensive_weight(m, 0.0)


@pytest.mark.parametrize(
    "A",
    [
        [[0.0, 1.0], [-4.0, 0.0]],  # an undamped mode: eigenvalues +-2i
        [[0.0]],  # an integrator
        [[0.5, 0.0], [0.0, -1.0]],  # unstable, Re = 0.5 < 1
    ],
)
def test_observability_gramian_refuses_a_matrix_not_asymptotically_stable(A):
    n = len(A)
    with pytest.raises(ValueError, match="asymptotically stable"):
        observability_gramian(A, np.ones((1, n)))


def test_observability_gramian_names_its_arguments():
    A = np.diag([-1.0, -2.0, -3.0])
    with pytest.raises(ValueError, match=r"^A must be square"):
        observability_gramian(np.ones((2, 3)), np.ones((1, 3)))
    with pytest.raises(ValueError, match=r"^C must have 3 columns"):
        observability_gramian(A, np.ones((1, 2)))
    # and the right one: diagonal A, C = [1, 1, 1]: P_ij = 1 / (a_i + a_j) negated
    a = np.diag(A)
    np.testing.assert_allclose(
        observability_gramian(A, np.ones((1, 3))), -1.0 / (a[:, None] + a[None]), rtol=1e-12
    )  # Bartels-Stewart on a diagonal matrix: a few roundings per entry
