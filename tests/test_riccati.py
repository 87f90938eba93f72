"""The Riccati layer against the single-mode closed forms over the extreme range."""

import numpy as np
import pytest

from gncrepro.lq import RiccatiError, kalman, lqr, single_mode
from gncrepro.models import modal_model

WEIGHTS = np.logspace(-10, 10, 21)
ZETAS = [0.0, 0.005, 0.01, 0.1]
OUTPUTS = {
    "position": (1.0, 0.0),
    "velocity": (0.0, 1.0),
    "mixed": (1.0, 1.0),
    "nonminimum": (1.0, -0.5),
}


def _rel(a, b):
    return np.linalg.norm(np.ravel(a) - np.ravel(b)) / np.linalg.norm(np.ravel(b))


@pytest.mark.parametrize("name", OUTPUTS)
@pytest.mark.parametrize("zeta", ZETAS)
def test_lqr_matches_closed_form(name, zeta):
    cq, cd = OUTPUTS[name]
    m = modal_model([1.3], [zeta], [0.7], c_zq=[cq], c_zqd=[cd])
    Q = m.Cz.T @ m.Cz
    for rho in WEIGHTS:
        K, P, info = lqr(m.A, m.Bu, Q, rho)
        # Closed form is cancellation-free; 1e-12 relative is ~4500 eps and still catches the
        # 1e-6 error of the unrefined Schur solution for zeta = 0 at rho = 1e10.
        assert _rel(K, single_mode.lqr_gain(1.3, zeta, 0.7, cq, cd, rho)) < 1e-12, rho
        # P: the closed form's p11 loses digits when P -> 0 (see the ledger's reason): 1e-9.
        assert _rel(P, single_mode.lqr_riccati(1.3, zeta, 0.7, cq, cd, rho)) < 1e-9, rho
        assert info.residual < 1e-13  # backward-stable: O(eps)
        assert info.spectral_abscissa < 0


@pytest.mark.parametrize("name", OUTPUTS)
@pytest.mark.parametrize("zeta", ZETAS)
def test_kalman_matches_closed_form(name, zeta):
    cq, cd = OUTPUTS[name]
    m = modal_model([0.8], [zeta], [1.0], b_w=[1.5], c_yq=[cq], c_yqd=[cd])
    for theta in WEIGHTS:
        L, S, info = kalman(m.A, m.Bw, m.Cy, 1.0, theta)
        # For a nonminimum-phase sensor S tends to a nonzero constant as theta -> 0, so the
        # quadratic term S C^T C S / theta (~1e10) cancels against O(1) terms and Newton
        # refinement stagnates near 2e-12 (measured against a 50-digit evaluation of the closed
        # form, which is itself exact to 1e-16); hence 1e-11 for that case.
        tol = 1e-11 if name == "nonminimum" else 1e-12
        assert _rel(L, single_mode.kalman_gain(0.8, zeta, 1.5, cq, cd, theta)) < tol, theta
        # Dual identity: the filter's error polynomial equals the LQR one with b = b_w.
        ev = np.sort_complex(np.linalg.eigvals(m.A - L @ m.Cy))
        cf = np.sort_complex(single_mode.closed_loop_poles(0.8, zeta, 1.5, cq, cd, theta))
        # eig() is accurate to about eps * ||A - L C|| in absolute terms (poles spread over
        # 11 decades at theta = 1e-10), hence the absolute part of the tolerance.
        np.testing.assert_allclose(ev, cf, rtol=1e-9, atol=1e-13 * np.abs(cf).max())


def test_schur_alone_is_off_for_undamped_mode_at_large_rho():
    """Why the layer refines: scipy's Schur solution drifts where ours does not."""
    import scipy.linalg as sla

    rho = 1e10
    m = modal_model([1.0], [0.0], [1.0], c_zq=[1.0], c_zqd=[1.0])
    Bs = m.Bu / np.sqrt(rho)
    P0 = sla.solve_continuous_are(m.A, Bs, m.Cz.T @ m.Cz, np.eye(1), balanced=True)
    K0 = Bs.T @ P0 / np.sqrt(rho)
    exact = single_mode.lqr_gain(1.0, 0.0, 1.0, 1.0, 1.0, rho)
    K, _, info = lqr(m.A, m.Bu, m.Cz.T @ m.Cz, rho)
    # Measured here: 1e-7..1e-6 for the Schur solution; the refined one is at rounding level.
    assert _rel(K0, exact) > 1e-9
    assert _rel(K, exact) < 1e-13
    assert info.newton_steps >= 1


