"""The least-gain refinement (gncrepro.lq.poles.gain.least_gain_on_fibre) checked independently:
the refined weight keeps the poles (numpy eigenvalues of A - B K with K from scipy's
solve_continuous_are), stays >= 0, lowers ||K||_F, and its report matches those gains; the
gradient matches central finite differences of ||K||_F^2 in the unknowns."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.gain import gain_gradient, least_gain_on_fibre
from gncrepro.lq.poles.newton import scaled_problem


def _request(seed=11, n=5, m=2):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=(n, n)) / np.sqrt(n), rng.normal(size=(n, m))
    R = np.array([[2.0, 0.3], [0.3, 0.5]])[:m, :m]
    C = rng.normal(size=(n, n))
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, R)
    tg = np.linalg.eigvals(A - B @ np.linalg.solve(R, B.T @ P0))
    tg = np.concatenate([tg[tg.imag == 0], tg[tg.imag > 0], np.conj(tg[tg.imag > 0])])
    return A, B, R, Q0, tg


def _gain(A, B, R, Q):
    return np.linalg.solve(R, B.T @ solve_continuous_are(A, B, Q, R))


def test_refinement_keeps_the_poles_and_lowers_the_gain():
    A, B, R, Q0, tg = _request()
    Q, info = least_gain_on_fibre(A, B, np.linalg.inv(R), tg, Q0, max_steps=4)
    w = np.linalg.eigvalsh(Q)
    assert w.min() >= -1e-12 * w.max() and np.array_equal(Q, Q.T)
    K0, K = _gain(A, B, R, Q0), _gain(A, B, R, Q)
    lam = np.sort_complex(np.linalg.eigvals(A - B @ K))
    # on the fibre: the poles kept to the Gauss-Newton corrections' floor (1e-9 relative)
    np.testing.assert_allclose(lam, np.sort_complex(tg), atol=1e-9 * max(1, abs(tg).max()))
    assert info["gain_norm_start"] == pytest.approx(np.linalg.norm(K0), rel=1e-9)
    assert info["gain_norm"] == pytest.approx(np.linalg.norm(K), rel=1e-8)
    assert info["gain_norm"] < info["gain_norm_start"]
    assert 1 <= info["steps"] <= 4 and info["stopped"] in ("max_steps", "converged", "no decrease")


def test_step_budget_and_tolerance_decide_when_it_stops():
    A, B, R, Q0, tg = _request()
    Rinv = np.linalg.inv(R)
    Q, info = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=0)
    assert info["steps"] == 0 and info["stopped"] == "max_steps"
    assert info["gain_norm"] == info["gain_norm_start"]
    np.testing.assert_allclose(Q, Q0, rtol=1e-10, atol=1e-12 * abs(Q0).max())
    Q, info = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=1)
    assert info["steps"] == 1 and info["stopped"] == "max_steps"
    # any relative decrease below rtol = 1 stops after the first accepted step
    Q, info = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=5, rtol=1.0)
    assert info["steps"] == 1 and info["stopped"] == "converged"
    # at a (local) minimum no step lowers the gain
    Qm, _ = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=10, rtol=0.0)
    Q, info = least_gain_on_fibre(A, B, Rinv, tg, Qm, max_steps=3, rtol=0.0)
    assert info["gain_norm"] <= info["gain_norm_start"] * (1 + 1e-12)


def test_gradient_matches_finite_differences_with_a_constraint():
    A, B, R, Q0, tg = _request(12)
    X = np.random.default_rng(0).normal(size=(5, 1))
    prob, D, Rh = scaled_problem(A, B, np.linalg.inv(R), tg, X)
    rng = np.random.default_rng(1)
    M = rng.normal(size=(prob.N.shape[1], 5))
    f, g = gain_gradient(prob, D, Rh, prob.evaluate(M)[3])
    L = (prob.N @ M) / D[:, None]
    K = _gain(A, B, R, L @ L.T)
    assert f == pytest.approx(np.sum(K**2), rel=1e-9)
    E, h = rng.normal(size=M.shape), 1e-6
    fp = gain_gradient(prob, D, Rh, prob.evaluate(M + h * E)[3])[0]
    fm = gain_gradient(prob, D, Rh, prob.evaluate(M - h * E)[3])[0]
    # central differences: truncation O(h^2), rounding O(eps f / h): 1e-6 relative
    assert (fp - fm) / (2 * h) == pytest.approx(g @ E.ravel(), rel=1e-6)
    assert g.shape == (M.size,)
