"""stepwise_weight (gncrepro.lq.poles.stepwise) with targets at its relative tolerances.

Its rules (the source): with ``scale = max(1, max|t|, max|lambda(A)|)``, a target whose
imaginary part is at most ``1e-9 scale`` is a real target (so a pair that close to the axis is
placed as a real double pole, missing only by that imaginary part); a real pole within
``1e-14 scale`` of its target, or a pair within that of its targets, is not shifted (no step).
Every placement is checked on the closed-loop poles of scipy's CARE at the returned weight."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.stepwise import stepwise_weight


def _poles(A, B, Q):
    P = solve_continuous_are(A, B, Q, np.eye(B.shape[1]))
    return np.linalg.eigvals(A - B @ B.T @ P)


def _miss(ev, tg):
    # largest distance from a target to the nearest closed-loop pole, and back
    d = np.abs(np.asarray(ev)[:, None] - np.asarray(tg)[None, :])
    return max(d.min(axis=0).max(), d.min(axis=1).max())


@pytest.mark.parametrize(
    ("A", "tg"),
    [
        # scale 1000 from the targets: 1e-7 <= 1e-9 * 1000, a real double pole at -1000
        (np.diag([0.1, 0.2]), np.array([-1000 + 1e-7j, -1000 - 1e-7j])),
        # scale 1 (every magnitude < 1): 7e-10 <= 1e-9, real
        (np.diag([0.3, 0.2]), np.array([-0.5 + 7e-10j, -0.5 - 7e-10j])),
        # scale 1: the imaginary part exactly 1e-9 * 1.0, the end of the closed bound: real
        (np.diag([0.3, 0.2]), np.array([-0.5 + 1e-9j, -0.5 - 1e-9j])),
    ],
)
def test_near_real_pair_is_placed_as_a_real_double_pole(A, tg):
    B = np.eye(2)
    Q, P, steps = stepwise_weight(A, B, np.eye(2), tg)
    assert [len(s["targets"]) for s in steps] == [1, 1]  # two real moves
    assert all(s["targets"][0].imag == 0 for s in steps)
    assert np.linalg.eigvalsh(Q).min() >= -1e-12 * np.abs(Q).max()  # Q >= 0
    # poles at the real part, a double pole: the miss is the imaginary part (+ rounding)
    ev = _poles(A, B, Q)
    assert _miss(ev, tg) <= abs(tg[0].imag) + 1e-12 * abs(tg[0])
    np.testing.assert_allclose(P, solve_continuous_are(A, B, Q, np.eye(2)), rtol=1e-9, atol=0)


@pytest.mark.parametrize("offset", [5e-9, 2e-9])
def test_pair_a_little_off_its_targets_is_shifted(offset):
    # eigenvalues -1 +- 1j, targets -(1 + offset) +- 1j: far above 1e-14 scale (scale 1.41),
    # so the pair moves; the poles of the CARE at the weight hit the targets to 1e-12
    A = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    B = np.eye(2)
    tg = np.array([-(1 + offset) + 1j, -(1 + offset) - 1j])
    Q, _, steps = stepwise_weight(A, B, np.eye(2), tg)
    assert len(steps) == 1
    assert _miss(_poles(A, B, Q), tg) <= 1e-12


def test_pole_within_the_skip_tolerance_is_not_shifted():
    # scale 100: -100 and a target 8 ulps (1.1e-13 <= 1e-14 * 100) away: no step for it; the
    # pair -1 +- 1j with targets 2 ulps of 1 off (4.4e-16): no step either; only -2 -> -3 moves
    A = np.zeros((4, 4))
    A[0, 0], A[1, 1] = -100.0, -2.0
    A[2:, 2:] = [[-1.0, 1.0], [-1.0, -1.0]]
    mu = -100.0
    for _ in range(8):
        mu = np.nextafter(mu, -np.inf)
    im = np.nextafter(np.nextafter(1.0, 2.0), 2.0)
    tg = np.array([mu, -3.0, -1 + im * 1j, -1 - im * 1j])
    Q, _, steps = stepwise_weight(A, np.eye(4), np.eye(4), tg)
    assert [s["targets"] for s in steps] == [[-3.0 + 0j]]
    assert _miss(_poles(A, np.eye(4), Q), tg) <= 1e-12 * 100


def test_pole_exactly_at_the_skip_tolerance_is_not_shifted():
    # scale 1: the eigenvalue 0 and its target -1e-14, exactly 1e-14 * 1.0 away (closed bound)
    A = np.diag([0.0, -0.5])
    tg = np.array([-1e-14, -0.75])
    Q, _, steps = stepwise_weight(A, np.eye(2), np.eye(2), tg)
    assert [s["targets"] for s in steps] == [[-0.75 + 0j]]


def test_pair_just_above_the_real_tolerance_is_moved_as_a_pair():
    # scale 1: 1.5e-9 > 1e-9 * 1.0, so a pair target: the two real eigenvalues move together
    # (one 2 x 2 step) to the pair; the CARE poles hit it to the 2 x 2 move's accuracy
    A = np.diag([0.3, 0.2])
    tg = np.array([-0.5 + 1.5e-9j, -0.5 - 1.5e-9j])
    Q, _, steps = stepwise_weight(A, np.eye(2), np.eye(2), tg)
    assert [len(s["targets"]) for s in steps] == [2]
    assert _miss(_poles(A, np.eye(2), Q), tg) <= 1e-8