def test_multi_mode_multi_input_residual_and_optimality():
    rng = np.random.default_rng(1)
    m = modal_model(
        [1, 2.5, 6, 11],
        [0.0, 0.01, 0.02, 0.005],
        rng.normal(size=(4, 2)),
        c_zq=rng.normal(size=(3, 4)),
        c_zqd=rng.normal(size=(3, 4)),
    )
    R = np.array([[2.0, 0.3], [0.3, 1.0]])
    Q = m.Cz.T @ m.Cz
    K, P, info = lqr(m.A, m.Bu, Q, R)
    res = m.A.T @ P + P @ m.A + Q - P @ m.Bu @ np.linalg.solve(R, m.Bu.T @ P)
    assert np.linalg.norm(res) / np.linalg.norm(P) < 1e-10
    np.testing.assert_allclose(K, np.linalg.solve(R, m.Bu.T @ P), rtol=1e-12, atol=1e-14)
    assert info.min_eig_p > 0
    # Independent algorithm: python-control (scipy path) agrees to its own accuracy.
    import control

    Kc, _, _ = control.lqr(m.A, m.Bu, Q, R)
    assert _rel(K, np.asarray(Kc)) < 1e-8


@pytest.mark.parametrize(
    "args, match",
    [
        ((np.eye(3), np.ones((2, 1)), np.eye(3), 1.0), "B must have 3 rows"),
        ((np.eye(2), np.ones((2, 1)), np.eye(3), 1.0), "Q must have shape"),
        ((np.eye(2), np.ones((2, 1)), np.eye(2), 0.0), "R must be positive definite"),
        ((np.eye(2), np.ones((2, 1)), np.eye(2), -1.0), "R must be positive definite"),
        ((np.eye(2), np.ones((2, 1)), -np.eye(2), 1.0), "Q must be positive semidefinite"),
        ((np.eye(2), np.ones((2, 1)), np.array([[1, 2], [0, 1.0]]), 1.0), "Q must be symmetric"),
    ],
)
def test_bad_arguments(args, match):
    with pytest.raises(ValueError, match=match):
        lqr(*args)


def test_undetectable_marginal_mode_is_refused_not_returned():
    # An undamped mode the weight does not see: no stabilizing solution exists.
    m = modal_model([1.0, 2.0], [0.0, 0.01], [1.0, 1.0], c_zq=[0.0, 1.0])
    with pytest.raises(RiccatiError, match="lqr"):
        lqr(m.A, m.Bu, m.Cz.T @ m.Cz, 1.0)


def test_residual_bound_is_enforced():
    m = modal_model([1.0], [0.01], [1.0], c_zq=[1.0])
    with pytest.raises(RiccatiError, match="residual"):
        lqr(m.A, m.Bu, m.Cz.T @ m.Cz, 1.0, residual_tol=1e-30)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: lqr(np.eye(2) + 1j, np.ones((2, 1)), np.eye(2), 1.0), "A must be real"),
        (
            lambda: lqr(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((0, 0)), 1.0),
            "A must not be empty",
        ),
        (lambda: lqr(np.full((2, 2), np.nan), np.ones((2, 1)), np.eye(2), 1.0), "A must be finite"),
        (lambda: kalman(-np.eye(2), np.eye(2), np.ones((1, 3)), 1.0, 1.0), "C must have 2 columns"),
        (
            lambda: kalman(-np.eye(2), np.eye(2), np.ones((1, 2)), [[1, 0.5], [0, 1]], 1.0),
            "W must be symmetric",
        ),
        (
            lambda: kalman(-np.eye(2), np.eye(2), np.ones((1, 2)), np.eye(2), 0.0),
            "V must be positive definite",
        ),
    ],
)
def test_bad_inputs_are_named_in_the_callers_terms(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_uncontrollable_unstable_mode_is_a_riccati_error_not_linalg():
    with pytest.raises(RiccatiError, match="no verified Riccati solution"):
        lqr(np.diag([1.0, 2.0]), np.array([[1.0], [0.0]]), np.eye(2), 1.0)
