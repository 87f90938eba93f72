"""The Newton iterations of the complete method (gncrepro.lq.poles.iterate, .geodesic) on a
toy residual map with an exact Jacobian (Rosenbrock's residuals): each step is its documented
formula (least-norm Gauss-Newton with Armijo halving, Levenberg-Marquardt with mu adapted,
the geodesic acceleration by a finite second difference), and the loop's stopping rules
(convergence at the floor, the stall window, the iteration cap, a failed start)."""

import numpy as np
import pytest

from gncrepro.lq.poles import geodesic as geo
from gncrepro.lq.poles import iterate as it


class Toy:
    """r(x) = [10 (x1 - x0^2), 1 - x0] (zero at x = (1, 1)), J exact, floor 1e-14."""

    def __init__(self, fail_at=None):
        self.calls = 0
        self.fail_at = fail_at

    def r(self, M):
        x0, x1 = M.ravel()
        return np.array([10 * (x1 - x0 * x0), 1 - x0])

    def J(self, M):
        x0, _ = M.ravel()
        return np.array([[-20 * x0, 10.0], [-1.0, 0.0]])

    def evaluate(self, M, jacobian=True):
        self.calls += 1
        if self.fail_at is not None and self.fail_at(M):
            raise FloatingPointError("toy failure")
        state = {"M": M.copy(), "L": M.copy()}
        r = self.r(M)
        if not jacobian:
            return r, None, None, state
        J, floor = self.complete(state)
        return r, J, floor, state

    def complete(self, state):
        return self.J(state["M"]), np.full(2, 1e-14)


M0 = np.array([[-1.2, 1.0]])


def test_converged_is_every_residual_at_its_floor_or_1e_13():
    assert it.converged(np.array([1e-13, -1e-13]), np.zeros(2))
    assert not it.converged(np.array([2e-13, 0.0]), np.zeros(2))
    assert it.converged(np.array([1e-9, 0.0]), np.array([1e-9, 0.0]))
    assert not it.converged(np.array([1e-9, 0.0]), np.array([0.9e-9, 0.0]))
    assert it.converged(np.array([1e-9, 0.0]), np.array([1.1e-10, 0.0]), loose=10.0)
    assert it.converged(np.array([1e-9]), np.array([1e-10]), loose=10.0) is True


def test_gauss_newton_step_is_the_least_norm_step_halved_until_armijo():
    p = Toy()
    M = M0.copy()
    r, J = p.r(M), p.J(M)
    f = r @ r
    JJ = J @ J.T
    s = np.trace(JJ) / 2
    d = (J.T @ np.linalg.solve(JJ + 1e-12 * s * np.eye(2), -r)).reshape(M.shape)
    alpha = 1.0
    while not p.r(M + alpha * d) @ p.r(M + alpha * d) < (1 - 1e-4 * alpha) * f:
        alpha *= 0.5
    M2, r2, state2 = it._gn_step(p, M, r, J, f, {})
    np.testing.assert_allclose(M2, M + alpha * d, rtol=1e-14)
    np.testing.assert_allclose(r2, p.r(M2), rtol=1e-14)
    assert alpha < 1  # the full step is rejected here (Rosenbrock's valley)
    # every trial failing: None after 30 halvings
    p2 = Toy(fail_at=lambda M: True)
    assert it._gn_step(p2, M, r, J, f, {}) is None and p2.calls == 30


def test_levenberg_marquardt_step_raises_mu_until_the_residual_falls():
    p = Toy()
    M = M0.copy()
    r, J = p.r(M), p.J(M)
    f = r @ r
    JJ = J @ J.T
    s = np.trace(JJ) / 2
    for mu0 in (1e-3, 0.7):
        state = {} if mu0 == 1e-3 else {"mu": mu0}  # default damping 1e-3
        mu = mu0
        while True:
            M2 = M + (J.T @ np.linalg.solve(JJ + mu * s * np.eye(2), -r)).reshape(M.shape)
            if p.r(M2) @ p.r(M2) < f:
                break
            mu *= 5
        out = it._lm_step(p, M, r, J, f, state)
        np.testing.assert_allclose(out[0], M2, rtol=1e-14)
        assert out[2]["mu"] == pytest.approx(max(mu / 5, 1e-15), rel=1e-15)
    # a trial that fails (FloatingPointError) counts as not lower: mu grows past it
    p3 = Toy(fail_at=lambda M: abs(M[0, 0] + 1.2) > 0.01)  # only tiny steps evaluate
    out = it._lm_step(p3, M, r, J, f, {})
    assert out is not None and np.abs(out[0] - M).max() <= 0.01
    # never lower: None once mu exceeds 1e8 (1e-3 * 5^k <= 1e8: 16 trials)
    p4 = Toy(fail_at=lambda M: True)
    assert it._lm_step(p4, M, r, J, f, {}) is None and p4.calls == 16


