"""Kill tests (docs/mutation.md) for the breakdown test of the fixed-iteration GMRES
(rhc/gmres.py): relative to ``||A v_j||`` (not to ``||r0||``: the scaling test below failed
with that, GMRES stopping after one iteration for ``||b|| = 1e20``), and inclusive."""

import numpy as np

from gncrepro.rhc.gmres import gmres_fixed


def test_the_iterate_scales_with_the_right_hand_side():
    """GMRES is homogeneous in ``b`` (from ``x0 = 0``): ``x(alpha b) = alpha x(b)`` for
    ``alpha`` = 1e-20 and 1e20, because its breakdown test is relative to ``||A v_j||``
    (``rtol=1e-12``: the same operations on scaled numbers, a few roundings)."""
    rng = np.random.default_rng(5)
    A = rng.standard_normal((6, 6)) + 3 * np.eye(6)
    b = rng.standard_normal(6)
    x = gmres_fixed(lambda v: A @ v, b, np.zeros(6), kmax=4)
    for alpha in (1e-20, 1e20):
        xa = gmres_fixed(lambda v: A @ v, alpha * b, np.zeros(6), kmax=4)
        np.testing.assert_allclose(xa, alpha * x, rtol=1e-12)


def test_a_breakdown_exactly_at_the_threshold_stops_the_iteration():
    """``A e_1 = a e_1 + c e_2`` with ``a = 2`` and ``c = 1e-14 * 2`` (a double), ``b = e_1``:
    after one Arnoldi step ``||A v_1|| = sqrt(a**2 + c**2)`` rounds to 2 exactly and
    ``h_21 = c`` exactly (the subtraction and the norm are exact), so ``h_21`` equals the
    threshold ``1e-14 ||A v_1||``, which counts as a breakdown (``<=``): the iterate stays in
    ``span(e_1)``, its other components exactly zero.  Iterating on would solve the system,
    whose second component is about ``-c / (a d) = -1e-4`` for ``d = 1e-10``."""
    a, d = 2.0, 1e-10
    c = 1e-14 * a
    A = np.array([[a, 0.3, 0.0], [c, d, 0.0], [0.0, 0.0, 1.0]])
    b = np.array([1.0, 0.0, 0.0])
    x = gmres_fixed(lambda v: A @ v, b, np.zeros(3), kmax=3)
    assert x[1] == 0.0 and x[2] == 0.0
    np.testing.assert_allclose(x[0], a / (a**2 + c**2), rtol=1e-15)
    assert abs(np.linalg.solve(A, b)[1]) > 1e-5  # what iterating on would give
