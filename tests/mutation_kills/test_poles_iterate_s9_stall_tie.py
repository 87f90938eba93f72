"""The stall test of ``_iterate`` (gncrepro.lq.poles.iterate): the loop "runs while it makes
progress (``||r||^2`` at least halves every window iterations)", so a residual that exactly
halves is progress, not a stall. A stand-in problem whose ``||r||^2`` is exactly ``2^-k`` after
``k`` steps (sums of squares of powers of two, exact in binary) runs to ``max_iter``; one
that falls by a little less than half is abandoned after the window.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.poles.iterate import _iterate


def _halving(k):
    """A residual with ``r @ r == 2.0**-k`` exactly: ``[2^-(k/2)]``, or two ``2^-((k+1)/2)``."""
    if k % 2 == 0:
        return np.array([2.0 ** -(k // 2)])
    return np.full(2, 2.0 ** -((k + 1) // 2))


class _StandIn:
    """``M`` counts the steps; the residual after ``k`` steps is ``residual(k)``; floor 0."""

    def __init__(self, residual):
        self.residual = residual

    def evaluate(self, M, jacobian=True):
        return self.residual(M), None, 0.0, {"L": None}

    def complete(self, state):
        return None, 0.0


def _step(prob, M, r, J, f, state):
    return M + 1, prob.residual(M + 1), state


def test_an_exact_halving_every_iteration_is_progress():
    prob = _StandIn(_halving)
    assert all(_halving(k) @ _halving(k) == 2.0**-k for k in range(8))  # exact in binary
    M, ok, its, res = _iterate(prob, 0, 6, None, _step, window=1)
    assert (M, ok, its) == (6, False, 6)  # ran to max_iter: never taken as stalled
    assert res == 2.0**-3  # max |r| after 6 steps: [2^-3]


def test_a_fall_by_less_than_half_is_a_stall():
    prob = _StandIn(lambda k: _halving(k) * (1 + 1e-9) ** k)  # ||r||^2 * (1 + 2e-9) per step
    M, ok, its, _ = _iterate(prob, 0, 6, None, _step, window=1)
    assert (M, ok, its) == (1, False, 1)  # abandoned at the first comparison