def test_accepted_if_lower_keeps_a_fifth_of_mu():
    p = Toy()
    M1 = np.array([[0.9, 0.8]])
    f = p.r(M1) @ p.r(M1)
    assert it.accepted_if_lower(p, M1, f, 1.0) is None  # equal: not lower
    M2, r2, st = it.accepted_if_lower(p, np.array([[1.0, 1.0]]), f, 1.0)
    assert st["mu"] == 0.2 and np.array_equal(r2, [0.0, 0.0])
    assert it.accepted_if_lower(p, np.array([[1.0, 1.0]]), f, 1e-16)[2]["mu"] == 1e-15


def test_geodesic_step_is_velocity_plus_half_the_acceleration():
    p = Toy()
    M = M0.copy()
    r, J = p.r(M), p.J(M)
    f = r @ r
    JJ = J @ J.T
    s = np.trace(JJ) / 2
    mu = 1e-3
    while True:
        S = np.linalg.inv(JJ + mu * s * np.eye(2))
        v = -(J.T @ (S @ r))
        rh = p.r(M + geo.FD_STEP * v.reshape(M.shape))
        rvv = (2.0 / geo.FD_STEP) * ((rh - r) / geo.FD_STEP - J @ v)
        a = -(J.T @ (S @ rvv))
        M2 = M + (v + 0.5 * a).reshape(M.shape)
        if np.linalg.norm(a) <= geo.ALPHA * np.linalg.norm(v) and p.r(M2) @ p.r(M2) < f:
            break
        mu *= 5
    out = geo._geodesic_step(p, M, r, J, f, {})
    np.testing.assert_allclose(out[0], M2, rtol=1e-13)
    assert out[2]["mu"] == pytest.approx(max(mu / 5, 1e-15), rel=1e-15)
    p4 = Toy(fail_at=lambda M: True)
    assert geo._geodesic_step(p4, M, r, J, f, {}) is None


def test_geodesic_constants_are_transtrum_and_sethnas():
    assert geo.ALPHA == 0.75 and geo.FD_STEP == 0.1


@pytest.mark.parametrize(
    "solver", [it.gauss_newton, it.levenberg_marquardt, geo.geodesic_levenberg_marquardt]
)
def test_solvers_converge_on_the_toy_map(solver):
    p = Toy()
    trace = []
    M, ok, its, res = solver(p, M0.copy(), 200, trace)
    assert ok and res <= 1e-13 and np.allclose(M, [[1.0, 1.0]], atol=1e-12)
    assert res == np.abs(p.r(M)).max()
    assert len(trace) == its + 1 and trace[0]["residual"] == np.abs(p.r(M0)).max()
    assert all(np.array_equal(t["L"].shape, (1, 2)) for t in trace)


def _slow_step(factor):
    def step(prob, M, r, J, f, state):
        M2 = M * 1.0
        return M2, r * factor, state

    return step


