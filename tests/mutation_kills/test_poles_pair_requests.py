"""The step-wise method's 2x2 pair move (gncrepro.lq.poles.moves.shift_pair), one request per
test (each a few milliseconds, so the mutation run keeps them all), checked against its
definition: ``Q~ >= 0``, ``P~`` the stabilizing solution of the 2x2 Riccati equation for ``Q~``
(scipy's solve_continuous_are), ``eig(Lam - G~ P~)`` the targets, a gain increment
``||BtW P~||_F`` no larger than the least found by an independent dense sweep of the conic; and
a refusal only where the 2x2 return-difference condition fails (numpy's characteristic
polynomials) or the dense sweep finds no clearly feasible point either."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps


def _sym(v):
    return np.stack(
        [np.stack([v[..., 0], v[..., 1]], -1), np.stack([v[..., 1], v[..., 2]], -1)], -2
    )


def _sweep(Lam, Gt, mu, BtW, n=2000):
    """(least ||BtW P||_F over the sampled conic points with min eig(Q~)/||Q~|| >= -1e-12,
    largest min eig(Q~)/||Q~|| over the sampled points): the symmetric P with
    tr(Gt P) = tr(Lam) - sum(mu), det(Lam - Gt P) = prod(mu), on n lines through a point of
    the plane (own parametrisation: the quadratic's coefficients from determinants)."""
    tau, delta = np.trace(Lam) - (mu[0] + mu[1]).real, (mu[0] * mu[1]).real
    a = np.array([Gt[0, 0], 2 * Gt[0, 1], Gt[1, 1]])
    p0 = tau * a / (a @ a)
    e1, e2 = np.linalg.svd(a[None, :])[2][1:]
    phi = np.linspace(0, np.pi, n, endpoint=False)
    D = _sym(np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2)
    M0, Dm = Lam - Gt @ _sym(p0), -Gt @ D
    c2, c0 = np.linalg.det(Dm), np.linalg.det(M0) - delta
    c1 = (np.linalg.det(M0 + Dm) - np.linalg.det(M0 - Dm)) / 2
    disc = c1**2 - 4 * c2 * c0
    sq = np.sqrt(np.maximum(disc, 0.0))
    best, qbest = np.inf, -np.inf
    with np.errstate(divide="ignore", invalid="ignore"):
        for r in ((-c1 + sq) / (2 * c2), (-c1 - sq) / (2 * c2)):
            P = _sym(p0)[None] + r[:, None, None] * D
            Q = P @ Gt @ P - Lam.T @ P - P @ Lam
            qn = np.linalg.eigvalsh(np.nan_to_num(Q))[:, 0] / np.linalg.norm(Q, axis=(1, 2))
            cost = np.linalg.norm(BtW @ P, axis=(1, 2))
            valid = (disc >= 0) & np.isfinite(cost) & np.isfinite(qn)
            if valid.any():
                qbest = max(qbest, qn[valid].max())
            good = valid & (qn >= -1e-12)
            if good.any():
                best = min(best, cost[good].min())
    return best, qbest


def _rd_condition(Lam, mu):
    """min(c0^2 - a0^2, c1^2 - 2 c0 - a1^2 + 2 a0) / max(1, |c0|, c1^2), from numpy's
    characteristic polynomials (Kalman's 2x2 return-difference condition)."""
    _, a1, a0 = np.poly(Lam)
    _, c1, c0 = np.real(np.poly(mu))
    return min(c0 * c0 - a0 * a0, c1 * c1 - 2 * c0 - a1 * a1 + 2 * a0) / max(1, abs(c0), c1 * c1)


def _requests():
    out = []
    for seed in (21, 22, 23, 24):
        rng = np.random.default_rng(seed)
        for i in range(12):
            Lam = 0.6 * rng.normal(size=(2, 2))
            Bt = rng.normal(size=(2, int(rng.integers(2, 4))))
            mu = complex(-rng.uniform(0.8, 3.0), rng.uniform(0.0, 1.5))
            mu = np.array([mu, np.conj(mu)]) if mu.imag > 0.2 else -rng.uniform(0.8, 3.0, 2) + 0j
            out.append(pytest.param(Lam, Bt, mu, rng.normal(size=(2, 2)), id=f"{seed}-{i}"))
    # nearly rank-one G~ (1e-6 and 1e-8 relative, above the rank-one threshold 1e-10): the
    # feasible arc is narrower than the grid, so the most nearly feasible point is refined
    rng = np.random.default_rng(5)
    for i, eps in enumerate([1e-4, 1e-6, 1e-8] * 3):
        Lam = rng.normal(size=(2, 2))
        g, h = rng.normal(size=2), rng.normal(size=2)
        Bt = np.column_stack([g, np.sqrt(eps) * np.linalg.norm(g) * h / np.linalg.norm(h)])
        mu = np.array([-2.0 + 1.0j, -2.0 - 1.0j]) * rng.uniform(0.7, 1.5)
        out.append(pytest.param(Lam, Bt, mu, rng.normal(size=(2, 2)), id=f"thin{i}"))
    return out


def _check_move(Lam, Bt, mu, Pt, Qt):
    Gt = Bt @ Bt.T
    scale = max(1.0, np.abs(Pt).max(), np.abs(Qt).max())
    w = np.linalg.eigvalsh(Qt)
    # Q~ >= 0: the returned weight is clipped at 0, so no eigenvalue below rounding
    assert w.min() >= -1e-12 * max(abs(w).max(), 1e-300)
    assert np.abs(Pt - Pt.T).max() <= 1e-14 * scale
    # the stabilizing Riccati solution of (Lam, G~, Q~): scipy's, to its conditioning (1e-6
    # relative covers the nearly rank-one requests, where the 2x2 equation is ill-posed)
    Pref = solve_continuous_are(Lam, Bt, Qt, np.eye(Bt.shape[1]))
    np.testing.assert_allclose(Pt, Pref, rtol=1e-6, atol=1e-6 * scale)
    # eig(Lam - G~ P~) = mu: a 2x2 eigenproblem, 1e-7 relative (a close pair splits by
    # sqrt(eps) at worst)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Gt @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), atol=1e-7 * max(1.0, np.abs(mu).max()))


@pytest.mark.parametrize("Lam, Bt, mu, BtW", _requests())
def test_pair_move_is_a_least_gain_nonnegative_move_or_a_justified_refusal(Lam, Bt, mu, BtW):
    Gt = Bt @ Bt.T
    best, qbest = _sweep(Lam, Gt, mu, BtW)
    try:
        Pt, Qt = ps.shift_pair(Lam, Gt, mu, BtW)
    except ps.StepwiseFailure:
        # refused: either the return-difference condition fails (the step's own margin is
        # 1e-6 relative), or no sampled point of the conic is clearly feasible (1e-6 relative
        # min eig(Q~)/||Q~||: a feasible arc that wide is met by the 256-line grid)
        assert _rd_condition(Lam, mu) < -1e-6 * 0.5 or qbest < 1e-6
        return
    _check_move(Lam, Bt, mu, Pt, Qt)
    # no feasible point of a dense sweep (2000 lines) has a smaller gain increment (sampled
    # points can only over-estimate the least; 1e-9 for the rounding of the two costs)
    assert np.linalg.norm(BtW @ Pt) <= best * (1 + 1e-9)
