"""Edges of the pair move (gncrepro.lq.poles.moves.shift_pair): the one-input cutoff of
``G~`` (``min eig <= 1e-10 max eig`` takes the closed-form spectral factor, checked against
scipy's Riccati solution for the dominant input alone), and a conic whose sweep meets it on
a line with ``det(D) = 0`` (the linear branch of the search: ``G~ = -e1 e1^T``, where the
grid angle pi/2 is such a line), which must end in the named refusal without numpy's
division warnings (the divisions by zero there are masked on purpose)."""

import warnings

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])
MU = np.array([-3 + 1j, -3 - 1j])


def test_eigenvalue_ratio_at_the_cutoff_takes_the_one_input_spectral_factor():
    Gt = np.diag([1e-10, 1.0])  # eigh returns 1e-10 and 1 exactly: the ratio is the cutoff
    Pt, Qt = ps.shift_pair(LAM, Gt, MU, np.eye(2), n_angles=16)
    # the closed form uses g = e2 alone: P~ is the Riccati solution of (Lam, e2, Q~, 1)
    # (scipy), 1e-12 relative; the conic search would solve with both inputs (which differs
    # by ~1e-7 here, the effect of the 1e-10 input on a gain of size 50)
    Pref = solve_continuous_are(LAM, np.array([[0.0], [1.0]]), Qt, np.eye(1))
    np.testing.assert_allclose(Pt, Pref, rtol=0, atol=1e-12 * np.abs(Pref).max())
    # and Q~ = h h^T has rank one (the spectral factor's form): 1e-12 relative
    w = np.linalg.eigvalsh(Qt)
    assert abs(w[0]) <= 1e-12 * w[1]


@pytest.mark.parametrize("n_angles", [2, 16])
def test_an_input_weight_without_a_positive_direction_is_refused_without_warnings(n_angles):
    # G~ = W^T G W >= 0 by construction; one with no positive eigenvalue reaches no input
    # direction (as shift_real's g <= 0): refused by name before the sweep
    Gt = -np.diag([1.0, 0.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning of numpy fails the test
        with pytest.raises(ps.StepwiseFailure, match="uncontrollable"):
            ps.shift_pair(LAM, Gt, MU, np.eye(2), n_angles=n_angles)


def test_weak_but_positive_definite_input_weight_is_not_uncontrollable():
    # a defect found by the mutation run: ||G~|| <= 1e-14 max(1, |Lam|) refused G~ = 1e-15 G0,
    # a weak input (R ~ 1e15), as uncontrollable; the test is now scale-free (G~'s largest
    # eigenvalue > 0, as shift_real's g > 0)
    G0 = np.array([[1.0, 0.2], [0.2, 0.7]])
    P0, Q0 = ps.shift_pair(LAM, G0, MU, np.eye(2))
    s = 1e-15
    Pt, Qt = ps.shift_pair(LAM, s * G0, MU, np.eye(2))
    # P~ = P0 / s, Q~ = Q0 / s solve the scaled problem (Q~ G~ terms scale the same way):
    # the least-gain move with BtW = I scales exactly so; 1e-9 relative
    np.testing.assert_allclose(s * Pt, P0, rtol=1e-9, atol=1e-9 * np.abs(P0).max())
    ach = np.sort_complex(np.linalg.eigvals(LAM - s * G0 @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(MU), rtol=0, atol=1e-9 * 3.2)
