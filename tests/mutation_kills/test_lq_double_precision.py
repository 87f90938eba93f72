"""Arguments given in single precision are computed with in double (mutation kills).

The functions convert their array arguments with ``dtype=float``; a float32 argument must
therefore give the float64 result of the same numbers (float32 arithmetic would differ from
it by about 1e-7, here checked to 1e-13), and a batch of any number of leading axes the
result of each plant alone.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.closed_loop_batch import lqg_closed_loops, modal_state_matrices
from gncrepro.lq.lqg_responses import siso_response

F32 = np.float32
TOL = 1e-13  # float64 rounding of the same numbers: equal to the last bits; float32: ~1e-7


def _check_same(got, ref):
    assert got.dtype == ref.dtype and got.dtype.itemsize >= 8
    np.testing.assert_allclose(got, ref, rtol=TOL, atol=0)


def test_modal_state_matrices_in_double():
    w = np.array([[0.3, 1.7, 2.9]], dtype=F32)
    z = np.array([0.013, 0.021, 0.05], dtype=F32)
    _check_same(modal_state_matrices(w, z), modal_state_matrices(w.astype(float), z.astype(float)))
    A = modal_state_matrices(w.astype(float), z.astype(float))[0]
    # the block of mode 2 written out (seed Eq. 1), from the float64 numbers
    wf, zf = float(w[0, 1]), float(z[1])
    np.testing.assert_array_equal(A[2:4, 2:4], [[0.0, 1.0], [-(wf**2), -2.0 * zf * wf]])


def test_lqg_closed_loops_with_two_batch_axes():
    rng = np.random.default_rng(7)
    n = 2
    A_plant = rng.standard_normal((2, 3, n, n))  # batch axes (2, 3): shape[1] != n
    Bu, Cy = rng.standard_normal((n, 1)), rng.standard_normal((1, n))
    F, H = rng.standard_normal((1, n)), rng.standard_normal((n, 1))
    A_K = rng.standard_normal((n, n))
    out = lqg_closed_loops(A_plant, Bu, Cy, F, H, A_K)
    assert out.shape == (2, 3, 2 * n, 2 * n)
    for i in range(2):
        for j in range(3):  # each is the documented block matrix, entries copied exactly
            ref = np.block([[A_plant[i, j], -Bu @ F], [H @ Cy, A_K]])
            np.testing.assert_array_equal(out[i, j], ref)


def test_siso_response_of_a_single_precision_matrix():
    A = np.array([[0.0, 1.0], [-4.3, -0.21]], dtype=F32)
    b, c = np.array([0.0, 1.3]), np.array([0.7, 0.1])
    w = np.array([0.5, 2.07, 8.0])
    got = siso_response(A, b, c, w)
    _check_same(got, siso_response(A.astype(float), b, c, w))
    # and it is C (jwI - A)^-1 B of those numbers, by dense solves (rounding level; 1e-12)
    Af = A.astype(float)
    direct = [c @ np.linalg.solve(1j * x * np.eye(2) - Af, b) for x in w]
    np.testing.assert_allclose(got, direct, rtol=1e-12)