def test_the_loop_stops_at_a_stall_the_cap_or_a_failed_start():
    p = Toy()
    # the residual falls by 0.99 an iteration: ||r||^2 halves every 35 iterations, within the
    # window of 40, so no stall; by 0.995 (halving every 69): a stall once the window is full
    # (iteration 40: its ||r||^2 is 0.995^80 = 0.67 of the one 40 before)
    M, ok, n, res = it._iterate(p, M0.copy(), 60, None, _slow_step(0.99))
    assert (ok, n) == (False, 60)
    M, ok, n, res = it._iterate(p, M0.copy(), 200, None, _slow_step(0.995))
    assert (ok, n) == (False, 40)
    M, ok, n, res = it._iterate(p, M0.copy(), 200, None, _slow_step(0.995), window=10)
    assert n == 10
    r0 = np.abs(p.r(M0)).max()
    assert res == pytest.approx(r0 * 0.995**10, rel=1e-12)
    # a start whose evaluation fails: not converged, 0 iterations, residual inf
    bad = Toy(fail_at=lambda M: True)
    Mb, okb, nb, rb = it._iterate(bad, M0.copy(), 10, None, _slow_step(0.5))
    assert (okb, nb, rb) == (False, 0, np.inf) and np.array_equal(Mb, M0)
    # no step lowers the residual: converged at 10x the floor, else not
    none = lambda *a: None  # noqa: E731
    last = {}
    M, ok, n, res = it.gauss_newton(Toy(), np.array([[1.0, 1.0 + 1e-14]]), 5, last=last)
    assert ok and n == 0 and last["J"].shape == (2, 2) and "M" in last["state"]
    M, ok, n, res = it._iterate(Toy(), np.array([[1.0, 1.0 + 5e-15]]), 5, None, none)
    assert ok  # |r| = 5e-14 <= 1e-13
    M, ok, n, res = it._iterate(Toy(), np.array([[1.0, 1.0 + 1e-13]]), 5, None, none)
    assert not ok and n == 0  # 1e-12 > max(10 * 1e-14, 1e-13)
    # the cap: converged judged on the last residual
    # (max |r0| = 4.4): after 3 steps of 1e-4, 4.4e-12 > 1e-13; of 1e-5, 4.4e-15, converged
    # at the cap itself
    M, ok, n, res = it._iterate(Toy(), M0.copy(), 3, None, _slow_step(1e-4))
    assert n == 3 and not ok
    M, ok, n, res = it._iterate(Toy(), M0.copy(), 3, None, _slow_step(1e-5))
    assert n == 3 and ok
    M, ok, n, res = it._iterate(Toy(), M0.copy(), 3, None, _slow_step(1e-8))
    assert ok and n == 2  # 4.4e-16 after two steps: converged before the cap


class Toy2(Toy):
    """Three residuals in four unknowns (M of shape (2, 2)), scaled by ``c``: J is 3 x 4, so
    J J^T (3 x 3) and the unknowns differ in size, and for c = 0.01 its mean diagonal is < 1."""

    def __init__(self, c=1.0, fail_at=None):
        super().__init__(fail_at)
        self.c = c

    def r(self, M):
        x = M.ravel()
        return self.c * np.array([10 * (x[1] - x[0] ** 2), 1 - x[0], x[2] * x[3] - 0.5])

    def J(self, M):
        x = M.ravel()
        return self.c * np.array(
            [[-20 * x[0], 10.0, 0, 0], [-1.0, 0, 0, 0], [0, 0, x[3], x[2]]]
        )  # fmt: skip

    def complete(self, state):
        return self.J(state["M"]), np.full(3, 1e-14)


def _lm_reference(p, M, mu, geodesic):
    r, J = p.r(M), p.J(M)
    f = r @ r
    JJ = J @ J.T
    s = max(np.trace(JJ) / JJ.shape[0], 1e-300)
    while mu <= 1e8:
        S = np.linalg.inv(JJ + mu * s * np.eye(JJ.shape[0]))
        v = -(J.T @ (S @ r))
        if geodesic:
            rh = p.r(M + geo.FD_STEP * v.reshape(M.shape))
            a = -(J.T @ (S @ ((2.0 / geo.FD_STEP) * ((rh - r) / geo.FD_STEP - J @ v))))
            M2 = M + (v + 0.5 * a).reshape(M.shape)
            ok = np.linalg.norm(a) <= geo.ALPHA * np.linalg.norm(v)
        else:
            M2, ok = M + v.reshape(M.shape), True
        if ok and p.r(M2) @ p.r(M2) < f:
            return M2, mu
        mu *= 5
    return None, mu


@pytest.mark.parametrize("c", [1.0, 0.01])
@pytest.mark.parametrize("geodesic", [False, True])
def test_damped_steps_with_a_kept_mu_and_a_rectangular_jacobian(c, geodesic):
    p = Toy2(c)
    M = np.array([[-1.2, 1.0], [0.3, 0.2]])
    r, J = p.r(M), p.J(M)
    step = geo._geodesic_step if geodesic else it._lm_step
    raised = False
    for mu0 in (1e-9, 1e-6, 1e-3, 1.0, 1e8):
        M2, mu = _lm_reference(p, M, mu0, geodesic)
        out = step(p, M, r, J, r @ r, {"mu": mu0})
        raised |= mu > mu0
        np.testing.assert_allclose(out[0], M2, rtol=1e-12, atol=1e-15)
        assert out[2]["mu"] == pytest.approx(max(mu / 5, 1e-15), rel=1e-15)
    assert raised  # some start needed more damping
    # above the cap no trial is made
    assert step(p, M, r, J, r @ r, {"mu": 1e8 + 0.5}) is None


