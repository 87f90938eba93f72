"""The return-difference certificate against a brute-force evaluation of
|Delta_cl(jw)| / |Delta_ol(jw)| on a dense grid (numpy's polyval of the two characteristic
polynomials), its closed-form parts (the ratio at w = 0, c_inf), and the touching directions
against numpy solves."""

import numpy as np
import pytest

from gncrepro.lq.poles.feasibility import (
    RD_TOL,
    ReturnDifference,
    return_difference_check,
    touching_constraints,
    uncontrollable_eigenvalues,
)


def _ratio(w, p, ev):
    s = 1j * np.asarray(w, dtype=float)
    return np.abs(np.polyval(np.poly(p), s)) / np.abs(np.polyval(np.poly(ev), s))


def _brute_min(p, ev):
    centres = np.abs(np.concatenate([p, ev]).imag)
    widths = np.abs(np.concatenate([p, ev]).real)
    w = [np.logspace(-4, 4, 4000), [0.0]]
    w += [c + wd * np.linspace(-6, 6, 1201) for c, wd in zip(centres, widths, strict=True)]
    w = np.unique(np.concatenate(w))
    w = w[w >= 0]
    r = _ratio(w, p, ev)
    # the documented minimum: over w = 0 and the interior local minima (the ratio tends to 1
    # as w -> inf, which the high-frequency test c_inf covers)
    loc = np.nonzero((r[1:-1] <= r[:-2]) & (r[1:-1] <= r[2:]))[0] + 1
    cand = np.concatenate([[0], loc])
    j = cand[np.argmin(r[cand])]
    return r[j], w[j]


