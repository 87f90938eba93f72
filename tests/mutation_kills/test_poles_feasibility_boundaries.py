"""Exact boundaries of the return-difference check (gncrepro.lq.poles.feasibility).

Documented contract of ``ReturnDifference``: ``ok`` is ``ratio >= 1 - RD_TOL`` and
``c_inf >= -RD_TOL sum |p|^2``; ``omega`` is ``inf`` when the violation is the high-frequency
one; ``ratio`` is the minimum over ``w >= 0``, so it is at most ``ratio_at_zero``. First-order
and diagonal systems give the ratio at ``w = 0`` in closed form, and ``1 - RD_TOL`` is hit
exactly (``exp(log(a)) == a`` for the double ``a = 1 - RD_TOL``).
"""

import numpy as np
import pytest

from gncrepro.lq.poles.feasibility import RD_TOL, return_difference_check

A_BOUND = 1 - RD_TOL


def test_the_boundary_ratio_is_exact_in_doubles():
    # premise of the two tests below: the ratio at w = 0 is exp(log a - log 1) = a exactly
    assert np.exp(np.log(A_BOUND)) == A_BOUND


def test_boundary_ratio_with_a_high_frequency_violation_is_certified_at_infinity():
    # A = -1, target -a: ratio^2 = (a^2 + w^2) / (1 + w^2) rises from a = 1 - RD_TOL at w = 0
    # (not below 1 - RD_TOL: no low-frequency violation) to 1; c_inf = a^2 - 1 = -2e-9 is
    # below -RD_TOL * a^2, so the certificate is the high-frequency one: omega = inf and the
    # asymptote's ratio 1 + c_inf / (2 hi^2) with hi = 100 (100 times the largest magnitude)
    rd = return_difference_check([[-1.0]], [[1.0]], [-A_BOUND])
    assert rd.ratio_at_zero == A_BOUND
    assert rd.c_inf == pytest.approx(A_BOUND**2 - 1, rel=1e-6)
    assert rd.ok is False
    assert rd.omega == np.inf
    assert rd.ratio == pytest.approx(1 + rd.c_inf / (2 * 100.0**2), abs=1e-15)


def test_ratio_exactly_at_the_tolerance_passes():
    # A = -I (eigenvalues -1, -1), targets -a/2 and -2: ratio at 0 = a (exact, the minimum:
    # ratio^2 = (a^2/4 + x)(4 + x) / (1 + x)^2 has d/dx log = 4/a^2 + 1/4 - 2 > 0 and no
    # interior minimum below it), c_inf = a^2/4 + 4 - 2 > 0: ok by the documented >=
    rd = return_difference_check(-np.eye(2), np.eye(2), [-A_BOUND / 2, -2.0])
    assert rd.ratio == 1 - RD_TOL
    assert rd.omega == 0.0
    assert rd.c_inf == pytest.approx(A_BOUND**2 / 4 + 2, rel=1e-12)
    assert rd.ok is True


@pytest.mark.parametrize("targets", [[0.0, -1.0], [-1e-200, -1e-200]])
def test_minimum_ratio_is_not_above_the_ratio_at_zero(targets):
    # A = diag(-1, -2): |Delta_cl(0)| / |Delta_ol(0)| = prod |p| / 2, which is 0 for a target
    # at the origin and 5e-401 (0 in doubles) for two targets at -1e-200; the minimum over
    # w >= 0 includes w = 0, so the reported ratio is that 0, not a floor such as exp(-700)
    rd = return_difference_check(np.diag([-1.0, -2.0]), [[1.0], [1.0]], targets)
    assert rd.ratio_at_zero == 0.0
    assert rd.ratio <= rd.ratio_at_zero
    assert rd.ok is False and rd.omega == 0.0
