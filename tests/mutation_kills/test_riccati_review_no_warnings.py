"""A well-posed Riccati solve and its checks emit no warning (mutation kills, review of
tests/equivalent_mutants.md).

``np.finfo(None)`` is numpy's float64, but deprecated since numpy 1.25 (a
``DeprecationWarning``, "finfo() dtype cannot be None"): the checks' positivity floor
(``failed_check``) and the exact residual's half-ulp weight (``ExactResidual.weight``) must
name their dtype. Every warning is turned into an error here; the values are checked too.
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from gncrepro.lq.riccati import lqr
from gncrepro.lq.riccati.core import fro_norm
from gncrepro.lq.riccati.exact import ExactResidual
from gncrepro.lq.riccati.verify import failed_check

A = np.array([[0.0, 1.0], [0.0, 0.0]])
B = np.array([[0.0], [1.0]])
TINY = 2.2250738585072014e-308  # the smallest normal float64, 2**-1022


def test_failed_check_warns_nothing_and_keeps_its_bound():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        K, P, info = lqr(A, B, np.eye(2), 1.0)
        # double integrator, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]] (closed form)
        np.testing.assert_allclose(P, [[3**0.5, 1.0], [1.0, 3**0.5]], rtol=1e-12)
        edge = -1e-10 * max(fro_norm(P), TINY)
        args = (P, 1e-10, 1e-12, 1e-6, 1e-4)
        assert failed_check("lqr", dataclasses.replace(info, min_eig_p=edge), *args) is None
        bad = dataclasses.replace(info, min_eig_p=-1e-9)
        assert "not positive semidefinite" in failed_check("lqr", bad, *args)
        # P = 0 exactly: the floor is the smallest normal number, so min eig -1e-320 passes
        zero = np.zeros((2, 2))
        tiny = dataclasses.replace(info, min_eig_p=-1e-320)
        assert failed_check("lqr", tiny, zero, *args[1:]) is None


def test_exact_weight_warns_nothing():
    res = np.array([[0.0, 1.0], [1.0, -3.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = ExactResidual.weight(res)
    eps = np.finfo(np.float64).eps
    np.testing.assert_array_equal(w, np.abs(res) * (1.0 + eps) + TINY)
