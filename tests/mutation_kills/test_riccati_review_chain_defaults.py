"""``chain.verified_solve``'s documented defaults (its signature: ``psd=True``,
``extended=False``), called directly (mutation kills, review of tests/equivalent_mutants.md).

Its two callers pass both flags, but the function is exported (``chain.__all__``) with those
defaults: called without them it must check ``P >= 0`` and must not refine in extended
precision. The definiteness check is seen on the problem of
``test_riccati_chain_messages.py`` (``A = -I``, ``B = R = I``, ``Q = diag(-1e-12, 0)``: the
stabilising ``P = diag(p, 0)``, ``p = -5.0e-13`` by the closed form, is not ``>= 0``); the
extended refinement on a problem whose extended-precision Newton step changes ``P``'s bits.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gncrepro.lq.riccati import chain
from gncrepro.lq.riccati.arguments import validated
from gncrepro.lq.riccati.methods import Unscaled
from gncrepro.lq.riccati.solve import RiccatiError
from gncrepro.lq.riccati.verify import (
    DEFAULT_CORRECTION_TOL,
    DEFAULT_ERROR_TOL,
    DEFAULT_RESIDUAL_TOL,
)

TOLS = (DEFAULT_RESIDUAL_TOL, DEFAULT_CORRECTION_TOL, DEFAULT_ERROR_TOL)


def _solve(A, B, Q, R, method="schur", **flags):
    A, Bs, Q, _ = validated(A, B, Q, R, q_psd=False)
    return chain.verified_solve(A, Bs, Q, TOLS, "lqr", method, Unscaled(B, R), **flags)


def test_default_checks_definiteness():
    A, B, Q = -np.eye(2), np.eye(2), np.diag([-1e-12, 0.0])
    p = -1e-12 / (1.0 + math.sqrt(1.0 - 1e-12))  # closed form of the stabilising root
    # "scipy" alone (the "schur" chain would try every method before it refuses)
    P, _ = _solve(A, B, Q, np.eye(2), "scipy", psd=False)
    np.testing.assert_allclose(P, np.diag([p, 0.0]), atol=1e-20)  # far below |p| = 5e-13
    with pytest.raises(RiccatiError, match="not positive semidefinite"):
        _solve(A, B, Q, np.eye(2), "scipy")


def test_default_does_not_refine_in_extended_precision():
    rng = np.random.default_rng(7)
    A = rng.standard_normal((4, 4))
    B = rng.standard_normal((4, 2))
    Q, R = np.eye(4), np.eye(2)
    P0, info0 = _solve(A, B, Q, R, psd=True, extended=False)
    # (with extended=True this problem's P differs in its last bits: checked when written)
    P, info = _solve(A, B, Q, R)
    np.testing.assert_array_equal(P, P0)
    assert info == info0
