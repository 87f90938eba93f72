"""The single-mode closed forms compute in double precision also for extended-precision
(``numpy.longdouble``) arguments (mutation kills, review of tests/equivalent_mutants.md).

A ``longdouble`` array holding float64 values is the same input as the float64 array: the
functions convert every argument to float64, so the gains are the float64 arrays of the
float64 call, bit for bit (an argument left unconverted would carry the arithmetic into extended
precision and return longdouble arrays). The gains are also checked against scipy's Riccati
solutions of the same one-mode problems.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.single_mode import kalman_gain, lqr_gain

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)

# omega, zeta, b, c_q, c_qd, weight: a lightly damped mode, weights over four decades
ARGS = {
    "omega": 2.3,
    "zeta": 0.013,
    "b": 0.7,
    "c_q": 1.1,
    "c_qd": 0.37,
    "weight": np.array([0.01, 0.3, 7.0, 90.0]),
}
ORDER = ("omega", "zeta", "b", "c_q", "c_qd", "weight")


def _care_gains(a, transpose):
    """LQR gain (or Kalman gain, by duality) from scipy's Riccati solver, one weight at a time."""
    w, z, b, cq, cqd = (a[k] for k in ORDER[:5])
    A = np.array([[0.0, 1.0], [-(w**2), -2.0 * z * w]])
    B = np.array([[0.0], [b]])
    c = np.array([[cq, cqd]])
    out = []
    for r in a["weight"]:
        if transpose:  # A L = P C^T / theta, P from the dual CARE
            P = sla.solve_continuous_are(A.T, c.T, B @ B.T, np.array([[r]]))
            out.append((P @ c.T / r)[:, 0])
        else:
            P = sla.solve_continuous_are(A, B, c.T @ c, np.array([[r]]))
            out.append((B.T @ P / r)[0])
    return np.array(out)


@pytest.mark.parametrize("fn", [lqr_gain, kalman_gain])
@pytest.mark.parametrize("name", ORDER)
def test_one_extended_precision_argument(fn, name):
    a = dict(ARGS)
    a[name] = np.asarray(ARGS[name], dtype=float).astype(LD)
    got = fn(*(a[k] for k in ORDER))
    ref = fn(*(ARGS[k] for k in ORDER))
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, ref)
    # scipy's Schur-based CARE on a well-conditioned 2-state problem: 1e-8 covers its
    # rounding (the closed forms are accurate to rounding)
    np.testing.assert_allclose(got, _care_gains(ARGS, fn is kalman_gain), rtol=1e-8, atol=1e-10)
