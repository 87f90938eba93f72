"""The starts of newton_weight (gncrepro.lq.poles.newton): the ends of the range that decides the
``c_inf``-sized start, and the starts' shape when the weight is constrained (``Q X = 0``).

As in ``test_poles_newton_starts.py``: on ``A = [[0, w], [-w, 0]]``, ``b = (0, 1)`` (balanced,
``D = I``, ``||G|| = 1``) with targets of modulus at most 1, ``base = 1`` and
``c0 / base^2 = c_inf = sum Re t^2 + 2 w^2`` (the eigenvalues ``+-jw``).  The docstring's range
is closed, ``1e-5 <= c0 / base^2 <= 1e3``: at either end the ``c_inf``-sized start is not
made.  ``max_iter=0`` evaluates each start without a step, so every start is listed."""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.poles import PoleAssignmentNotFound
from gncrepro.lq.poles.newton import newton_weight
from gncrepro.lq.poles.problem import scaled_problem


def _ratio(A, B, tg):
    # c0 / base^2 as newton_weight forms it (its comment: c_inf / ||Bs||_F^2 over base^2)
    prob, _, _ = scaled_problem(A, B, np.eye(B.shape[1]), tg, None)
    base = float(prob.scale.max() / np.sqrt(max(np.linalg.norm(prob.G, 2), 1e-300)))
    c_inf = float(np.sum((prob.t**2).real) - np.sum((np.linalg.eigvals(prob.A) ** 2).real))
    return c_inf / max(float(np.sum(prob.B**2)), 1e-300) / base**2


def _tried(A, B, tg, **kw):
    with pytest.raises(PoleAssignmentNotFound) as e:
        newton_weight(A, B, np.eye(B.shape[1]), tg, max_iter=0, n_random=0, **kw)
    return e.value


def _rotation(w):
    return np.array([[0.0, w], [-w, 0.0]]), np.array([[0.0], [1.0]])


@pytest.mark.parametrize(
    ("w", "tg", "end"),
    [
        # 2 w^2 = 1e-5 to the last bit (checked through _ratio); Re t^2 = 0
        (np.sqrt(5e-6), np.array([-0.5 + 0.5j, -0.5 - 0.5j]), 1e-5),
        # w = 715/32 exact, w^2 exact; targets -1, -c with c^2 = 999 - 2 w^2: the sum is 1e3
        (22.34375, np.array([-1.0, -np.sqrt(999 - 2 * 22.34375**2)], dtype=complex), 1e3),
    ],
)
def test_no_c_inf_start_at_the_ends_of_the_closed_range(w, tg, end):
    A, B = _rotation(w)
    assert _ratio(A, B, tg) == end  # the input sits exactly on the end
    exc = _tried(A, B, tg)
    labels = [t["start"] for t in exc.tried]
    assert not any(lab.startswith("c_inf-sized") for lab in labels)  # closed range
    assert labels[0] == "1 x (scale^2/||G||) I (LM)"


def test_constrained_starts_annihilate_the_directions():
    # X = e1 (k = 1 < n = 2 unknown rows): each start is a (k, n) factor, Q = D^-1 N M^T M N^T
    # D^-1 ... the weight it hands on satisfies the documented Q X = 0 and Q >= 0
    A, B = _rotation(1e-3)  # c0 / base^2 = 2e-6: the c_inf-sized starts, then the fixed ones
    X = np.array([[1.0], [0.0]])
    tg = np.array([-0.5 + 0.5j, -0.5 - 0.5j])
    exc = _tried(A, B, tg, X=X)
    labels = [t["start"] for t in exc.tried]
    assert labels[0] == "c_inf-sized I (LM)"
    assert len(labels) == 2 * (3 + 4)  # every start evaluated
    Q = exc.best_Q
    assert Q is not None
    np.testing.assert_allclose(Q @ X, 0.0, atol=1e-14 * max(1.0, np.abs(Q).max()))  # Q X = 0
    assert np.linalg.eigvalsh(Q).min() >= -1e-14 * np.abs(Q).max()  # Q >= 0
