"""Kill tests (docs/mutation.md) for the double-precision refinement's step acceptance
(``refine`` in lq/riccati/core.py), with the correction equation's solver replaced by one that
returns chosen corrections: a step that multiplies the normalised residual by more than 10 is
not kept, one that multiplies it by less is, and a failed solve ends the refinement with what
it had.  The residual is linear in a small perturbation of the solution (``Res(P* + X) =
Omega(X) - X G X``), so ``P1 = P* + alpha E`` has ``alpha`` times the residual of ``P* + E``
up to ``alpha |E|`` relative (``|E| = 1e-7`` here).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gncrepro.lq.riccati import core

# the double integrator, Q = I, R = 1: P* = [[sqrt 3, 1], [1, sqrt 3]] (closed form)
A = np.array([[0.0, 1.0], [0.0, 0.0]])
B = np.array([[0.0], [1.0]])
Q = np.eye(2)
P_STAR = np.array([[math.sqrt(3.0), 1.0], [1.0, math.sqrt(3.0)]])
E = 1e-7 * np.array([[1.0, -0.5], [-0.5, 2.0]])


class _Solver:
    def __init__(self, corrections):
        self._left = list(corrections)

    def solve(self, C):
        if not self._left:
            raise np.linalg.LinAlgError("no more corrections")
        return self._left.pop(0)


def _refine(monkeypatch, corrections, max_steps=1):
    solver = _Solver(corrections)
    monkeypatch.setattr(core, "SchurLyapunov", lambda M: solver)
    return core.refine(A, B, Q, P_STAR + E, max_steps)


@pytest.mark.parametrize(("alpha", "kept"), [(10.5, 0), (9.5, 1)])
def test_a_step_is_kept_unless_it_multiplies_the_residual_by_more_than_ten(monkeypatch, alpha,
                                                                          kept):  # fmt: skip
    """``alpha = 10.5``: the residual grows 10.5 times (1e-6 relative off), not kept, the
    start returned; ``9.5``: kept."""
    P0 = P_STAR + E
    r0 = core.residual_matrix(A, B, Q, P0)[1]
    r1 = core.residual_matrix(A, B, Q, P_STAR + alpha * E)[1]
    assert r1 / r0 == pytest.approx(alpha, rel=1e-5)  # the premise (linear regime)
    P, steps, r_start, r, r_p, corr = _refine(monkeypatch, [(alpha - 1.0) * E])
    assert steps == kept and r_start == r0
    if kept:
        np.testing.assert_array_equal(P, P0 + (alpha - 1.0) * E)
        assert r == r1
    else:
        np.testing.assert_array_equal(P, P0)
        assert r == r0 and math.isnan(corr)


def test_a_failed_solve_ends_the_refinement_with_what_it_had(monkeypatch):
    """One good step (back to ``P*``), then the solver fails: one step kept, ``P*`` returned
    (its residual at rounding level), the correction that step's."""
    P, steps, r0, r, r_p, corr = _refine(monkeypatch, [-E], max_steps=3)
    assert steps == 1
    np.testing.assert_allclose(P, P_STAR, rtol=0, atol=1e-15)  # P* + E - E: rounding of E
    assert r < 1e-3 * r0
    assert corr == pytest.approx(np.linalg.norm(E) / np.linalg.norm(P), rel=1e-12)
