"""The step-wise weight and the single-input spectral factor against their definitions: the
weight is >= 0, its stabilizing Riccati solution (scipy's solve_continuous_are) places the
targets (numpy's eigenvalues), the step-wise P is that solution, and a single-input gain is
the unique placement gain (scipy.signal.place_poles)."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are
from scipy.signal import place_poles

from gncrepro.lq.poles import InfeasiblePolesError
from gncrepro.lq.poles.stepwise import (
    StepwiseFailure,
    _plan,
    single_input_spectral_factor,
    stepwise_weight,
)


def _left_shifted(ev, rng):
    """Targets each eigenvalue moved left with its imaginary part kept (every 1x1 and 2x2
    step's condition holds: mu <= -|lam|, and n0sq, n1sq > 0 for a pair)."""
    out = []
    for z in ev:
        if z.imag < 0:
            continue
        re = -abs(z.real) - rng.uniform(0.3, 1.5)
        out += [complex(re, z.imag), complex(re, -z.imag)] if z.imag > 0 else [complex(re)]
    return np.array(out)


def _closes(x, y, tol):
    np.testing.assert_allclose(np.sort_complex(x), np.sort_complex(y), atol=tol)


@pytest.mark.parametrize("m", [1, 2, 3])
def test_stepwise_weight_is_a_riccati_decomposition(m):
    rng = np.random.default_rng(40 + m)
    done = 0
    for _ in range(6):
        n = int(rng.integers(3, 6))
        A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
        R = np.diag(rng.uniform(0.5, 2.0, m))
        Rinv = np.linalg.inv(R)
        tg = _left_shifted(np.linalg.eigvals(A), rng)
        try:
            Q, P, steps = stepwise_weight(A, B, Rinv, tg)
        except StepwiseFailure:
            continue
        done += 1
        w = np.linalg.eigvalsh(0.5 * (Q + Q.T))
        assert w.min() >= -1e-10 * max(abs(w).max(), 1.0)  # a sum of Q~ >= 0 blocks
        # P is the stabilizing solution for (A, B, Q, R): scipy's, 1e-7 relative
        Pref = solve_continuous_are(A, B, 0.5 * (Q + Q.T), R)
        np.testing.assert_allclose(P, Pref, rtol=1e-7, atol=1e-7 * np.abs(Pref).max())
        # and it places the targets (1e-7: the eigenvalues of these small closed loops)
        _closes(np.linalg.eigvals(A - B @ Rinv @ B.T @ P), tg, 1e-7 * max(1, abs(tg).max()))
        # every step moved some eigenvalues to some targets with a nonnegative block weight
        moved = [t for s in steps for t in s["targets"]]
        assert len(moved) <= n and all(min(s["eig_q_step"]) >= -1e-10 for s in steps)
        assert all(any(abs(t - u) < 1e-12 for u in tg) for t in moved)
    assert done >= 2


def test_targets_equal_to_eigenvalues_take_no_step():
    # stable A, its own eigenvalues as targets: nothing to move, Q = P = 0
    A = np.array([[-1.0, 2.0, 0.0], [-2.0, -1.0, 0.0], [0.0, 0.0, -3.0]])
    Q, P, steps = stepwise_weight(A, np.eye(3)[:, :2], np.eye(2), np.linalg.eigvals(A))
    assert steps == [] and not Q.any() and not P.any()


def test_plan_pairs_complex_targets_with_real_eigenvalues_and_back():
    def kinds(blocks):
        return sorted(
            (len(e), bool(np.iscomplex(e[0])), bool(np.iscomplex(t[0]))) for e, t in blocks
        )

    # a complex target pair takes the two real eigenvalues of largest magnitude
    blocks = _plan(np.array([-1.0, -2.0, -3.0]), np.array([-2 + 1j, -2 - 1j, -4.0]), 1e-9)
    assert kinds(blocks) == [(1, False, False), (2, False, True)]
    pair = next(e for e, t in blocks if len(e) == 2)
    assert sorted(z.real for z in pair) == [-3.0, -2.0]
    # a complex eigenvalue pair goes to the two real targets of largest magnitude
    blocks = _plan(np.array([3j, -3j, -1.0]), np.array([-4.0, -5.0, -6.0]), 1e-9)
    assert kinds(blocks) == [(1, False, False), (2, True, False)]
    pair = next(t for e, t in blocks if len(e) == 2)
    assert sorted(z.real for z in pair) == [-6.0, -5.0]
    for e, t in blocks:  # each block moves a conjugate-closed set to a conjugate-closed set
        assert np.allclose(np.sort_complex(np.conj(e)), np.sort_complex(e))
        assert np.allclose(np.sort_complex(np.conj(t)), np.sort_complex(t))
    with pytest.raises(StepwiseFailure, match="not enough real eigenvalues"):
        _plan(np.array([1j, -1j, -1.0]), np.array([-1 + 1j, -1 - 1j, -2 + 2j, -2 - 2j]), 1e-9)
    with pytest.raises(StepwiseFailure, match="not enough real targets"):
        _plan(np.array([1j, -1j, 2j, -2j]), np.array([-1 + 1j, -1 - 1j, -2.0]), 1e-9)


def test_real_blocks_pair_by_magnitude():
    # reals sorted by |.|: the smallest eigenvalue to the smallest target
    blocks = _plan(np.array([-3.0, 0.5, -1.0]), np.array([-4.0, -1.0, -2.0]), 1e-9)
    pairs = sorted((e[0].real, t[0].real) for e, t in blocks)
    assert pairs == [(-3.0, -4.0), (-1.0, -2.0), (0.5, -1.0)]


@pytest.mark.parametrize("n", [2, 3, 5])
def test_single_input_spectral_factor_places_the_lqr_poles(n):
    rng = np.random.default_rng(n)
    A, b = rng.normal(size=(n, n)), rng.normal(size=(n, 1))
    C = rng.normal(size=(1, n))
    P0 = solve_continuous_are(A, b, C.T @ C + 0.1 * np.eye(n), np.eye(1))
    tg = np.linalg.eigvals(A - b @ b.T @ P0)  # LQR poles of a weight: reachable
    Q, h = single_input_spectral_factor(A, b, tg)
    assert np.array_equal(Q, np.outer(h, h)) and h.shape == (n,)
    Q2, h2 = single_input_spectral_factor(A, b.ravel(), tg)  # b as a vector: the same
    assert np.array_equal(h, h2)
    P = solve_continuous_are(A, b, Q, np.eye(1))
    K = b.T @ P
    scale = max(1.0, np.abs(tg).max())
    _closes(np.linalg.eigvals(A - b @ K), tg, 1e-7 * scale)  # the targets, 1e-7 relative
    # one input: the placement gain is unique, so K is scipy's place_poles gain
    Kp = place_poles(A, b, tg).gain_matrix
    np.testing.assert_allclose(K, Kp, rtol=1e-6, atol=1e-8 * np.abs(Kp).max())


def test_single_input_spectral_factor_refusals():
    A, b = np.diag([-2.0, -3.0]), np.array([1.0, 1.0])
    # slower than the open loop: D(jw) < 0 at high frequency (sum p^2 < sum lambda^2)
    with pytest.raises(InfeasiblePolesError, match="high frequency"):
        single_input_spectral_factor(A, b, [-1.0, -1.5])


_T3 = np.array([[1.0, 0.3, 0.2], [0.0, 1.0, 0.4], [0.1, 0.0, 1.0]])  # non-orthogonal eigenvectors


def _places_exactly(A, B, tg, tol=1e-10):
    Q, P, steps = stepwise_weight(A, B, np.eye(B.shape[1]), np.asarray(tg, dtype=complex))
    Qs = 0.5 * (Q + Q.T)
    P2 = solve_continuous_are(A, B, Qs, np.eye(B.shape[1]))
    lam = np.linalg.eigvals(A - B @ B.T @ P2)
    _closes(lam, np.asarray(tg, dtype=complex), tol * max(1, np.abs(tg).max()))
    for s in steps:
        assert set(s) == {"eigenvalues", "targets", "eig_q_step"}
    return steps


@pytest.mark.parametrize(
    "A, tg",
    [
        # a real eigenvalue already at its target, then one to move (the loop goes on)
        (np.diag([-1.0, -2.0]), [-1.0, -3.0]),
        # a pair already at its targets, then a real eigenvalue to move
        (
            np.array([[-1.0, 1.0, 0.0], [-1.0, -1.0, 0.0], [0.0, 0.0, -2.0]]),
            [-1 + 1j, -1 - 1j, -3.0],
        ),
        # two real eigenvalues to a complex pair (a 2-d left basis from two real vectors)
        (np.diag([-1.0, -2.0]), [-3 + 1j, -3 - 1j]),
        # two of three real eigenvalues to a complex pair (the basis must not repeat a vector)
        (_T3 @ np.diag([-1.0, -2.0, -4.0]) @ np.linalg.inv(_T3), [-5 + 1j, -5 - 1j, -6.0]),
        # a complex pair to two real targets
        (np.array([[-1.0, 2.0], [-2.0, -1.0]]), [-3.0, -4.0]),
    ],
)
def test_stepwise_blocks_skip_only_what_is_in_place(A, tg):
    # B with coupled columns (B = I with a symmetric A keeps A - B B^T P symmetric: real poles)
    B = np.eye(A.shape[0])
    B[1, 0], B[1, 1] = 0.7, 0.2
    if A.shape == (3, 3):  # the 3x3 cases: a general two-input B
        B = np.random.default_rng(0).normal(size=(3, 2))
    _places_exactly(A, B, tg)


def test_a_pair_close_to_its_targets_is_still_moved():
    # 5e-9 (relative) from the targets: beyond 1e-14 scale, so moved to 1e-10
    A = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    t = -1.0 * (1 + 5e-9) + 1j
    _places_exactly(A, np.eye(2), [t, np.conj(t)], tol=1e-11)


def test_complex_pairs_are_matched_by_magnitude():
    # eigenvalues -0.1 +- 1j and -0.2 +- 5j, targets -1 +- 1j and -0.5 +- 5j: by magnitude the
    # slow pair goes to the slow targets (a real-part order would cross them)
    A = np.zeros((4, 4))
    A[:2, :2] = [[-0.1, 1.0], [-1.0, -0.1]]
    A[2:, 2:] = [[-0.2, 5.0], [-5.0, -0.2]]
    tg = [-1 + 1j, -1 - 1j, -0.5 + 5j, -0.5 - 5j]
    steps = _places_exactly(A, np.eye(4), tg)
    for s in steps:
        e, t = np.array(s["eigenvalues"]), np.array(s["targets"])
        assert abs(abs(e[0].imag) - abs(t[0].imag)) < 0.5  # each pair keeps its frequency


def test_plan_with_exactly_two_reals_for_a_pair():
    (block,) = _plan(np.array([-1.0, -2.0]), np.array([-2 + 1j, -2 - 1j]), 1e-9)
    assert len(block[0]) == 2
    (block,) = _plan(np.array([3j, -3j]), np.array([-4.0, -5.0]), 1e-9)
    assert len(block[1]) == 2
