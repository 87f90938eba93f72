"""The return-difference margin of the pair move (gncrepro.lq.poles.moves.shift_pair) at its
bound: a request whose violation is exactly ``_RD_SKIP * scale`` (1e-6 relative) is not
refused before the conic search (the refusal needs ``min(n0sq, n1sq) < -1e-6 scale``,
strictly), one beyond it is.

Exact arithmetic: ``Lam = diag(a, 0)`` has ``det = 0`` exactly (numpy's LU gives a zero
pivot) and ``a1 = -a``; the targets ``0, 0`` have ``c1 = c0 = 0``, so ``n0sq = 0``,
``n1sq = -a^2`` and ``scale = max(1, 0, 0) = 1``; for ``a = 1e-3`` the double ``1e-3 * 1e-3``
is the double ``1e-6``: ``n1sq == -_RD_SKIP * scale`` bit for bit."""

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

G0 = np.array([[1.0, 0.2], [0.2, 0.7]])  # full rank: the conic search's branch
MU = np.array([0.0, 0.0], dtype=complex)


def test_the_margin_is_exact_for_this_request():
    n0sq, n1sq, scale = ps._spectral_condition(np.diag([1e-3, 0.0]), MU)
    assert (n0sq, scale) == (0.0, 1.0)
    assert n1sq == -ps._RD_SKIP * scale  # the bound itself, as the module docstring derives


@pytest.mark.parametrize(
    "a, skipped",
    [
        (1e-3, False),  # violation exactly 1e-6: the search runs (and finds no weight)
        (1.001e-3, True),  # 1.002e-6 > 1e-6: refused before the search, by the condition
    ],
)
def test_a_violation_at_the_margin_goes_to_the_search(a, skipped):
    # moving 1e-3 to 0 needs a target <= -1e-3 (a weight cannot slow a mode below its
    # mirror image): no Q~ >= 0 exists, so both end in a refusal, named by the stage
    with pytest.raises(ps.StepwiseFailure) as exc:
        ps.shift_pair(np.diag([a, 0.0]), G0, MU, np.eye(2))
    assert ("return-difference condition" in str(exc.value)) is skipped
    assert ("finds no nonnegative weight" in str(exc.value)) is not skipped