def _requests(count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        n = int(rng.integers(2, 6))
        A = rng.normal(size=(n, n))
        k = int(rng.integers(0, n // 2 + 1))
        z = -rng.uniform(0.05, 2.0, k) + 1j * rng.uniform(0.2, 3.0, k)
        p = np.concatenate([z, np.conj(z), -rng.uniform(0.1, 3.0, n - 2 * k)])
        yield A, p


@pytest.mark.parametrize("seed", [1, 2])
def test_ratio_is_the_minimum_over_frequency(seed):
    for A, p in _requests(25, seed):
        ev = np.linalg.eigvals(A)
        rd = return_difference_check(A, np.zeros((A.shape[0], 1)), p)
        # the exact parts: the ratio at w = 0 and c_inf = sum Re p^2 - sum Re lambda^2
        assert rd.ratio_at_zero == pytest.approx(
            np.prod(np.abs(p)) / np.prod(np.abs(ev)), rel=1e-12
        )
        assert rd.c_inf == pytest.approx(
            np.sum((p**2).real) - np.sum((ev**2).real), abs=1e-12 * (1 + np.sum(np.abs(p) ** 2))
        )
        scale = np.sum(np.abs(p) ** 2)
        rmin, wmin = _brute_min(p, ev)
        if rd.c_inf < -RD_TOL * scale and rmin >= 1 - RD_TOL:
            continue  # the high-frequency case, checked below
        # the refined minimum is at most the dense grid's least value (to rounding, 1e-12)
        # and at least it minus the grid's resolution (1e-4 relative on these grids)
        assert rd.ratio <= rmin * (1 + 1e-12)
        assert rd.ratio >= rmin * (1 - 1e-4)
        # its frequency: where the ratio takes that value
        assert _ratio([rd.omega], p, ev)[0] == pytest.approx(rd.ratio, rel=1e-10)
        assert rd.ok == bool(rd.ratio >= 1 - RD_TOL and rd.c_inf >= -RD_TOL * scale)


def test_a_narrow_dip_is_found_with_its_frequency():
    # a lightly damped mode (0.5 %) whose target is less damped (0.4 %): the ratio dips below 1
    # only within about z w of w = 3
    wn, z = 3.0, 0.005
    ev = np.array([-z * wn + 1j * wn * np.sqrt(1 - z * z)])
    ev = np.concatenate([ev, np.conj(ev)])
    A = np.array([[0.0, 1.0], [-wn * wn, -2 * z * wn]])
    zt = 0.004
    p = np.array([-zt * wn + 1j * wn * np.sqrt(1 - zt * zt)])
    p = np.concatenate([p, np.conj(p)])
    rd = return_difference_check(A, np.eye(2), p)
    w = np.linspace(2.95, 3.05, 400001)
    r = _ratio(w, p, ev)
    assert not rd.ok
    assert rd.ratio == pytest.approx(r.min(), rel=1e-9)
    assert rd.omega == pytest.approx(w[np.argmin(r)], abs=1e-6)  # the grid's spacing, 2.5e-7


def test_singular_plant_ratio_at_zero_is_infinite_and_minimum_elsewhere():
    # a double integrator: Delta_ol(0) = 0, so the ratio is infinite at w = 0
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    p = np.array([-1.0 + 1.0j, -1.0 - 1.0j])
    rd = return_difference_check(A, np.array([[0.0], [1.0]]), p)
    # documented as inf; the log-sum is capped at exp(700) (noted, not pinned here)
    assert rd.ratio_at_zero >= 1e300
    # |(jw)^2 + 2 jw + 2| / w^2 = sqrt(w^4 + 4) / w^2 falls monotonically to 1: no interior
    # minimum, so the minimum reported is the one at w = 0; c_inf = 2 Re (-1 + j)^2 - 0 = 0
    assert rd.ok and rd.omega == 0.0 and rd.ratio == rd.ratio_at_zero
    assert rd.c_inf == pytest.approx(0.0, abs=1e-15)


def test_high_frequency_violation_is_reported_at_infinity():
    # A = -I (2x2), targets -2 +- j b with c_inf = 2 (4 - b^2) - 2 = -2e-8 < 0: the ratio is
    # 1 + c_inf / (2 w^2) + ... < 1 only far above the grid; reported at w = inf with the
    # ratio at the grid's top frequency (100 x the largest magnitude)
    b = np.sqrt(3.0 + 1e-8)
    p = np.array([-2 + 1j * b, -2 - 1j * b])
    rd = return_difference_check(-np.eye(2), np.eye(2), p)
    assert not rd.ok and rd.omega == np.inf
    hi = 100 * np.abs(p).max()
    assert rd.ratio == pytest.approx(1 + rd.c_inf / (2 * hi**2), rel=1e-15)
    assert rd.ratio_at_zero == pytest.approx(np.prod(np.abs(p)), rel=1e-12)


def test_touching_directions_are_the_documented_columns():
    rng = np.random.default_rng(3)
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    n = 4
    p = -np.arange(1.0, 5.0)
    rd = ReturnDifference(True, 1.0, 2.0, 0.0, 1.0)  # touching at 0, at w = 2 and at inf
    X, where = touching_constraints(A, B, rd, p)
    Xw = np.linalg.solve(2j * np.eye(n) - A, B)
    ref = np.hstack([np.linalg.solve(A, B), Xw.real, Xw.imag, B])
    np.testing.assert_allclose(X, ref, rtol=1e-12, atol=1e-14)
    assert where == ["w = 0", "w = 2 rad/s", "w = inf"]
    # within RD_TOL of 1 still touches; beyond it does not
    X, where = touching_constraints(
        A, B, ReturnDifference(True, 1 + 0.5 * RD_TOL, 2.0, 10.0, 1 - 0.5 * RD_TOL), p
    )
    assert where == ["w = 0", "w = 2 rad/s"] and X.shape == (4, 6)
    X, where = touching_constraints(
        A, B, ReturnDifference(True, 1 + 2 * RD_TOL, 2.0, 10.0, 1 + 2 * RD_TOL), p
    )
    assert where == [] and X.shape == (4, 0)
    # c_inf relative to sum |p|^2 (here 30): touching within 30 RD_TOL, not beyond
    X, where = touching_constraints(A, B, ReturnDifference(True, 2.0, 2.0, 20 * RD_TOL, 2.0), p)
    assert where == ["w = inf"] and np.array_equal(X, B)
    X, where = touching_constraints(A, B, ReturnDifference(True, 2.0, 2.0, 40 * RD_TOL, 2.0), p)
    assert where == []
    # a touching ratio at w = 0 as the minimum (omega = 0) is not also a w0 > 0 constraint,
    # nor one at w = inf
    X, where = touching_constraints(A, B, ReturnDifference(True, 1.0, 0.0, 1.0, 1.0), p)
    assert where == ["w = 0"]
    X, where = touching_constraints(A, B, ReturnDifference(False, 1.0, np.inf, -1.0, 3.0), p)
    assert where == []


def test_uncontrollable_eigenvalues_uses_a_relative_rank_tolerance():
    # [A - lam I, B] loses rank at lam = -1 only: B's coupling to the second mode is eps-small
    for s in (1e-3, 1.0, 1e3):
        A, B = s * np.diag([-1.0, -2.0]), s * np.array([[0.0], [1.0]])
        np.testing.assert_array_equal(uncontrollable_eigenvalues(A, B), [-s + 0j])
        B2 = s * np.array([[1e-12], [1.0]])  # sigma_min ~ 1e-12 s: below 1e-10 ||[A, B]||
        np.testing.assert_array_equal(uncontrollable_eigenvalues(A, B2), [-s + 0j])
        B3 = s * np.array([[1e-8], [1.0]])  # above it: controllable
        assert uncontrollable_eigenvalues(A, B3).size == 0
        assert uncontrollable_eigenvalues(A, B3, tol=1e-7).size == 1


def test_one_frequency_log_ratio_is_the_batch_one_including_exact_hits():
    import warnings

    from gncrepro.lq.poles.feasibility import _log_ratio, _log_ratio_at

    p = np.array([-0.5 + 1j, -0.5 - 1j, -2.0])
    ev = np.array([1j, -1j, -0.3])  # an undamped mode: the ratio is infinite at w = 1
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the exact hit is handled, without a warning
        for x in (0.0, 0.37, 1.0, 2.5):
            a, b = _log_ratio_at(x, p, ev), _log_ratio(x, p, ev)[0]
            assert a == b or (np.isinf(a) and a == b)
        assert _log_ratio_at(1.0, p, ev) == np.inf
        assert _log_ratio_at(1.0, ev, p) == -np.inf
        # a direct evaluation: sum log|jw - p| - sum log|jw - lambda|
        ref = np.sum(np.log(np.abs(0.37j - p))) - np.sum(np.log(np.abs(0.37j - ev)))
        assert _log_ratio_at(0.37, p, ev) == pytest.approx(ref, rel=1e-14)
        np.testing.assert_allclose(_log_ratio([0.37, 2.5], p, ev)[0], ref, rtol=1e-14)
