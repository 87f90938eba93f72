"""Kill tests (docs/mutation.md) for how ``care`` decides whether ``P >= 0`` is required
(``_care`` in lq/riccati/solve.py): exactly when ``Q`` passes ``lqr``'s own definiteness test,
``min eig Q >= -1e-12 max(1, max|Q|)`` (the rounding tolerance of ``checked``).

Diagonal problems with one state weighted negatively, so the stabilising solution has a
negative eigenvalue (closed form: for ``a_i < 0``, ``b_i = 1``, ``r = 1``, each state's
equation ``p^2 - 2 a p - q = 0`` has the stabilising root ``p = a + sqrt(a^2 + q)``); at the
tolerance ``Q`` counts as ``>= 0`` and that ``P`` is refused (as ``lqr`` refuses it), just past
it ``Q`` is indefinite and ``care`` returns ``P`` (which ``lqr`` refuses to be given).
"""

import math

import numpy as np
import pytest

from gncrepro.lq.riccati.solve import RiccatiError, care, lqr

# (a, q): a unit-scale weight, and one whose max|Q| = 4 scales the tolerance to 4e-12
EDGE = {
    "unit": ((-1.0, -1.0), (-1e-12, 0.0)),
    "scaled": ((-1e-3, -1e6), (-4e-12, 4.0)),
}


def _problem(a, q):
    return np.diag(a), np.eye(2), np.diag(q), np.eye(2)


def _stabilising(a, q):
    # p = a + sqrt(a^2 + q), written without cancellation: q / (sqrt(a^2 + q) - a)
    return np.array([qi / (math.sqrt(ai * ai + qi) - ai) for ai, qi in zip(a, q, strict=True)])


@pytest.mark.parametrize("case", sorted(EDGE))
@pytest.mark.parametrize("extended", [True, False])
def test_q_at_the_tolerance_counts_as_semidefinite_and_p_must_be(case, extended):
    a, q = EDGE[case]
    p = _stabilising(a, q)
    assert p.min() < 0.0  # the solution the check refuses
    with pytest.raises(RiccatiError, match=r"solution is not positive semidefinite"):
        care(*_problem(a, q), extended=extended)
    with pytest.raises(RiccatiError, match=r"solution is not positive semidefinite"):
        lqr(*_problem(a, q))


@pytest.mark.parametrize("case", sorted(EDGE))
@pytest.mark.parametrize("extended", [True, False])
def test_q_just_past_the_tolerance_is_indefinite_and_p_is_returned(case, extended):
    a, q0 = EDGE[case]
    q = (q0[0] * 1.01, q0[1])  # 1 % past the tolerance
    P = care(*_problem(a, q), extended=extended)[0]
    p = _stabilising(a, q)
    # rtol 1e-9: the diagonal equation is well conditioned (closed loop -sqrt(a^2 + q)); the
    # atol covers the off-diagonal zeros at the rounding of the largest entry
    np.testing.assert_allclose(P, np.diag(p), rtol=1e-9, atol=1e-15 * np.abs(p).max())
    assert np.linalg.eigvalsh(P).min() < 0.0
    with pytest.raises(ValueError, match=r"^Q must be positive semidefinite"):
        lqr(*_problem(a, q))
