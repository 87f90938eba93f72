"""The stopping rule of :func:`gncrepro.lq.riccati.bound.norm1_estimate` on a tie: it follows
LAPACK ``dlacn2`` (its documented model), which stops when the estimate of a new unit vector
does not exceed the previous one (``IF( EST.LE.ESTOLD ) GO TO 120``: "<=", a tie stops), and
then takes the alternative test vector.

The operator is an integer 4 x 4 matrix ``M`` acting on the entries of a 2 x 2 matrix, for
which every step can be followed by hand (exact binary fractions):

- start ``X = 1/4``: ``M X`` has row sums / 4 ``(-0.5, -0.25, 0.5, -0.25)``, estimate 1.5;
- ``Z = M^T sign(M X) = (4, -8, 7, 3)``: the largest entry picks ``j = (0, 1)``, the symmetric
  unit vector ``(e_01 + e_10) / 2``, with ``M X = (-0.5, 0, 0, 1)``: estimate 1.5 again, a tie,
  so the iteration stops at 1.5;
- the alternative vector, symmetrised, is ``(1, 1/6, 1/6, -2)``, with ``||M x||_1 = 15.5``
  and ``||x||_1 = 10/3``: 4.65, the result.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.riccati.bound import norm1_estimate

M = np.array([[2, 2, -3, -3], [-2, 1, -1, 1], [1, -3, 3, 1], [-3, 2, 0, 0]], dtype=float)


def test_a_tie_stops_the_iteration_as_in_dlacn2():
    def apply(X):
        return (M @ X.ravel()).reshape(2, 2)

    def apply_t(X):
        return (M.T @ X.ravel()).reshape(2, 2)

    x_alt = np.array([1.0, 1.0 / 6.0, 1.0 / 6.0, -2.0])
    alt = np.abs(M @ x_alt).sum() / np.abs(x_alt).sum()
    assert alt == pytest.approx(4.65, rel=1e-15)  # the hand computation above
    assert norm1_estimate(apply, apply_t, 2) == pytest.approx(4.65, rel=1e-14)
