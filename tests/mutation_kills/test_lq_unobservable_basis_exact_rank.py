"""``unobservable_basis`` with ``rtol = 0`` (exact rank): a Krylov block that projects to an
exact zero adds no direction, so the unobservable mode of a diagonal system stays (mutation
kill: ``s >= tol`` would take the zero singular value's arbitrary vector into the span).
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.detectability import unobservable_basis


def test_exact_rank_keeps_the_unobservable_coordinate():
    # A = diag(-1, -2), C = [1, 0]: x2 never reaches y (Kailath Sec. 2.4); A^T e1 = -e1 lies
    # in the span exactly, its projection is exactly 0, a rank-0 block at any rtol >= 0
    V = unobservable_basis(np.diag([-1.0, -2.0]), [[1.0, 0.0]], rtol=0.0)
    assert V.shape == (2, 1)
    np.testing.assert_allclose(np.abs(V[:, 0]), [0.0, 1.0], atol=1e-15)  # +-e2, orthonormal
