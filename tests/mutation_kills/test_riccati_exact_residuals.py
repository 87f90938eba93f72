"""Kill tests (docs/mutation.md) for the residuals of the extended refinement
(lq/riccati/exact.py: ``ExactResidual`` and its rational Gauss-Jordan ``_inverse``;
lq/riccati/extended.py: ``_LongDouble`` and its refined ``_inverse``) against rational
arithmetic written out here (``fractions.Fraction``: exact).
"""

from fractions import Fraction

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.riccati import exact, extended
from gncrepro.lq.riccati.exact import ExactResidual

RNG = np.random.default_rng(21)
N, M = 3, 2
A = RNG.standard_normal((N, N))
B = RNG.standard_normal((N, M))
Q = np.eye(N) + 0.1 * np.ones((N, N))
R = np.array([[2.0, 0.3], [0.3, 0.7]])


def _fr(X):
    return [[Fraction(float(x)) for x in row] for row in np.atleast_2d(X)]


def _mul(X, Y):
    return [[sum((X[i][k] * Y[k][j] for k in range(len(Y))), Fraction(0))
             for j in range(len(Y[0]))] for i in range(len(X))]  # fmt: skip


def _inv2(Rf):
    (a, b), (c, d) = Rf
    det = a * d - b * c
    return [[d / det, -b / det], [-c / det, a / det]]


def _exact_residual(P):
    """``A^T P + P A + Q - P B R^-1 B^T P`` in rationals, symmetrised (as documented)."""
    Af, Bf, Qf, Pf = _fr(A), _fr(B), _fr(Q), _fr(P)
    PA = _mul(Pf, Af)
    PB = _mul(Pf, Bf)
    PGP = _mul(_mul(PB, _inv2(_fr(R))), [list(r) for r in zip(*PB, strict=True)])
    res = [[PA[j][i] + PA[i][j] + Qf[i][j] - PGP[i][j] for j in range(N)] for i in range(N)]
    return [[(res[i][j] + res[j][i]) / 2 for j in range(N)] for i in range(N)]


def _near_solution():
    return sla.solve_continuous_are(A, B, Q, R)


@pytest.mark.parametrize("which", ["random", "solution"])
def test_exact_residual_is_the_rational_value_rounded(which):
    """Each entry is the double nearest the exact rational residual (``float(Fraction)``
    rounds correctly), far from a solution and at one (where the double residual is all
    rounding)."""
    P = RNG.standard_normal((N, N)) if which == "random" else _near_solution()
    P = 0.5 * (P + P.T)
    want = np.array([[float(v) for v in row] for row in _exact_residual(P)])
    got = ExactResidual(A, B, Q, R).residual(P)
    np.testing.assert_array_equal(got, want)


def test_exact_weight_is_half_an_ulp_above_the_rounded_value():
    res = np.array([[1.0, -2.0], [-2.0, 0.0]])
    w = ExactResidual.weight(res)
    assert (w >= np.abs(res)).all() and w[1, 1] == np.finfo(float).tiny
    assert w[0, 1] == 2.0 * (1.0 + np.finfo(float).eps) + np.finfo(float).tiny


@pytest.mark.parametrize(
    "Mx",
    [
        [[2.0, 0.0], [0.0, 3.0]],  # the last row's first entry is 0: pivoting must pick row 0
        [[0.0, 1.0], [1.0, 0.0]],  # a zero first pivot: rows must be swapped
        [[4.0, 1.0, 0.0], [1.0, 0.0, 2.0], [0.0, 2.0, 5.0]],
        [[1e-3, 2.0, 0.0], [2.0, 1.0, 0.5], [0.0, 0.5, 3.0]],
    ],
)
def test_rational_inverse_is_exact(Mx):
    Mf = _fr(np.array(Mx))
    inv = exact._inverse(Mf)
    m = len(Mf)
    assert _mul(inv, Mf) == [[Fraction(int(i == j)) for j in range(m)] for i in range(m)]
    assert _mul(Mf, inv) == [[Fraction(int(i == j)) for j in range(m)] for i in range(m)]


def test_rational_inverse_refuses_a_singular_matrix():
    with pytest.raises(ZeroDivisionError, match="R is singular"):
        exact._inverse(_fr(np.array([[1.0, 2.0], [2.0, 4.0]])))


@pytest.mark.skipif(not extended.extended_available(), reason="longdouble is double here")
def test_longdouble_inverse_and_its_error_bound():
    """``R^-1`` refined in longdouble: its error against the exact inverse is below the
    returned entrywise bound, which is a few longdouble ulps (``4 m eps_ld |X|``: two refined
    Newton-Schulz steps leave rounding only)."""
    X, err = extended._inverse(R)
    inv = _inv2(_fr(R))
    true = np.array(
        [
            [float(abs(Fraction(*X[i, j].as_integer_ratio()) - inv[i][j])) for j in range(M)]
            for i in range(M)
        ]  # fmt: skip
    )
    absX = np.abs(X).astype(float)
    assert (err >= true).all() and (err > 0).all()
    assert (err <= 4 * M * extended._EPS_LD * absX).all()


@pytest.mark.skipif(not extended.extended_available(), reason="longdouble is double here")
def test_longdouble_residual_is_within_its_weight_of_the_exact_one():
    """At a solution (the residual all rounding) the longdouble residual is within its weight
    of the exact one, and the weight is the residual's size plus extended-level rounding of
    the terms (below ``1e-16`` of their size: double rounding would be 1e-16)."""
    P = _near_solution()
    P = 0.5 * (P + P.T)
    ld = extended._LongDouble(A, B, Q, R)
    got = ld.residual(P)
    W = ld.weight(got)
    want = np.array([[float(v) for v in row] for row in _exact_residual(P)])
    assert (np.abs(got - want) <= W).all()
    PB = np.abs(P) @ np.abs(B)
    terms = 2 * np.abs(P) @ np.abs(A) + np.abs(Q) + PB @ np.abs(np.linalg.inv(R)) @ PB.T
    assert ((W - np.abs(got) * (1 + np.finfo(float).eps)) <= 1e-16 * terms.max()).all()
    assert (W >= np.abs(got)).all()
