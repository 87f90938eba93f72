"""The pair move (gncrepro.lq.poles.moves.shift_pair) asked to keep the pair where it is.

With targets equal to the eigenvalues of ``Lam`` the zero move ``P~ = 0`` (``Q~ = 0``, no gain
increment) lies on the conic: it is the least-gain move, whatever the input weight.  Here the
eigenvalues are exact in floating point (``diag(-1, -2)``, and ``-1 +- 1j`` of the real block
``[[-1, 1], [-1, -1]]``) so that every line of the sweep passes through ``P~ = 0`` (the plane's
point is ``0``, the quadratic's constant term exactly ``0``), a point with ``Q~ = 0``: on the
``Q~ >= 0`` boundary, and accepted by the search's ``min eig(Q~) / ||Q~|| >= -1e-12``."""

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

REQUESTS = {
    "reals": (np.diag([-1.0, -2.0]), np.array([-1.0, -2.0])),
    "pair": (np.array([[-1.0, 1.0], [-1.0, -1.0]]), np.array([-1 + 1j, -1 - 1j])),
}
WEIGHTS = {
    "isotropic": np.eye(2),
    "skewed": np.array([[1.0, 0.2], [0.2, 0.7]]),
    "coupled": np.array([[2.0, -0.5], [-0.5, 0.3]]),
}


@pytest.mark.parametrize("req", sorted(REQUESTS))
@pytest.mark.parametrize("weight", sorted(WEIGHTS))
@pytest.mark.parametrize("n_angles", [3, 8, 256])
def test_keeping_the_pair_is_the_zero_move(req, weight, n_angles):
    Lam, mu = REQUESTS[req]
    Pt, Qt = ps.shift_pair(Lam, WEIGHTS[weight], mu, np.eye(2), n_angles=n_angles)
    # the least gain is 0, reached only by P~ = 0 (||BtW P~||_F with BtW = I); then
    # Q~ = P~ G~ P~ - Lam^T P~ - P~ Lam = 0: both exactly (the grid's own point r = 0)
    assert np.array_equal(Pt, np.zeros((2, 2)))
    assert np.array_equal(Qt, np.zeros((2, 2)))
