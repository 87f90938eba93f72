"""``unobservable_basis`` against the null space of the observability matrix (mutation kills).

The unobservable subspace of ``(A, C)`` is the null space of ``O = [C; C A; ...; C A^(n-1)]``
(Kalman); ``scipy.linalg.null_space`` of ``O`` gives it independently, and the returned basis
must be orthonormal, span the same subspace (equal orthogonal projectors), and be
``A``-invariant with ``C V = 0``.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.detectability import unobservable_basis

TOL = 1e-9  # projector / residual agreement on well-conditioned systems of order <= 6


def _system(n_obs, n_unobs, p, seed, chain=False):
    """(A, C) with an observable part of order n_obs and an unobservable one of order n_unobs,
    in random orthonormal coordinates. ``chain``: a single output reaching the observable
    states one integrator at a time (several Krylov steps needed)."""
    rng = np.random.default_rng(seed)
    n = n_obs + n_unobs
    if chain:
        Ao = np.diag(np.ones(n_obs - 1), 1) - 0.3 * np.eye(n_obs)
    else:
        Ao = rng.standard_normal((n_obs, n_obs))
    Au = rng.standard_normal((n_unobs, n_unobs))
    A21 = rng.standard_normal((n_unobs, n_obs))  # the seen part drives the unseen one only
    A = np.block([[Ao, np.zeros((n_obs, n_unobs))], [A21, Au]])
    Co = np.zeros((p, n_obs))
    if chain:
        Co[0, 0] = 1.0
    else:
        Co = rng.standard_normal((p, n_obs))
    C = np.hstack([Co, np.zeros((p, n_unobs))])
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    return Q.T @ A @ Q, C @ Q


def _check(A, C, V):
    n = A.shape[0]
    obs = np.vstack([C @ np.linalg.matrix_power(A, i) for i in range(n)]) if C.size else None
    ref = sla.null_space(obs) if obs is not None else np.eye(n)
    assert V.shape == (n, ref.shape[1])
    np.testing.assert_allclose(V.T @ V, np.eye(V.shape[1]), rtol=0, atol=TOL)
    np.testing.assert_allclose(V @ V.T, ref @ ref.T, rtol=0, atol=TOL)
    if V.shape[1]:
        scale = max(1.0, np.linalg.norm(A, 2))
        assert np.linalg.norm(C @ V) <= TOL * scale if C.size else True
        AV = A @ V
        assert np.linalg.norm(AV - V @ (V.T @ AV)) <= TOL * scale  # A-invariant


@pytest.mark.parametrize(
    ("n_obs", "n_unobs", "p", "chain"),
    [(3, 2, 1, False), (4, 2, 1, True), (2, 3, 2, False), (5, 0, 1, True), (3, 0, 2, False)],
)
def test_basis_is_the_null_space_of_the_observability_matrix(n_obs, n_unobs, p, chain):
    A, C = _system(n_obs, n_unobs, p, seed=10 * n_obs + n_unobs, chain=chain)
    V = unobservable_basis(A, C)
    assert V.shape[1] == n_unobs
    _check(A, C, V)


def test_no_outputs_or_zero_outputs_leave_everything_unobservable():
    A = np.array([[0.0, 1.0, 0.0], [-2.0, -0.1, 0.0], [0.0, 0.0, -1.0]])
    for C in (np.zeros((0, 3)), np.zeros((2, 3))):
        V = unobservable_basis(A, C)
        assert V.shape == (3, 3)
        np.testing.assert_allclose(V.T @ V, np.eye(3), rtol=0, atol=1e-12)


def test_zero_system_and_empty_system():
    V = unobservable_basis(np.zeros((2, 2)), np.zeros((1, 2)))
    assert V.shape == (2, 2)  # nothing is seen: the whole space (scale 0 -> 1)
    V = unobservable_basis(np.zeros((2, 2)), np.array([[1.0, 0.0]]))
    _check(np.zeros((2, 2)), np.array([[1.0, 0.0]]), V)  # the second state, unseen
    assert V.shape == (2, 1) and abs(abs(V[1, 0]) - 1.0) <= 1e-12
    assert unobservable_basis(np.zeros((0, 0)), np.zeros((1, 0))).shape == (0, 0)


def test_rank_tolerance_is_relative_to_the_system_scale():
    """A coupling of 1e-12 relative to ``||A||``: unobservable at the default ``rtol`` whatever
    the system's units, observable for a smaller ``rtol``."""
    for units in (1e-6, 1.0, 1e6):
        A = units * np.array([[-1.0, 0.0], [1e-12, -2.0]])  # state 0 reaches state 1 weakly
        C = units * np.array([[0.0, 1.0]])  # only state 1 is measured
        assert unobservable_basis(A, C).shape == (2, 1)
        assert unobservable_basis(A, C, rtol=1e-14).shape == (2, 0)


def test_one_state():
    assert unobservable_basis(np.array([[-1.0]]), np.array([[0.0]])).shape == (1, 1)
    assert unobservable_basis(np.array([[-1.0]]), np.array([[2.0]])).shape == (1, 0)


def test_single_precision_is_computed_in_double():
    A, C = _system(3, 2, 1, seed=4)
    V32 = unobservable_basis(A.astype(np.float32), C.astype(np.float32))
    V = unobservable_basis(A.astype(np.float32).astype(float), C.astype(np.float32).astype(float))
    assert V32.dtype == np.float64
    # the same numbers in double: equal to rounding (float32 arithmetic would be ~1e-7 off)
    np.testing.assert_allclose(V32 @ V32.T, V @ V.T, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("A", "C", "rtol", "k"),
    [
        # the scale is ||A||_2 = 2 (not the Frobenius norm sqrt(5)): a coupling of 1e-12 is
        # seen for rtol = 1e-12 / 2.1 (tol = 0.95e-12) and would not be for sqrt(5) rtol
        (np.array([[-1.0, 0.0], [1e-12, -2.0]]), np.array([[0.0, 1e-3]]), 1e-12 / 2.1, 0),
        # the scale is ||C||_2 = 1 when it exceeds ||A||_2 = 2e-3: a coupling of 1e-11 is below
        # tol = 1e-10 (unseen), above rtol ||A||_2 = 2e-13
        (np.array([[-1e-3, 0.0], [1e-11, -2e-3]]), np.array([[0.0, 1.0]]), 1e-10, 1),
        # ||C||_2 = 1 (not its Frobenius norm sqrt(2)): a coupling of 1.2e-10 is above
        # tol = 1e-10 (seen), below sqrt(2) 1e-10
        (
            np.array([[-1e-3, 0.0, 1.2e-10], [0.0, -2e-3, 0.0], [0.0, 0.0, -3e-3]]),
            np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
            1e-10,
            0,
        ),
    ],
)
def test_the_scale_is_the_larger_two_norm(A, C, rtol, k):
    assert unobservable_basis(A, C, rtol=rtol).shape == (A.shape[0], k)
