"""The return-difference certificate (gncrepro.lq.poles.feasibility) on second-order requests
with closed forms.

With ``Delta_ol(s) = s^2 + a1 s + a0`` and ``Delta_cl(s) = s^2 + c1 s + c0``, ``x = w^2``:
``ratio^2 = (x^2 + al x + C) / (x^2 + be x + E)`` with ``al = c1^2 - 2 c0``, ``C = c0^2``,
``be = a1^2 - 2 a0``, ``E = a0^2``; its stationary points solve
``(be - al) x^2 + 2 (E - C) x + (al E - be C) = 0``.  For real eigenvalues ``-a, -b`` and
targets ``-c, -e`` with ``c e = a b`` the ratio is below 1 at every ``w > 0``, least
``1 + c_inf / (2 (a + b)^2)`` (to first order) at ``w = sqrt(a b)``, and tends to 1 as
``1 + c_inf / (2 w^2)``: a violation the check reports at ``w = inf`` with that asymptote at
the top of its grid (100 times the largest magnitude); ``ok`` holds exactly when
``ratio >= 1 - RD_TOL`` and ``c_inf >= -RD_TOL sum |p|^2``, that bound included, and
touching_constraints adds ``B`` exactly when ``|c_inf| <= RD_TOL max(sum |p|^2, 1)``.
"""

import warnings

import numpy as np
import pytest

from gncrepro.lq.poles.feasibility import (
    RD_TOL,
    ReturnDifference,
    return_difference_check,
    touching_constraints,
    uncontrollable_eigenvalues,
)

# lightly damped: eigenvalues -0.1 +- 1j, targets -0.05 +- 1j (less damped: infeasible)
A_LD = np.array([[-0.1, 1.0], [-1.0, -0.1]])
P_LD = [-0.05 + 1j, -0.05 - 1j]


def _stationary_x(a1, a0, c1, c0):
    al, be, C, E = c1**2 - 2 * c0, a1**2 - 2 * a0, c0**2, a0**2
    return np.roots([be - al, 2 * (E - C), al * E - be * C]), (al, be, C, E)


def test_lightly_damped_violation_at_the_closed_form_minimum():
    rd = return_difference_check(A_LD, None, P_LD)
    roots, (al, be, C, E) = _stationary_x(0.2, 1.01, 0.1, 0.05**2 + 1)
    x = roots[np.argmin(abs(roots - 1))].real  # the minimum near w = 1
    ratio = np.sqrt((x * x + al * x + C) / (x * x + be * x + E))
    assert rd.ok is False
    # the refined minimiser to 1e-7 relative (a bounded search stops at ~sqrt(eps) relative,
    # 1.5e-8, when its absolute tolerance is 1e-12 w; the default 1e-5 would leave ~3e-6)
    assert rd.omega == pytest.approx(np.sqrt(x), rel=1e-7)
    # the value is flat at the minimum: 1e-12 relative (the error in w squared, times the
    # curvature, plus the rounding of the log-sums)
    assert rd.ratio == pytest.approx(ratio, rel=1e-12)
    assert rd.ratio_at_zero == pytest.approx(1.0025 / 1.01, rel=1e-14)  # c0 / a0
    # the default grid is n_freq = 400 points (the signature's default), bit for bit
    assert rd == return_difference_check(A_LD, None, P_LD, n_freq=400)


def test_target_on_the_imaginary_axis_is_reported_where_the_ratio_vanishes():
    # targets +-1j: |Delta_cl(j)| = 0, so the ratio is 0 at w = 1 (a grid point: the targets'
    # magnitude); the refinement around it cannot do better, and the reported ratio is 0
    # (below 1e-300: the log-ratio is clipped at -700 to stay finite)
    rd = return_difference_check(A_LD, None, [1j, -1j])
    assert rd.ok is False and rd.omega == 1.0 and 0.0 <= rd.ratio < 1e-300


@pytest.mark.parametrize("a, b", [(0.2, 0.8), (0.1, 0.3)])
def test_high_frequency_violation_reports_the_asymptote_at_the_top_of_the_grid(a, b):
    # c e = a b (ratio 1 at w = 0), c^2 + e^2 - a^2 - b^2 = c_inf ~ -2 eps (b^2 - a^2):
    # beyond RD_TOL sum |p|^2, while the ratio's minimum 1 + c_inf / (2 (a + b)^2) stays within
    # RD_TOL of 1 (the check must then report the high-frequency violation, not that minimum)
    eps = 1.0e-9 / (b * b - a * a) * (a * a + b * b)
    c, e = a * (1 + eps), b / (1 + eps)
    rd = return_difference_check(np.diag([-a, -b]), None, [-c, -e])
    # c_inf to the rounding of the squares (1e-16 absolute against ~1e-9)
    assert rd.c_inf == pytest.approx((c * c + e * e) - (a * a + b * b), abs=1e-15)
    assert rd.c_inf < -RD_TOL * (c * c + e * e)
    assert 1 + rd.c_inf / (2 * (a + b) ** 2) > 1 - RD_TOL  # the minimum is within RD_TOL
    assert rd.ok is False and rd.omega == np.inf
    hi = 100 * b  # the top of the grid: 100 times the largest magnitude (b; every one < 1)
    # the asymptote 1 + c_inf / (2 w^2) at w = hi, to the rounding of 1 + x (1.1e-16)
    assert rd.ratio == pytest.approx(1 + rd.c_inf / (2 * hi**2), rel=0, abs=1.2e-16)


