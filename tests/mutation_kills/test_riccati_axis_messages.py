"""The refusal of a weight that leaves a mode on the imaginary axis unobservable
(lq/riccati/axis.py) through the solvers: its message is the solver's own, and it names the
modes it found (the first four of them).

- ``lqr(..., method="scipy")`` on scipy's 5-state pole-placement system with a rank-one
  weight (``tests/test_detectability.py``: the exact LQR keeps a mode at 0, so no stabilising
  solution exists) raises the axis check's message itself, named ``lqr:`` as every check's
  message (one method, its check failed: :func:`gncrepro.lq.riccati.chain.verified_solve`
  raises that check's message, not the summary of a chain that found no solution);
- six undamped unobserved modes are named by their first four (``modes[:4]``), so that the
  message stays one readable line for a large unobserved subspace.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from gncrepro.lq.riccati import RiccatiError, lqr
from gncrepro.lq.riccati.axis import axis_mode_problem
from gncrepro.lq.riccati.core import AXIS_TOL
from gncrepro.testproblems.poles import pole_test_problem


def test_one_method_refused_by_the_axis_check_raises_that_checks_message():
    p = pole_test_problem("scipy 5x2")
    L = np.random.default_rng(1).normal(size=(5, 1))
    Q = L @ L.T / np.linalg.norm(L @ L.T, 2)
    with pytest.raises(RiccatiError) as exc:
        lqr(p.A, p.B, 1e-6 * Q, np.eye(2), method="scipy")
    said = str(exc.value)
    pattern = r"^lqr: the weight leaves mode\(s\) \S+ on the imaginary axis unobservable"
    assert re.match(pattern, said)
    assert "no verified Riccati solution" not in said  # not the chain's summary


def test_the_message_names_the_first_four_modes():
    # three undamped oscillators (+-1i, +-2i, +-3i), Q = 0: all six modes unobserved on the axis
    A = np.zeros((6, 6))
    for k, w in enumerate((1.0, 2.0, 3.0)):
        A[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = [[0.0, w], [-w, 0.0]]
    said = axis_mode_problem("lqr", A, np.zeros((6, 6)), 0.0, AXIS_TOL)
    assert said is not None
    shown = re.search(r"mode\(s\) (.*) on the imaginary axis", said).group(1)
    modes = [complex(z) for z in shown.split(", ")]
    assert len(modes) == 4
    # each named mode is one of the six, to the message's 3 digits
    for z in modes:
        assert abs(z.real) < 1e-9 and round(abs(z.imag), 3) in (1.0, 2.0, 3.0)
