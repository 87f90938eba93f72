"""``unobservable_basis`` takes extended-precision (``numpy.longdouble``) matrices as the
float64 matrices of the same values (mutation kills, review of tests/equivalent_mutants.md).

The documented arguments are array_like; the function converts ``A`` and ``C`` to float64
before any ``numpy.linalg`` call (numpy's ``linalg`` refuses longdouble arrays with a
``TypeError``), so a longdouble array holding float64 values gives the float64 basis, bit for
bit. The basis is checked against ``scipy.linalg.null_space`` of the observability matrix too.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.detectability import unobservable_basis

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)


def _system():
    """A 5-state (A, C) with a 2-dimensional unobservable subspace, in rotated coordinates."""
    rng = np.random.default_rng(7)
    Ao = rng.standard_normal((3, 3))
    A = np.block([[Ao, np.zeros((3, 2))], [rng.standard_normal((2, 3)), -np.eye(2)]])
    C = np.hstack([rng.standard_normal((1, 3)), np.zeros((1, 2))])
    Q, _ = np.linalg.qr(rng.standard_normal((5, 5)))
    return Q.T @ A @ Q, C @ Q


@pytest.mark.parametrize("which", ["A", "C", "both"])
def test_longdouble_matrices_give_the_float64_basis(which):
    A, C = _system()
    a = A.astype(LD) if which in ("A", "both") else A
    c = C.astype(LD) if which in ("C", "both") else C
    V = unobservable_basis(a, c)
    assert V.dtype == np.float64
    np.testing.assert_array_equal(V, unobservable_basis(A, C))
    obs = np.vstack([C @ np.linalg.matrix_power(A, i) for i in range(5)])
    ref = sla.null_space(obs)
    assert V.shape == (5, 2) == ref.shape
    # orthogonal projectors of a well-separated 2-dimensional subspace: rounding level
    np.testing.assert_allclose(V @ V.T, ref @ ref.T, rtol=0, atol=1e-9)
