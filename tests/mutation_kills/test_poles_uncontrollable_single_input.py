"""A single-input system with an uncontrollable mode (found by a mutation run's kill tests):
the closed-form spectral factor solved a singular system and raised numpy's LinAlgError, both
for a feasible request (the uncontrollable eigenvalue exactly among the targets, with
``method="newton"``, where the step-wise method is not tried) and for one whose target is off
that eigenvalue by more than ``pole_tol`` but within the certificate's tolerance."""

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import PoleAssignmentNotFound, lqr_pole_assignment

A = np.diag([-3.0, -0.5])
B = np.array([[1.0], [0.0]])  # the mode at -0.5 is uncontrollable


@pytest.mark.parametrize("method", ["newton", "auto"])
@pytest.mark.parametrize("off", [0.0, 3e-9])
def test_uncontrollable_eigenvalue_among_the_targets_is_assigned(method, off):
    """Targets -4 and the uncontrollable -0.5 (or 3e-9 off it, inside ``pole_tol = 1e-8``):
    a weight Q >= 0 whose LQR gain (scipy's CARE, R = 1) places -4 and keeps -0.5. Tolerances:
    the documented one on the poles, ``pole_tol max(1, |t_i|)`` (the near-cancelled factor of
    the 3e-9 case moves -4 by about 3e-9), 1e-12 on Q's smallest eigenvalue (Q = h h^T)."""
    Q, K, _ = lqr_pole_assignment(A, B, [-4.0, -0.5 - off], method=method)
    assert np.linalg.eigvalsh(0.5 * (Q + Q.T)).min() >= -1e-12
    P = solve_continuous_are(A, B, 0.5 * (Q + Q.T), np.eye(1))
    np.testing.assert_allclose(K, B.T @ P, rtol=1e-9, atol=1e-12)
    poles = np.sort(np.linalg.eigvals(A - B @ K).real)
    assert np.all(np.abs(poles - [-4.0, -0.5]) <= 1e-8 * np.array([4.0, 1.0]))


def test_target_off_the_uncontrollable_eigenvalue_by_more_than_pole_tol_is_not_found():
    """3e-8 off -0.5 (beyond ``pole_tol = 1e-8``, within the certificate's 1e-8 max|t|): the
    documented PoleAssignmentNotFound, not a numpy error."""
    with pytest.raises(PoleAssignmentNotFound):
        lqr_pole_assignment(A, B, [-4.0, -0.5 - 3e-8])
