"""Kill tests (docs/mutation.md) for the method chain's verdicts (``verified_solve`` in
lq/riccati/chain.py): which methods are tried, in which order, with or without slycot, and what
the refusal says when every method's solution fails a check, when one method alone fails, and
when some methods could not solve at all.

The problem that every method solves and every solution fails: ``A = -I``, ``B = I``, ``R = I``,
``Q = diag(-1e-12, 0)``.  ``Q``'s negative eigenvalue is exactly at the rounding tolerance of
the definiteness test (``-1e-12 max(1, max|Q|)``), so ``Q`` counts as ``>= 0`` and ``P >= 0``
is required; the stabilising solution is ``P = diag(p, 0)`` with ``p^2 + 2 p + 1e-12 = 0``,
``p = -1e-12 / (1 + sqrt(1 - 1e-12)) = -5.0e-13`` (closed form), which fails that check on every
method.
"""

import math

import numpy as np
import pytest

from gncrepro.lq.riccati import chain
from gncrepro.lq.riccati.core import InitialSolveFailed
from gncrepro.lq.riccati.solve import RiccatiError, care, lqr

A_NEG = -np.eye(2)
B_EYE = np.eye(2)
Q_EDGE = np.diag([-1e-12, 0.0])
P11 = -1e-12 / (1.0 + math.sqrt(1.0 - 1e-12))  # closed form of the stabilising root
ALL = ("schur", "scipy", "slycot", "sb02od", "pencil")

# an undamped oscillator the weight does not see: no stabilising solution; the Schur path and
# SLICOT cannot separate the subspace, scipy's solvers return a solution on the axis
A_OSC = np.array([[0.0, 1.0], [-1.0, 0.0]])
B_OSC = np.array([[0.0], [1.0]])
TAIL = (
    "; check that the system is stabilizable and that the weighted output detects every "
    "marginally stable mode"
)


def _psd_check(name):
    return f"{name}: solution is not positive semidefinite (min eig {P11:.3e})"


def _every_method(name, methods):
    c = _psd_check(name)
    listed = "; ".join(f"{m}: {c}" for m in methods)
    return f"{c} (every method's solution failed a check: {listed})"


@pytest.mark.parametrize("name", ["lqr", "kalman", " a: b"])
def test_every_method_tried_in_order_and_the_refusal_lists_each(name):
    """The default chain tries the five methods in their documented order (slycot installed);
    each solution fails the same check, so the refusal repeats that check and lists every
    method's verdict, exactly.  The name is repeated verbatim, whatever it holds (a leading
    space, a ``": "``: the parsing of the verdicts must not depend on it)."""
    with pytest.raises(RiccatiError) as exc:
        care(A_NEG, B_EYE, Q_EDGE, np.eye(2), name=name)
    assert str(exc.value) == _every_method(name, ALL)


@pytest.mark.parametrize("method", ALL[1:])
def test_one_method_alone_raises_its_check_verbatim(method):
    """A method other than ``"schur"`` (the chain) asked for is the only one tried; its failed
    check is the refusal, with nothing added."""
    with pytest.raises(RiccatiError) as exc:
        care(A_NEG, B_EYE, Q_EDGE, np.eye(2), method=method)
    assert str(exc.value) == _psd_check("lqr")


def test_without_slycot_the_chain_skips_its_two_methods(monkeypatch):
    """Where slycot cannot be imported the default chain is schur, scipy, pencil."""
    monkeypatch.setattr(chain, "slycot_available", lambda: False)
    with pytest.raises(RiccatiError) as exc:
        care(A_NEG, B_EYE, Q_EDGE, np.eye(2))
    assert str(exc.value) == _every_method("lqr", ("schur", "scipy", "pencil"))


@pytest.mark.parametrize("method", ["slycot", "sb02od"])
def test_a_slycot_method_asked_for_is_tried_whatever_the_availability_test_says(
    monkeypatch, method
):
    """Only the default chain consults ``slycot_available``: a method asked for by name is run
    (and here, slycot being installed, it solves and its check fails)."""
    monkeypatch.setattr(chain, "slycot_available", lambda: False)
    with pytest.raises(RiccatiError) as exc:
        care(A_NEG, B_EYE, Q_EDGE, np.eye(2), method=method)
    assert str(exc.value) == _psd_check("lqr")


