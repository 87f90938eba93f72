"""``eq30_rounding_bound`` is the documented first-order bound, evaluated here with
``numpy.linalg.cond`` at each frequency and the closed loop ``[[A, -Bu F], [H Cy, A_K]]``
built by hand (mutation kills).  The model has two disturbances and two performance outputs
(the closed loop uses the first of each)."""

from __future__ import annotations

import numpy as np

from gncrepro.lq.lqg_closed_loop import closed_loop_response, eq30_rounding_bound
from gncrepro.lq.lqg_responses import plant_responses
from gncrepro.models.modal import modal_model

W = np.array([0.4, 1.3, 2.6, 5.0])


def _model():
    return modal_model(
        [1.0, 3.0],
        [0.02, 0.04],
        [1.0, 0.5],
        b_w=[[0.3, 1.0], [1.0, -0.6]],
        c_zq=[[1.0, 0.8], [0.2, 0.5]],
        c_yq=[0.3, 0.1],
        c_yqd=[1.0, 0.8],
    )


F = np.array([[0.4, 0.9, -0.3, 0.6]])
H = np.array([[0.5], [1.1], [0.2], [0.7]])


def _tf(C, A, B, x):
    return (C[:1] @ np.linalg.solve(1j * x * np.eye(A.shape[0]) - A, B[:, :1]))[0, 0]


def test_bound_is_the_documented_formula():
    m = _model()
    A_K = m.A - m.Bu @ F - H @ m.Cy
    Acl = np.block([[m.A, -m.Bu @ F], [H @ m.Cy, A_K]])
    g = {
        "g_zw": np.array([_tf(m.Cz, m.A, m.Bw, x) for x in W]),
        "g_zu": np.array([_tf(m.Cz, m.A, m.Bu, x) for x in W]),
        "g_yw": np.array([_tf(m.Cy, m.A, m.Bw, x) for x in W]),
        "g_yu": np.array([_tf(m.Cy, m.A, m.Bu, x) for x in W]),
    }
    K = np.array([0.7 - 0.2j, -1.1 + 0.4j, 0.3 + 0.9j, 2.0 - 1.0j])  # any compensator values
    det = g["g_zw"] * g["g_yu"] - g["g_zu"] * g["g_yw"]
    num, den = g["g_zw"] + det * K, 1 + g["g_yu"] * K
    cancel = (np.abs(g["g_zw"]) + np.abs(det * K)) / np.abs(num) + (
        1 + np.abs(g["g_yu"] * K)
    ) / np.abs(den)

    def cond(M):
        return np.array([np.linalg.cond(1j * x * np.eye(M.shape[0]) - M) for x in W])

    ref = cancel * (1 + cond(m.A) + cond(A_K)) + cond(Acl)
    got = eq30_rounding_bound(m, F, H, W, g, K)
    # condition numbers (SVDs) and ratios of the same numbers: rounding level; 1e-10
    np.testing.assert_allclose(got, ref, rtol=1e-10)


def test_closed_loop_response_uses_the_first_disturbance_and_output():
    m = _model()
    A_K = m.A - m.Bu @ F - H @ m.Cy
    Acl = np.block([[m.A, -m.Bu @ F], [H @ m.Cy, A_K]])
    Bcl = np.vstack([m.Bw[:, :1], np.zeros((4, 1))])
    Ccl = np.hstack([m.Cz[:1], np.zeros((1, 4))])
    ref = [_tf(Ccl, Acl, Bcl, x) for x in W]
    # 8x8 dense solves away from the closed-loop poles: rounding level; 1e-10
    np.testing.assert_allclose(closed_loop_response(m, F, H, W), ref, rtol=1e-10)


def test_plant_responses_are_the_first_columns_and_rows():
    m = _model()
    g = plant_responses(m, W)
    pairs = {"g_zw": (m.Cz, m.Bw), "g_zu": (m.Cz, m.Bu), "g_yw": (m.Cy, m.Bw), "g_yu": (m.Cy, m.Bu)}
    for key, (C, Bm) in pairs.items():
        # 4x4 dense solves away from the poles: rounding level; 1e-10
        np.testing.assert_allclose(g[key], [_tf(C, m.A, Bm, x) for x in W], rtol=1e-10)