@pytest.mark.parametrize("c", [1.0, 0.01])
def test_gauss_newton_step_on_a_rectangular_jacobian(c):
    p = Toy2(c)
    M = np.array([[-1.2, 1.0], [0.3, 0.2]])
    r, J = p.r(M), p.J(M)
    JJ = J @ J.T
    s = max(np.trace(JJ) / 3, 1e-300)
    d = (J.T @ np.linalg.solve(JJ + 1e-12 * s * np.eye(3), -r)).reshape(M.shape)
    alpha, f = 1.0, r @ r
    while not p.r(M + alpha * d) @ p.r(M + alpha * d) < (1 - 1e-4 * alpha) * f:
        alpha *= 0.5
    np.testing.assert_allclose(it._gn_step(p, M, r, J, f, {})[0], M + alpha * d, rtol=1e-14)


class Line:
    """A residual map along the Gauss-Newton direction only: at M + alpha d the residual is
    r sqrt(g(alpha)), so the Armijo test sees ||r||^2 = g(alpha) f; J = I (d = -r)."""

    def __init__(self, g):
        self.g = g

    def evaluate(self, M2, jacobian=True):
        # M = 1, r = 1, d = -1 / (1 + 1e-12): alpha to 9 digits
        alpha = float(np.round(1.0 - M2.ravel()[0], 9))
        return np.array([np.sqrt(self.g(alpha))]), None, None, {"L": M2}


@pytest.mark.parametrize(
    "g, alpha",
    [
        ({1.0: 0.99995}.get, None),  # f falls by 5e-5 < 1e-4 alpha at every alpha: refused
        ({1.0: 0.99995, 0.5: 0.9999}.get, 0.5),  # 1e-4 at alpha 1/2: 1e-4 alpha = 5e-5, taken
        ({1.0: 0.5, 2.0: 0.1}.get, 1.0),  # the full step is the first trial
    ],
)
def test_armijo_rule_of_the_gauss_newton_step(g, alpha):
    p = Line(lambda a: g(a, 1.0))
    M, r, J = np.array([[1.0]]), np.array([1.0]), np.array([[1.0]])
    out = it._gn_step(p, M, r, J, 1.0, {})
    if alpha is None:
        assert out is None
    else:
        assert out[0][0, 0] == pytest.approx(1.0 - alpha, abs=1e-11)


class FloorToy(Toy):
    def __init__(self, floor):
        super().__init__()
        self.floor = floor

    def complete(self, state):
        return self.J(state["M"]), np.full(2, self.floor)


def test_every_exit_hands_back_the_jacobian_and_state_of_the_returned_point():
    def check(result, last, p):
        M = result[0]
        assert set(last) == {"J", "state"}
        np.testing.assert_array_equal(last["J"], p.J(M))
        np.testing.assert_array_equal(last["state"]["M"], M)

    p = Toy()
    for step, max_iter, window in (
        (_slow_step(0.995), 200, 10),  # the stall exit
        (lambda *a: None, 5, 40),  # no step lowers the residual
        (_slow_step(0.9), 3, 40),  # the iteration cap
        (_slow_step(1e-8), 5, 40),  # converged
    ):
        last = {}
        check(it._iterate(p, M0.copy(), max_iter, None, step, last, window), last, p)


def test_stall_rule_compares_with_the_value_a_full_window_back():
    # ||r||^2 falls by 0.962^2 an iteration: halving takes 8.9 iterations, within a window of 10
    # (no stall: the cap is reached), though not within 8
    M, ok, n, res = it._iterate(Toy(), M0.copy(), 30, None, _slow_step(0.962), window=10)
    assert (ok, n) == (False, 30)


def test_no_step_exit_accepts_ten_times_the_floor():
    none = lambda *a: None  # noqa: E731
    # floor 1e-12: |r| = 5e-12 is within 10 floors (converged), 1.05e-11 is not
    M, ok, n, res = it._iterate(FloorToy(1e-12), np.array([[1.0, 1.0 + 5e-13]]), 5, None, none)
    assert ok and n == 0
    M, ok, n, res = it._iterate(FloorToy(1e-12), np.array([[1.0, 1.0 + 1.05e-12]]), 5, None, none)
    assert not ok
