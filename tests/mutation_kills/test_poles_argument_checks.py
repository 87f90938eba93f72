"""The argument checks of lqr_pole_assignment (gncrepro.lq.poles.arguments), against their
documented contract: a bad argument is refused with a ``ValueError`` that names it (the message
starts with the argument's name, ``gncrepro.validation``) before any work; a 1-D ``B`` is one
input column; ``R`` must be positive definite (a singular one is refused); and the targets come
back in canonical order (reals, then the pairs as exact conjugates), an imaginary part within
``1e-10 max(1, max|p|)`` taken as zero and a pair mismatch beyond ``1e-8 max(1, max|p|)``
refused."""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.poles import lqr_pole_assignment
from gncrepro.lq.poles.arguments import _canonical_targets, _check_inputs

A2 = np.array([[0.0, 1.0], [-2.0, -0.3]])
B2 = np.array([[0.0], [1.0]])
P2 = [-1.0, -2.0]


@pytest.mark.parametrize(
    ("A", "B", "poles", "R", "message"),
    [
        (np.ones((2, 3)), B2, P2, None, r"^A must be square"),
        (A2, np.array([[0.0], [1j]]), P2, None, r"^B must be real"),
        (A2, np.ones((3, 1)), P2, None, r"^B must have 2 rows"),
        (A2, np.ones(3), P2, None, r"^B must have 2 rows"),  # 1-D: a column of 3 rows
        (A2, B2, P2, np.eye(2), r"^R must have shape \(1, 1\)"),
        (A2, np.eye(2), P2, np.array([[1.0, 0.5], [0.0, 1.0]]), r"^R must be symmetric"),
        (A2, B2, P2, np.array([[0.0]]), r"^R must be symmetric positive definite"),
        (A2, np.eye(2), P2, np.diag([1.0, 0.0]), r"^R must be symmetric positive definite"),
        (A2, B2, ["a", "b"], None, r"^poles must hold"),
        (A2, B2, [[1.0, 2.0], [3.0]], None, r"^poles must be numbers"),  # ragged
        (A2, B2, [-1.0, np.nan], None, r"^poles must be finite"),
        (A2, B2, [-1.0], None, r"^poles must have 2 entries"),
    ],
)
def test_bad_arguments_are_refused_by_name(A, B, poles, R, message):
    with pytest.raises(ValueError, match=message):
        lqr_pole_assignment(A, B, poles, R)


def test_one_dimensional_b_is_one_input_column():
    A, B, R, p, t = _check_inputs(A2, np.array([0.0, 1.0]), P2, None)
    assert B.shape == (2, 1) and np.array_equal(B, B2)
    assert np.array_equal(R, np.eye(1))  # the default R for one input
    np.testing.assert_array_equal(p, np.array(P2, dtype=complex))  # exact: a conversion
    np.testing.assert_array_equal(t, np.array(P2, dtype=complex))


@pytest.mark.parametrize(
    ("poles", "ok"),
    [
        # max|p| <= 1: the scale is 1, the pair tolerance 1e-8 (the mismatch here 1.5e-8)
        ([-0.5 + 0.5j, -0.5 - (0.5 + 1.5e-8) * 1j], False),
        ([-0.5 + 0.5j, -0.5 - (0.5 + 0.5e-8) * 1j], True),
        # max|p| = 10: the scale is 10 (a tolerance 1e-7); the imaginary-part threshold 1e-9
        ([-10.0 + 5e-10j, -1.0], True),
        ([-10.0 + 5e-9j, -1.0], False),  # neither real nor paired
    ],
)
def test_pair_and_real_tolerances_scale_with_the_largest_target(poles, ok):
    if ok:
        _, _, _, _, t = _check_inputs(A2, B2, poles, None)
        assert np.array_equal(t, np.conj(t[::-1])) or np.all(t.imag == 0)
    else:
        with pytest.raises(ValueError, match="^poles must be closed under complex conjugation"):
            _check_inputs(A2, B2, poles, None)


def test_canonical_targets_thresholds_are_inclusive():
    # an imaginary part of exactly 1e-10 (scale 1) is zero: a real target
    t = _canonical_targets(np.array([-0.5 + 1e-10j, -0.7]), 1.0)
    assert np.array_equal(t, np.array([-0.5, -0.7], dtype=complex))
    # a pair mismatch of exactly 1e-8 (2e-8 - 1e-8, exact in binary) is accepted; the upper
    # member is kept and its exact conjugate appended
    t = _canonical_targets(np.array([-0.5 + 1e-8j, -0.5 - 2e-8j]), 1.0)
    assert np.array_equal(t, np.array([-0.5 + 1e-8j, -0.5 - 1e-8j]))
