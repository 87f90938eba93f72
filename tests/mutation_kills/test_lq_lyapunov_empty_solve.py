"""``SchurLyapunov`` of the empty system: ``solve`` gives the empty ``X`` (its constructor
accepts ``M`` of shape (0, 0) by a branch of its own; ``dtrsyl`` refuses empty arrays with a
raw f2py error, fixed in ``solve``)."""

from __future__ import annotations

import numpy as np

from gncrepro.lq.lyapunov import SchurLyapunov


def test_empty_system_solves_to_the_empty_matrix():
    X = SchurLyapunov(np.zeros((0, 0))).solve(np.zeros((0, 0)))
    # the unique solution of the equation on R^0: shape (0, 0), float64 as for every n
    assert X.shape == (0, 0) and X.dtype == np.float64
