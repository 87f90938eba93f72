"""``modal_responses`` computes in double precision also for extended-precision
(``numpy.longdouble``) damping ratios and output coefficients (mutation kills, review of
tests/equivalent_mutants.md).

A ``longdouble`` array holding float64 values is the same input as the float64 array; the
function converts ``zeta``, ``b``, ``c_q`` and ``c_qd`` to float64, so the result is the complex128
array of the float64 call, bit for bit (left unconverted, the arithmetic would run in extended
precision and return complex256). The values are checked against the modal closed form too.
"""

from __future__ import annotations

import numpy as np
import pytest

# the same two-mode model and its closed form as the float32 kills
from test_models_double_precision import ARGS, _closed_form

from gncrepro.models.response import modal_responses

LD = np.longdouble


@pytest.mark.skipif(np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64")
@pytest.mark.parametrize("name", ["omega_n", "zeta", "b", "c_q", "c_qd", "omega"])
def test_one_extended_precision_argument(name):
    a = dict(ARGS)
    a[name] = ARGS[name].astype(LD)
    got = modal_responses(**a)
    ref = modal_responses(**ARGS)
    assert got.dtype == np.complex128
    np.testing.assert_array_equal(got, ref)
    # the closed form summed in another order: rounding level of well-separated poles
    np.testing.assert_allclose(got[0], _closed_form(ARGS), rtol=1e-12)
