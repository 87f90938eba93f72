"""The exact one-mode LQR/Kalman formulas of ``gncrepro.lq.single_mode`` checked independently
(mutation kills):

- the closed-loop poles against ``numpy.linalg.eigvals(A - B K)`` with ``K`` from
  ``scipy.linalg.solve_continuous_are`` (seed Eqs. 3-6 for one mode of Eq. 1), over a grid of
  weights that has both complex and real (overdamped) pairs, broadcast over two axes;
- the gains broadcast over arguments of different shapes against the gains point by point;
- single-precision arguments computed in double (the ``dtype=float`` conversions);
- the refusals of ``omega <= 0``, ``zeta < 0``, ``rho <= 0`` by name;
- the unweighted undamped mode (``c_q = c_qd = 0``, ``zeta = 0``): no floating-point warning.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.single_mode import (
    _pair,
    closed_loop_coefficients,
    closed_loop_poles,
    kalman_gain,
    lqr_gain,
)

F32 = np.float32


def _care_gain(omega, zeta, b, c_q, c_qd, rho):
    A = np.array([[0.0, 1.0], [-(omega**2), -2.0 * zeta * omega]])
    B = np.array([[0.0], [b]])
    c = np.array([[c_q, c_qd]])
    P = sla.solve_continuous_are(A, B, c.T @ c, np.array([[rho]]))
    return A, B, (B.T @ P / rho)[0]


def test_poles_over_a_two_axis_grid_match_the_riccati_solve():
    omega, zeta, b, c_q, c_qd = 1.3, 0.02, 0.8, 1.0, 0.6
    rho = np.array([[1e-4, 1e-2], [1.0, 1e2]])[:, None, :] * np.array([1.0, 3.0, 0.2])[:, None]
    rho = rho.reshape(2, 3, 2)[:, :, 0]  # shape (2, 3)
    p = closed_loop_poles(omega, zeta, b, c_q, c_qd, rho)
    assert p.shape == (2, 3, 2) and p.dtype == complex
    n_real = 0
    for idx in np.ndindex(rho.shape):
        A, B, K = _care_gain(omega, zeta, b, c_q, c_qd, rho[idx])
        ref = np.linalg.eigvals(A - B @ K[None])
        got = p[idx]
        # scipy's CARE and eigvals on a 2x2 system: 1e-7 relative to the pole magnitudes
        # (the CARE residual of scipy at these weights is about 1e-10 relative)
        scale = np.abs(ref).max()
        if np.all(ref.imag == 0):
            n_real += 1
            assert np.all(got.imag == 0)  # a real pair is returned real
            # documented order: the root nearer the origin first
            assert abs(got[0]) <= abs(got[1])
            np.testing.assert_allclose(
                np.sort(got.real), np.sort(ref.real), rtol=0, atol=1e-7 * scale
            )
        else:
            assert got[0].imag > 0 > got[1].imag  # larger imaginary part first
            np.testing.assert_allclose(
                np.sort_complex(got), np.sort_complex(ref), rtol=0, atol=1e-7 * scale
            )
    assert 0 < n_real < rho.size  # both branches are exercised


def test_real_pair_at_one_point():
    """A scalar call in the overdamped regime: two real poles, nearer one first."""
    omega, zeta, b, c_q, c_qd, rho = 1.0, 0.5, 1.0, 1.0, 3.0, 0.1
    p = closed_loop_poles(omega, zeta, b, c_q, c_qd, rho)
    A, B, K = _care_gain(omega, zeta, b, c_q, c_qd, rho)
    ref = np.sort(np.linalg.eigvals(A - B @ K[None]).real)[::-1]  # nearer the origin first
    assert p.shape == (2,) and np.all(p.imag == 0)
    # 2x2 CARE: 1e-8 relative
    np.testing.assert_allclose(p.real, ref, rtol=1e-8)


def test_gains_broadcast_over_arguments_of_different_shapes():
    zeta = np.array([0.0, 0.01, 0.3])  # only the damping is an array
    K = lqr_gain(2.0, zeta, 1.0, 1.0, 0.5, 0.1)
    L = kalman_gain(2.0, zeta, 1.0, 1.0, 0.5, 0.1)
    assert K.shape == (3, 2) and L.shape == (3, 2)
    for i, z in enumerate(zeta):
        _, _, Kr = _care_gain(2.0, z, 1.0, 1.0, 0.5, 0.1)
        # scipy's CARE: 1e-8 relative
        np.testing.assert_allclose(K[i], Kr, rtol=1e-8)
        np.testing.assert_allclose(K[i], lqr_gain(2.0, z, 1.0, 1.0, 0.5, 0.1), rtol=1e-15)
        np.testing.assert_allclose(L[i], kalman_gain(2.0, z, 1.0, 1.0, 0.5, 0.1), rtol=1e-15)


@pytest.mark.parametrize(
    ("x", "y"),
    [
        (1.5, np.array([1.0, 2.0, 3.0])),
        (np.array([1.0, 2.0]), -0.5),
        (2.0, 3.0),
        (np.ones((2, 1)), np.arange(3.0)),
    ],
)
def test_pair_is_the_stack_of_the_broadcast_arrays(x, y):
    # documented in its docstring: np.stack(np.broadcast_arrays(x, y), axis=-1)
    ref = np.stack(np.broadcast_arrays(x, y), axis=-1)
    got = _pair(x, y)
    assert got.shape == ref.shape
    np.testing.assert_array_equal(got, ref)


def test_single_precision_arguments_are_computed_in_double():
    args32 = [F32(x) for x in (1.7, 0.013, 0.9, 1.1, 0.37, 0.011)]
    args64 = [float(x) for x in args32]  # the same numbers
    for f in (closed_loop_coefficients, lqr_gain, kalman_gain, closed_loop_poles):
        got, ref = f(*args32), f(*args64)
        for g, r in zip(
            got if isinstance(got, tuple) else [got],
            ref if isinstance(ref, tuple) else [ref],
            strict=True,
        ):
            g, r = np.asarray(g), np.asarray(r)
            assert g.dtype.itemsize >= 8
            # float64 arithmetic on the same numbers: equal to rounding (float32 would be 1e-7)
            np.testing.assert_allclose(g, r, rtol=1e-14, atol=0)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(omega=0.0), r"^omega must be > 0"),
        (dict(zeta=-0.01), r"^zeta must be >= 0"),
        (dict(rho=0.0), r"^rho must be > 0"),
    ],
)
def test_bad_parameters_are_refused_by_name(kwargs, message):
    args = dict(omega=2.0, zeta=0.01, b=1.0, c_q=1.0, c_qd=0.5, rho=0.1) | kwargs
    with pytest.raises(ValueError, match=message):
        closed_loop_coefficients(**args)


def test_unweighted_undamped_mode_raises_no_warning():
    """``c_q = c_qd = 0``, ``zeta = 0``: no control is needed (``a0 = omega^2``, ``a1 = 0``); the
    ``0 / 0`` of the rate correction is computed under ``errstate``, so no warning escapes."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a0, a1, da0, _ = closed_loop_coefficients(2.0, 0.0, 1.0, 0.0, 0.0, 0.1)
        _ = closed_loop_coefficients(np.array([2.0, 3.0]), 0.0, 1.0, 0.0, 0.0, 0.1)
    assert (a0, a1, da0) == (4.0, 0.0, 0.0)  # exact: sqrt(16), sqrt(0), 0 / 8
