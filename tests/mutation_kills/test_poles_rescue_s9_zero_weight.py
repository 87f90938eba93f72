"""``needs_zero_weight`` (gncrepro.lq.poles.rescue): the LQR poles of ``Q = 0`` are the stable
eigenvalues of ``A`` and the unstable ones mirrored across the imaginary axis to ``-Re + j Im``
(gncrepro.lq.poles.special's docstring; Kwakernaak & Sivan 1972). The mirror keeps the
imaginary part: an eigenvalue ``3 - 1j`` goes to ``-3 - 1j``, not to ``-3 + 1j``. For a real
``A`` the eigenvalues come in conjugate pairs, so a complex ``A`` (eigenvalues with no
conjugate partner) is what shows which one is meant.
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.poles.rescue import needs_zero_weight

A = np.diag([-1.0 + 2.0j, 3.0 - 1.0j])  # one stable eigenvalue, one unstable
NONE = np.zeros((2, 0))


@pytest.mark.parametrize(
    ("targets", "expected"),
    [
        ([-1.0 + 2.0j, -3.0 - 1.0j], True),  # the stable one kept, the unstable one mirrored
        ([-1.0 - 2.0j, -3.0 + 1.0j], False),  # the conjugates: not the poles of Q = 0
    ],
)
def test_the_mirror_of_an_unstable_eigenvalue_keeps_its_imaginary_part(targets, expected):
    assert needs_zero_weight(A, np.array(targets), NONE, 1e-10) is expected


def test_a_real_system_with_a_complex_unstable_pair():
    # eigenvalues 1 +- 2j (A = [[1, 2], [-2, 1]]): Q = 0 mirrors them to -1 +- 2j
    Ar = np.array([[1.0, 2.0], [-2.0, 1.0]])
    assert needs_zero_weight(Ar, np.array([-1.0 + 2.0j, -1.0 - 2.0j]), NONE, 1e-10) is True
    assert needs_zero_weight(Ar, np.array([-1.5 + 2.0j, -1.5 - 2.0j]), NONE, 1e-10) is False
