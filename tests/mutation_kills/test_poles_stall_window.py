"""The stall window of the Newton iterations (gncrepro.lq.poles.iterate, .geodesic) and the
refinement's failure report (gncrepro.lq.poles.special.refined_or_first), against their
documented contracts.

``window``: a start is abandoned when ``||r||^2`` fell by less than a factor 2 over ``window``
iterations.  On an infeasible request (a pair nearer the imaginary axis than the open-loop one,
``sum Re t^2 < sum Re lambda^2``: no weight places it) the residual stalls near 0.1; its first
step more than halves ``||r||^2`` (max|r| 0.44 -> 0.16) and the second does not (0.16 -> 0.14),
so with ``window=1`` every solver stops after two iterations, where the default window (40)
lets them run on until no step lowers the residual (10 to 37 iterations here)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import VerificationError
from gncrepro.lq.poles.geodesic import geodesic_levenberg_marquardt
from gncrepro.lq.poles.iterate import gauss_newton, levenberg_marquardt
from gncrepro.lq.poles.newton import scaled_problem, unknowns_from
from gncrepro.lq.poles.special import refined_or_first

A2 = np.array([[0.0, 1.0], [-2.0, -0.3]])  # eigenvalues -0.15 +- 1.41j
B2 = np.array([[0.0], [1.0]])


@pytest.mark.parametrize(
    "solver", [gauss_newton, levenberg_marquardt, geodesic_levenberg_marquardt]
)
def test_window_of_one_abandons_a_stalled_start_after_two_iterations(solver):
    tg = np.array([-0.01 + 1.4j, -0.01 - 1.4j])
    prob, D, _ = scaled_problem(A2, B2, np.eye(1), tg)
    M0 = unknowns_from(prob, D, np.eye(2))
    M, ok, its, res = solver(prob, M0, 200, window=1)
    assert not ok and its == 2
    assert 0.1 < res < 0.2  # stalled, far from zero (the infeasible request's floor ~0.1)


def test_refinement_failure_keeps_the_first_weight_and_says_why():
    rng = np.random.default_rng(3)
    A, B = rng.normal(size=(3, 3)), rng.normal(size=(3, 2))
    C = rng.normal(size=(3, 3))
    Q0 = C @ C.T
    P0 = solve_continuous_are(A, B, Q0, np.eye(2))
    tg = np.linalg.eigvals(A - B @ B.T @ P0)
    tg = np.concatenate([tg[tg.imag == 0], tg[tg.imag > 0], np.conj(tg[tg.imag > 0])])

    def check(Q):  # the independent check failing on the refined weight
        raise VerificationError("no stabilizing solution")

    first = {"pole_errors": np.zeros(3)}
    Q, chk, refinement = refined_or_first(
        A, B, np.eye(2), tg, Q0, np.zeros((3, 0)), first, check, lambda c: True
    )
    assert Q is Q0 and chk is first
    assert refinement == {"steps": 0, "stopped": "refinement failed (no stabilizing solution)"}
