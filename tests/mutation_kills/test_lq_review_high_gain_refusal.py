"""``high_gain_asymptote`` refuses a model without relative degree one (``Cz Bu = 0`` or
``Cy Bw = 0``) by that name, before it evaluates anything on the grid (mutation kill, review
of tests/equivalent_mutants.md).

The refusal is a property of the model alone. Here the grid holds the natural frequency of an
undamped mode, where the plant's responses do not exist (``j w I - A`` is singular, and
``plant_responses`` raises numpy's ``LinAlgError``): the documented ``ValueError`` naming
Eq. 29 must come first, for either product zero.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.lqg_asymptotes import high_gain_asymptote
from gncrepro.lq.lqg_responses import plant_responses
from gncrepro.models.modal import modal_model

CASES = {
    # displacement performance output: Cz Bu = 0; rate sensor: Cy Bw = 1.5
    "czbu": dict(c_zq=[1.0], c_yqd=[0.5]),
    # rate performance output: Cz Bu = 1.5; displacement sensor: Cy Bw = 0
    "cybw": dict(c_zqd=[0.5], c_yq=[1.0]),
}


@pytest.mark.parametrize("case", list(CASES))
def test_refusal_comes_before_the_grid(case):
    m = modal_model([2.0], [0.0], [3.0], **CASES[case])
    czbu, cybw = (m.Cz @ m.Bu)[0, 0], (m.Cy @ m.Bw)[0, 0]
    assert (czbu == 0) != (cybw == 0)  # exactly one of the two is zero
    w = np.array([1.0, 2.0, 3.0])  # 2.0 is the undamped mode's frequency
    with pytest.raises(np.linalg.LinAlgError):  # the premise: no responses at w = 2
        plant_responses(m, w)
    with pytest.raises(ValueError, match=r"Eq\. 29 needs Cz Bu != 0 and Cy Bw != 0"):
        high_gain_asymptote(m, 1e-6, 1e-6, w)
