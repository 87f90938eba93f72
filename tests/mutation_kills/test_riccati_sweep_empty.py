"""No weights: :func:`gncrepro.lq.riccati.lqr_sweep` and :func:`kalman_sweep` return empty
stacks of their documented shapes, ``K`` (0, m, n) and ``P`` (0, n, n), ``L`` (0, n, p) and
``S`` (0, n, n), so that they stack with the results of other sweeps of the same system (a
defect before: ``K`` (0, m, 0), ``L`` (0, p, 0) with the axes of ``K``, ``P`` (0, 0, 0)).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.riccati.sweep import kalman_sweep, lqr_sweep

A = np.array([[-1.0, 0.5, 0.0], [0.0, -2.0, 0.3], [0.2, 0.0, -3.0]])
B = np.array([[0.0, 1.0], [1.0, 0.0], [0.5, 0.2]])  # m = 2
C = np.array([[1.0, 0.0, 0.0]])  # p = 1


def test_lqr_sweep_of_no_weight_has_the_documented_shapes():
    K, P, infos = lqr_sweep(A, B, np.eye(3), [])
    assert K.shape == (0, 2, 3) and P.shape == (0, 3, 3) and infos == []
    K1, P1, _ = lqr_sweep(A, B, np.eye(3), [1.0])
    assert np.concatenate([K, K1]).shape == (1, 2, 3)  # stacks with a one-weight sweep
    assert np.concatenate([P, P1]).shape == (1, 3, 3)


def test_kalman_sweep_of_no_weight_has_the_documented_shapes():
    L, S, infos = kalman_sweep(A, B, C, np.eye(2), [])
    assert L.shape == (0, 3, 1) and S.shape == (0, 3, 3) and infos == []
    L1, S1, _ = kalman_sweep(A, B, C, np.eye(2), [1.0])
    assert np.concatenate([L, L1]).shape == (1, 3, 1)
    assert np.concatenate([S, S1]).shape == (1, 3, 3)


def test_with_no_weight_the_order_is_read_from_a_alone_and_nothing_is_raised():
    """No call of ``lqr`` is made, so nothing is raised (the loop over no weights raises
    nothing); the order ``n`` of the empty stacks is ``A``'s number of rows (``A`` (n, n) in
    the documented shapes), whatever the other arguments, and 0 when ``A`` does not convert
    (no order can be read from it)."""
    B4 = np.ones((4, 2))  # 4 rows for a 3-state A: not looked at with no weight
    K, P, _ = lqr_sweep(A, B4, np.eye(3), [])
    assert K.shape == (0, 2, 3) and P.shape == (0, 3, 3)
    K, P, _ = lqr_sweep(np.ones((3, 4)), B, np.eye(3), [])  # rows, not columns
    assert K.shape == (0, 2, 3) and P.shape == (0, 3, 3)
    K, P, infos = lqr_sweep("not a matrix", B, np.eye(3), [])
    assert K.shape == (0, 2, 0) and P.shape == (0, 0, 0) and infos == []
