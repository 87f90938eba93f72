"""Real arguments in extended precision (``numpy.longdouble``) give the double-precision results
(mutation kills, review of tests/equivalent_mutants.md).

The frequency-domain functions convert ``omega`` and the gains to float64 before any
arithmetic, so a ``longdouble`` array holding float64 values is the same input as the float64
array: the same complex128 result (numpy's ``linalg`` has no extended-precision kernels, so an
unconverted ``longdouble`` grid would reach ``solve``/``cond`` as complex256 and be refused,
and an unconverted ``longdouble`` gain would make the result complex256). The results are also
checked against the transfer functions solved one frequency at a time.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq.lqg_asymptotes import low_gain_asymptote
from gncrepro.lq.lqg_closed_loop import eq30_rounding_bound
from gncrepro.lq.lqg_responses import plant_responses
from gncrepro.models.modal import modal_model

LD = np.longdouble
W = np.array([0.4, 1.3, 2.6, 5.0])
F = np.array([[0.4, 0.9, -0.3, 0.6]])
H = np.array([[0.5], [1.1], [0.2], [0.7]])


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


def _tf(C, A, B, x):
    return (C[:1] @ np.linalg.solve(1j * x * np.eye(A.shape[0]) - A, B[:, :1]))[0, 0]


def test_plant_responses_of_a_longdouble_grid():
    m = _model()
    got = plant_responses(m, W.astype(LD))
    ref = plant_responses(m, W)
    for key, (C, B) in {
        "g_zw": (m.Cz, m.Bw),
        "g_zu": (m.Cz, m.Bu),
        "g_yw": (m.Cy, m.Bw),
        "g_yu": (m.Cy, m.Bu),
    }.items():
        assert got[key].dtype == np.complex128
        # the longdouble values are the float64 ones: the same computation, bit for bit
        np.testing.assert_array_equal(got[key], ref[key])
        direct = np.array([_tf(C, m.A, B, x) for x in W])
        # two backward-stable solves of the same well-conditioned systems: rounding level
        np.testing.assert_allclose(got[key], direct, rtol=1e-12)


def test_eq30_bound_of_a_longdouble_grid():
    m = _model()
    g = plant_responses(m, W)
    K = np.array([0.7 - 0.2j, -1.1 + 0.4j, 0.3 + 0.9j, 2.0 - 1.0j])  # any compensator values
    got = eq30_rounding_bound(m, F, H, W.astype(LD), g, K)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, eq30_rounding_bound(m, F, H, W, g, K))


def test_low_gain_asymptote_of_a_longdouble_gain():
    m = _model()
    for form in ("eq25", "eq26"):
        for dominant_only in (False, True):
            got = low_gain_asymptote(m, F.astype(LD), W, dominant_only=dominant_only, form=form)
            ref = low_gain_asymptote(m, F, W, dominant_only=dominant_only, form=form)
            assert got.dtype == np.complex128
            np.testing.assert_array_equal(got, ref)
    # eq26 in full: F (jwI - A)^-1 Bw / Cy (jwI - A)^-1 Bw, one solve per frequency
    direct = np.array([_tf(F, m.A, m.Bw, x) / _tf(m.Cy, m.A, m.Bw, x) for x in W])
    # ratios of rounding-level solves of well-conditioned systems
    np.testing.assert_allclose(low_gain_asymptote(m, F.astype(LD), W), direct, rtol=1e-11)
