"""Kill tests (docs/mutation.md) for the argument checks of the Riccati layer
(lq/riccati/arguments.py: ``validated``, ``checked``, ``check_symmetric``, ``check_tolerances``,
``min_eigvalsh``; ``kalman``'s own checks in solve.py): each malformed argument refused before
any work with a ``ValueError`` naming it (the documented contract), each well-formed edge case
accepted.  The refusal's text is matched from its start, so the argument named is the one
refused, not a later one.
"""

import numpy as np
import pytest

from gncrepro.lq.riccati.arguments import (
    check_symmetric,
    check_tolerances,
    checked,
    min_eigvalsh,
    validated,
)
from gncrepro.lq.riccati.solve import kalman, lqr

A2 = np.array([[0.0, 1.0], [-2.0, -0.5]])
B2 = np.array([[0.0], [1.0]])
C2 = np.array([[1.0, 0.0]])


@pytest.mark.parametrize(
    ("args", "msg"),
    [
        ((np.ones((2, 3)), B2, np.eye(2), 1.0), r"^A must have shape \(2, 2\), got \(2, 3\)"),
        ((A2, np.ones((3, 1)), np.eye(2), 1.0), r"^B must have 2 rows \(the number of states\)"),
        ((A2, B2, np.eye(3), 1.0), r"^Q must have shape \(2, 2\), got \(3, 3\)"),
        ((A2, B2, np.eye(2), np.eye(2)), r"^R must have shape \(1, 1\), got \(2, 2\)"),
        ((A2, B2, [[1.0, 0.5], [0.0, 1.0]], 1.0), r"^Q must be symmetric"),
        ((A2, np.ones((2, 2)), np.eye(2), [[1.0, 0.5], [0.0, 1.0]]), r"^R must be symmetric"),
        ((A2, B2, np.diag([1.0, -1e-3]), 1.0), r"^Q must be positive semidefinite"),
        ((A2, B2, np.eye(2), 0.0), r"^R must be positive definite"),
        ((A2, B2, np.eye(2), -1.0), r"^R must be positive definite"),
        ((A2, np.ones((2, 2)), np.eye(2), np.diag([1.0, 0.0])), r"^R must be positive definite"),
        ((A2, np.ones((2, 2)), np.eye(2), np.diag([1.0, -1.0])), r"^R must be positive definite"),
    ],
)
def test_lqr_refuses_each_malformed_argument_by_name(args, msg):
    with pytest.raises(ValueError, match=msg):
        lqr(*args)


def test_validated_scales_r_out_of_b():
    """``Bs = B Rc^-T`` with ``R = Rc Rc^T`` (Cholesky, lower): ``Bs Bs^T = B R^-1 B^T``
    (``rtol = 1e-14``: a few roundings of order-1 numbers); a 1 x 1 ``R`` is its square root."""
    R = np.array([[4.0, 1.0], [1.0, 2.0]])
    B = np.array([[1.0, 0.0], [2.0, 1.0]])
    A, Bs, Q, Rc = validated(A2, B, np.eye(2), R)
    np.testing.assert_allclose(Rc @ Rc.T, R, rtol=1e-14)
    assert Rc[0, 1] == 0.0  # lower triangular
    np.testing.assert_allclose(Bs @ Bs.T, B @ np.linalg.solve(R, B.T), rtol=1e-14)
    _, Bs1, _, Rc1 = validated(A2, B2, np.eye(2), 4.0)
    assert Rc1[0, 0] == 2.0
    np.testing.assert_array_equal(Bs1, B2 / 2.0)


def test_checked_symmetrises_q_and_r_and_keeps_an_indefinite_q_on_request():
    """A ``Q`` asymmetric at the rounding level is accepted and symmetrised; ``q_psd=False``
    accepts an indefinite ``Q`` (``care``)."""
    Q = np.array([[1.0, 0.5 + 1e-15], [0.5, 2.0]])
    _, _, Qs, _ = checked(A2, B2, Q, np.eye(1))
    np.testing.assert_array_equal(Qs, Qs.T)
    assert Qs[0, 1] == 0.5 * (Q[0, 1] + Q[1, 0])
    Qi = np.diag([1.0, -1.0])
    _, _, Qo, _ = checked(A2, B2, Qi, np.eye(1), q_psd=False)
    np.testing.assert_array_equal(Qo, Qi)
    with pytest.raises(ValueError, match=r"^Q must be positive semidefinite"):
        checked(A2, B2, Qi, np.eye(1))


