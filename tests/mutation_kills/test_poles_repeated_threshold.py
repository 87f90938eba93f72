"""lqr_pole_assignment (gncrepro.lq.poles.assign) on ordinary requests: no warning at all
(``np.finfo`` must name its dtype: ``np.finfo(None)`` is float64 but deprecated since numpy
1.25, a ``DeprecationWarning``), and targets closer than ``1e-8 max(1, max|t|)`` are repeated
ones: the least-gain refinement, whose residuals divide by the targets' separations, is not run
for them (``refinement["stopped"]`` says so) and is run for targets just farther apart."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import lqr_pole_assignment

NOT_REFINED = "repeated targets: not refined"


def test_an_ordinary_request_warns_nothing():
    A = np.array([[0.0, 1.0], [-2.0, -0.3]])
    B = np.array([[0.0], [1.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Q, K, info = lqr_pole_assignment(A, B, [-1.0, -2.0])
    P = solve_continuous_are(A, B, Q, np.eye(1))
    lam = np.sort(np.linalg.eigvals(A - B @ B.T @ P).real)
    np.testing.assert_allclose(lam, [-2.0, -1.0], rtol=1e-8)  # the default pole_tol
    np.testing.assert_allclose(K, B.T @ P, rtol=1e-8, atol=1e-12)  # K = R^-1 B^T P


@pytest.mark.parametrize(
    ("A", "targets", "repeated"),
    [
        # max|t| = 10: the threshold is 1e-7; 5e-8 apart are repeated
        (np.random.default_rng(11).normal(size=(3, 3)), [-10.0, -10.0 - 5e-8, -3.0], True),
        # max|t| < 1: the threshold is 1e-8; 1.5e-8 apart are distinct, 0.5e-8 repeated
        (np.array([[-0.1, 0.05, 0.0], [0.0, -0.2, 0.03], [0.02, 0.0, -0.15]]),
         [-0.5, -0.5 - 1.5e-8, -0.8], False),
        (np.array([[-0.1, 0.05, 0.0], [0.0, -0.2, 0.03], [0.02, 0.0, -0.15]]),
         [-0.5, -0.5 - 0.5e-8, -0.8], True),
    ],
)  # fmt: skip
def test_repeated_targets_are_not_refined(A, targets, repeated):
    B = np.random.default_rng(11).normal(size=(3, 2))
    Q, K, info = lqr_pole_assignment(A, B, targets)
    assert (info.refinement["stopped"] == NOT_REFINED) is repeated
