"""The symmetry test of :func:`gncrepro.lq.riccati.core.stable_subspace_solution`: the stable
invariant subspace ``[Z11; Z21]`` of a Hamiltonian is the graph of the symmetric ``P``, so
``Z11^T Z21 = Z11^T P Z11`` is symmetric; an asymmetry beyond the documented loose bound
``max(1e3 eps, 1e-6 ||Z11^T Z21||_1)`` (relative to the size of ``Z11^T Z21``) refuses the
subspace as unreliable.

The matrices here are built with a known stable subspace: ``H = V diag(-1, -2, -3, 1, 2, 3)
V^-1`` with ``V = [[I, 0], [X, I]]``, whose stable subspace is the graph ``[I; X]``, so the
solution is ``X`` when ``X`` is symmetric.  ``X = c I`` with a small ``c = 1e-3`` makes
``||Z11^T Z21||_1`` about ``c``, where a bound relative to it (``1e-6 c``) and one divided by
it (``1e-6 / c``) are far apart.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.riccati.core import InitialSolveFailed, stable_subspace_solution

N = 3
C = 1e-3
K = np.array([[0.0, 1.0, -0.5], [-1.0, 0.0, 0.7], [0.5, -0.7, 0.0]])  # antisymmetric


def _hamiltonian_like(X):
    V = np.block([[np.eye(N), np.zeros((N, N))], [X, np.eye(N)]])
    H = V @ np.diag([-1.0, -2.0, -3.0, 1.0, 2.0, 3.0]) @ np.linalg.inv(V)
    return H, float(np.abs(H).sum(axis=0).max())


def test_a_symmetric_graph_gives_its_matrix():
    """``X = c I + 0.1 c S`` (symmetric): the solution is ``X`` (to rounding of ``||X||``)."""
    S = np.array([[1.0, 0.2, 0.0], [0.2, -1.0, 0.3], [0.0, 0.3, 0.5]])
    X = C * np.eye(N) + 0.1 * C * S
    H, h_norm = _hamiltonian_like(X)
    np.testing.assert_allclose(stable_subspace_solution(H, h_norm), X, rtol=0, atol=1e-14)


def test_an_asymmetric_graph_is_refused_relative_to_its_size():
    """``X = c I + 0.01 c K`` (``K`` antisymmetric): a relative asymmetry of about ``1e-2``,
    ``1e4`` times the bound ``1e-6 ||Z11^T Z21||_1``, is refused by name (a bound divided by
    the size, ``1e-6 / c = 1e-3``, would pass its absolute asymmetry of about ``2.5e-5``)."""
    H, h_norm = _hamiltonian_like(C * np.eye(N) + 0.01 * C * K)
    with pytest.raises(InitialSolveFailed, match=r"^Z11\^T Z21 is not symmetric"):
        stable_subspace_solution(H, h_norm)
