"""Kill tests (docs/mutation.md) for ``kalman`` (lq/riccati/solve.py): the filter's own name in
its refusals, each method on the dual problem (the pencil methods take the caller's ``C`` and
``V`` unscaled), the ``S >= 0`` check, the extended refinement on request, and the rounding
tolerance of ``W >= 0``.

Reference: the double integrator observed in position with noise on the acceleration,
``S = [[sqrt 2, 1], [1, sqrt 2]]``, ``L = [sqrt 2, 1]^T`` (closed form of the dual LQR).
"""

import numpy as np
import pytest

from gncrepro.lq.riccati.core import NEWTON_STEPS
from gncrepro.lq.riccati.solve import RiccatiError, kalman

A = np.array([[0.0, 1.0], [0.0, 0.0]])
BW = np.array([[0.0], [1.0]])
C = np.array([[1.0, 0.0]])
R2 = np.sqrt(2.0)


@pytest.mark.parametrize("method", ["schur", "scipy", "slycot", "sb02od", "pencil"])
def test_each_method_solves_the_filter(method):
    """``rtol = 1e-12``: a well-conditioned 2-state solve, refined."""
    L, S, info = kalman(A, BW, C, 1.0, 1.0, method=method)
    assert info.method == method
    np.testing.assert_allclose(S, [[R2, 1.0], [1.0, R2]], rtol=1e-12)
    np.testing.assert_allclose(L, [[R2], [1.0]], rtol=1e-12)


@pytest.mark.parametrize("extended", [True, False])
def test_extended_refinement_on_request(extended):
    """With ``extended=True`` at least one extended step follows the two double ones (the
    first is always taken); the solution is the closed form either way."""
    L, S, info = kalman(A, BW, C, 1.0, 1.0, extended=extended)
    np.testing.assert_allclose(S, [[R2, 1.0], [1.0, R2]], rtol=1e-12)
    if extended:
        assert info.newton_steps > NEWTON_STEPS
    else:
        assert info.newton_steps == NEWTON_STEPS


def test_a_refusal_names_the_filter():
    with pytest.raises(RiccatiError, match=r"^kalman: the estimated forward error bound"):
        kalman(A, BW, C, 1.0, 1.0, method="scipy", error_tol=1e-300)


def test_s_must_be_semidefinite():
    """``W = diag(-1e-12, 0)`` is ``>= 0`` to the rounding tolerance, and the exact
    stabilising ``S = diag(p, 0)``, ``p = -1e-12 / (1 + sqrt(1 - 1e-12)) < 0`` (``A = -I``,
    ``Bw = C = I``, ``V = I``; closed form) is refused by the ``S >= 0`` check."""
    with pytest.raises(RiccatiError, match=r"^kalman: solution is not positive semidefinite"):
        kalman(-np.eye(2), np.eye(2), np.eye(2), np.diag([-1e-12, 0.0]), np.eye(2))


def test_w_tolerance_is_relative_to_one_below_unit_scale():
    """``-1e-12 max(1, max|W|)``: at ``max|W| = 0.5`` the tolerance is ``1e-12`` (not
    ``5e-13``, not ``2e-12``)."""
    kalman(-np.eye(2), np.eye(2), np.eye(2), np.diag([0.5, -0.9e-12]), np.eye(2))
    with pytest.raises(ValueError, match=r"^W must be positive semidefinite"):
        kalman(-np.eye(2), np.eye(2), np.eye(2), np.diag([0.5, -1.5e-12]), np.eye(2))
