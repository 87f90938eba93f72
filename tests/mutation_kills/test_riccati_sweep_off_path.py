"""Weights that leave the stacked path of :func:`gncrepro.lq.riccati.lqr_sweep` are solved by
the reference :func:`gncrepro.lq.riccati.lqr` (the module's documented contract: "A weight
whose solve leaves the common path anywhere ... is solved again by the reference itself"), and
those that stay on it are not: checked by counting the reference's calls and by comparing the
results bit for bit with the loop ``[lqr(A, B, Q, w I) for w in weights]``.

- A refused weight stays refused after the refinement steps (an ``ok`` flag cleared before the
  steps is never set again), also for a stable ``A`` where the stack's placeholder problem
  (``B`` zeroed) has a finite solution;
- a failed initial Schur solve, a failed Schur form of the closed loop and a failed stacked
  eigenvalue computation send the weights concerned to the reference.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.riccati import lqr, sweep
from gncrepro.lq.riccati.core import InitialSolveFailed

# a stable 3-state system (eigenvalues -1, -2, -3 plus coupling), one input
A = np.array([[-1.0, 0.5, 0.0], [0.0, -2.0, 0.3], [0.2, 0.0, -3.0]])
B = np.array([[0.0], [1.0], [0.5]])
Q = np.diag([1.0, 0.5, 0.2])


def _counting(monkeypatch):
    calls = []

    def wrapped(*args, **kw):
        calls.append(float(args[3][0, 0]))
        return lqr(*args, **kw)

    monkeypatch.setattr(sweep, "lqr", wrapped)
    return calls


def _spoil_first_correction(monkeypatch, spoil):
    """Make ``spoil(dP)`` change (in place, on a copy) the first stacked Newton correction
    ``sweep._lyapunov_solve`` returns; the list of its calls (one entry each) is returned."""
    real = sweep._lyapunov_solve
    seen = []

    def spoiled(T, Z, C, ok):
        dP = real(T, Z, C, ok)
        seen.append(1)
        if len(seen) == 1:
            dP = dP.copy()
            spoil(dP)
        return dP

    monkeypatch.setattr(sweep, "_lyapunov_solve", spoiled)
    return seen


def _fail_on_call(monkeypatch, name, k, exc):
    """Replace ``sweep.<name>`` by the real function that raises ``exc`` on its ``k``-th call
    (the injected failure)."""
    real = getattr(sweep, name)
    seen = []

    def failing(*args, **kw):
        seen.append(1)
        if len(seen) == k:
            raise exc
        return real(*args, **kw)

    monkeypatch.setattr(sweep, name, failing)


def _assert_loop(got, weights):
    """The loop's results, bit for bit (the module's claim)."""
    ref = [lqr(A, B, Q, w * np.eye(1)) for w in weights]
    K, P, infos = got
    assert K.tobytes() == np.stack([r[0] for r in ref]).tobytes()
    assert P.tobytes() == np.stack([r[1] for r in ref]).tobytes()
    assert [i.as_dict() for i in infos] == [r[2].as_dict() for r in ref]


@pytest.mark.parametrize("bad", [-1.0, 0.0])
def test_a_refused_weight_of_a_stable_system_raises_the_references_error(monkeypatch, bad):
    """``R = w <= 0`` is refused by ``lqr`` ("R must be positive definite"); the sweep raises
    that error, although the stack's placeholder for it (``B`` zeroed: the Lyapunov solution of
    the stable ``A``) is finite and would pass every check."""
    calls = _counting(monkeypatch)
    with pytest.raises(ValueError, match=r"^R must be positive definite"):
        sweep.lqr_sweep(A, B, Q, [1.0, 2.0, bad, 3.0])
    assert calls == [1.0, bad]  # the first weight, then the refused one (2.0 stayed stacked)


def test_a_failed_initial_schur_solve_goes_to_the_reference(monkeypatch):
    """The stacked initial solve of the second weight fails (injected): that weight is solved by
    ``lqr`` (its results are the loop's), the others stay on the stacked path."""
    _fail_on_call(monkeypatch, "stable_subspace_solution", 2, InitialSolveFailed("injected"))
    weights = [1.0, 2.0, 3.0, 4.0]
    calls = _counting(monkeypatch)
    got = sweep.lqr_sweep(A, B, Q, weights)
    assert calls == [1.0, 3.0]
    _assert_loop(got, weights)


def test_a_failed_closed_loop_schur_form_goes_to_the_reference(monkeypatch):
    """The stacked Schur form of the second weight's closed loop fails (injected): that weight
    is solved by ``lqr``, the others stay on the stacked path."""
    _fail_on_call(monkeypatch, "real_schur", 2, np.linalg.LinAlgError("injected"))
    weights = [1.0, 2.0, 3.0, 4.0]
    calls = _counting(monkeypatch)
    got = sweep.lqr_sweep(A, B, Q, weights)
    assert calls == [1.0, 3.0]
    _assert_loop(got, weights)


def test_a_failed_stacked_eigenvalue_computation_sends_every_weight_to_the_reference(
    monkeypatch,
):
    """``numpy.linalg.eigvals`` of the stack of closed loops fails (injected, on stacks only):
    every weight is then solved by ``lqr``, with the loop's results."""
    real = np.linalg.eigvals

    def failing(M):
        if np.ndim(M) == 3:
            raise np.linalg.LinAlgError("injected")
        return real(M)

    monkeypatch.setattr(np.linalg, "eigvals", failing)
    weights = [1.0, 2.0, 3.0]
    calls = _counting(monkeypatch)
    got = sweep.lqr_sweep(A, B, Q, weights)
    assert calls == weights
    _assert_loop(got, weights)


def test_with_no_state_weight_a_failed_initial_solve_still_goes_to_the_reference(monkeypatch):
    """``Q = 0`` and a stable ``A``: ``P = 0`` is the exact solution, which the refinement steps
    reach from any start that gives a zero residual, so only the path's bookkeeping (not a later
    check) can send the weight whose initial solve failed (injected) to the reference, as the
    contract requires; the results are the loop's (``lqr`` gives ``P = 0``, ``K = 0``)."""
    _fail_on_call(monkeypatch, "stable_subspace_solution", 1, InitialSolveFailed("injected"))
    Q0 = np.zeros((3, 3))
    weights = [1.0, 2.0, 3.0]
    calls = _counting(monkeypatch)
    K, P, infos = sweep.lqr_sweep(A, B, Q0, weights)
    assert calls == [1.0, 2.0]  # the first weight, then the one whose initial solve failed
    np.testing.assert_array_equal(P, 0.0)  # the exact solution of A^T P + P A = 0, A stable
    np.testing.assert_array_equal(K, 0.0)
    assert [i.method for i in infos] == ["schur"] * 3


def test_a_refinement_step_not_kept_goes_to_the_reference(monkeypatch):
    """The first stacked Newton correction of the second weight is spoiled (injected: ``1e-12``
    added to each entry, which raises its residual to about ``2e-12``, far above ten times the
    initial one, yet within ``residual_tol``): the step is not kept, so that weight is solved by
    ``lqr`` (its results are the loop's), although the spoiled solution would pass the later
    checks; the others stay stacked."""

    def spoil(dP):
        dP[1] += 1e-12

    seen = _spoil_first_correction(monkeypatch, spoil)
    weights = [1.0, 2.0, 3.0, 4.0]
    calls = _counting(monkeypatch)
    got = sweep.lqr_sweep(A, B, Q, weights)
    assert len(seen) == 2  # the two Newton steps of the stacked path
    assert calls == [1.0, 3.0]
    _assert_loop(got, weights)


def test_a_non_finite_correction_sends_only_its_weight_to_the_reference(monkeypatch):
    """The first stacked Newton correction of the second weight is made NaN (injected): that
    weight alone leaves the path (it is solved by ``lqr``), the others stay stacked."""

    def spoil(dP):
        dP[1, 0, 0] = np.nan

    _spoil_first_correction(monkeypatch, spoil)
    weights = [1.0, 2.0, 3.0, 4.0]
    calls = _counting(monkeypatch)
    got = sweep.lqr_sweep(A, B, Q, weights)
    assert calls == [1.0, 3.0]
    _assert_loop(got, weights)


@pytest.mark.parametrize(("factor", "kept"), [(10.0, True), (10.5, False)])
def test_a_step_is_kept_unless_it_worsens_the_residual_more_than_tenfold(monkeypatch, factor, kept):
    """``core.refine``'s documented rule, on the stack: a step is kept only if it does not make
    the normalised residual worse by more than 10x.  The second weight's residual after the first
    step is set (injected) to ``factor`` times the initial one: at exactly 10x the step is kept
    (the weight stays stacked), at 10.5x it is not (the weight is solved by ``lqr``)."""
    real = sweep._residual
    seen, r0 = [], {}

    def scaled(*args):
        res, r, r_p = real(*args)
        seen.append(1)
        if len(seen) == 1:  # the initial solutions' residuals
            r0["r"] = r.copy()
        elif len(seen) == 2:  # after the first step
            r = r.copy()
            r[1] = factor * max(r0["r"][1], np.finfo(float).eps)
        return res, r, r_p

    monkeypatch.setattr(sweep, "_residual", scaled)
    weights = [1.0, 2.0, 3.0, 4.0]
    calls = _counting(monkeypatch)
    sweep.lqr_sweep(A, B, Q, weights)
    assert calls == ([1.0] if kept else [1.0, 3.0])
