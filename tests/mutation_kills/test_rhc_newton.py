"""Kill tests (docs/mutation.md) for the two Newton solvers of the C/GMRES numpy reference
(``CGMRES.newton``, used to start a run and to polish it, and ``CGMRES.newton_dense``, the
independent check of the real-time solution), against what their docstrings promise.

The residual of a solver instance is replaced by designed functions (an instance attribute
shadows the method, and both solvers and ``jacobian_T`` call ``self.residual_T``): a linear map
whose solution is known, ``U**2 + 1`` (no real root, no step ever decreases ``||F||`` from
``U = 0``), the cyclic shift (GMRES makes no progress before its ``n``-th iteration), and
scripted sequences of residuals with exactly representable norms.  Each test states which
documented behaviour it pins down.
"""

import numpy as np
import pytest

from gncrepro.papers.tether.rhc_lq import mode_ocp
from gncrepro.rhc import CGMRES, CGMRESSettings, verify

MODE = dict(omega=1.0, zeta=0.01, b=1.0, q=[1.0, 1.0], r=1.0, s=[10.0, 10.0])
X = np.array([1.0, -0.3])


@pytest.fixture(scope="module")
def mode():
    return mode_ocp(**MODE)


def solver(mode, n: int, h: float = 1e-6) -> CGMRES:
    """A CGMRES instance with ``n`` unknowns (the mode has one input: ``N = n`` steps)."""
    ocp, _ = mode
    return CGMRES(ocp, CGMRESSettings(N=n, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0, fd_step=h))


class Calls:
    """A residual that records its ``(T, t)`` arguments and counts its calls."""

    def __init__(self, fun):
        self.fun, self.args = fun, []

    def __call__(self, U, x, T, t=0.0):
        self.args.append((T, t))
        return self.fun(np.asarray(U, dtype=float))

    def __len__(self):
        return len(self.args)


def scripted(values):
    """A residual returning the given vectors in turn (``U`` ignored)."""
    it = iter(values)
    return lambda U, x, T, t=0.0: np.array(next(it), dtype=float)


# --- CGMRES.newton ----------------------------------------------------------------------------


def test_one_newton_step_solves_a_linear_problem_by_either_branch(mode):
    """The stationarity conditions of a linear-quadratic horizon are linear in ``U``: one
    Newton step (``iters=1``) from zero lands on the discrete Riccati solution (an independent
    recursion, ``verify.discrete_lq_inputs``), by the dense branch and by the GMRES branch
    (``n = 20 <= 60`` iterations: the whole Krylov space).  ``atol=1e-7``: the forward
    differences of a linear map carry rounding ``eps ||F|| / h`` with ``h = 1e-6``."""
    ocp, M = mode
    N, T, t = 20, 1.5, 0.25
    ric, _ = verify.discrete_lq_inputs(M["A"], M["B"], M["Q"], M["R"], M["S"], X, T, N)
    for dense_max in (CGMRES.DENSE_NEWTON_MAX, 0):
        s = solver(mode, N)
        s.DENSE_NEWTON_MAX = dense_max
        U, nf = s.newton(X, T, np.zeros(N), iters=1, t=t)
        np.testing.assert_allclose(U, ric.ravel(), rtol=0, atol=1e-7)
        assert nf < 1e-6


def test_newton_passes_the_horizon_and_the_time_to_every_residual(mode):
    """Every residual (the start, the Jacobian's or GMRES's differences, the trial steps) is
    evaluated at the given ``T`` and ``t``, and ``t`` defaults to 0."""
    for dense_max in (CGMRES.DENSE_NEWTON_MAX, 0):
        s = solver(mode, 3)
        s.DENSE_NEWTON_MAX = dense_max
        s.residual_T = calls = Calls(lambda U: U**2 - 2.0)
        s.newton(X, 0.7, np.ones(3), iters=2, t=0.3)
        assert len(calls) > 4 and set(calls.args) == {(0.7, 0.3)}
        s.residual_T = calls = Calls(lambda U: U**2 - 2.0)
        s.newton(X, 0.7, np.ones(3), iters=2)
        assert set(calls.args) == {(0.7, 0.0)}


def test_the_dense_jacobian_is_forward_differences_of_the_settings_step(mode):
    """The dense branch forms ``J`` by forward differences of step ``settings.fd_step`` from
    the current residual: for ``F = U**2 - 2`` that is ``2 U + h`` exactly in real arithmetic,
    so one step from ``U = 1`` gives ``1 + 1 / (2 + h)``; with ``h = 0.1`` the central
    difference (``2 U``, giving 1.5) and the default step (1e-7) are far from it (``rtol=1e-9``:
    rounding of the differences)."""
    h = 0.1
    s = solver(mode, 2, h=h)
    s.residual_T = calls = Calls(lambda U: U**2 - 2.0)
    U, _ = s.newton(X, 1.0, np.ones(2), iters=1)
    np.testing.assert_allclose(U, 1.0 + 1.0 / (2.0 + h), rtol=1e-9)
    assert len(calls) == 1 + 2 + 1  # the start, n forward differences, one accepted trial


