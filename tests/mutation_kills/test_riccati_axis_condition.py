"""Kill tests (docs/mutation.md) for the rounding level of the axis-mode check
(``axis_mode_problem`` in lq/riccati/axis.py): an unobservable mode counts as on the
imaginary axis when its real part is within ``kappa AXIS_TOL ||A||_1``, ``kappa = 1 / |l^H r|``
its eigenvalue condition number (unit left and right eigenvectors).  The threshold must grow
with ``kappa``: on the triangular ``A = [[d, c], [0, -d]]`` (``Q = 0``: every mode
unobservable) the eigenvalue ``d`` has ``r = e_1``, ``l = (2d, c) / sqrt(4 d^2 + c^2)``, so
``kappa = sqrt(4 d^2 + c^2) / (2 d)`` by hand, about ``c / (2 d)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gncrepro.lq.riccati.axis import AXIS_CHECK, axis_mode_problem
from gncrepro.lq.riccati.core import AXIS_TOL


def _problem(d, c):
    return axis_mode_problem("lqr", np.array([[d, c], [0.0, -d]]), np.zeros((2, 2)), 0.0, 1e-15)


def _edge(c):
    """The ``d`` at which ``d = kappa AXIS_TOL ||A||_1`` (``||A||_1 = c + d``), by bisection
    on the closed-form ``kappa``."""
    lo, hi = 1e-300, 1.0
    for _ in range(200):
        d = math.sqrt(lo * hi)
        kappa = math.sqrt(4 * d * d + c * c) / (2 * d)
        lo, hi = (d, hi) if d <= kappa * AXIS_TOL * (c + d) else (lo, d)
    return lo


def test_a_non_normal_pair_within_its_rounding_level_is_on_the_axis():
    """``d = 1e-9``, ``c = 1``: ``kappa = 5e8``, level ``1.1e-6 > d``: both modes reported,
    listed ``", "``-separated; the normal ``diag(d, -d)`` (``kappa = 1``, level ``2.2e-15``) is
    not on the axis."""
    msg = _problem(1e-9, 1.0)
    assert msg is not None and "mode(s) 1e-09+0j, -1e-09+0j on the imaginary axis" in msg
    normal = np.diag([1e-9, -1e-9])
    assert axis_mode_problem("lqr", normal, np.zeros((2, 2)), 0.0, 1e-15) is None


@pytest.mark.parametrize("c", [1e-2, 1e-3])
def test_the_level_is_kappa_times_the_rounding(c):
    """Either side of the closed-form edge (``d*`` about ``c sqrt(AXIS_TOL / 2)``, 3.3e-10 for
    ``c = 0.01``): 20 % inside reported, 20 % outside not (the margin covers the eigenvalue
    solver's rounding of ``l^H r``, relative ``1e-7`` at most here)."""
    d = _edge(c)
    assert d <= AXIS_CHECK  # the other test ("near", relative to the mode's size) passes
    assert _problem(0.8 * d, c) is not None
    assert _problem(1.25 * d, c) is None


def test_the_condition_number_is_each_modes_own_in_any_basis():
    """The same pair beside a mode at -1, in a rotated basis ``U (.) U^T`` (``U`` orthogonal:
    the condition numbers are unchanged, the eigenvectors dense): ``d = 1e-9``, ``c = 1e-2``,
    ``kappa = 5e6``, level about ``1e-8 > d`` (plus the rotation's rounding of the pair,
    ``kappa eps`` = 6e-10): both reported, and not the mode at -1; with ``c = 0`` (normal,
    ``kappa = 1``) none."""
    U, _ = np.linalg.qr(np.random.default_rng(3).standard_normal((3, 3)))

    def rotated(d, c):
        M = np.zeros((3, 3))
        M[0, 0] = -1.0
        M[1:, 1:] = [[d, c], [0.0, -d]]
        return U @ M @ U.T

    msg = axis_mode_problem("lqr", rotated(1e-9, 1e-2), np.zeros((3, 3)), 0.0, 1e-15)
    assert msg is not None and msg.count("e-09+0j") == 2 and "-1+0j" not in msg
    assert axis_mode_problem("lqr", rotated(1e-9, 0.0), np.zeros((3, 3)), 0.0, 1e-15) is None
