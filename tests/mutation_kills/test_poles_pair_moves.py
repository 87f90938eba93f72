"""The step-wise method's 2x2 moves (gncrepro.lq.poles.moves) checked against their definition:
``Q~ >= 0``, ``P~`` the stabilizing solution of the 2x2 Riccati equation for ``Q~`` (scipy's
solve_continuous_are), ``eig(Lam - G~ P~)`` the targets, and the gain increment
``||BtW P~||_F`` no larger than the least found by an independent dense sweep of the conic."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are
from test_poles_pair_requests import _sweep  # the same independent conic sweep

from gncrepro.lq.poles import moves as ps


def _least_cost_on_conic(Lam, Gt, mu, BtW, n=800):
    """Least ``||BtW P||_F`` over symmetric P with tr(Gt P) = tr(Lam) - sum(mu), det(Lam - Gt P)
    = prod(mu) and Q~ = P Gt P - Lam^T P - P Lam >= -1e-12 ||Q~||: the independent dense sweep
    of the conic of ``test_poles_pair_requests`` (its first value)."""
    return _sweep(Lam, Gt, mu, BtW, n)[0]


def _requests(count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        # well-damped targets left of a small block: mostly reachable (and some not)
        Lam = 0.6 * rng.normal(size=(2, 2))
        Bt = rng.normal(size=(2, int(rng.integers(2, 4))))
        mu = complex(-rng.uniform(0.8, 3.0), rng.uniform(0.0, 1.5))
        mu = np.array([mu, np.conj(mu)]) if mu.imag > 0.2 else -rng.uniform(0.8, 3.0, 2) + 0j
        yield Lam, Bt, mu, rng.normal(size=(2, 2))


def _check_move(Lam, Gh, mu, Pt, Qt):
    """Gh: a factor of G~ = Gh Gh^T."""
    Gt = Gh @ Gh.T
    scale = max(1.0, np.abs(Pt).max(), np.abs(Qt).max())
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * max(abs(w).max(), 1e-300)  # Q~ >= 0 (clipped to rounding)
    assert np.array_equal(Pt, Pt.T) or np.abs(Pt - Pt.T).max() <= 1e-14 * scale
    # the stabilizing Riccati solution of (Lam, G~, Q~): scipy's, to its conditioning (1e-7
    # relative covers the near-uniform requests, where the 2x2 equation is mildly ill-posed)
    Pref = solve_continuous_are(Lam, Gh, Qt, np.eye(Gh.shape[1]))
    np.testing.assert_allclose(Pt, Pref, rtol=1e-7, atol=1e-7 * scale)
    # eig(Lam - G~ P~) = mu: a 2x2 eigenproblem, 1e-7 relative (a close pair splits by
    # sqrt(eps) at worst)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Gt @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), atol=1e-7 * max(1.0, np.abs(mu).max()))


@pytest.mark.parametrize("seed", [21, 22, 23])
def test_pair_moves_place_the_pair_with_a_nonnegative_weight_and_least_gain(seed):
    placed = 0
    for Lam, Bt, mu, BtW in _requests(12, seed=seed):
        Gt = Bt @ Bt.T
        try:
            Pt, Qt = ps.shift_pair(Lam, Gt, mu, BtW)
        except ps.StepwiseFailure:
            continue
        placed += 1
        _check_move(Lam, Bt, mu, Pt, Qt)
        # no feasible point of a dense sweep (800 lines) has a smaller gain increment (sampled
        # points can only over-estimate the least; 1e-9 for the rounding of the two costs)
        assert np.linalg.norm(BtW @ Pt) <= _least_cost_on_conic(Lam, Gt, mu, BtW) * (1 + 1e-9)
    assert placed >= 3


def test_rank_one_pair_move_is_the_spectral_factor():
    # one effective input: G~ = g g^T, Q~ = h h^T of rank one (the 2x2 spectral factor)
    rng = np.random.default_rng(8)
    done = 0
    for _ in range(12):
        Lam, g = rng.normal(size=(2, 2)), rng.normal(size=2)
        mu = np.array([-4.0 + 1.0j, -4.0 - 1.0j]) * rng.uniform(0.5, 2)
        try:
            Pt, Qt = ps.shift_pair(Lam, np.outer(g, g), mu, rng.normal(size=(2, 2)))
        except ps.StepwiseFailure:
            continue
        done += 1
        _check_move(Lam, g[:, None], mu, Pt, Qt)
        w = np.linalg.eigvalsh(Qt)
        assert abs(w[0]) <= 1e-10 * w[1]  # rank one
    assert done >= 4


@pytest.mark.parametrize("lam, mu, g", [(0.5, -0.7, 2.0), (-0.3, -1.2, 0.5), (0.0, -2.0, 1.0)])
def test_real_move_is_the_scalar_closed_form(lam, mu, g):
    # lam - g p = mu and 2 lam p + q - g p^2 = 0: p = (lam - mu) / g, q = (mu^2 - lam^2) / g
    Pt, Qt = ps.shift_real(lam, mu, g)
    assert Pt.shape == Qt.shape == (1, 1)
    assert Pt[0, 0] == pytest.approx((lam - mu) / g, rel=1e-15)
    assert Qt[0, 0] == pytest.approx((mu * mu - lam * lam) / g, rel=1e-15)


@pytest.mark.parametrize("lam, mu, g", [(0.5, -0.4, 1.0), (-1.0, -0.5, 1.0), (-1.0, -2.0, 0.0)])
def test_real_move_refuses_what_no_weight_reaches(lam, mu, g):
    # mu > -|lam| (a weight cannot slow a mode, nor leave it unstable), or g = 0 (no input)
    with pytest.raises(ps.StepwiseFailure):
        ps.shift_real(lam, mu, g)


def test_real_move_at_the_mirror_image_is_the_zero_weight():
    # mu = -|lam| exactly: Q~ = 0 (the LQR of Q = 0 mirrors an unstable pole); within 1e-12
    # relative of it still accepted, with Q~ clipped at 0
    Pt, Qt = ps.shift_real(0.8, -0.8, 2.0)
    assert Qt[0, 0] == 0.0 and Pt[0, 0] == pytest.approx(0.8, rel=1e-15)
    Pt, Qt = ps.shift_real(0.8, -0.8 + 5e-13, 2.0)
    assert Qt[0, 0] == 0.0


def test_spectral_condition_of_real_target_pairs_and_its_scale():
    # Delta(s) = s^2 + a1 s + a0 (of Lam), Delta_cl = (s - mu1)(s - mu2) = s^2 + c1 s + c0:
    # n0sq = c0^2 - a0^2, n1sq = c1^2 - 2 c0 - a1^2 + 2 a0, scale = max(1, |c0|, c1^2), from
    # numpy's characteristic polynomials
    rng = np.random.default_rng(9)
    for _ in range(20):
        Lam = rng.normal(size=(2, 2)) * rng.uniform(0.1, 3)
        mu = -rng.uniform(0.05, 4.0, 2) + 0j  # two distinct real targets
        _, a1, a0 = np.poly(Lam)
        _, c1, c0 = np.real(np.poly(mu))
        n0sq, n1sq, scale = ps._spectral_condition(Lam, mu)
        tol = 1e-12 * (1 + c0 * c0 + a0 * a0 + c1 * c1 + a1 * a1)
        assert abs(n0sq - (c0 * c0 - a0 * a0)) <= tol
        assert abs(n1sq - (c1 * c1 - 2 * c0 - a1 * a1 + 2 * a0)) <= tol
        assert scale == pytest.approx(max(1.0, abs(c0), c1 * c1), rel=1e-14)
    assert ps._spectral_condition(np.zeros((2, 2)), np.array([-0.1, -0.2]))[2] == 1.0


def test_real_move_tolerance_is_relative_to_max_one_lam():
    # accepted within 1e-12 max(1, |lam|) of -|lam|, refused beyond
    ps.shift_real(0.5, -0.5 + 0.8e-12, 1.0)
    with pytest.raises(ps.StepwiseFailure, match="mu <= -|lam|"):
        ps.shift_real(0.5, -0.5 + 1.5e-12, 1.0)
    ps.shift_real(40.0, -40.0 + 3e-11, 1.0)
    with pytest.raises(ps.StepwiseFailure):
        ps.shift_real(40.0, -40.0 + 5e-11, 1.0)


def test_nearly_rank_one_input_uses_the_spectral_factor():
    # G~ = 100 g g^T + 1e-8 I: the small eigenvalue (1e-8) is below 1e-10 of the large one
    # (125): one effective input, Q~ = h h^T of rank one
    Lam = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    G = 100 * np.outer([1.0, 0.5], [1.0, 0.5]) + 1e-8 * np.eye(2)
    mu = np.array([-3 + 1j, -3 - 1j])
    Pt, Qt = ps.shift_pair(Lam, G, mu, np.eye(2))
    w = np.linalg.eigvalsh(Qt)
    assert abs(w[0]) <= 1e-12 * w[1]
    ach = np.sort_complex(np.linalg.eigvals(Lam - G @ Pt))
    # the rank-one model ignores the 1e-8 part of G~: the poles move by about 1e-8 relative
    np.testing.assert_allclose(ach, np.sort_complex(mu), atol=1e-7)


def test_negligible_or_small_input_weights():
    Lam = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    mu = np.array([-3 + 1j, -3 - 1j])
    # a weak but positive definite G~ (an input weight R ~ 1e14): the pair moves, with a weight
    # 1e14 times that of G~ = I (P~ scales as 1 / G~ for BtW = I; to 1e-7: each is the least-gain
    # search's point, found to about 2e-8 on a flat minimum); eigenvalues to 1e-9 of |mu|
    P1, _ = ps.shift_pair(Lam, np.eye(2), mu, np.eye(2))
    Pt, _ = ps.shift_pair(Lam, 1e-14 * np.eye(2), mu, np.eye(2))
    np.testing.assert_allclose(1e-14 * Pt, P1, rtol=1e-7, atol=1e-7 * np.abs(P1).max())
    ach = np.sort_complex(np.linalg.eigvals(Lam - 1e-14 * Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-9 * 3.2)
    # G~ = 0: no input reaches the pair (refused by name)
    with pytest.raises(ps.StepwiseFailure, match="uncontrollable"):
        ps.shift_pair(Lam, np.zeros((2, 2)), mu, np.eye(2))
    # a small but ordinary G~ (entries 0.3): placed
    G = 0.3 * np.array([[1.0, 0.2], [0.2, 0.8]])
    Gh = np.linalg.cholesky(G)
    Pt, Qt = ps.shift_pair(Lam, G, mu, np.eye(2))
    _check_move(Lam, Gh, mu, Pt, Qt)
