"""Kill tests (docs/mutation.md) for the residual and its normalisation
(``residual_matrix``, ``normalised_residual`` in lq/riccati/core.py) against the residual
worked out by hand on small integer (or dyadic) matrices, where every product is exact, and on
the edge cases of the normalisation (``P = 0``, a zero scale, a scale below 1).
"""

import math

import numpy as np
import pytest

from gncrepro.lq.riccati.core import fro_norm, normalised_residual, residual_matrix

A = np.array([[1.0, 2.0], [3.0, 4.0]])
BS = np.array([[1.0], [0.0]])
Q = np.array([[1.0, 0.0], [0.0, 2.0]])
P = np.array([[2.0, 1.0], [1.0, 3.0]])
# by hand: P A = [[5, 8], [10, 14]], A^T P = [[5, 10], [8, 14]], P Bs = [2, 1]^T,
# P G P = [[4, 2], [2, 1]]; Res = A^T P + P A + Q - P G P
RES = np.array([[7.0, 16.0], [16.0, 29.0]])
NRES = math.sqrt(49 + 256 + 256 + 841)  # ||Res||_F
NQ, NA, NP, NPGP = math.sqrt(5), math.sqrt(30), math.sqrt(15), 5.0  # ||Q||, ||A||, ||P||, ||PGP||


@pytest.mark.parametrize("cached", [False, True])
def test_residual_and_its_normalisations_by_hand(cached):
    """``r = ||Res|| / (||Q|| + 2 ||A|| ||P|| + ||P G P||)``, ``r_p = ||Res|| / ||P||``; the
    cached norms, when given, are the same numbers (``rtol = 1e-15``: a few roundings of
    numbers of order 1)."""
    kw = {"norm_q": fro_norm(Q), "norm_a": fro_norm(A)} if cached else {}
    res, r, r_p = residual_matrix(A, BS, Q, P, **kw)
    np.testing.assert_array_equal(res, RES)  # exact: small integers
    assert r == pytest.approx(NRES / (NQ + 2 * NA * NP + NPGP), rel=1e-15, abs=0)
    assert r_p == pytest.approx(NRES / NP, rel=1e-15, abs=0)


def test_small_problem_whose_scale_is_below_one():
    """``A``, ``Bs``, ``P`` scaled by 1/8 and ``Q`` by 1/64 (exact): by hand ``A^T P + P A + Q
    = [[11, 18], [18, 30]] / 64`` and ``P G P = [[4, 2], [2, 1]] / 4096``; the scale ``||Q|| +
    2 ||A|| ||P|| + ||P G P||`` is below 1 and still divides."""
    s = 0.125
    res, r, r_p = residual_matrix(s * A, s * BS, s * s * Q, s * P)
    lin = np.array([[11.0, 18.0], [18.0, 30.0]]) / 64.0
    pgp = np.array([[4.0, 2.0], [2.0, 1.0]]) / 4096.0
    np.testing.assert_array_equal(res, lin - pgp)
    nres = np.linalg.norm(lin - pgp)
    scale = s * s * NQ + 2 * (s * NA) * (s * NP) + NPGP * s**4
    assert scale < 1.0
    assert r == pytest.approx(nres / scale, rel=1e-14, abs=0)
    assert r_p == pytest.approx(nres / (s * NP), rel=1e-14, abs=0)


def test_zero_solution_and_zero_weight():
    """``P = 0`` with ``Q = 0``: the residual is 0 and so is ``r`` (no 0/0), ``r_p = inf``;
    ``P = 0`` with ``Q != 0``: ``Res = Q``, ``r = ||Q|| / ||Q|| = 1``, ``r_p = inf``."""
    zero = np.zeros((2, 2))
    res, r, r_p = residual_matrix(A, BS, zero, zero)
    np.testing.assert_array_equal(res, zero)
    assert r == 0.0 and r_p == math.inf
    res, r, r_p = residual_matrix(A, BS, Q, zero)
    np.testing.assert_array_equal(res, Q)
    assert r == 1.0 and r_p == math.inf


def test_normalised_residual_formula():
    """The formula on numbers (``2 ||A|| ||P||`` with factor 2; no scale: the norm itself)."""
    assert normalised_residual(6.0, 1.0, 2.0, 0.5, 3.0) == (6.0 / 6.0, 6.0 / 0.5)
    assert normalised_residual(6.0, 0.0, 0.0, 0.0, 0.0) == (6.0, math.inf)
    assert normalised_residual(0.25, 0.5, 0.0, 0.0, 0.0) == (0.5, math.inf)
