"""The least-gain descent (gncrepro.lq.poles.gain.least_gain_on_fibre) on a small request
(n = 3, m = 2: each call a few milliseconds), checked against its contract: every accepted
step keeps the poles (numpy eigenvalues of A - B K with K from scipy's solve_continuous_are)
and ``Q >= 0``, lowers ``||K||_F`` (scipy's gain of the returned weight), ``steps`` counts the
accepted steps, and ``stopped`` says why it stopped: the step budget, or no step lowering the
gain at a local minimum."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles.gain import least_gain_on_fibre


def _request(seed=3, n=3, m=2):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
    R = np.diag([1.5, 0.7])
    C = rng.normal(size=(n, n))
    Q0 = C @ C.T
    K0 = np.linalg.solve(R, B.T @ solve_continuous_are(A, B, Q0, R))
    return A, B, R, Q0, np.linalg.eigvals(A - B @ K0)


def _gain(A, B, R, Q):
    return np.linalg.solve(R, B.T @ solve_continuous_are(A, B, Q, R))


def _check(A, B, R, Q, tg, info):
    w = np.linalg.eigvalsh(Q)
    assert np.array_equal(Q, Q.T) and w.min() >= -1e-12 * w.max()  # Q = L L^T, to rounding
    K = _gain(A, B, R, Q)
    # on the fibre: the poles kept to the Gauss-Newton corrections' floor (1e-9 relative)
    lam = np.sort_complex(np.linalg.eigvals(A - B @ K))
    np.testing.assert_allclose(lam, np.sort_complex(tg), atol=1e-9 * max(1, abs(tg).max()))
    # the reported gain is scipy's gain of the returned weight (1e-8: the poles' floor above
    # propagated through the 3x3 Riccati equation)
    assert info["gain_norm"] == pytest.approx(np.linalg.norm(K), rel=1e-8)


def test_each_accepted_step_lowers_the_gain_and_is_counted():
    A, B, R, Q0, tg = _request()
    Rinv = np.linalg.inv(R)
    norms = []
    for k in range(4):
        Q, info = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=k, rtol=0.0)
        _check(A, B, R, Q, tg, info)
        # rtol = 0: no accepted step stops it, so it runs the whole budget (far from the
        # minimum here: the first three steps each lower the gain)
        assert info["steps"] == k and info["stopped"] == "max_steps"
        K0 = _gain(A, B, R, Q0)
        assert info["gain_norm_start"] == pytest.approx(np.linalg.norm(K0), rel=1e-9)
        norms.append(info["gain_norm"])
    assert norms[0] == info["gain_norm_start"]
    assert all(b < a for a, b in zip(norms[:-1], norms[1:], strict=True))


def test_at_a_local_minimum_no_step_lowers_the_gain():
    A, B, R, Q0, tg = _request()
    Rinv = np.linalg.inv(R)
    Qm, info = least_gain_on_fibre(A, B, Rinv, tg, Q0, max_steps=60, rtol=0.0)
    # with rtol = 0 only the absence of a lower point stops it before the budget
    assert info["stopped"] == "no decrease" and 0 < info["steps"] < 60
    _check(A, B, R, Qm, tg, info)
    Q, info2 = least_gain_on_fibre(A, B, Rinv, tg, Qm, max_steps=5, rtol=0.0)
    assert info2["steps"] == 0 and info2["stopped"] == "no decrease"
    np.testing.assert_allclose(Q, Qm, rtol=1e-9, atol=1e-9 * abs(Qm).max())  # the start, again


def test_default_step_budget_is_ten():
    # this descent needs 11 accepted steps to reach its local minimum (rtol = 0): the default
    # budget, max_steps=10 in the signature, stops it one short
    A, B, R, Q0, tg = _request()
    Q, info = least_gain_on_fibre(A, B, np.linalg.inv(R), tg, Q0, rtol=0.0)
    assert info["steps"] == 10 and info["stopped"] == "max_steps"
    _check(A, B, R, Q, tg, info)
