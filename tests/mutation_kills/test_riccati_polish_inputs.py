"""What :func:`gncrepro.lq.riccati.chain.verified_solve` hands to the extended refinement
(:func:`gncrepro.lq.riccati.extended.polish`) with ``extended=True``:

- the closed loop's Lyapunov solver that the double refinement formed (``extended_refine``'s
  documented ``lyap``: "the first step reuses it"), the same object, not ``None``;
- the double refinement's step count and last correction, which ``polish`` reports when the
  extended refinement keeps no step (its documented "the step count and last correction
  including the double refinement's ``steps`` and ``corr``").
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.riccati import chain, lqr
from gncrepro.lq.riccati import extended as xp

A = np.array([[0.0, 1.0], [-2.0, -0.3]])
B = np.array([[0.0], [1.0]])
Q = np.diag([1.0, 0.5])

pytestmark = pytest.mark.skipif(not xp.extended_available(), reason="no extended residual")


def _capture_refine(monkeypatch):
    got = []
    real = chain.refine

    def recording(*args, **kw):
        out = real(*args, **kw)
        got.append(out)
        return out

    monkeypatch.setattr(chain, "refine", recording)
    return got


def test_polish_gets_the_double_refinements_lyapunov_solver(monkeypatch):
    refined = _capture_refine(monkeypatch)
    seen = []
    real = xp.extended_refine

    def recording(Ab, Bb, Bsb, Qb, R, Pb, lyap, dd):
        seen.append(lyap)
        return real(Ab, Bb, Bsb, Qb, R, Pb, lyap, dd)

    monkeypatch.setattr(xp, "extended_refine", recording)
    lqr(A, B, Q, np.eye(1), extended=True)
    assert len(refined) == 1 and len(seen) == 1
    assert refined[0][-1] is not None and seen[0] is refined[0][-1]


def test_with_no_extended_step_kept_the_double_refinements_count_and_correction(monkeypatch):
    refined = _capture_refine(monkeypatch)
    monkeypatch.setattr(xp, "EXTENDED_STEPS", 0)  # no extended step is made, none kept
    _, _, info = lqr(A, B, Q, np.eye(1), extended=True)
    _, steps, *_, corr, _, _ = refined[0]
    assert info.newton_steps == steps == 2  # the double refinement's two kept steps
    assert isinstance(info.correction, float) and info.correction == corr