def test_q_psd_tolerance_is_relative_to_the_largest_entry_above_one():
    """``min eig Q >= -1e-12 max(1, max|Q|)``: at ``max|Q| = 1e6`` an eigenvalue of -5e-7 is
    rounding (accepted), -2e-6 is not."""
    checked(A2, B2, np.diag([1e6, -5e-7]), np.eye(1))
    with pytest.raises(ValueError, match=r"^Q must be positive semidefinite"):
        checked(A2, B2, np.diag([1e6, -2e-6]), np.eye(1))
    checked(A2, B2, np.diag([1.0, -1e-12]), np.eye(1))  # the tolerance itself is accepted
    with pytest.raises(ValueError, match=r"^Q must be positive semidefinite"):
        checked(A2, B2, np.diag([0.5, -2e-12]), np.eye(1))  # max(1, ...) = 1, not 0.5


def test_check_symmetric_tolerance():
    """``|M - M^T| <= 1e-14 max(1, max|M|) + rtol |M^T|``: an absolute floor 1e-14 (scaled by
    the largest entry above 1) and a relative ``rtol`` (default 1e-12)."""
    check_symmetric("M", np.array([[0.0, 5e-15], [0.0, 0.0]]))  # below the floor
    check_symmetric("M", np.array([[0.0, 1e-14], [0.0, 0.0]]))  # at the floor: inclusive
    with pytest.raises(ValueError, match=r"^M must be symmetric"):
        check_symmetric("M", np.array([[0.0, 2e-14], [0.0, 0.0]]))
    check_symmetric("M", np.array([[1e3, 5e-12], [0.0, 0.0]]))  # floor 1e-11 at max 1e3
    big = np.array([[1.0, 1e6 * (1 + 5e-13)], [1e6, 1.0]])
    check_symmetric("M", big)  # relative 5e-13 < rtol
    with pytest.raises(ValueError, match=r"^M must be symmetric"):
        check_symmetric("M", big, rtol=1e-13)
    with pytest.raises(ValueError, match=r"^M must be symmetric"):
        check_symmetric("M", np.array([[1.0, 1e6 * (1 + 1e-10)], [1e6, 1.0]]))
    check_symmetric("M", np.array([[3.0]]))


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), True, "1e-3", None])
def test_check_tolerances_refuses_each_bad_value_by_name(bad):
    with pytest.raises(ValueError, match=r"^second_tol must be a finite number > 0, got "):
        check_tolerances(first_tol=1e-3, second_tol=bad)


def test_check_tolerances_accepts_finite_positive_numbers():
    check_tolerances(a=1e-300, b=1, c=np.float64(0.5), d=1e300)


def test_min_eigvalsh():
    """The smallest eigenvalue (a 1 x 1 matrix: its entry; 2 x 2: by hand, 1 +- 2)."""
    assert min_eigvalsh(np.array([[-3.0]])) == -3.0
    assert min_eigvalsh(np.array([[1.0, 2.0], [2.0, 1.0]])) == pytest.approx(-1.0, abs=1e-15)


@pytest.mark.parametrize(
    ("args", "msg"),
    [
        ((np.ones((2, 3)), np.eye(2), C2, np.eye(2), 1.0), r"^A must have shape \(2, 2\)"),
        ((A2, np.ones((3, 1)), C2, 1.0, 1.0), r"^Bw must have 2 rows \(the number of states\)"),
        ((A2, np.eye(2), np.ones((1, 3)), np.eye(2), 1.0), r"^C must have 2 columns"),
        ((A2, np.eye(2), C2, 1.0, 1.0), r"^W must have shape \(2, 2\), got \(1, 1\)"),
        ((A2, np.eye(2), C2, np.eye(2), np.eye(2)), r"^V must have shape \(1, 1\), got \(2, 2\)"),
        ((A2, np.eye(2), C2, [[1.0, 0.5], [0.0, 1.0]], 1.0), r"^W must be symmetric"),
        ((A2, np.eye(2), np.eye(2), np.eye(2), [[1.0, 0.5], [0.0, 1.0]]), r"^V must be symmetric"),
        ((A2, np.eye(2), C2, np.diag([1.0, -1e-3]), 1.0), r"^W must be positive semidefinite"),
        ((A2, np.eye(2), C2, np.eye(2), 0.0), r"^V must be positive definite"),
        ((A2, np.eye(2), np.eye(2), np.eye(2), np.diag([1.0, 0.0])), r"^V must be positive def"),
        ((A2, 1e200 * np.eye(2), C2, 1e200 * np.eye(2), 1.0), r"^Bw W Bw\^T must be finite"),
    ],
)
def test_kalman_refuses_each_malformed_argument_by_its_own_name(args, msg):
    with pytest.raises(ValueError, match=msg):
        kalman(*args)


