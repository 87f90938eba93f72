"""Kill tests (docs/mutation.md) for the sweeps' weight argument (``_as_weights`` in
lq/riccati/sweep.py): complex weights are refused by name, also with a zero imaginary part
(the dtype is complex: ``numpy.iscomplexobj``), not silently cut to their real parts.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.riccati.sweep import kalman_sweep, lqr_sweep

A = np.array([[0.0, 1.0], [-2.0, -0.3]])
B = np.array([[0.0], [1.0]])
C = np.array([[1.0, 0.0]])


@pytest.mark.parametrize("weights", [[1.0 + 0.0j, 2.0], np.array([2.0 + 1.0j])])
def test_complex_weights_are_refused(weights):
    with pytest.raises(ValueError, match="^weights must be real, got a complex array$"):
        lqr_sweep(A, B, np.eye(2), weights)
    with pytest.raises(ValueError, match="^weights must be real, got a complex array$"):
        kalman_sweep(A, B, C, 1.0, weights)
