"""The refusals of lqr_pole_assignment with a certificate, at their boundaries: a target on
the imaginary axis, an uncontrollable eigenvalue at 0 or matched within 1e-8 (relative to
max(1, |t|)), and the return-difference certificate's frequency (finite or infinite)."""

import numpy as np
import pytest

from gncrepro.lq.poles import InfeasiblePolesError, lqr_pole_assignment


def test_a_target_on_the_imaginary_axis_is_refused():
    A, B = np.diag([-1.0, -2.0]), np.eye(2)
    with pytest.raises(InfeasiblePolesError, match="negative real parts") as e:
        lqr_pole_assignment(A, B, [0.0, -2.0])
    assert e.value.certificate["kind"] == "unstable target"
    with pytest.raises(InfeasiblePolesError, match="negative real parts"):
        lqr_pole_assignment(A, B, [0.5j, -0.5j])
    # a stable target of real part between -1 and 0 is not refused as unstable
    Q, K, info = lqr_pole_assignment(np.diag([-0.1, -2.0]), B, [-0.5, -2.0])
    assert info.pole_error <= 1e-8


def test_uncontrollable_eigenvalues_at_their_boundaries():
    B = np.array([[1.0], [0.0]])
    # an uncontrollable eigenvalue at 0: not stabilizable (Re >= 0), whatever the targets
    with pytest.raises(InfeasiblePolesError, match="not stabilizable") as e:
        lqr_pole_assignment(np.diag([-3.0, 0.0]), B, [-4.0, 0.0 - 1e-3])
    assert e.value.certificate == {"kind": "not stabilizable", "eigenvalue": 0j}
    # uncontrollable -0.5 (stable): kept when among the targets; refused when no target is
    # within 1e-8 max(1, max |t|) of it
    A = np.diag([-3.0, -0.5])
    Q, K, info = lqr_pole_assignment(A, B, [-4.0, -0.5])
    assert info.min_eig_q >= -1e-12 and info.pole_error <= 1e-8
    with pytest.raises(InfeasiblePolesError, match="not among the targets") as e:
        lqr_pole_assignment(A, B, [-4.0, -0.5 - 5e-8])  # 5e-8 > 4e-8
    assert e.value.certificate["kind"] == "uncontrollable eigenvalue"
    assert e.value.certificate["eigenvalue"] == pytest.approx(-0.5)
    # the same offset against a small target set (scale 1): refused beyond 1e-8
    A2 = np.diag([-0.9, -0.5])
    with pytest.raises(InfeasiblePolesError, match="not among the targets"):
        lqr_pole_assignment(A2, B, [-0.95, -0.5 - 1.5e-8])


def test_return_difference_certificate_names_its_frequency():
    # high frequency: sum Re p^2 < sum Re lambda^2 while the ratio stays >= 1 on the grid
    b = np.sqrt(3.0 + 1e-8)
    with pytest.raises(InfeasiblePolesError, match="at w -> inf") as e:
        lqr_pole_assignment(-np.eye(2), np.eye(2), [-2 + 1j * b, -2 - 1j * b])
    c = e.value.certificate
    assert c["kind"] == "return difference" and c["omega"] == np.inf and c["c_inf"] < 0
    # at w = 0: prod |p| < prod |lambda|
    with pytest.raises(InfeasiblePolesError, match=r"at w = 0 rad/s") as e:
        lqr_pole_assignment(np.diag([-2.0, -3.0]), np.eye(2), [-1.0, -5.0])
    assert e.value.certificate["omega"] == 0.0
    assert e.value.certificate["ratio"] == pytest.approx(5.0 / 6.0, rel=1e-12)
