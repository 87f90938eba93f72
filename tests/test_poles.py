"""LQR pole assignment with Q >= 0: placement, definiteness, margins, refusals."""

import numpy as np
import pytest
from scipy.signal import place_poles

from gncrepro.lq import lqr
from gncrepro.lq.poles import (
    InfeasiblePolesError,
    lqr_pole_assignment,
    margins,
    return_difference_check,
    single_input_spectral_factor,
)
from gncrepro.models import modal_model
from gncrepro.studies.pole_assignment import sweep, targets_from_spec

A_UNSTABLE = np.array([[0, 1, 0, 0], [2, 0, -1, 0], [0, 0, 0, 1], [-1, 0, 1, 0.0]])
B_TWO = np.array([[0, 0], [1, 0], [0, 0], [0, 1.0]])


def _check(A, B, targets, Q, K, info):
    # Q >= 0 up to rounding; the poles of an independent Riccati solve are the targets.
    assert np.linalg.eigvalsh(Q).min() >= -1e-12 * np.linalg.norm(Q)
    K2, _, _ = lqr(A, B, Q, np.eye(B.shape[1]))
    np.testing.assert_allclose(K, K2, rtol=1e-9, atol=1e-12)
    ach = np.sort_complex(np.linalg.eigvals(A - B @ K))
    np.testing.assert_allclose(ach, np.sort_complex(np.asarray(targets, complex)), atol=1e-8)
    assert info.pole_error < 1e-8


def test_single_input_matches_spectral_factor_and_place():
    m = modal_model([1.0, 3.0], [0.01, 0.01], [1.0, 0.7])
    tg = [-0.3 + 1j, -0.3 - 1j, -0.5 + 3j, -0.5 - 3j]
    Q, K, info = lqr_pole_assignment(m.A, m.Bu, tg)
    _check(m.A, m.Bu, tg, Q, K, info)
    Qs, _ = single_input_spectral_factor(m.A, m.Bu, tg)
    Ks, _, _ = lqr(m.A, m.Bu, Qs, 1.0)
    # Both are LQR gains with the same poles; single-input placement gains are unique.
    assert np.linalg.norm(K - Ks) / np.linalg.norm(Ks) < 1e-10
    Kp = place_poles(m.A, m.Bu, tg).gain_matrix
    assert np.linalg.norm(K - Kp) / np.linalg.norm(Kp) < 1e-10


def test_multi_input_real_targets_from_unstable_plant():
    tg = [-1.0, -1.5, -2.0, -3.0]
    Q, K, info = lqr_pole_assignment(A_UNSTABLE, B_TWO, tg)
    _check(A_UNSTABLE, B_TWO, tg, Q, K, info)
    assert info.gain_mismatch < 1e-10  # the steps' gain is the Riccati gain of the sum


def test_multi_input_structural_damping():
    m = modal_model([1.0, 5.0, 25.0], [0.005] * 3, [[1, 0.2], [0.5, 1], [0.3, -0.8]])
    tg = targets_from_spec({"target_damping": 0.1}, m.A, m.omega, m.zeta)
    Q, K, info = lqr_pole_assignment(m.A, m.Bu, tg)
    _check(m.A, m.Bu, tg, Q, K, info)
    mg = margins(m.A, m.Bu, K)
    # LQR with R = I: (I + L)^H (I + L) >= I, so GM in [1/2, inf) and PM >= 60 deg per loop.
    assert mg["sigma_min_return_difference"] >= 1 - 1e-6
    for loop in mg["loops"]:
        assert loop["gain_margin_low"] <= 0.5 and loop["gain_margin_high"] == np.inf
        assert loop["phase_margin_deg"] >= 60


def test_margins_of_a_known_loop():
    # Plant 1/s with u = -k x: L(s) = k/s, gain margin [0, inf), phase margin exactly 90 deg.
    mg = margins(np.zeros((1, 1)), np.ones((1, 1)), np.array([[2.0]]))
    (loop,) = mg["loops"]
    assert loop["gain_margin_low"] < 1e-9 and loop["gain_margin_high"] == np.inf
    assert abs(loop["phase_margin_deg"] - 90.0) < 0.1  # grid interpolation
    assert abs(mg["sigma_min_return_difference"] - 1.0) < 1e-3  # |1 + 2/(jw)| -> 1 at high w


def test_placement_gain_can_lack_margins():
    m = modal_model([1.0, 5.0, 25.0], [0.005] * 3, [[1, 0.2], [0.5, 1], [0.3, -0.8]])
    tg = targets_from_spec({"target_damping": 0.1}, m.A, m.omega, m.zeta)
    Kp = place_poles(m.A, m.Bu, tg).gain_matrix
    assert margins(m.A, m.Bu, Kp)["sigma_min_return_difference"] < 0.5  # measured 0.03


@pytest.mark.parametrize(
    "targets, match",
    [
        ([-0.1, -0.2, -0.3, -0.4], "return-difference"),  # product of magnitudes too small
        ([0.5, -1.0, -2.0, -3.0], "negative real parts"),
    ],
)
def test_infeasible_targets_are_refused(targets, match):
    with pytest.raises(InfeasiblePolesError, match=match):
        lqr_pole_assignment(A_UNSTABLE, B_TWO, targets)


def test_real_eigenvalue_alone_cannot_move_right_of_minus_abs():
    A = np.diag([-3.0, -1.0])
    with pytest.raises(InfeasiblePolesError, match="mu <= -|lam|"):
        lqr_pole_assignment(A, np.array([[1.0], [0.0]]), [-2.0, -1.0])


@pytest.mark.parametrize(
    "kwargs, exc, match",
    [
        ({"poles": [-1, -2, -3]}, ValueError, "4 entries"),
        ({"poles": [-1 + 1j, -1 + 1j, -2, -3]}, ValueError, "conjugation"),
        ({"poles": [-1, -2, -3, -4], "R": -np.eye(2)}, ValueError, "positive definite"),
    ],
)
def test_bad_arguments(kwargs, exc, match):
    with pytest.raises(exc, match=match):
        lqr_pole_assignment(A_UNSTABLE, B_TWO, **kwargs)


def test_return_difference_check_detects_w0_violation():
    ok, ratio, w = return_difference_check(A_UNSTABLE, B_TWO, [-0.1, -0.2, -0.3, -0.4])
    assert not ok and w == 0.0
    # |Delta_cl(0)| / |Delta_ol(0)| = (0.1*0.2*0.3*0.4) / |det A| exactly
    assert ratio == pytest.approx(0.0024 / abs(np.linalg.det(A_UNSTABLE)), rel=1e-12)


def test_small_sweep_never_returns_wrong_answers():
    s = sweep(seed=3, samples=20, n_states=4, n_inputs=2)
    assert s["total_wrong"] == 0
    assert s["infeasible"]["refused_fraction"] == 1.0
    assert s["shifted"]["assigned_fraction"] >= 0.9  # measured 0.985 over 200 samples
    assert s["worst_min_eig_q_rel"] >= -1e-12
    assert s["worst_sigma_min"] >= 1 - 1e-6
