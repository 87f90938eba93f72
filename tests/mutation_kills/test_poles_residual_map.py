"""The complete method's residual map (gncrepro.lq.poles.problem) against independent
computations: the Riccati solution (scipy's solve_continuous_are), the Weierstrass residuals
from numpy's eigenvalues, the Jacobian by central finite differences, the rounding floor from
the eigenvector condition numbers, the balanced coordinates and the admissible subspace; and
newton_weight's result checked by an independent Riccati solve."""

import numpy as np
import pytest
from scipy.linalg import matrix_balance, solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles.newton import newton_weight
from gncrepro.lq.poles.problem import Problem, scaled_problem, unknowns_from, weight_from

EPS = np.finfo(float).eps


def _system(seed, n=4, m=2):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) * np.array([1.0, 10.0, 0.1, 1.0][:n])[None, :]  # to balance
    B = rng.normal(size=(n, m))
    R = np.array([[2.0, 0.3], [0.3, 0.5]])[:m, :m]
    C = rng.normal(size=(n, n))
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, R)
    tg = np.linalg.eigvals(A - B @ np.linalg.solve(R, B.T @ P0))
    tg = np.concatenate([tg[tg.imag == 0], tg[tg.imag > 0], np.conj(tg[tg.imag > 0])])
    return A, B, R, Q0, tg, rng


def _weierstrass(t, lam):
    """r_k = prod_i (t_k - lam_i) / prod_{j != k} (t_k - t_j) / max(1, |t_k|), with a real row
    per real target and the real and imaginary parts of each pair's upper target."""
    out = []
    for k, z in enumerate(t):
        if z.imag < -1e-12 * max(1, abs(z)):
            continue
        w = np.prod(z - lam) / np.prod(np.delete(z - t, k)) / max(1.0, abs(z))
        out += [w.real] if abs(z.imag) <= 1e-12 * max(1, abs(z)) else [w.real, w.imag]
    return np.array(out)


def test_scaled_problem_is_the_balanced_system_with_r_scaled_out():
    A, B, R, Q0, tg, rng = _system(1)
    Rinv = np.linalg.inv(R)
    prob, D, Rh = scaled_problem(A, B, Rinv, tg)
    _, (Dref, _) = matrix_balance(A, permute=False, separate=True)
    np.testing.assert_array_equal(D, Dref)
    np.testing.assert_allclose(Rh @ Rh.T, Rinv, rtol=1e-14)
    np.testing.assert_allclose(prob.A, np.diag(1 / D) @ A @ np.diag(D), rtol=1e-14)
    np.testing.assert_allclose(
        prob.B @ prob.B.T, np.diag(1 / D) @ B @ Rinv @ B.T @ np.diag(1 / D), rtol=1e-12, atol=1e-14
    )
    assert not prob.constrained and np.array_equal(prob.N, np.eye(4))
    # the unknowns of Q give Q back (Q = D^-1 L L^T D^-1, L = N M)
    M = unknowns_from(prob, D, Q0)
    np.testing.assert_allclose(
        weight_from(prob, D, M), Q0, rtol=1e-10, atol=1e-12 * np.abs(Q0).max()
    )
    Qb = weight_from(prob, D, M)
    assert np.array_equal(Qb, Qb.T)


def test_constrained_problem_annihilates_the_directions():
    A, B, R, Q0, tg, rng = _system(2)
    X = rng.normal(size=(4, 1))
    prob, D, _ = scaled_problem(A, B, np.linalg.inv(R), tg, X)
    assert prob.constrained and prob.N.shape == (4, 3)
    np.testing.assert_allclose(prob.N.T @ prob.N, np.eye(3), atol=1e-14)
    M = rng.normal(size=(3, 4))
    Q = weight_from(prob, D, M)
    assert np.linalg.norm(Q @ X) <= 1e-13 * np.linalg.norm(Q) * np.linalg.norm(X)
    # a rank-deficient X (a repeated column) gives the same subspace
    prob2, _, _ = scaled_problem(A, B, np.linalg.inv(R), tg, np.hstack([X, 2 * X]))
    assert prob2.N.shape == (4, 3)
    np.testing.assert_allclose(prob2.N @ prob2.N.T, prob.N @ prob.N.T, atol=1e-13)
    # an empty X: unconstrained
    prob3, _, _ = scaled_problem(A, B, np.linalg.inv(R), tg, np.zeros((4, 0)))
    assert not prob3.constrained


