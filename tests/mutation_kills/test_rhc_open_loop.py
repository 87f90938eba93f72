"""Kill tests (docs/mutation.md) for the open-loop optimum of one horizon
(``open_loop.open_loop_optimum``, ``_solve_optimum``, ``_optimum_key``): the optimum against the
discrete Riccati recursion, the predicted states against the Euler recursion, the
continuation's residual as the continuation alone gives it, the cache's contract (the same
inputs by value reuse a solve, any other input does not; the oldest of 32 is dropped), and the
refusal of a Newton that does not reach ``||F|| < 1e-8``."""

import functools

import numpy as np
import pytest

from gncrepro.papers.tether.rhc_lq import mode_ocp
from gncrepro.rhc import CGMRES, CGMRESSettings, make_solver, verify
from gncrepro.rhc import open_loop as ol

MODE = dict(omega=1.0, zeta=0.01, b=1.0, q=[1.0, 1.0], r=1.0, s=[10.0, 10.0])
ST = CGMRESSettings(N=4, horizon=0.5, alpha=0.0, kmax=4, zeta=10.0)
X0, T = np.array([1.0, -0.3]), 0.5


@functools.cache
def _mode():
    ocp, M = mode_ocp(**MODE)
    ocp.compiled  # noqa: B018  (built in the setup)
    CGMRES(ocp, ST).residual_T(np.zeros(4), X0, T)  # lambdified in the setup
    return ocp, M


@pytest.fixture(scope="module")
def mode():
    return _mode()


@pytest.fixture
def empty_cache():
    saved = ol._OPTIMA.copy()
    ol._OPTIMA.clear()
    yield ol._OPTIMA
    ol._OPTIMA.clear()
    ol._OPTIMA.update(saved)


def test_the_optimum_its_states_and_the_solvers_state(mode, empty_cache):
    ocp, M = mode
    s = CGMRES(ocp, ST)
    r = ol.open_loop_optimum(s, X0, T, [0.0], steps=8)
    assert set(r) == {"U", "norm_F", "continuation_norm_F", "x"}
    ric, _ = verify.discrete_lq_inputs(M["A"], M["B"], M["Q"], M["R"], M["S"], X0, T, 4)
    # Newton stops at ||F|| < 1e-10 (its tolerance), ||J^-1|| about 10: within 1e-9
    np.testing.assert_allclose(r["U"], ric.ravel(), rtol=0, atol=1e-8)
    assert r["norm_F"] < 1e-8
    # the continuation alone, on a fresh solver, gives the same residual (deterministic)
    cont = CGMRES(ocp, ST).continuation_in_horizon(X0, T, [0.0], steps=8)
    assert r["continuation_norm_F"] == cont and cont > 1e-6
    dtau = T / 4
    Ad, Bd = np.eye(2) + dtau * M["A"], dtau * M["B"]
    xs = [X0]
    for u in r["U"]:
        xs.append(Ad @ xs[-1] + Bd[:, 0] * u)
    np.testing.assert_allclose(r["x"], xs, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(s.U, r["U"])
    assert s.Udot.shape == (4,) and s.Udot.dtype == np.float64 and not s.Udot.any()
    r["U"][:] = 99.0  # a copy: the cached optimum is not changed
    again = ol.open_loop_optimum(s, X0, T, [0.0], steps=8)
    np.testing.assert_allclose(again["U"], ric.ravel(), rtol=0, atol=1e-8)


def test_the_cache_reuses_the_same_inputs_only(mode, empty_cache):
    ocp, _ = mode
    s = CGMRES(ocp, ST)
    ol.open_loop_optimum(s, [1, 0], T, [0], steps=5)
    ol.open_loop_optimum(s, [1.0, 0.0], T, [0.0], steps=5)  # the same values
    assert len(empty_cache) == 1
    ol.open_loop_optimum(s, [1.0, 0.0], T, [0.1], steps=5)  # another guess
    assert len(empty_cache) == 2
    other = CGMRES(ocp.with_params(_dummy_weight=0.5), ST)  # another parameter value
    ol.open_loop_optimum(other, [1.0, 0.0], T, [0.1], steps=5)
    assert len(empty_cache) == 3


def test_the_cache_tells_the_solver_kinds_and_the_default_steps_apart(mode, empty_cache):
    ocp, _ = mode
    ol.open_loop_optimum(CGMRES(ocp, ST), [1.0, 0.0], T, [0.1], steps=5)
    c = make_solver(ocp, ST, "compiled")  # another kind of solver, the same inputs
    ol.open_loop_optimum(c, [1.0, 0.0], T, [0.1], steps=5)
    assert len(empty_cache) == 2
    ol.open_loop_optimum(c, [1.0, 0.0], T, [0.1])  # the default: 400 steps
    ol.open_loop_optimum(c, [1.0, 0.0], T, [0.1], steps=400)
    assert len(empty_cache) == 3


def test_the_oldest_of_32_is_dropped(mode, empty_cache):
    ocp, _ = mode
    for i in range(32):
        empty_cache[("placeholder", i)] = {"U": np.zeros(4)}
    s = CGMRES(ocp, ST)
    ol.open_loop_optimum(s, X0, T, [0.0], steps=5)
    assert len(empty_cache) == 32
    assert ("placeholder", 0) not in empty_cache and ("placeholder", 1) in empty_cache
    assert ("placeholder", 31) in empty_cache


class StuckNewton(CGMRES):
    """A Newton that stops at a given ``||F||``."""

    left = 1e-8

    def newton(self, x, T, U0, iters=50, tol=1e-10, t=0.0):
        return np.asarray(U0, dtype=float), self.left


@pytest.mark.parametrize("left", [1e-8, 0.5])
def test_a_newton_left_at_or_above_1e_8_is_refused(mode, empty_cache, left):
    ocp, _ = mode
    s = StuckNewton(ocp, ST)
    s.left = left
    with pytest.raises(RuntimeError, match="Newton after the continuation in the horizon left"):
        ol.open_loop_optimum(s, X0, T, [0.0], steps=5)