def test_solve_failures_and_failed_checks_together_are_listed_in_order():
    """No stabilising solution: methods that could not solve and methods whose solution failed
    a check; the refusal says no verified solution, lists each method's verdict in the chain's
    order and ends with the advice."""
    with pytest.raises(RiccatiError) as exc:
        lqr(A_OSC, B_OSC, np.zeros((2, 2)), 1.0)
    msg = str(exc.value)
    assert msg.startswith("lqr: no verified Riccati solution (schur: ")
    assert msg.endswith(")" + TAIL)
    body = msg[len("lqr: no verified Riccati solution (") : -len(")" + TAIL)]
    at = [body.index(f"{m}: ") for m in ALL]
    assert at == sorted(at)  # each listed, in order
    stab = "lqr: the solution is not stabilizing"
    assert body[at[1] :].startswith("scipy: " + stab)
    assert body[at[4] :].startswith("pencil: " + stab)


def test_one_failed_check_among_solve_failures_is_not_reported_as_the_only_verdict(monkeypatch):
    """Two methods, one could not solve, one solution failed a check: still "no verified
    Riccati solution" with both verdicts (a lone check is repeated verbatim only when it is the
    only verdict)."""
    monkeypatch.setattr(chain, "DEFAULT_CHAIN", ("schur", "scipy"))
    with pytest.raises(RiccatiError) as exc:
        lqr(A_OSC, B_OSC, np.zeros((2, 2)), 1.0)
    msg = str(exc.value)
    assert msg.startswith("lqr: no verified Riccati solution (schur: the Hamiltonian has ")
    assert "; scipy: lqr: the solution is not stabilizing" in msg
    assert msg.endswith(TAIL)


def _failing(msg):
    def f(*args):
        raise InitialSolveFailed(msg)

    return f


def test_after_a_failed_and_a_non_finite_initial_solve_the_next_method_is_tried(monkeypatch):
    """The double integrator (``Q = I``, ``R = 1``: ``P = [[sqrt 3, 1], [1, sqrt 3]]``, closed
    form) with the Schur path failing and scipy's returning NaN: the chain goes on to SLICOT's
    ``sb02md``, whose refined solution is the closed form (``rtol = 1e-12``: a backward-stable
    solve of a well-conditioned 2-state equation, refined)."""
    monkeypatch.setattr(chain, "initial_schur", _failing("injected"))
    monkeypatch.setattr(chain, "initial_scipy", lambda *a: np.full((2, 2), np.nan))
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    K, P, info = lqr(A, B, np.eye(2), 1.0)
    s3 = math.sqrt(3.0)
    np.testing.assert_allclose(P, [[s3, 1.0], [1.0, s3]], rtol=1e-12)
    assert info.method == "slycot"


def test_every_initial_solve_failing_lists_each_reason(monkeypatch):
    """Each method's reason, in order: an exception's text, or "the initial solution is not
    finite"."""
    monkeypatch.setattr(chain, "initial_schur", _failing("injected schur"))
    monkeypatch.setattr(chain, "initial_scipy", lambda *a: np.full((2, 2), np.inf))
    monkeypatch.setattr(chain, "initial_slycot", _failing("injected slycot"))
    monkeypatch.setattr(chain, "initial_sb02od", lambda *a: np.full((2, 2), np.nan))
    monkeypatch.setattr(chain, "initial_pencil", _failing("injected pencil"))
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(RiccatiError) as exc:
        lqr(A, B, np.eye(2), 1.0)
    nf = "the initial solution is not finite"
    assert str(exc.value) == (
        f"lqr: no verified Riccati solution (schur: injected schur; scipy: {nf}; "
        f"slycot: injected slycot; sb02od: {nf}; pencil: injected pencil)" + TAIL
    )
