"""Kill tests (docs/mutation.md) for the checks on the stacked path of lq/riccati/sweep.py
(``_stacked_solve``): a tolerance the first weight's solution meets and a later weight's does
not.  The sweep must raise what the loop of ``lqr`` raises at that weight (the module's
contract), so the stacked path must apply the same checks with the same tolerances, each in
its place.  The error bounds and residuals here are rounding-level numbers of this system
(measured: error bound 7.9e-15 at ``w = 1``, 1.2e-14 at ``w = 1e-4``; residual 1.2e-17 at
``w = 1``, 4.7e-17 at ``w = 1e-8``); the test asserts the premise with the loop itself.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from gncrepro.lq.riccati import RiccatiError, lqr
from gncrepro.lq.riccati.sweep import lqr_sweep

A = np.array([[0.0, 1.0], [-2.0, -0.3]])
B = np.array([[0.0], [1.0]])
Q = np.diag([1.0, 0.5])


@pytest.mark.parametrize(
    ("tols", "weights"),
    [({"error_tol": 1e-14}, [1.0, 1e-4]), ({"residual_tol": 2e-17}, [1.0, 1e-8])],
)
def test_a_later_weight_that_fails_a_check_is_refused_as_the_loop_refuses_it(tols, weights):
    lqr(A, B, Q, weights[0] * np.eye(1), **tols)  # the premise: the first weight passes
    with pytest.raises(RiccatiError) as loop:
        lqr(A, B, Q, weights[-1] * np.eye(1), **tols)  # and the last fails
    with pytest.raises(RiccatiError, match=f"^{re.escape(str(loop.value))}$"):
        lqr_sweep(A, B, Q, weights, **tols)