def _on_the_bound():
    """Targets -0.5 +- 0.5j (sum Re p^2 = 0 exactly, sum |p|^2 = s) and eigenvalues -l1, -l2
    with fl(l1^2) + fl(l2^2) = RD_TOL s exactly: c_inf = -RD_TOL s, on the documented bound."""
    p = np.array([-0.5 + 0.5j, -0.5 - 0.5j])
    s = float(np.sum(np.abs(p) ** 2))
    t = RD_TOL * s
    l1 = np.sqrt(t)
    while l1 * l1 >= t:
        l1 = np.nextafter(l1, 0.0)
    l2 = np.sqrt(t - l1 * l1)  # the remainder (exact: within the ulps of t)
    return np.diag([-l1, -l2]), p, s


def test_high_frequency_term_on_the_relative_bound_passes():
    A, p, s = _on_the_bound()
    rd = return_difference_check(A, None, p)
    assert rd.c_inf == -RD_TOL * s  # the request sits exactly on the bound
    assert rd.ratio >= 1 - RD_TOL  # and the ratio is above 1 on the grid (the dip is at 1e4)
    assert rd.ok is True  # the bound is inclusive (ReturnDifference.ok's documentation)
    B = np.array([[1.0], [1.0]])
    X, where = touching_constraints(A, B, rd, p)
    # c_inf = 0 to RD_TOL max(sum |p|^2, 1) (inclusive): Q B = 0 is required
    assert where == ["w = inf"] and np.array_equal(X, B)


def test_high_frequency_term_between_the_absolute_and_doubled_bound_does_not_touch():
    # c_inf = -1.5e-9, sum |p|^2 = 1: beyond RD_TOL max(sum |p|^2, 1), so no Q B = 0 (a
    # high-frequency violation, reported at w = inf)
    p = np.array([-0.5 + 0.5j, -0.5 - 0.5j])
    lam = np.sqrt(1.5e-9)
    A = np.diag([-lam, 0.0])
    rd = return_difference_check(A, None, p)
    assert rd.c_inf == pytest.approx(-1.5e-9, rel=1e-12)  # -lam^2, rounded
    assert rd.ok is False and rd.omega == np.inf
    X, where = touching_constraints(A, np.array([[1.0], [1.0]]), rd, p)
    assert where == [] and X.shape == (2, 0)


def test_touching_below_unit_frequency_adds_the_resolvent_directions():
    # a ratio touching 1 at w0 = 0.5 rad/s (a ReturnDifference as the check returns it):
    # Q X(j w0) = 0 with X(j w0) = (j w0 I - A)^-1 B, real and imaginary parts
    A = np.array([[0.0, 1.0], [-2.0, -3.0]])
    B = np.array([[0.0], [1.0]])
    rd = ReturnDifference(True, 1.0, 0.5, 5.0, 3.0)
    X, where = touching_constraints(A, B, rd, [-1.0, -4.0])
    Xw = np.linalg.inv(0.5j * np.eye(2) - A) @ B
    assert where == ["w = 0.5 rad/s"]
    np.testing.assert_allclose(X, np.hstack([Xw.real, Xw.imag]), rtol=1e-14, atol=1e-15)


def test_singular_open_loop_is_checked_without_warnings():
    # an integrator (eigenvalue 0, magnitude 0): the grid spans the nonzero magnitudes
    A = np.array([[0.0, 1.0], [0.0, -1.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rd = return_difference_check(A, None, [-1 + 1j, -1 - 1j])
    assert np.isfinite(rd.ratio) and np.isfinite(rd.omega)
    # c_inf = sum Re p^2 - sum Re lambda^2 = 0 - 1 (exact)
    assert rd.c_inf == -1.0 and rd.ok is False


def test_pbh_threshold_uses_the_spectral_norm():
    # sigma_min([A - lambda I, B]) relative to ||[A, B]||_2 (the largest singular value);
    # here the Frobenius norm is 1.3 times larger, so the two readings differ
    A = np.diag([-1.0, -2.0, -3.0, -4.0])
    B = np.array([[1e-6], [1.0], [1.0], [1.0]])
    M = np.hstack([A + np.eye(4), B])
    smin = np.linalg.svd(M, compute_uv=False)[-1]
    n2 = np.linalg.svd(np.hstack([A, B]), compute_uv=False)[0]
    nf = np.linalg.norm(np.hstack([A, B]))
    assert nf > 1.3 * n2
    # tol 10 % either side of sigma_min / ||[A, B]||_2 (far beyond the rounding of either)
    assert uncontrollable_eigenvalues(A, B, tol=0.9 * smin / n2).size == 0
    assert uncontrollable_eigenvalues(A, B, tol=1.1 * smin / n2).tolist() == [-1.0]


def test_all_zero_request_is_refused_without_an_error():
    # A = 0 and targets 0: no nonzero magnitude spans a grid (the default one is used); the
    # ratio 0/0 at w = 0 is undefined (numpy warns of the -inf - -inf) and the request is not
    # ok (its targets are not stable)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        rd = return_difference_check(np.zeros((2, 2)), None, [0.0, 0.0])
    assert rd.ok is False and rd.c_inf == 0.0 and rd.omega == 0.0
