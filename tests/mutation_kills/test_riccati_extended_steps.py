"""Kill tests (docs/mutation.md) for the step control of the extended-precision refinement
(``extended_refine`` and ``polish`` in lq/riccati/extended.py), with the correction equation's
solver replaced by one that returns chosen corrections: a step is kept while its correction
is at most half the last one, the refinement stops after a correction at or below
``eps max|Pb|``, a failed or non-finite correction ends it with what it had, and the residual
is the exact rational one up to ``EXACT_MAX_N`` states, the longdouble one above.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from gncrepro.lq.lyapunov import SchurLyapunov
from gncrepro.lq.riccati import extended
from gncrepro.lq.riccati.exact import EXACT_MAX_N

EPS = float(np.finfo(float).eps)
# the double integrator, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]] (closed form)
A = np.array([[0.0, 1.0], [0.0, 0.0]])
B = np.array([[0.0], [1.0]])
Q = np.eye(2)
R = np.eye(1)
P = np.array([[math.sqrt(3.0), 1.0], [1.0, math.sqrt(3.0)]])
OFF = np.array([[0.0, 1.0], [1.0, 0.0]])  # a correction of the off-diagonal: max|P| unchanged


class _Solver:
    """A closed-loop Lyapunov solver whose ``solve`` returns the given corrections in turn
    (then fails), with the true closed loop's Schur form for the final bound."""

    def __init__(self, corrections):
        real = SchurLyapunov((A - B @ (B.T @ P)).T)
        self.T, self.Z = real.T, real.Z
        self._left = list(corrections)
        self.calls = 0

    def solve(self, C):
        self.calls += 1
        if not self._left:
            raise np.linalg.LinAlgError("no more corrections")
        return self._left.pop(0)


def _refine(monkeypatch, corrections):
    solver = _Solver(corrections)
    monkeypatch.setattr(extended, "SchurLyapunov", lambda M: solver)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = extended.extended_refine(A, B, B, Q, R, P.copy(), solver, np.ones((2, 2)))
    return out, solver


def test_a_correction_of_exactly_half_the_last_is_kept(monkeypatch):
    """``2^-30`` then ``2^-31`` (exactly half: not more than half): both kept, then the solver
    fails and the refinement stops with two steps; the correction reported is the last."""
    s = 2.0**-30
    (Pb, res, bound, steps, corr, drift), solver = _refine(monkeypatch, [s * OFF, 0.5 * s * OFF])
    assert steps == 2 and solver.calls == 3
    np.testing.assert_array_equal(Pb, P + s * OFF + 0.5 * s * OFF)
    # ||dP||_F / ||Pb||_F of the last step (rel 1e-15: two norms of a few entries)
    want = np.linalg.norm(0.5 * s * OFF) / np.linalg.norm(Pb)
    assert corr == pytest.approx(want, rel=1e-15)
    assert np.isfinite(bound) and bound > 0.0


def test_a_correction_of_three_quarters_of_the_last_is_not_kept(monkeypatch):
    """``2^-30`` then ``0.75 * 2^-30``: the second does not halve, so one step is kept and the
    solution is the first step's."""
    s = 2.0**-30
    (Pb, res, bound, steps, corr, drift), solver = _refine(monkeypatch, [s * OFF, 0.75 * s * OFF])
    assert steps == 1 and solver.calls == 2
    np.testing.assert_array_equal(Pb, P + s * OFF)


@pytest.mark.parametrize("ratio", [1.0, 2.0])
def test_a_correction_at_or_below_eps_max_p_ends_the_refinement(monkeypatch, ratio):
    """A first correction of ``eps max|Pb| / ratio`` (``max|Pb| = sqrt 3``, on the diagonal,
    which the off-diagonal correction leaves alone): the refinement stops after it, though
    a halving second correction is offered."""
    s = EPS * math.sqrt(3.0) / ratio
    (Pb, res, bound, steps, corr, drift), solver = _refine(monkeypatch, [s * OFF, 0.25 * s * OFF])
    assert steps == 1 and solver.calls == 1


def test_a_correction_above_eps_max_p_does_not_end_it(monkeypatch):
    """``2 eps max|Pb|`` (``max|Pb| = sqrt 3 > 1``, so above ``eps / max|Pb|`` too): the next,
    halving correction is taken."""
    s = 2.0 * EPS * math.sqrt(3.0)
    (Pb, res, bound, steps, corr, drift), solver = _refine(monkeypatch, [s * OFF, 0.25 * s * OFF])
    assert steps == 2


def test_a_failed_or_non_finite_first_correction_keeps_the_start(monkeypatch):
    """The solver fails at once, or returns NaN: no step, the start returned as it was, the
    correction NaN (none taken) and the drift 0."""
    for corrections in ([], [np.full((2, 2), np.nan)]):
        (Pb, res, bound, steps, corr, drift), _ = _refine(monkeypatch, corrections)
        assert steps == 0 and math.isnan(corr) and drift == 0.0
        np.testing.assert_array_equal(Pb, P)


def test_polish_reports_the_double_correction_when_it_takes_no_step(monkeypatch):
    """``polish`` adds its steps to the double refinement's and reports the double
    refinement's last correction (``0.125`` here) when it kept none."""
    solver = _Solver([])
    monkeypatch.setattr(extended, "SchurLyapunov", lambda M: solver)
    out = extended.polish(A, B, Q, P.copy(), solver, np.ones(2), (B, R), 3, 0.125)
    assert out[1] == 0.125 and out[2] == 3


def test_polish_balances_with_d_d_transposed(monkeypatch):
    """``d = (2, 1/2)``: ``polish``'s bound is ``extended_refine``'s with ``dd = d d^T`` (the
    caller's ``P = dd * Pb``), not another combination of ``d`` (the same call, the same bits)."""
    d = np.array([2.0, 0.5])
    want = extended.extended_refine(A, d[:, None] * B, B, Q, R, P.copy(), _Solver([]),
                                    np.outer(d, d))  # fmt: skip
    got = extended.polish(A, B, Q, P.copy(), _Solver([]), d, (B, R), 0, 0.0)
    assert got[3] == want[2]
    other = extended.extended_refine(A, d[:, None] * B, B, Q, R, P.copy(), _Solver([]),
                                     d[:, None] / d[None, :])  # fmt: skip
    assert other[2] != want[2]  # the premise: the balancing changes the bound


class _Chosen(Exception):
    pass


@pytest.mark.parametrize("n", [EXACT_MAX_N, EXACT_MAX_N + 1])
def test_the_residual_is_exact_up_to_exact_max_n_states(monkeypatch, n):
    """The evaluator built for ``n`` states: the rational ``ExactResidual`` up to
    ``EXACT_MAX_N``, the longdouble one above (the docstring's contract)."""

    def exact(*args):
        raise _Chosen("exact")

    def longdouble(*args):
        raise _Chosen("longdouble")

    monkeypatch.setattr(extended, "ExactResidual", exact)
    monkeypatch.setattr(extended, "_LongDouble", longdouble)
    eye = np.eye(n)
    with pytest.raises(_Chosen) as chosen:
        extended.extended_refine(-eye, eye[:, :1], eye[:, :1], eye, R, eye, None, np.ones((n, n)))
    assert str(chosen.value) == ("exact" if n <= EXACT_MAX_N else "longdouble")
