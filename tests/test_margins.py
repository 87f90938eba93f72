"""Loop margins in one place: exact SISO margins, grid margins, return difference."""

import numpy as np
import pytest

from gncrepro.lq import lqr
from gncrepro.lq.margins import (
    loop_margins,
    return_difference_minimum,
    siso_margins,
    state_feedback_margins,
)


def test_integrator_loop_has_exact_margins():
    # L(s) = 2/s: no phase crossover, gain crossover at w = 2 with phase -90 deg.
    m = siso_margins([[0.0]], [[1.0]], [[2.0]])
    assert m.gain_margin_down == 0.0 and m.gain_margin_up == np.inf
    assert m.phase_margin_deg == pytest.approx(90.0, abs=1e-9)
    assert m.gain_crossover_w == pytest.approx([2.0], rel=1e-12)


@pytest.mark.parametrize("k", [0.5, 2.0, 6.0])
def test_third_order_lag_matches_closed_form(k):
    # L(s) = k / (s + 1)^3: phase -180 deg at w = sqrt(3) where |L| = k / 8, so GM_up = 8 / k;
    # |L| = 1 at w_c = sqrt(k^(2/3) - 1) (if k > 1) with PM = 180 - 3 atan(w_c) (degrees).
    A = np.array([[-1.0, 1, 0], [0, -1, 1], [0, 0, -1]])
    B, C = np.array([[0.0], [0], [1]]), np.array([[k, 0.0, 0]])
    m = siso_margins(A, B, C)
    assert m.gain_margin_up == pytest.approx(8.0 / k, rel=1e-10)
    assert m.phase_crossover_w == pytest.approx([np.sqrt(3.0)], rel=1e-10)
    if k > 1:
        wc = np.sqrt(k ** (2 / 3) - 1)
        assert m.phase_margin_deg == pytest.approx(180 - 3 * np.degrees(np.arctan(wc)), abs=1e-8)
    else:
        assert m.phase_margin_deg == np.inf


def test_siso_margins_agree_with_python_control():
    ct = pytest.importorskip("control")
    rng = np.random.default_rng(4)
    compared = 0
    while compared < 40:
        n = int(rng.integers(1, 7))
        A = rng.normal(size=(n, n)) - rng.uniform(0, 2) * np.eye(n)
        B = rng.normal(size=(n, 1))
        C = rng.normal(size=(1, n)) * 10 ** rng.uniform(-1, 1.5)
        if np.max(np.linalg.eigvals(A - B @ C).real) >= -1e-6:
            continue
        m = siso_margins(A, B, C)
        gm, pm, _, _, _, _ = ct.stability_margins(ct.ss(A, B, C, 0), returnall=True)
        gm, pm = np.atleast_1d(gm), np.atleast_1d(pm)
        up = min([g for g in gm if g > 1], default=np.inf)
        down = max([g for g in gm if 0 < g < 1], default=0.0)
        pmc = np.min(np.abs(pm)) if pm.size else np.inf
        # python-control finds the crossings by polynomial roots; both are exact to rounding
        assert m.gain_margin_up == pytest.approx(up, rel=1e-6)
        assert m.gain_margin_down == pytest.approx(down, rel=1e-6, abs=1e-12)
        assert m.phase_margin_deg == pytest.approx(pmc, rel=1e-6, abs=1e-6)
        compared += 1


def test_gain_margin_is_the_stability_boundary():
    # the exact factor puts a closed-loop eigenvalue on the imaginary axis (independent check)
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -3.0, -2.5]])
    B, C = np.array([[0.0], [0.0], [1.0]]), np.array([[2.0, 0.0, 0.0]])
    m = siso_margins(A, B, C)
    # closed form: s^3 + 2.5 s^2 + 3 s + 1 + 2k has roots +-j sqrt(3) at k = (2.5 * 3 - 1) / 2
    assert m.gain_margin_up == pytest.approx(3.25, rel=1e-12)
    for factor, stable in ((1 - 1e-7, True), (1 + 1e-7, False)):
        ev = np.linalg.eigvals(A - factor * m.gain_margin_up * B @ C)
        assert bool(ev.real.max() < 0) is stable


def test_grid_margins_approach_the_exact_ones():
    A = np.array([[-1.0, 1, 0], [0, -1, 1], [0, 0, -1]])
    B, C = np.array([[0.0], [0], [1]]), np.array([[4.0, 0.0, 0]])
    w = np.logspace(-2, 2, 4000)
    L = (
        C
        @ np.linalg.solve(1j * w[:, None, None] * np.eye(3) - A, np.broadcast_to(B, (w.size, 3, 1)))
    )[:, 0, 0]
    g, e = loop_margins(w, L), siso_margins(A, B, C)
    # interpolation on a grid of relative spacing 2.3e-3: errors of order spacing^2
    assert g.gain_margin_up == pytest.approx(e.gain_margin_up, rel=1e-4)
    assert g.phase_margin_deg == pytest.approx(e.phase_margin_deg, rel=1e-4)


def test_lqr_state_feedback_has_the_guaranteed_margins():
    rng = np.random.default_rng(7)
    A, B = rng.normal(size=(6, 6)), rng.normal(size=(6, 2))
    K, _, _ = lqr(A, B, np.eye(6), np.eye(2))
    mg = state_feedback_margins(A, B, K)
    # (I + L)^H (I + L) >= I for LQR with R = I: sigma_min >= 1, GM in [1/2, inf), PM >= 60 deg
    assert mg.sigma_min >= 1 - 1e-9
    for lp in mg.loops:
        assert lp.gain_margin_down <= 0.5 and lp.gain_margin_up == np.inf
        assert lp.phase_margin_deg >= 60


def test_return_difference_minimum_is_refined_between_grid_points():
    # one lightly damped mode under a weak gain: L(jw) = (0.3 - 0.05 jw) / (1 - w^2 + 0.002 jw)
    # comes near -1 just above the mode; the closed form on a fine grid is the reference
    A = np.array([[0.0, 1.0], [-1.0, -0.002]])
    B, K = np.array([[0.0], [1.0]]), np.array([[0.3, -0.05]])
    sig, w, _, curve = return_difference_minimum(A, B, K, np.logspace(-2, 2, 50))
    wf = np.linspace(0.5, 2.0, 1_500_001)
    ref = np.abs(1 + (0.3 - 0.05j * wf) / (1 - wf**2 + 0.002j * wf))
    # spacing 1e-6 with curvature O(1): the grid reference is good to ~1e-12
    assert sig == pytest.approx(ref.min(), rel=1e-8)
    assert w == pytest.approx(wf[np.argmin(ref)], rel=1e-5)
    assert sig < curve.min() - 1e-3  # the coarse grid alone misses it
