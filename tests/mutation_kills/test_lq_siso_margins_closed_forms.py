"""``siso_margins`` on ``L(s) = k / (s (s + 1) (s + 2))``, whose margins are closed forms
(mutation kills): the phase crossover is at ``w = sqrt(2)`` with ``L = -k / 6`` (gain margin
``6 / k``), the gain crossover solves ``w^2 (1 + w^2) (4 + w^2) = k^2`` (found here by
``scipy.optimize.brentq``), and the closed loop ``s^3 + 3 s^2 + 2 s + k`` is stable for
``k < 6`` (Routh).  The phase margin is also compared with python-control's."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize

from gncrepro.lq.loop_margins import siso_margins

A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, -2.0, -3.0]])  # s^3 + 3 s^2 + 2 s
B = np.array([[0.0], [0.0], [1.0]])


@pytest.mark.parametrize("k", [2.0, 0.75])
def test_margins_of_a_type_one_third_order_loop(k):
    C = np.array([[k, 0.0, 0.0]])
    m = siso_margins(A, B, C)
    assert m.stable is True
    # closed forms, located by the code's root refinement: 1e-9 relative covers it
    assert m.gain_margin_up == pytest.approx(6.0 / k, rel=1e-9)
    assert m.omega_gain_margin_up == pytest.approx(np.sqrt(2.0), rel=1e-9)
    assert m.gain_margin_down == 0.0 and m.omega_gain_margin_down is None
    np.testing.assert_allclose(m.phase_crossover_w, [np.sqrt(2.0)], rtol=1e-9)
    wc = scipy.optimize.brentq(lambda w: w**2 * (1 + w**2) * (4 + w**2) - k**2, 1e-3, 10.0)
    np.testing.assert_allclose(m.gain_crossover_w, [wc], rtol=1e-9)
    Lc = k / (1j * wc * (1j * wc + 1) * (1j * wc + 2))
    assert m.phase_margin_deg == pytest.approx(180.0 - abs(np.degrees(np.angle(Lc))), rel=1e-9)


def test_against_python_control():
    """(Slow: python-control's import, seconds, is paid here; the mutation run leaves this test
    out, the closed-form one above is the kill test.)"""
    import control

    k = 2.0
    C = np.array([[k, 0.0, 0.0]])
    m = siso_margins(A, B, C)
    gm, pm, _, _, _, _ = control.stability_margins(control.ss(A, B, C, 0))
    # python-control's margins from its own frequency response: 1e-6 relative
    assert (m.gain_margin_up, m.phase_margin_deg) == pytest.approx((gm, pm), rel=1e-6)


def test_an_unstable_closed_loop_has_no_margins():
    m = siso_margins(A, B, np.array([[10.0, 0.0, 0.0]]))  # k = 10 > 6: unstable
    assert m.stable is False
    assert np.isnan([m.gain_margin_up, m.gain_margin_down, m.phase_margin_deg]).all()


def test_one_dimensional_b_and_c_are_the_column_and_the_row():
    C = np.array([[2.0, 0.0, 0.0]])
    # documented shapes (n, 1) or (n,) for B, (1, n) or (n,) for C: the same loop
    assert siso_margins(A, B.ravel(), C.ravel()).to_dict() == siso_margins(A, B, C).to_dict()


def test_unstable_loop_lists_no_crossings():
    m = siso_margins(A, B, np.array([[10.0, 0.0, 0.0]]))
    assert m.gain_crossover_w == [] and m.phase_crossover_w == []


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((np.ones((3, 2)), B, [[1.0, 0.0, 0.0]]), r"^A must be square"),
        ((A, np.ones((4, 1)), [[1.0, 0.0, 0.0]]), r"^B must have 3 rows"),
        ((A, np.ones(4), [[1.0, 0.0, 0.0]]), r"^B must have 3 rows"),
        ((A, B, [[1.0, 0.0, 0.0, 0.0]]), r"^C must have 3 columns"),
        ((A, B, [1.0, 0.0, 0.0, 0.0]), r"^C must have 3 columns"),
    ],
)
def test_siso_margins_names_the_bad_argument(args, message):
    with pytest.raises(ValueError, match=message):
        siso_margins(*args)
