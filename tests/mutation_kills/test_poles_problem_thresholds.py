"""A documented threshold of the residual map (gncrepro.lq.poles.problem) at its edge:
scaled_problem removes from ``L``'s column space the directions ``D^-1 X`` whose singular
value exceeds ``1e-10`` times the largest (strictly): one exactly at ``1e-10`` is a rounding
direction, kept admissible."""

import numpy as np

from gncrepro.lq.poles.problem import scaled_problem


def test_a_direction_exactly_at_the_relative_rank_threshold_stays_admissible():
    # A diagonal: balanced as it is (D = 1); X's singular values are exactly 1 and 1e-10 (an
    # SVD of a matrix with one nonzero per column is exact), so 1e-10 * sv[0] = sv[1]
    A = np.diag([-1.0, -2.0, -3.0])
    X = np.zeros((3, 2))
    X[0, 0], X[1, 1] = 1.0, 1e-10
    assert np.linalg.svd(X, compute_uv=False).tolist() == [1.0, 1e-10]
    prob, D, _ = scaled_problem(A, np.eye(3)[:, :2], np.eye(2), np.array([-1.0, -2, -3]), X)
    np.testing.assert_array_equal(D, np.ones(3))
    # only the first direction is removed: N spans the complement of e1 (orthonormal, 1e-15)
    assert prob.N.shape == (3, 2) and prob.constrained
    np.testing.assert_allclose(prob.N.T @ np.eye(3)[:, 0], 0.0, atol=1e-15)
    np.testing.assert_allclose(prob.N.T @ prob.N, np.eye(2), atol=1e-15)
