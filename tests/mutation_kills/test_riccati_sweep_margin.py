"""The rounding margin of the stacked path's stability check (:mod:`gncrepro.lq.riccati.sweep`)
is the one-problem path's: ``AXIS_TOL ||A - G P||_1`` (``solution_info``'s margin, the
``margin`` parameter documented by :func:`gncrepro.lq.riccati.axis.axis_mode_problem`), so it
grows with the closed loop's size.  Checked on a system whose closed loop has ``||A - G P||_1``
far from 1 (about 60), where the margin and its reciprocal differ by a factor of 3600.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.riccati import lqr, sweep
from gncrepro.lq.riccati.core import AXIS_TOL

A = np.array([[-10.0, 40.0, 0.0], [0.0, -20.0, 5.0], [3.0, 0.0, -30.0]])
B = np.array([[0.0], [1.0], [0.5]])
Q = np.eye(3)


def test_the_stacked_margin_is_axis_tol_times_the_closed_loops_norm(monkeypatch):
    margins = []
    real = sweep.failed_check

    def recording(name, info, P, residual_tol, margin, *args, **kw):
        margins.append(margin)
        return real(name, info, P, residual_tol, margin, *args, **kw)

    monkeypatch.setattr(sweep, "failed_check", recording)
    weights = [1.0, 2.0, 5.0]
    K, P, _ = sweep.lqr_sweep(A, B, Q, weights)
    assert len(margins) == 2  # the weights after the first, checked on the stacked path
    for margin, k in zip(margins, K[1:], strict=True):
        acl_norm = np.abs(A - B @ k).sum(axis=0).max()  # ||A - B K||_1 = ||A - G P||_1
        assert acl_norm > 30.0
        np.testing.assert_allclose(margin, AXIS_TOL * acl_norm, rtol=1e-12)
    # and the results are the loop's (the module's claim)
    for w, k in zip(weights, K, strict=True):
        assert k.tobytes() == lqr(A, B, Q, w * np.eye(1))[0].tobytes()
