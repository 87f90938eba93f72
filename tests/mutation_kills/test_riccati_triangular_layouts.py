"""Kill tests (docs/mutation.md) for the direct LAPACK triangular solve of the Riccati layer
(``solve_triangular`` in lq/riccati/lapack_calls.py), against scipy.linalg.solve_triangular,
whose layout handling and errors it reproduces: both triangles, in both memory orders (a
Fortran-ordered ``a`` goes to ``dtrtrs`` as it is, a C-ordered one as its transpose), and a
zero first pivot.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.riccati.lapack_calls import solve_triangular


def _triangle(lower, order):
    rng = np.random.default_rng(7)
    full = rng.standard_normal((4, 4)) + 4.0 * np.eye(4)  # well-conditioned triangle
    a = np.tril(full) if lower else np.triu(full)
    # the other triangle holds garbage that must not be read
    junk = np.triu(full, 1) * 100.0 if lower else np.tril(full, -1) * 100.0
    return np.array(a + junk, order=order)


@pytest.mark.parametrize("order", ["C", "F"])
@pytest.mark.parametrize("lower", [True, False])
def test_the_solve_reads_the_named_triangle_in_either_layout(lower, order):
    """``x`` solves ``tri(a) x = b`` (``rtol = 1e-13``, a residual of order-1 data; the bits are
    scipy's, checked with ``array_equal``)."""
    a = _triangle(lower, order)
    b = np.random.default_rng(8).standard_normal((4, 2))
    x = solve_triangular(a, b, lower=lower)
    tri = np.tril(a) if lower else np.triu(a)
    np.testing.assert_allclose(tri @ x, b, rtol=1e-13, atol=1e-13)
    assert np.array_equal(x, sla.solve_triangular(a, b, lower=lower))


@pytest.mark.parametrize("order", ["C", "F"])
def test_a_zero_first_pivot_is_a_singular_matrix(order):
    """``a_00 = 0``: ``dtrtrs`` reports ``info = 1``, which scipy (and this call) turn into
    ``LinAlgError`` naming diagonal 0."""
    a = np.array([[0.0, 0.0], [1.0, 2.0]], order=order)
    with pytest.raises(np.linalg.LinAlgError, match="diagonal 0"):
        solve_triangular(a, np.ones((2, 1)), lower=True)
    with pytest.raises(np.linalg.LinAlgError):
        sla.solve_triangular(a, np.ones((2, 1)), lower=True)