def test_a_step_that_never_decreases_the_residual_is_halved_29_times_and_taken():
    """``F = U**2 + 1`` (one unknown) at ``U = 0``, its minimum: every trial increases
    ``||F||``; the step is halved after each of 30 trials and the last trial, ``2**-29`` of the
    Newton step ``-F / J`` (``J = ((0 + h)**2 + 1 - 1) / h`` in floating point), is taken.
    Thirty trials plus the start and one difference are 32 residuals."""
    s = CGMRES.__new__(CGMRES)
    s.h = h = 1e-3
    s.residual_T = calls = Calls(lambda U: U**2 + 1.0)
    U, nf = s.newton(X, 1.0, np.zeros(1), iters=1)
    J = ((0.0 + h) ** 2 + 1.0 - 1.0) / h
    np.testing.assert_allclose(U, 0.5**29 * (-1.0 / J), rtol=1e-12)
    assert len(calls) == 32
    assert nf == pytest.approx(1.0 + U[0] ** 2, rel=1e-15)


def test_a_step_that_leaves_the_residual_equal_is_not_accepted_early():
    """A constant residual (``J = 0``, the least-squares step is zero): every trial's norm
    equals the current one, which is not a decrease, so all 30 trials are made in each of the
    ``iters`` iterations: ``1 + iters (n + 30)`` residuals."""
    s = CGMRES.__new__(CGMRES)
    s.h = 1e-6
    s.residual_T = calls = Calls(lambda U: np.full(2, 0.5))
    U, nf = s.newton(X, 1.0, np.zeros(2), iters=3)
    assert len(calls) == 1 + 3 * (2 + 30)
    assert nf == np.linalg.norm([0.5, 0.5])
    np.testing.assert_array_equal(U, 0.0)


def test_fifty_iterations_by_default_and_a_residual_equal_to_tol_is_not_converged():
    """``iters`` defaults to 50: on ``U**2 + 1`` (never converges) the Jacobian is formed 50
    times.  ``||F|| == tol`` (``2**-34``, exact) is not converged (the loop runs while
    ``||F|| >= tol``), and the default ``tol`` is 1e-10: a residual of norm 1.05e-10 is
    iterated on, one of 0.95e-10 is not."""
    s = CGMRES.__new__(CGMRES)
    s.h = 1e-6
    s.DENSE_NEWTON_MAX = CGMRES.DENSE_NEWTON_MAX
    jac = []
    real = s.jacobian_T
    s.jacobian_T = lambda *a, **k: (jac.append(1), real(*a, **k))[1]
    s.residual_T = Calls(lambda U: U**2 + 1.0)
    s.newton(X, 1.0, np.array([0.3]))
    assert len(jac) == 50
    for value, tol, iterated in ((2.0**-34, 2.0**-34, True), (1.05e-10, None, True),
                                 (0.95e-10, None, False)):  # fmt: skip
        s.residual_T = calls = Calls(lambda U, v=value: np.array([v]))
        kw = {} if tol is None else {"tol": tol}
        s.newton(X, 1.0, np.zeros(1), iters=1, **kw)
        assert (len(calls) > 1) is iterated, (value, tol)


def test_the_returned_inputs_are_floats_even_when_no_step_is_taken():
    """``U0`` given as integers and already converged: ``U`` is returned as a float copy."""
    s = CGMRES.__new__(CGMRES)
    s.h = 1e-6
    s.residual_T = Calls(lambda U: np.zeros(2))
    U0 = np.array([1, 2])
    U, nf = s.newton(X, 1.0, U0)
    assert U.dtype == np.float64 and nf == 0.0 and U is not U0


def test_up_to_dense_newton_max_unknowns_are_solved_densely_and_gmres_takes_60_iterations(mode):
    """The cyclic shift ``F = P U - e_1`` with ``n = 61`` unknowns: GMRES makes no progress
    before its 61st iteration (the Krylov space of ``e_1`` contains the solution only then),
    so the GMRES branch, capped at 60 iterations, leaves ``U = 0`` after one Newton step,
    while the dense branch (taken up to and including ``DENSE_NEWTON_MAX`` unknowns) solves it
    (``atol=1e-8``: forward-difference rounding, ``h = 1e-6``)."""
    n = 61
    P = np.roll(np.eye(n), 1, axis=0)
    e1 = np.eye(n)[0]
    s = solver(mode, n)
    s.residual_T = lambda U, x, T, t=0.0: P @ U - e1
    s.DENSE_NEWTON_MAX = n
    U, nf = s.newton(X, 1.0, np.zeros(n), iters=1)
    np.testing.assert_allclose(U, np.linalg.solve(P, e1), rtol=0, atol=1e-8)
    s.DENSE_NEWTON_MAX = n - 1
    U, nf = s.newton(X, 1.0, np.zeros(n), iters=1)
    np.testing.assert_allclose(U, 0.0, rtol=0, atol=1e-6)  # rounding of the differences only
    assert nf == pytest.approx(1.0, rel=1e-6)


