"""Kill tests (docs/mutation.md) for the extended refinement itself (lq/riccati/extended.py:
``extended_refine``, ``polish``) in balanced coordinates, from a perturbed start, against a
closed form.

The double integrator with ``Q = I``, ``R = 4``: ``P = [[sqrt 5, 2], [2, 2 sqrt 5]]`` (by hand:
``p12^2 / 4 = 1``, ``p22^2 / 4 = 2 p12 + 1``, ``p11 = p12 p22 / 4``), closed loop ``s^2 +
(sqrt 5 / 2) s + 1/2``, spectral abscissa ``-sqrt 5 / 4``.  Balanced by ``d = (2, 1/2)``
(powers of two: exact).
"""

import numpy as np
import pytest

from gncrepro.lq.lyapunov import SchurLyapunov
from gncrepro.lq.riccati.extended import EXTENDED_STEPS, extended_refine, polish

A = np.array([[0.0, 1.0], [0.0, 0.0]])
B = np.array([[0.0], [1.0]])
Q = np.eye(2)
R = np.array([[4.0]])
S5 = np.sqrt(5.0)
P_STAR = np.array([[S5, 2.0], [2.0, 2.0 * S5]])
ALPHA = -S5 / 4.0
D = np.array([2.0, 0.5])
DD = np.outer(D, D)
AB = A * (D[:, None] / D[None, :])
BB = D[:, None] * B
BSB = BB / 2.0  # B R^-1/2, balanced
QB = Q / DD


def _start():
    E = 1e-9 * np.array([[1.0, -2.0], [-2.0, 3.0]])
    Pb0 = P_STAR / DD + E
    return Pb0, SchurLyapunov((AB - BSB @ (BSB.T @ Pb0)).T)


def test_extended_refine_converges_to_the_closed_form():
    """From a start 1e-9 off: the caller's ``P = dd * Pb`` within 4 ulps of the closed form,
    its exact residual at rounding level, a positive bound at the rounding level, at least two
    steps (quadratic convergence from 1e-9: 1e-18 after two, below ``eps``), the last step's
    correction and abscissa move at rounding level."""
    Pb0, lyap = _start()
    Pb, res, bound, steps, corr, drift = extended_refine(AB, BB, BSB, QB, R, Pb0, lyap, DD)
    np.testing.assert_allclose(Pb * DD, P_STAR, rtol=4 * np.finfo(float).eps, atol=0)
    # the exact residual of a P within ulps of the solution: a few ulps of the terms (|Qb| = 4)
    assert np.abs(res).max() <= 1e-14
    assert 0.0 < bound <= 1e-14
    assert 2 <= steps <= EXTENDED_STEPS
    assert 0.0 <= corr <= 1e-14
    assert 0.0 <= drift <= 1e-12 * abs(ALPHA)


def test_polish_forms_the_schur_form_when_not_given_and_counts_the_steps():
    """``polish`` with no Schur form builds that of the closed loop at ``Pb`` (so it is the
    refinement with that form, to the bit), adds its steps to the double refinement's and
    reports its own last correction (not the double one) once it took a step."""
    Pb0, lyap = _start()
    want = extended_refine(AB, BB, BSB, QB, R, Pb0, lyap, DD)
    Pb, corr, steps, bound, res_b, drift = polish(AB, BSB, QB, Pb0, None, D, (B, R), 2, 0.125)
    assert Pb.tobytes() == want[0].tobytes() and res_b.tobytes() == want[1].tobytes()
    assert bound == want[2] and drift == want[5]
    assert steps == 2 + want[3] and corr == want[4] != 0.125
    again = polish(AB, BSB, QB, Pb0, lyap, D, (B, R), 2, 0.125)
    assert again[0].tobytes() == want[0].tobytes()


def test_one_step_reports_how_far_it_moved_the_closed_loop_abscissa(monkeypatch):
    """With one extended step allowed, from a start 1e-3 off: ``drift`` is ``|alpha(P1) -
    alpha(P0)|``, the spectral abscissae of ``A - G P`` before and after the step (numpy's
    eigenvalues of the balanced closed loop, the same spectrum as the caller's; ``rtol =
    1e-12``: the same eigenvalue problems), and the correction is that step's relative size."""
    from gncrepro.lq.riccati import extended

    monkeypatch.setattr(extended, "EXTENDED_STEPS", 1)
    Pb0 = P_STAR / DD + 1e-3 * np.array([[1.0, -2.0], [-2.0, 3.0]])
    lyap = SchurLyapunov((AB - BSB @ (BSB.T @ Pb0)).T)
    Pb, res, bound, steps, corr, drift = extended_refine(AB, BB, BSB, QB, R, Pb0, lyap, DD)

    def alpha(P):
        return np.linalg.eigvals(AB - BSB @ (BSB.T @ P)).real.max()

    assert steps == 1
    assert drift == pytest.approx(abs(alpha(Pb) - alpha(Pb0)), rel=1e-12)
    assert drift > 1e-6  # a 1e-3 start moves it
    dP = Pb - Pb0
    assert corr == pytest.approx(np.linalg.norm(dP) / np.linalg.norm(Pb), rel=1e-12)


def test_drift_at_exactly_the_tolerance_is_accepted():
    """``drift <= DRIFT_TOL |alpha|`` passes (inclusive)."""
    from gncrepro.lq.riccati.extended import DRIFT_TOL, drifting
    from gncrepro.lq.riccati.verify import RiccatiInfo

    info = RiccatiInfo(1e-16, 1e-16, 1e-16, 3, -1.0, 1.0, "schur", 1e-16, 1e-12)
    assert drifting("care", info, DRIFT_TOL * 1.0) is None
    assert drifting("care", info, np.nextafter(DRIFT_TOL, 1.0)).startswith("care: the solution")


def test_extended_precision_is_used_only_where_longdouble_is_wider(monkeypatch):
    """Where ``longdouble`` is ``double`` (its epsilon that of double) it is not used; with
    x86's 64-bit mantissa (epsilon 2^-63) it is."""
    from gncrepro.lq.riccati import extended

    monkeypatch.setattr(extended, "_EPS_LD", extended._EPS)
    assert extended.extended_available() is False
    monkeypatch.setattr(extended, "_EPS_LD", 2.0**-63)
    assert extended.extended_available() is True
