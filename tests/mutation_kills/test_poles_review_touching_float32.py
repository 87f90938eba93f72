"""``touching_constraints`` measures ``c_inf`` against ``RD_TOL sum |p|^2`` in double precision
also for single-precision poles (mutation kills, review of tests/equivalent_mutants.md: the entry
argued that the poles enter only as ``|p|^2``, the same for a real or a complex array; true for
float64 and integers, but float32 poles not cast would have their squares summed in float32, 1e-8
relative off).

``c_inf`` is put 1e-10 relative inside and outside the documented threshold, computed from the
float64 values of the float32 poles: the direction ``B`` (``"w = inf"``) is required inside and
not outside.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.poles.feasibility import RD_TOL, ReturnDifference, touching_constraints


@pytest.mark.parametrize("seed", range(4))
def test_high_frequency_touch_threshold_of_float32_poles(seed):
    rng = np.random.default_rng(seed)
    A = np.diag(-rng.uniform(0.5, 3.0, 5))
    B = rng.standard_normal((5, 1))
    p32 = (-rng.uniform(0.5, 3.0, 5) + 1j * rng.uniform(0.0, 2.0, 5)).astype(np.complex64)
    threshold = RD_TOL * float(np.sum(np.abs(p32.astype(complex)) ** 2))  # > RD_TOL: sum > 1
    for scale, touches in ((1 - 1e-10, True), (1 + 1e-10, False)):
        rd = ReturnDifference(True, 2.0, np.inf, threshold * scale, 2.0)  # only c_inf can touch
        X, where = touching_constraints(A, B, rd, p32)
        assert (where == ["w = inf"]) is touches
        np.testing.assert_array_equal(X, B if touches else np.zeros((5, 0)))
    # real float32 poles too
    r32 = p32.real.copy()
    threshold = RD_TOL * float(np.sum(r32.astype(float) ** 2))
    for scale, touches in ((1 - 1e-10, True), (1 + 1e-10, False)):
        rd = ReturnDifference(True, 2.0, np.inf, threshold * scale, 2.0)
        assert (touching_constraints(A, B, rd, r32)[1] == ["w = inf"]) is touches