# --- CGMRES.newton_dense ----------------------------------------------------------------------


def test_newton_dense_on_a_linear_map_one_iteration_and_the_inverse_jacobian_norm():
    """``F = A U - b`` with a nonsymmetric ``A`` of distinct singular values: one LU step
    solves it (``iterations == 1``), and ``inv_jacobian_norm`` is ``||A^-1||_2`` (an
    independent ``numpy.linalg.norm``; ``rtol=1e-8``: central differences of a linear map are
    exact up to rounding ``eps ||F|| / h``).  The Jacobian is formed once: ``2 n`` central
    differences at the start, reused in the first iteration, plus the start and the result's
    residual."""
    A = np.array([[3.0, 1.0, 0.0], [0.5, 2.0, 0.2], [0.0, -0.4, 0.7]])
    b = 1e-6 * np.array([1.0, -2.0, 0.5])  # small: the differences' rounding stays below tol
    s = CGMRES.__new__(CGMRES)
    s.residual_T = calls = Calls(lambda U: A @ U - b)
    r = s.newton_dense(X, 1.0, np.zeros(3))
    np.testing.assert_allclose(r["U"], np.linalg.solve(A, b), rtol=1e-9)
    assert r["iterations"] == 1 and r["converged"]
    assert r["inv_jacobian_norm"] == pytest.approx(np.linalg.norm(np.linalg.inv(A), 2), rel=1e-8)
    assert len(calls) == 2 * 3 + 2
    assert set(calls.args) == {(1.0, 0.0)}
    s.residual_T = calls = Calls(lambda U: A @ U - b)
    s.newton_dense(X, 0.6, np.zeros(3), t=0.2)
    assert set(calls.args) == {(0.6, 0.2)}


def test_newton_dense_forms_a_fresh_jacobian_from_the_second_iteration():
    """``F = U**2 - 2`` from ``U = 1``: Newton (a fresh Jacobian each iteration) reaches
    ``|F| < 1e-11`` in as many iterations as the exact Newton recursion
    ``U <- U - (U**2 - 2) / (2 U)`` does (counted here independently), one Jacobian per
    iteration (the start's reused in the first); a chord method (the start's Jacobian kept)
    needs more.  Every Jacobian is taken at the given ``T`` and ``t``."""
    s = CGMRES.__new__(CGMRES)
    s.residual_T = calls = Calls(lambda U: U**2 - 2.0)
    jac = []
    real = s.jacobian_T
    s.jacobian_T = lambda *a, **k: (jac.append(1), real(*a, **k))[1]
    r = s.newton_dense(X, 0.9, np.ones(1), t=0.2)
    assert set(calls.args) == {(0.9, 0.2)}
    u, k = 1.0, 0
    while abs(u * u - 2.0) >= 1e-11:
        u, k = u - (u * u - 2.0) / (2.0 * u), k + 1
    assert r["iterations"] == k and r["converged"]
    assert len(jac) == k
    np.testing.assert_allclose(r["U"], np.sqrt(2.0), rtol=1e-11)  # |F| < 1e-11


def test_newton_dense_thirty_iterations_by_default_and_none_when_asked():
    """``U**2 + 1`` never converges: 30 iterations by default, and ``converged`` is False.
    ``iters=0``: no iteration, ``U0`` returned as a float copy."""
    s = CGMRES.__new__(CGMRES)
    s.residual_T = Calls(lambda U: U**2 + 1.0)
    r = s.newton_dense(X, 1.0, np.array([0.3]))
    assert r["iterations"] == 30 and not r["converged"]
    r = s.newton_dense(X, 1.0, np.array([3]), iters=0)
    assert r["iterations"] == 0 and r["U"].dtype == np.float64
    assert r["norm_F"] == 10.0 and not r["converged"]


def test_newton_dense_stops_below_tol_and_calls_converged_below_ten_tol():
    """Scripted residuals (the Jacobian fixed at the identity), ``tol = 2**-37``: a residual
    of norm exactly ``tol`` is not below it (one more iteration); the result is converged when
    its final norm is below ``10 tol``: 5 tol yes, 10 tol and 10.5 tol no."""
    tol = 2.0**-37
    s = CGMRES.__new__(CGMRES)
    s.jacobian_T = lambda U, x, T, h=1e-7, F=None, t=0.0: np.eye(1)
    s.residual_T = scripted([[1.0], [tol], [0.0]])
    r = s.newton_dense(X, 1.0, np.zeros(1), tol=tol)
    assert r["iterations"] == 2 and r["norm_F"] == 0.0
    for final, converged in ((5 * tol, True), (10 * tol, False), (10.5 * tol, False)):
        s.residual_T = scripted([[1.0], [final]])
        r = s.newton_dense(X, 1.0, np.zeros(1), iters=1, tol=tol)
        assert r["iterations"] == 1 and r["norm_F"] == final
        assert r["converged"] is converged, final
