"""Kill tests (docs/mutation.md) for the numpy C/GMRES reference's prediction and residual
(``CGMRES.predicted``, ``CGMRES.residual_T``) and its horizon continuation, against closed
forms of small hand-written problems (the ``Problem`` protocol, no sympy): the time enters
every step, integers are computed as floats, and the continuation's stabilised Euler march
leaves exactly one step's Euler error."""

import dataclasses

import numpy as np
import pytest

from gncrepro.rhc import CGMRES, CGMRESSettings

ST = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0)


@dataclasses.dataclass
class Tracking:
    """``x' = u**3 + t``, cost ``(u - t)**2 / 2`` along the horizon, no terminal cost: the
    costate is zero, and the stationarity residual of step ``i`` is ``u_i - t_i``.  ``f`` and ``hu``
    use the arrays they are given as they are (no conversion): ``u**3`` in ``f`` overflows
    int64 for an integer ``u = 3e6``."""

    nx: int = 1
    nu: int = 1
    nw: int = 1

    def f(self, x, w, t=0.0):
        return w**3 + t

    def hx(self, x, w, lam, t=0.0):
        return np.zeros(1)

    def hu(self, x, w, lam, t=0.0):
        return w - t + 0.0 * lam

    def phix(self, x, t=0.0):
        return np.zeros(1)

    def project(self, U):
        return U


def test_the_residual_reads_each_steps_time_and_the_time_defaults_to_zero():
    """``F_i = u_i - (t + i T / N)`` (exact in floating point for these numbers)."""
    s = CGMRES(Tracking(), ST)
    U = np.array([0.5, 1.0, -0.25, 2.0])
    for t in (0.0, 0.75):
        steps = t + np.arange(4) * (2.0 / 4)
        np.testing.assert_array_equal(s.residual_T(U, [0.0], 2.0, t), U - steps)
    np.testing.assert_array_equal(s.residual_T(U, [0.0], 2.0), s.residual_T(U, [0.0], 2.0, 0.0))


def test_the_prediction_has_n_plus_one_states_from_the_given_time_in_floats():
    """``x_{i+1} = x_i + dtau (u_i**3 + t_i)`` (N + 1 states, the first the given one), the
    same for integer ``U`` as for the same floats although ``u**3`` would overflow int64 (the
    time's share, 1e-9, is below the rounding there), and the time defaults to 0: with
    ``U = 0`` over ``T = 1`` the last state is ``0.5 (t + t + 0.5)``."""
    s = CGMRES(Tracking(), dataclasses.replace(ST, N=2))
    U_int = [3_000_000, -2_000_000]
    xs = s.predicted(U_int, np.array([0.25]), 1e-9)
    assert xs.shape == (3, 1) and xs.dtype == np.float64
    u = np.array(U_int, dtype=float)
    expect = 0.25 + np.concatenate([[0.0], np.cumsum(0.5e-9 * u**3)])
    np.testing.assert_allclose(xs[:, 0], expect, rtol=1e-15)
    np.testing.assert_array_equal(xs, s.predicted(u, np.array([0.25]), 1e-9, 0.0))
    assert s.predicted([0.0, 0.0], [0.0], 1.0)[-1, 0] == 0.25
    assert s.predicted([0.0, 0.0], [0.0], 1.0, 1.0)[-1, 0] == 1.25


def test_the_continuation_march_leaves_one_steps_euler_error():
    """``F(U, T) = U - T**2`` (``J = I``): after the start (``U = 0`` at ``T = 1e-12``) each
    of the ``steps`` Euler steps in ``T`` with ``zeta_T = steps / T_target`` sets
    ``F <- F (1 - zeta_T dT) - dT**2 + h dT`` (the forward difference in ``T`` reads
    ``-(2 T + h)``), and ``zeta_T dT = 1`` leaves exactly the last step's error: ``||F|| =
    sqrt(n) (dT**2 - h dT)`` for any number of steps (``rel=1e-9``: rounding).  A rate of
    ``2 / dT`` would alternate and give 0 after two steps.  The solver keeps the result in
    ``U`` (its residual is the one returned) and zero rates of ``U``'s shape and dtype."""
    s = CGMRES(Tracking(), ST)
    h = s.h
    s.residual_T = lambda U, x, T, t=0.0: np.asarray(U, dtype=float) - T**2
    for steps in (2, 3):
        dT = 1.0 / steps
        nf = s.continuation_in_horizon(np.zeros(1), 1.0, [0.0], steps=steps)
        assert nf == pytest.approx(2.0 * (dT**2 - h * dT), rel=1e-9)
        assert nf == np.linalg.norm(s.residual_T(s.U, None, 1.0))
        assert s.Udot.shape == s.U.shape == (4,) and s.Udot.dtype == np.float64
        assert not s.Udot.any()
