"""Kill tests (docs/mutation.md) for lq/riccati/sweep.py: the sweeps hand their tolerances to
the one-weight reference solve (``lqr``, ``kalman``), so a tolerance no solution can meet is
refused for the first weight as ``lqr``/``kalman`` refuse it; and a weight whose Hamiltonian
overflows leaves the stacked path alone (the other weights stay on it, as the module documents:
only a weight that leaves the common path is solved again by the reference).
"""

import numpy as np
import pytest

from gncrepro.lq.riccati import RiccatiError, kalman, lqr, sweep
from gncrepro.lq.riccati.sweep import kalman_sweep, lqr_sweep

A = np.array([[0.0, 1.0], [-2.0, -0.3]])
B = np.array([[0.0], [1.0]])
Q = np.diag([1.0, 0.5])
C = np.array([[1.0, 0.0]])

# Each tolerance at 1e-300: the solution's residual (1e-17), error bound (1e-14) and last
# Newton correction (1e-16) are rounding-level, never below 1e-300; the defaults (1e-10, 1e-4,
# 1e-6) pass them.
TIGHT = [
    ("residual_tol", "exceeds the bound 1.0e-300"),
    ("error_tol", "exceeds error_tol = 1.0e-300"),
    ("correction_tol", r"\(bound 1.0e-300\)"),
]


@pytest.mark.parametrize(("tol", "message"), TIGHT)
def test_lqr_sweep_hands_its_tolerances_to_lqr(tol, message):
    with pytest.raises(RiccatiError, match=message):
        lqr(A, B, Q, np.eye(1), **{tol: 1e-300})  # the reference itself refuses it
    with pytest.raises(RiccatiError, match=message):
        lqr_sweep(A, B, Q, [1.0, 2.0], **{tol: 1e-300})


@pytest.mark.parametrize(("tol", "message"), TIGHT)
def test_kalman_sweep_hands_its_tolerances_to_kalman(tol, message):
    with pytest.raises(RiccatiError, match=message):
        kalman(A, B, C, 1.0, np.eye(1), **{tol: 1e-300})
    with pytest.raises(RiccatiError, match=message):
        kalman_sweep(A, B, C, 1.0, [1.0, 2.0], **{tol: 1e-300})


@pytest.mark.filterwarnings("ignore:overflow:RuntimeWarning", "ignore:invalid value:RuntimeWarning")
def test_an_overflowing_weight_leaves_the_stacked_path_alone(monkeypatch):
    """``w = 1e-310``: ``G = B B^T / w`` overflows to ``inf``, so that weight's Hamiltonian is
    not finite and the reference solves it (and refuses it: scipy's "must not contain infs").
    The finite weights before it stay on the stacked path: ``lqr`` is called for the first
    weight and the overflowing one only, not for every weight."""
    calls = []

    def counted(*args, **kwargs):
        calls.append(float(args[3][0, 0]))
        return lqr(*args, **kwargs)

    monkeypatch.setattr(sweep, "lqr", counted)
    with pytest.raises(ValueError, match="infs or NaNs"):
        lqr_sweep(A, B, Q, [1.0, 2.0, 3.0, 1e-310])
    assert calls == [1.0, 1e-310]