def test_kalman_accepts_w_at_the_rounding_tolerance_and_a_zero_w():
    """``W`` with an eigenvalue of ``-1e-12 max(1, max|W|)`` counts as ``>= 0``, at
    ``max|W| = 1e6`` too (-5e-7); ``W = 0`` (no process noise, ``A`` stable) gives ``S = 0``."""
    kalman(A2, np.eye(2), C2, np.diag([1.0, -1e-12]), 1.0)
    kalman(A2, np.eye(2), C2, np.diag([1e6, -5e-7]), 1.0)
    with pytest.raises(ValueError, match=r"^W must be positive semidefinite"):
        kalman(A2, np.eye(2), C2, np.diag([1e6, -2e-6]), 1.0)
    L, S, _ = kalman(A2, np.eye(2), C2, np.zeros((2, 2)), 1.0)
    np.testing.assert_array_equal(S, np.zeros((2, 2)))


_GOOD_LQR = {"A": A2, "B": B2, "Q": np.eye(2), "R": 1.0}
_GOOD_KALMAN = {"A": A2, "Bw": np.eye(2), "C": C2, "W": np.eye(2), "V": 1.0}


def _with_nan(value):
    bad = np.array(value, dtype=float, ndmin=2).copy()
    bad[0, 0] = np.nan
    return bad


@pytest.mark.parametrize("name", sorted(_GOOD_LQR))
def test_lqr_names_a_non_finite_argument(name):
    args = dict(_GOOD_LQR, **{name: _with_nan(_GOOD_LQR[name])})
    with pytest.raises(ValueError, match=rf"^{name} must be finite"):
        lqr(*args.values())


@pytest.mark.parametrize("name", sorted(_GOOD_KALMAN))
def test_kalman_names_a_non_finite_argument(name):
    args = dict(_GOOD_KALMAN, **{name: _with_nan(_GOOD_KALMAN[name])})
    with pytest.raises(ValueError, match=rf"^{name} must be finite"):
        kalman(*args.values())


def test_check_solution_names_a_non_finite_or_misshapen_p():
    from gncrepro.lq.riccati.verify import check_solution

    with pytest.raises(ValueError, match=r"^P must be finite"):
        check_solution(A2, B2, np.eye(2), 1.0, _with_nan(np.eye(2)))
    with pytest.raises(ValueError, match=r"^P must have shape \(2, 2\), got \(3, 3\)"):
        check_solution(A2, B2, np.eye(2), 1.0, np.eye(3))


def test_kalman_with_fewer_noise_inputs_than_states_is_the_closed_form():
    """The double integrator observed in position, noise on the acceleration (``Bw`` is
    2 x 1): ``S = [[sqrt 2, 1], [1, sqrt 2]]``, ``L = [sqrt 2, 1]^T`` (the closed form of the
    dual LQR; ``rtol = 1e-12``: a well-conditioned 2-state solve, refined)."""
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    L, S, _ = kalman(A, np.array([[0.0], [1.0]]), C2, 1.0, 1.0)
    r2 = np.sqrt(2.0)
    np.testing.assert_allclose(S, [[r2, 1.0], [1.0, r2]], rtol=1e-12)
    np.testing.assert_allclose(L, [[r2], [1.0]], rtol=1e-12)


@pytest.mark.parametrize(
    ("args", "msg"),
    [
        ((np.ones((2, 3)), B2, np.eye(2), np.eye(1)), r"^A must have shape \(2, 2\), got \(2, 3\)"),
        ((A2, np.ones((3, 1)), np.eye(2), np.eye(1)), r"^B must have 2 rows"),
        ((A2, B2, np.eye(3), np.eye(1)), r"^Q must have shape \(2, 2\), got \(3, 3\)"),
        ((A2, B2, np.eye(2), np.eye(2)), r"^R must have shape \(1, 1\), got \(2, 2\)"),
    ],
)
def test_checked_refuses_shapes_by_name_on_its_own(args, msg):
    """``checked`` is an entry of its own (for a caller that converted its arguments): it
    checks the shapes itself."""
    with pytest.raises(ValueError, match=msg):
        checked(*args)


def test_check_solution_requires_q_semidefinite():
    """``check_solution`` checks its arguments as ``lqr`` does (``validated``'s default)."""
    from gncrepro.lq.riccati.verify import check_solution

    with pytest.raises(ValueError, match=r"^Q must be positive semidefinite"):
        check_solution(A2, B2, np.diag([1.0, -1.0]), 1.0, np.eye(2))
