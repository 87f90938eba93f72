"""Extended-precision (``numpy.longdouble``) real arguments of the pole-assignment checks are
the same numbers as their float64 values (mutation kills, review of
tests/equivalent_mutants.md).

``return_difference_check`` and ``single_input_spectral_factor`` convert ``A`` and ``b`` (and
the targets) before any arithmetic; numpy's ``linalg`` has no extended-precision kernels
(``eigvals``, ``solve`` refuse ``float128``), so an unconverted ``longdouble`` argument would be
refused or computed in another precision. Given the float64 values in a ``longdouble`` array,
both functions must return the float64 results bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import return_difference_check, single_input_spectral_factor

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)


def _problem(n=3):
    rng = np.random.default_rng(n)
    A, b = rng.normal(size=(n, n)), rng.normal(size=(n, 1))
    C = rng.normal(size=(1, n))
    P0 = solve_continuous_are(A, b, C.T @ C + 0.1 * np.eye(n), np.eye(1))
    return A, b, np.linalg.eigvals(A - b @ b.T @ P0)  # LQR poles of a weight: reachable


def _same(a, b):
    for name in a._fields:  # a NamedTuple
        x, y = getattr(a, name), getattr(b, name)
        assert type(x) is type(y), name
        assert np.array_equal(x, y, equal_nan=True), name


@pytest.mark.parametrize("which", ["A", "poles"])
def test_return_difference_check_of_longdouble_arguments(which):
    A, b, p = _problem()
    ref = return_difference_check(A, b, p)
    assert ref.ok  # LQR poles pass (the premise)
    if which == "A":
        got = return_difference_check(A.astype(LD), b, p)
    else:  # real targets: two real LQR poles of a diagonal plant, given as longdouble
        A = np.diag([-1.0, 2.0])
        p = np.array([-1.5, -2.5])
        ref = return_difference_check(A, b[:2], p)
        got = return_difference_check(A, b[:2], p.astype(LD))
    _same(got, ref)


@pytest.mark.parametrize("which", ["A", "b"])
def test_single_input_spectral_factor_of_longdouble_arguments(which):
    A, b, p = _problem()
    Q, h = single_input_spectral_factor(A, b, p)
    args = {"A": A, "b": b}
    args[which] = args[which].astype(LD)
    Q2, h2 = single_input_spectral_factor(args["A"], args["b"], p)
    assert h2.dtype == np.float64
    np.testing.assert_array_equal(h2, h)
    np.testing.assert_array_equal(Q2, Q)
