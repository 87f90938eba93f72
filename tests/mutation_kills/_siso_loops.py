"""Loops shared by the siso_margins kill tests: a numerator with a prescribed ``|n(jw)|^2``
and the controllable canonical form of ``num / den``."""

import numpy as np


def stable_numerator(N):
    """``num`` (coefficients, highest power first) with ``|num(jw)|^2 = N(w^2)``: the stable
    spectral factor of ``N(-s^2)`` (``N`` a ``numpy.polynomial.Polynomial`` in ``nu = w^2``,
    positive on ``nu >= 0``)."""
    c = N.coef
    ns = np.zeros(2 * len(c) - 1)  # N(-s^2) in s
    ns[0::2] = c * (-1.0) ** np.arange(len(c))
    roots = np.roots(ns[::-1])
    return np.real(np.sqrt(c[-1]) * np.poly(roots[roots.real < 0]))


def companion(num, den):
    """``A, B, C`` of ``num / den`` in controllable canonical form (``den`` monic)."""
    n = len(den) - 1
    A = np.zeros((n, n))
    A[0, :] = -den[1:]
    A[1:, :-1] = np.eye(n - 1)
    B = np.zeros((n, 1))
    B[0, 0] = 1.0
    C = np.zeros((1, n))
    C[0, n - len(num) :] = num
    return A, B, C
