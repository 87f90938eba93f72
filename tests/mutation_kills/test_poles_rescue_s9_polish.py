"""``_polish`` (gncrepro.lq.poles.rescue) against its documented contract: Gauss-Newton, then
Levenberg-Marquardt, then geodesic Levenberg-Marquardt, each with the stall window
:data:`POLISH_WINDOW`; a solver that fails (FloatingPointError, ValueError, LinAlgError) is
skipped for the next; the least-residual weight is returned when its ``max |r_k|`` is *within*
the cap ``pole_tol / 10`` (``<=``). The weights are checked with scipy's Riccati solver.
"""

from __future__ import annotations

import numpy as np
import pytest
from _rescue_systems import lqr_system, pole_error

from gncrepro.lq.poles import rescue as rs


@pytest.fixture(scope="module")
def system():
    return lqr_system()


@pytest.mark.parametrize("error", [FloatingPointError, ValueError, np.linalg.LinAlgError])
def test_a_failing_gauss_newton_is_skipped_for_levenberg_marquardt(system, monkeypatch, error):
    A, B, Q0, tg = system

    def fails(*args, **kwargs):
        raise error("stand-in failure")

    monkeypatch.setattr(rs, "gauss_newton", fails)
    Q = rs._polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Q0 * 1.01, 1e-8)
    # the next solver (LM) converges from poles 3e-3 off: to the per-pole floor, far below
    # pole_tol = 1e-8 (scipy's poles of Q, independent of the iteration's own solver)
    assert Q is not None
    assert pole_error(A, B, Q, tg) <= 1e-9


def test_every_solver_gets_the_polish_stall_window(system, monkeypatch):
    A, B, Q0, tg = system
    seen = []

    def recording(real):
        def solver(prob, M, max_iter, *args, **kwargs):
            seen.append(kwargs.get("window"))
            return real(prob, M, max_iter, *args, **kwargs)

        return solver

    for name in ("gauss_newton", "levenberg_marquardt", "geodesic_levenberg_marquardt"):
        monkeypatch.setattr(rs, name, recording(getattr(rs, name)))
    # one iteration each: none converges, so all three run (docstring: each with POLISH_WINDOW)
    Q = rs._polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Q0 * 1.01, 10.0, max_iter=1)
    assert seen == [rs.POLISH_WINDOW] * 3
    assert Q is not None and pole_error(A, B, Q, tg) < 1e-2 * pole_error(A, B, Q0 * 1.01, tg)


def test_a_residual_equal_to_the_cap_is_within_it(system, monkeypatch):
    A, B, Q0, tg = system
    pole_tol = 1e-6
    cap = 0.1 * pole_tol  # the documented cap, computed as _polish computes it

    def at_the_cap(prob, M, max_iter, *args, **kwargs):
        return M, False, 1, cap  # not converged, max|r_k| exactly the cap

    for name in ("gauss_newton", "levenberg_marquardt", "geodesic_levenberg_marquardt"):
        monkeypatch.setattr(rs, name, at_the_cap)
    Q = rs._polish(A, B, np.eye(2), tg, np.zeros((4, 0)), Q0, pole_tol)
    # "within the cap" includes it: the start itself comes back (Q0 = L L^T to rounding)
    assert Q is not None
    np.testing.assert_allclose(Q, Q0, rtol=1e-12, atol=1e-12 * np.abs(Q0).max())
