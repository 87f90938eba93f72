"""Kill tests (docs/mutation.md) for the method chain's balancing (lq/riccati/chain.py): each
initial solve that works in the caller's coordinates (scipy, slycot, sb02od, the pencil) has
its solution carried into the balanced coordinates (``P / (d d^T)``) before the refinement."""

import numpy as np
import pytest
import scipy.linalg as sl

from gncrepro.lq.riccati.core import symplectic_scaling
from gncrepro.lq.riccati.solve import care

# A stable random system in units a thousand times apart (mm, m, km): the same system as
# A0, B0, Q0 = I in a state basis scaled by S, so the symplectic scaling is far from 1.
_S = np.diag([1e-3, 1.0, 1e3])
_RNG = np.random.default_rng(0)
A0 = _RNG.standard_normal((3, 3)) - 2 * np.eye(3)
B0 = _RNG.standard_normal((3, 1))
A = _S @ A0 @ np.linalg.inv(_S)
B = _S @ B0
Q = np.linalg.inv(_S) @ np.linalg.inv(_S)


def test_the_problem_needs_balancing():
    d = symplectic_scaling(A, B @ B.T, Q)
    assert d.max() / d.min() > 1e5  # the scaling the chain applies is far from the identity


@pytest.mark.parametrize("method", ["schur", "scipy", "slycot", "sb02od", "pencil"])
def test_each_method_alone_solves_a_badly_scaled_problem(method):
    """Each method alone gives the stabilising solution, which in the unscaled basis is
    ``S^-T P0 S^-1`` with ``P0`` scipy's solution of the unit-scaled problem (an independent
    solve; ``rtol=1e-9``: the refined solution's relative error bound is far smaller, and the
    two bases differ by exact powers of ten only up to rounding).  A solution carried into the
    balanced coordinates the wrong way (``P dd`` for ``P / dd``) is off by factors up to
    1e12, and the refinement's check refuses it."""
    P, _, _, info = care(A, B, Q, 1.0, method=method)
    assert info.method == method
    Si = np.linalg.inv(_S)
    P_ref = Si.T @ sl.solve_continuous_are(A0, B0, np.eye(3), np.eye(1)) @ Si
    np.testing.assert_allclose(P, P_ref, rtol=1e-9, atol=0)
