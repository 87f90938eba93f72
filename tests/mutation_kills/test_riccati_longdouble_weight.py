"""Kill tests (docs/mutation.md) for the extended-precision residual of the refinement
(lq/riccati/extended.py: ``_LongDouble.residual`` and ``_LongDouble.weight``): the residual
against the exact rational one (``fractions.Fraction``) far from a solution, and the weight's
parts, the rounding of the residual to double (``|res| (1 + eps)``) and the extended rounding of
its terms, written out from the class's description.
"""

from fractions import Fraction

import numpy as np
import pytest

from gncrepro.lq.riccati import extended

pytestmark = pytest.mark.skipif(
    not extended.extended_available(), reason="longdouble is double here"
)

RNG = np.random.default_rng(2512)
N, M = 3, 2
A = RNG.standard_normal((N, N))
B = RNG.standard_normal((N, M))
Q = np.eye(N) + 0.1 * np.ones((N, N))
R = np.array([[2.0, 0.3], [0.3, 0.7]])
P = RNG.standard_normal((N, N))
P = 0.5 * (P + P.T)  # a symmetric P far from the solution: the residual is O(1), not rounding

EPS = float(np.finfo(float).eps)
EPS_LD = float(np.finfo(np.longdouble).eps)


def _fr(X):
    return [[Fraction(float(x)) for x in row] for row in np.atleast_2d(X)]


def _mul(X, Y):
    return [[sum((X[i][k] * Y[k][j] for k in range(len(Y))), Fraction(0))
             for j in range(len(Y[0]))] for i in range(len(X))]  # fmt: skip


def _exact_residual(P):
    """``A^T P + P A + Q - P B R^-1 B^T P`` in rationals (``R^-1`` of the 2 x 2 by its
    adjugate), symmetrised."""
    Af, Bf, Qf, Pf = _fr(A), _fr(B), _fr(Q), _fr(P)
    (a, b), (c, d) = _fr(R)
    det = a * d - b * c
    Ri = [[d / det, -b / det], [-c / det, a / det]]
    PA, PB = _mul(Pf, Af), _mul(Pf, Bf)
    PGP = _mul(_mul(PB, Ri), [list(r) for r in zip(*PB, strict=True)])
    res = [[PA[j][i] + PA[i][j] + Qf[i][j] - PGP[i][j] for j in range(N)] for i in range(N)]
    return np.array([[float((res[i][j] + res[j][i]) / 2) for j in range(N)] for i in range(N)])


def test_longdouble_residual_is_the_exact_one_far_from_a_solution():
    """Far from a solution (residual O(1)) the longdouble residual rounded to double equals the
    exact one to within the extended rounding of its terms (``1e-15`` of their size: the
    extended rounding is ``(2n + 2m + 6) eps_ld = 1.7e-18`` of them, the final rounding half an
    ulp of the residual; a residual off by a factor would be off by O(1))."""
    got = extended._LongDouble(A, B, Q, R).residual(P)
    want = _exact_residual(P)
    PB = np.abs(P) @ np.abs(B)
    terms = 2 * np.abs(P) @ np.abs(A) + np.abs(Q) + PB @ np.abs(np.linalg.inv(R)) @ PB.T
    assert np.abs(want).max() > 0.1  # the test's premise: far from a solution
    assert (np.abs(got - want) <= 1e-15 * terms).all()
    np.testing.assert_array_equal(got, got.T)  # symmetrised


def test_longdouble_weight_is_the_rounding_to_double_plus_the_extended_rounding():
    """``W = |res| (1 + eps) + gamma (|PA| + |PA|^T + |Q| + pgp) + |PB| E |PB|^T
    + 2 eps_ld pgp`` with ``gamma = (2n + 2m + 6) eps_ld`` (the rounding of the inner products
    of length ``n`` (``P A``, ``P B``) and ``m`` (``(P B) R^-1``, ``... (P B)^T``) and of the
    sums, Higham Sec. 3.5), ``pgp = U |R^-1| U^T``, ``U = |P| |B|``, ``E`` the error bound of
    the refined ``R^-1`` (``_inverse``, checked against the exact inverse in
    ``test_riccati_exact_residuals.py``).

    With ``res = 0`` the weight is the extended part alone (``rtol = 1e-12``: sums of
    nonnegative terms, the products here in double instead of longdouble, 1e-16 relative).
    With ``|res| = 1`` (a P scaled to 2^-20, so the extended part is below 1e-27) it is at
    least ``1 + eps``: the residual rounded to double is within half an ulp of the extended
    one, and the weight must cover that."""
    ld = extended._LongDouble(A, B, Q, R)
    ld.residual(P)
    got = ld.weight(np.zeros((N, N)))
    X, E = extended._inverse(R)
    Xf = np.abs(X).astype(float)
    U = np.abs(P) @ np.abs(B)
    pgp = U @ Xf @ U.T
    absPA = np.abs(P @ A)
    absPB = np.abs(P @ B)
    gamma = (2 * N + 2 * M + 6) * EPS_LD
    want = gamma * (absPA + absPA.T + np.abs(Q) + pgp) + absPB @ E @ absPB.T + 2 * EPS_LD * pgp
    np.testing.assert_allclose(got, want, rtol=1e-12)

    small = 2.0**-20
    ld = extended._LongDouble(A, B, small * small * Q, R)
    ld.residual(small * P)
    res = np.ones((N, N))
    res[0, 1] = res[1, 0] = -1.0
    W = ld.weight(res)
    assert (W >= 1.0 + EPS).all()
    assert (W <= 1.0 + 2 * EPS).all()  # the extended part is far below an ulp of 1
