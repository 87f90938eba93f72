"""The documented margins of the step-wise moves (gncrepro.lq.poles.moves): a pair whose 2x2
return-difference condition fails by more than ``_RD_SKIP`` (1e-6 relative to
``max(1, |c0|, c1^2)``) is refused before the conic search, one that fails by less goes to
the search (which then finds no nonnegative weight either); an input weight ``G~`` above
``1e-14 max(1, |Lam|)`` moves the pair; the real move accepts a target within
``1e-12 max(1, |lam|)`` of ``-|lam|``, that bound included. Exact-integer requests: with
``Lam = [[1, 1], [0, 3]]`` (``a1 = -4``, ``a0 = 3``) and targets ``-0.5``, ``-6 (1 - d)``,
``n0sq = c0^2 - a0^2 = 9 (1 - d)^2 - 9 ~ -18 d`` and ``scale = c1^2 ~ 42.25``."""

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

L13 = np.array([[1.0, 1.0], [0.0, 3.0]])


@pytest.mark.parametrize(
    "d, skipped",
    [
        (1e-3, True),  # n0sq / scale ~ -4e-4, beyond the 1e-6 margin: refused before the search
        (1e-7, False),  # ~ -4e-8, within the margin: the search runs (and fails)
    ],
)
def test_pair_beyond_the_return_difference_margin_is_refused_before_the_search(d, skipped):
    mu = np.array([-0.5, -6.0 * (1 - d)], dtype=complex)
    n0sq, n1sq, scale = ps._spectral_condition(L13, mu)
    # the request's violation, from the integer polynomials (1e-6 relative: the rounding of
    # 9 (1 - d)^2 - 9, 1e-15 absolute, against |n0sq| >= 1.8e-6)
    expected = (9 * (1 - d) ** 2 - 9) / (6.5 - 6 * d) ** 2
    assert n0sq / scale == pytest.approx(expected, rel=1e-6, abs=0.0)
    Gt = np.array([[1.0, 0.2], [0.2, 0.7]])  # full rank: the conic search's branch
    with pytest.raises(ps.StepwiseFailure) as exc:
        ps.shift_pair(L13, Gt, mu, np.eye(2))
    assert ("return-difference condition" in str(exc.value)) is skipped
    assert ("finds no nonnegative weight" in str(exc.value)) is not skipped


def test_a_small_input_weight_above_the_negligible_level_moves_the_pair():
    # G~ = 1.2e-14 I: ||(G00, 2 G01, G11)|| = 1.7e-14 > 1e-14 max(1, |Lam|) = 1e-14: placed
    # (P~ ~ 1e14, so eig(Lam - G~ P~) to 1e-6 relative: P~'s rounding times G~)
    Lam = np.array([[-1.0, 1.0], [-1.0, -1.0]])
    mu = np.array([-3 + 1j, -3 - 1j])
    Gt = 1.2e-14 * np.eye(2)
    Pt, Qt = ps.shift_pair(Lam, Gt, mu, np.eye(2))
    ach = np.sort_complex(np.linalg.eigvals(Lam - Gt @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(mu), atol=1e-6 * 3.2)
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * abs(w).max()  # Q~ >= 0, clipped at rounding


def test_real_move_tolerance_is_inclusive():
    # lam = 0: the bound is -|lam| + 1e-12 max(1, |lam|) = 1e-12 exactly; a target there is
    # accepted (P~ = (lam - mu) / g, Q~ = max(mu^2 - lam^2, 0) / g), one above it refused
    Pt, Qt = ps.shift_real(0.0, 1e-12, 2.0)
    assert Pt[0, 0] == -0.5e-12 and Qt[0, 0] == 0.5e-24
    with pytest.raises(ps.StepwiseFailure):
        ps.shift_real(0.0, 1.0000001e-12, 2.0)


def test_spectral_condition_scale_of_a_lightly_damped_target_pair():
    # targets -0.1 +- 3j: Delta_cl = s^2 + 0.2 s + 9.01, so max(1, |c0|, c1^2) = |c0| = 9.01
    # (real target pairs always have c1^2 >= 4 |c0|); Lam = 0: a1 = a0 = 0,
    # n0sq = c0^2, n1sq = c1^2 - 2 c0 (1e-12: the rounding of 0.2^2 and 0.1^2 + 9)
    n0sq, n1sq, scale = ps._spectral_condition(np.zeros((2, 2)), np.array([-0.1 + 3j, -0.1 - 3j]))
    assert scale == pytest.approx(9.01, rel=1e-12)
    assert n0sq == pytest.approx(9.01**2, rel=1e-12)
    assert n1sq == pytest.approx(0.04 - 18.02, rel=1e-12)
