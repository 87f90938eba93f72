"""rescued_weight and needs_zero_weight (gncrepro.lq.poles.rescue) against their documented
contracts.

- ``rescued_weight`` keeps the touching directions ``X`` (``Q X = 0``) in the polish of the
  Newton plan's weight, whether that Newton run converged (its weight) or not (its
  least-residual weight); ``tried`` starts with ``tried_before`` and collects every attempt,
  also those of a failed Newton run from the placement start.  Here ``newton_weight`` is
  replaced by a stand-in that returns (or raises with) a given weight, so the polish, which is
  the real one, is what is checked: each weight independently on scipy's CARE poles.
- ``needs_zero_weight``: ``|t - mirrored eigenvalue| / max(1, |t|) <= pole_tol`` (closed)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal  # noqa: F401 (the placement rescue imports it lazily)
from _rescue_systems import pole_error, touching_system

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles import rescue as rs
from gncrepro.lq.poles.newton import NewtonResult


@pytest.fixture(scope="module")
def touching():
    # a weight with Q0 X = 0 and its LQR poles; Q1 off them by ~1e-3, still with Q1 X = 0
    rng = np.random.default_rng(4)
    A, B, Q0, X, tg = touching_system(rng)
    E = rng.normal(size=(4, 3))
    E -= X @ np.linalg.lstsq(X, E, rcond=None)[0]
    Q1 = Q0 + 1e-3 * E @ E.T
    return A, B, X, tg, Q1


def _accept(A, B, X, tg):
    # the caller's independent check: poles to 1e-8 and the touching directions annihilated
    def accept(Q):
        scale = max(1.0, np.abs(Q).max())
        return pole_error(A, B, Q, tg) <= 1e-8 and np.abs(Q @ X).max() <= 1e-10 * scale

    return accept


@pytest.mark.parametrize("converged", [True, False])
def test_newton_plan_polish_keeps_the_touching_directions(touching, monkeypatch, converged):
    A, B, X, tg, Q1 = touching
    assert pole_error(A, B, Q1, tg) > 1e-5  # the stand-in's weight misses: it needs the polish

    def stand_in(*args, **kw):
        if converged:
            return NewtonResult(Q1, 1, [{"start": "stand-in", "iterations": 1}])
        exc = PoleAssignmentNotFound("stand-in", [{"start": "stand-in", "iterations": 1}])
        exc.best_Q = Q1
        raise exc

    monkeypatch.setattr(rs, "newton_weight", stand_in)
    Q, label, tried = rs.rescued_weight(
        A, B, np.eye(2), tg, X, None, _accept(A, B, X, tg), pole_tol=1e-8
    )
    assert label == "newton"
    assert pole_error(A, B, Q, tg) <= 1e-8
    assert np.abs(Q @ X).max() <= 1e-10 * np.abs(Q).max()  # Q X = 0 kept by the polish
    assert tried[-1] == {"start": "newton", "converged": True}


def test_failed_placement_newton_run_is_added_to_tried(touching, monkeypatch):
    A, B, _, tg, _ = touching
    before = [{"start": "caller", "iterations": 3, "residual": 1.0}]
    mine = [{"start": "placement stand-in", "iterations": 2, "residual": 0.5}]

    def stand_in(*args, **kw):
        exc = PoleAssignmentNotFound("stand-in", list(mine))
        exc.best_Q = None
        raise exc

    monkeypatch.setattr(rs, "newton_weight", stand_in)
    none = np.zeros((4, 0))
    with pytest.raises(PoleAssignmentNotFound) as e:
        # no first weight, no directions: only the placement start is left to try
        rs.rescued_weight(A, B, np.eye(2), tg, none, None, lambda Q: False, pole_tol=1e-8,
                          tried_before=before)  # fmt: skip
    label = "newton from the placement gain"
    assert e.value.tried == before + mine + [{"start": label, "converged": False}]
    assert "2 Newton starts (least max|r| 5.00e-01)" in str(e.value)


def test_zero_weight_at_exactly_the_pole_tolerance():
    # eigenvalues 1, -2 mirror to -1, -2; the target -2.5 is 0.5 / 2.5 away: with pole_tol
    # equal to that very quotient the closed bound holds; just below it does not
    A = np.diag([1.0, -2.0])
    tg = np.array([-1.0, -2.5], dtype=complex)
    tol = 0.5 / 2.5
    none = np.zeros((2, 0))
    assert rs.needs_zero_weight(A, tg, none, tol)
    assert not rs.needs_zero_weight(A, tg, none, np.nextafter(tol, 0.0))
