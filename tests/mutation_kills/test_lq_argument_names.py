"""Bad arguments refused by name, before any work (mutation kills; the contract of
``gncrepro.validation``: a ``ValueError`` whose message starts with the argument's name)."""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.feedback_costs import added_damping
from gncrepro.lq.lyapunov import solve_lyapunov
from gncrepro.lq.margins import return_difference_minimum, state_feedback_margins

A2 = np.array([[0.0, 1.0], [-4.0, -0.04]])
B2 = np.array([[0.0], [1.0]])
K2 = np.array([[0.0, 0.4]])


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((np.ones((2, 3)), B2, K2), r"^A must be square"),
        ((A2, np.ones((3, 1)), K2), r"^B must have 2 rows"),
        ((A2, B2, np.ones((2, 2))), r"^K must have 1 rows"),  # B @ K would still be 2x2
        ((A2, B2, np.ones((1, 3))), r"^K must have 2 columns"),
        ((A2, np.array([[0.0], [np.nan]]), K2), r"^B must be finite"),
        ((A2, B2, [[0.0, np.inf]]), r"^K must be finite"),
    ],
)
def test_added_damping_and_margins_name_the_bad_argument(args, message):
    for f in (added_damping, state_feedback_margins, return_difference_minimum):
        with pytest.raises(ValueError, match=message):
            f(*args)


@pytest.mark.parametrize(
    ("M", "C", "message"),
    [
        (np.ones((2, 3)), np.eye(2), r"^M must be square"),
        (A2, np.eye(3), r"^C must have shape \(2, 2\)"),
        (A2, np.array([[1.0, 2.0], [0.0, 1.0]]), r"^C must be symmetric"),
    ],
)
def test_solve_lyapunov_names_the_bad_argument(M, C, message):
    with pytest.raises(ValueError, match=message):
        solve_lyapunov(M, C)
