"""The least gain on a fibre in closed form (gncrepro.lq.poles.gain.least_gain_on_fibre).

``A = diag(-1, -3)``, ``B = R = I``: the Riccati solution is ``P = K`` and
``Q = P^2 - A P - P A``; the weights with the poles ``{-2, -5}`` are those with
``A - P = U diag(-2, -5) U^T`` (``U`` a rotation by ``theta``), a one-parameter fibre. By the
Hoffman-Wielandt inequality ``||P||_F = ||A - U diag(-2, -5) U^T||_F`` is least for the
matched ordering (``theta = 0``): ``P = diag(1, 2)``, ``||K||_F = sqrt(5)``, with
``Q = diag(3, 16) >= 0``. From a rotated start the Barzilai-Borwein descent with Gauss-Newton
corrections converges superlinearly on this smooth one-parameter problem: ten steps reach the
minimum to rounding.
"""

import numpy as np
import pytest

from gncrepro.lq.poles.gain import least_gain_on_fibre

A = np.diag([-1.0, -3.0])
LAM = np.array([-2.0, -5.0])


def _start(theta):
    c, s = np.cos(theta), np.sin(theta)
    U = np.array([[c, -s], [s, c]])
    P = A - U @ np.diag(LAM) @ U.T
    return P @ P - A @ P - P @ A


@pytest.mark.parametrize("theta", [0.1, 0.3, 0.5])
def test_descent_reaches_the_hoffman_wielandt_minimum(theta):
    Q0 = _start(theta)
    assert np.linalg.eigvalsh(Q0).min() > 0.1  # an admissible start, Q0 > 0
    Q, info = least_gain_on_fibre(
        A, np.eye(2), np.eye(2), LAM.astype(complex), Q0, max_steps=10, rtol=1e-10
    )
    # the start's gain ||A - U diag U^T||_F is above the minimum; the descent reaches it
    assert info["gain_norm_start"] > np.sqrt(5) + 1e-3
    assert info["gain_norm"] == pytest.approx(np.sqrt(5), abs=1e-12)
    # and the weight there is the closed form diag(3, 16)
    np.testing.assert_allclose(Q, np.diag([3.0, 16.0]), atol=1e-9)
