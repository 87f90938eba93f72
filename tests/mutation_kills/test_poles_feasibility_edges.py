"""Edges of the feasibility certificates (gncrepro.lq.poles.feasibility), from closed forms:
the high-frequency term ``c_inf = sum Re p^2 - sum Re lambda^2`` is held to ``RD_TOL`` relative
to ``sum |p|^2`` (a violation within it passes, one beyond it is reported at ``w = inf`` with
a ratio below 1 and ``ok`` the bool False); the PBH test counts ``sigma_min <= tol ||[A, B]||``,
so with ``tol = 0`` an exactly uncontrollable eigenvalue (``sigma_min = 0``) still counts; an
empty system has no uncontrollable eigenvalue."""

import numpy as np
import pytest

from gncrepro.lq.poles.feasibility import (
    RD_TOL,
    return_difference_check,
    uncontrollable_eigenvalues,
)

# A with eigenvalues 10 and 20, targets -11 and -sqrt(379 - d): sum Re p^2 = 500 - d, so
# c_inf = -d, against RD_TOL * sum |p|^2 = 5e-7; the low frequencies pass by far
# (prod |p| = 11 sqrt(379) > 200 = prod |lambda|, and the ratio tends to 1 from below only as
# 1 - d / (2 w^2))
A = np.diag([10.0, 20.0])


def _targets(d):
    return [-11.0, -np.sqrt(379.0 - d)]


def test_high_frequency_term_within_the_relative_tolerance_passes():
    rd = return_difference_check(A, None, _targets(1e-7))
    # c_inf to the rounding of 379 - d (1e-13 absolute)
    assert rd.c_inf == pytest.approx(-1e-7, abs=1e-12)
    assert abs(rd.c_inf) < RD_TOL * 500  # within the relative tolerance, not an absolute one
    assert rd.ok is True


def test_high_frequency_violation_beyond_the_tolerance_is_reported_at_infinity():
    rd = return_difference_check(A, None, _targets(1e-6))
    assert rd.c_inf == pytest.approx(-1e-6, abs=1e-12)
    assert rd.ok is False and rd.omega == np.inf
    # the ratio's asymptote 1 + c_inf / (2 w^2) at a finite top frequency: below 1, by less
    # than RD_TOL (the violation is in c_inf, not in the ratio's value)
    assert 1 - RD_TOL < rd.ratio < 1


def test_pbh_threshold_is_inclusive_and_an_empty_system_has_none():
    # [A - 2 I, B] = [[-1, 0, 1], [0, 0, 0]]: sigma_min = 0 exactly, counted even at tol = 0
    A2, B2 = np.diag([1.0, 2.0]), np.array([[1.0], [0.0]])
    assert uncontrollable_eigenvalues(A2, B2, tol=0.0).tolist() == [2.0]
    assert uncontrollable_eigenvalues(A2, B2).tolist() == [2.0]
    ev = uncontrollable_eigenvalues(np.zeros((0, 0)), np.zeros((0, 1)))
    assert ev.shape == (0,) and ev.dtype == complex