def test_riccati_residual_and_floor_are_the_definitions():
    A, B, R, Q0, tg, rng = _system(3)
    prob, D, _ = scaled_problem(A, B, np.linalg.inv(R), tg)
    M = unknowns_from(prob, D, 0.5 * Q0) + 0.1 * rng.normal(size=(4, 4))
    L = prob.N @ M
    Qs = L @ L.T
    P = solve_continuous_are(prob.A, prob.B, Qs, np.eye(2))
    Pp = prob.riccati(Qs)
    np.testing.assert_allclose(Pp, P, rtol=1e-9, atol=1e-11 * np.abs(P).max())
    assert np.array_equal(Pp, Pp.T)
    r, J, floor, state = prob.evaluate(M)
    lam = np.linalg.eigvals(prob.A - prob.B @ prob.B.T @ P)
    np.testing.assert_allclose(r, _weierstrass(prob.t, lam), rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(state["L"], L, rtol=1e-15)
    # floor: 10 eps max_i kappa_i ||A_cl||_2 / max(1, |t_k|), kappa_i = ||w_i|| ||row i of W^-1||
    lam2, W = np.linalg.eig(state["Acl"])
    kappa = np.linalg.norm(W, axis=0) * np.linalg.norm(np.linalg.inv(W), axis=1)
    scale = np.maximum(1.0, np.abs(prob.t[prob.sel]))
    ref = 10 * EPS * kappa.max() * np.linalg.norm(state["Acl"], 2) / scale
    np.testing.assert_allclose(floor, ref, rtol=1e-6)
    # the Jacobian by central differences in M (h = 1e-6: truncation ~1e-12, rounding ~1e-10)
    h = 1e-6
    for _ in range(3):
        E = rng.normal(size=M.shape)
        rp = prob.evaluate(M + h * E, jacobian=False)[0]
        rm = prob.evaluate(M - h * E, jacobian=False)[0]
        np.testing.assert_allclose(
            (rp - rm) / (2 * h), J @ E.ravel(), rtol=1e-5, atol=1e-7 * np.abs(J).max()
        )
    # jacobian=False: the trial point's residual only
    r2, J2, f2, _ = prob.evaluate(M, jacobian=False)
    assert J2 is None and f2 is None and np.array_equal(r2, r)


def test_residual_is_zero_at_a_weight_with_the_target_poles():
    A, B, R, Q0, tg, rng = _system(4)
    prob, D, _ = scaled_problem(A, B, np.linalg.inv(R), tg)
    r, J, floor, state = prob.evaluate(unknowns_from(prob, D, Q0))
    assert np.abs(r).max() <= 1e-10  # near its floor (Kleinman-refined)
    assert r.shape == (4,) and J.shape == (4, 16)


def test_rows_of_real_targets_and_pairs():
    t = np.array([-1.0, -2 + 1j, -2 - 1j, -3.0])
    prob = Problem(np.diag([-1.0, -2.0, -3.0, -4.0]), np.eye(4)[:, :2], t)
    assert prob.sel.tolist() == [0, 3, 1, 1] and prob.isim.tolist() == [False, False, False, True]
    assert prob.scale.tolist() == [1.0, np.sqrt(5), np.sqrt(5), 3.0]
    assert not prob.stiff
    assert Problem(np.diag([-1.0, -2.0]), np.eye(2), np.array([-1.0, -2e5])).stiff


@pytest.mark.parametrize("m", [1, 2])
def test_newton_weight_places_the_targets(m):
    A, B, R, Q0, tg, rng = _system(5 + m, m=m)
    Rinv = np.linalg.inv(R)
    res = newton_weight(A, B, Rinv, tg)
    w = np.linalg.eigvalsh(res.Q)
    assert w.min() >= -1e-12 * w.max()
    P = solve_continuous_are(A, B, res.Q, R)
    lam = np.sort_complex(np.linalg.eigvals(A - B @ Rinv @ B.T @ P))
    np.testing.assert_allclose(lam, np.sort_complex(tg), atol=1e-8 * max(1, abs(tg).max()))
    last = res.tried[-1]
    assert last["converged"] and last["iterations"] == res.iterations
    assert all(not t["converged"] for t in res.tried[:-1])
    assert res.trace and res.trace[-1]["residual"] <= 1e-8


def _start_residual(prob, D, M, A, B, R):
    """max |r| of the weight Q = D^-1 N M M^T N^T D^-1, from scipy's CARE (independent)."""
    Q = weight_from(prob, D, M)
    P = solve_continuous_are(A, B, Q, R)
    lam = np.linalg.eigvals(A - B @ np.linalg.solve(R, B.T @ P))
    return np.abs(_weierstrass(prob.t, lam)).max()


@pytest.mark.parametrize("tiny", [False, True])
def test_newton_starts_are_the_documented_sequence(tiny):
    # max_iter = 0: each start is only evaluated, so ``tried`` lists every start in order with
    # the residual of the start itself, recomputed here from the documented start weights
    A, B, R, Q0, tg, rng = _system(9)
    if tiny:  # the LQR poles of a tiny weight: c_inf-sized starts come first
        P0 = solve_continuous_are(A, B, 1e-9 * Q0, R)
        tg = np.linalg.eigvals(A - B @ np.linalg.solve(R, B.T @ P0))
        tg = np.concatenate([tg[tg.imag == 0], tg[tg.imag > 0], np.conj(tg[tg.imag > 0])])
    Rinv = np.linalg.inv(R)
    with pytest.raises(PoleAssignmentNotFound) as exc:
        newton_weight(A, B, Rinv, tg, start_Q=1.5 * Q0, max_iter=0, n_random=2)
    e = exc.value
    assert type(e).__name__ == "PoleAssignmentNotFound"
    prob, D, _ = scaled_problem(A, B, Rinv, tg)
    n = 4
    base = prob.scale.max() / np.sqrt(np.linalg.norm(prob.G, 2))
    starts = [("given weight", unknowns_from(prob, D, 1.5 * Q0))]
    c_inf = np.sum((prob.t**2).real) - np.sum((np.linalg.eigvals(prob.A) ** 2).real)
    c0 = c_inf / np.sum(prob.B**2)
    assert (not 1e-5 <= c0 / base**2 <= 1e3) == tiny
    if tiny:
        starts.append(("c_inf-sized I", np.sqrt(c0) * np.eye(n)))
        for j in range(2):
            M = np.sqrt(c0) * np.random.default_rng(100 + j).normal(size=(n, n))
            starts.append((f"c_inf-sized random {j}", M))
    for c in (1.0, 1e-2, 1e2, 1e-4):
        starts.append((f"{c:g} x (scale^2/||G||) I", np.sqrt(c) * base * np.eye(n)))
    g = np.random.default_rng(0)
    for j in range(2):
        amp = base * 10 ** g.uniform(-1, 1) / np.sqrt(n)
        starts.append((f"random {j}", amp * g.normal(size=(n, n))))
    labels = [f"{s} ({k})" for s, _ in starts for k in ("LM", "GN")]
    assert [t["start"] for t in e.tried] == labels
    assert all(t["iterations"] == 0 and not t["converged"] for t in e.tried)
    for t, (_label, M) in zip(e.tried[::2], starts, strict=True):
        # the start's own residual (scipy's CARE vs the Schur solve: 1e-7 relative)
        assert t["residual"] == pytest.approx(_start_residual(prob, D, M, A, B, R), rel=1e-7)
    best = min(range(len(starts)), key=lambda i: e.tried[2 * i]["residual"])
    np.testing.assert_allclose(e.best_Q, weight_from(prob, D, starts[best][1]), rtol=1e-12)
    assert f"from {len(labels)} starts (" in str(e)
    assert f"{labels[0]}: 0 its, max|r| {e.tried[0]['residual']:.2e}; " in str(e)
    assert str(e).endswith("no certificate of infeasibility is known for these poles")
