"""lqr_pole_assignment (gncrepro.lq.poles.assign) at the ends of its relative thresholds, and its
documented ``gain_mismatch``.

The thresholds, all closed: an uncontrollable eigenvalue is among the targets when one lies
within ``1e-8 max(1, max|t|)`` of it (else the certificate "uncontrollable eigenvalue"); a pole
is placed when its relative error is at most ``pole_tol`` (or its rounding level); targets at
most ``1e-8 max(1, max|t|)`` apart are repeated (the least-gain refinement then is not run:
"repeated targets: not refined").  The inputs below sit on the ends exactly in binary:
``s = 4 * 1e-8`` is ``1e-8 * 4`` (a power-of-two scaling is exact), ``2s - s = s`` exactly."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import lqr_pole_assignment
from gncrepro.lq.poles.arguments import _check_inputs
from gncrepro.lq.poles.feasibility import uncontrollable_eigenvalues
from gncrepro.lq.poles.special import min_separation
from gncrepro.lq.poles.stepwise import stepwise_weight

S = 4 * 1e-8


def test_uncontrollable_eigenvalue_at_the_tolerance_is_a_target_and_its_pole_is_placed():
    # A = diag(-1, -2s), b = e1: -2s is uncontrollable (kept by every closed loop, A_cl upper
    # triangular); the target -s lies s = 1e-8 max(1, 4) from it: among the targets, and its
    # pole error |-2s + s| / max(1, s) = s equals pole_tol = s: within (closed bound)
    A = np.diag([-1.0, -2 * S])
    B = np.array([[1.0], [0.0]])
    (lam,) = uncontrollable_eigenvalues(A, B)
    assert lam == -2 * S  # exactly the diagonal entry
    Q, K, info = lqr_pole_assignment(A, B, [-4.0, -S], pole_tol=S)
    errs = np.abs(np.linalg.eigvals(A - B @ K)[:, None] - np.array([-4.0, -S])[None, :])
    assert errs[:, 1].min() == S  # the uncontrollable pole misses by exactly pole_tol
    # the controllable pole from scipy's CARE at the returned weight: within pole_tol of -4
    P = solve_continuous_are(A, B, Q, np.eye(1))
    ev = np.linalg.eigvals(A - B @ B.T @ P)
    assert np.min(np.abs(ev + 4.0)) / 4.0 <= S
    assert np.min(np.abs(ev + 2 * S)) <= 1e-20  # the uncontrollable one stays put
    assert info.pole_error == pytest.approx(S, rel=1e-12, abs=0)


def test_targets_exactly_at_the_repeated_threshold_are_repeated():
    # targets -4, -s, -2s: separation s = 1e-8 max(1, 4): repeated, so not refined
    tg = np.array([-4.0, -S, -2 * S])
    assert min_separation(tg.astype(complex)) == 1e-8 * 4.0
    A = np.diag([-1.0, -3e-8, -5e-8])
    B = np.eye(3)
    Q, K, info = lqr_pole_assignment(A, B, tg)
    assert info.refinement == {"steps": 0, "stopped": "repeated targets: not refined"}
    # the poles of scipy's CARE at the returned weight: each target to 1e-8 relative
    P = solve_continuous_are(A, B, Q, np.eye(3))
    ev = np.sort(np.linalg.eigvals(A - B @ B.T @ P).real)
    ref = np.sort(tg)
    assert np.all(np.abs(ev - ref) <= 1e-8 * np.maximum(1.0, np.abs(ref)))


def test_gain_mismatch_is_the_relative_gain_difference_of_the_steps():
    # documented: ||K_steps - K_riccati|| / ||K_riccati||, K_steps = R^-1 B^T (sum of the steps'
    # P); a small gain (||K|| ~ 3e-3: targets next to the open-loop poles) tells the relative
    # difference from the absolute one and from ||diff|| ||K||
    A = np.array([[-1.0, 0.3], [0.0, -2.0]])
    B = np.array([[1.0, 0.0], [0.5, 1.0]])
    tg = [-1.001, -2.003]
    Q, K, info = lqr_pole_assignment(A, B, tg, criterion=None)
    assert info.method == "stepwise"
    A2, B2, R, _, t = _check_inputs(A, B, tg, None)
    _, P, _ = stepwise_weight(A2, B2, np.linalg.inv(R), t)  # the same steps, deterministic
    diff = np.linalg.norm(B2.T @ P - K)
    assert diff > 0 and np.linalg.norm(K) < 1e-2
    assert info.gain_mismatch == pytest.approx(diff / np.linalg.norm(K), rel=1e-12, abs=0)
    # and the steps' sum is the stabilizing solution: rounding-level mismatch against scipy
    Ksci = B.T @ solve_continuous_are(A, B, Q, np.eye(2))
    assert np.linalg.norm(B2.T @ P - Ksci) / np.linalg.norm(Ksci) <= 1e-10
