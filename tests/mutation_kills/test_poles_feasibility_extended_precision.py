"""The feasibility certificates (gncrepro.lq.poles.feasibility) take any real array_like,
extended precision included (numpy's linalg refuses long double, so the inputs are read as
float64): the PBH test and the touching directions of a long-double system are those of its
float64 copy (the same values: every entry below is exact in both precisions)."""

import numpy as np

from gncrepro.lq.poles.feasibility import (
    return_difference_check,
    touching_constraints,
    uncontrollable_eigenvalues,
)

# eigenvalues 1 and 2, one input; its mirror image -1, -2 touches at w = 0 and w = inf
A = np.array([[0.0, 1.0], [-2.0, 3.0]])
B = np.array([[0.0], [1.0]])
# diag(1, 2) with B = e1: the eigenvalue 2 is uncontrollable
A2, B2 = np.diag([1.0, 2.0]), np.array([[1.0], [0.0]])


def test_pbh_test_of_long_double_inputs_is_that_of_float64():
    ld = np.longdouble
    ref = uncontrollable_eigenvalues(A2, B2)
    assert ref.tolist() == [2.0]
    assert uncontrollable_eigenvalues(A2.astype(ld), B2).tolist() == ref.tolist()
    assert uncontrollable_eigenvalues(A2, B2.astype(ld)).tolist() == ref.tolist()


def test_touching_directions_of_a_long_double_system_are_those_of_float64():
    poles = [-1.0, -2.0]
    rd = return_difference_check(A, B, poles)
    X, where = touching_constraints(A, B, rd, poles)
    assert "w = 0" in where and "w = inf" in where
    for A_, B_ in [(A.astype(np.longdouble), B), (A, B.astype(np.longdouble))]:
        X2, where2 = touching_constraints(A_, B_, rd, poles)
        assert where2 == where and X2.dtype == np.float64
        np.testing.assert_array_equal(X2, X)  # the same float64 operations
