"""``siso_margins`` validates a 1-D ``B`` or ``C`` as it does the 2-D one: a boolean among the
numbers, or a ragged list, is refused naming the argument (``refuse_non_numbers``'s contract;
before the fix a 1-D list was reshaped first, and the reshape turned ``[0, 0, True]`` into
floats that passed, or raised numpy's unnamed ragged-array error).
"""

from __future__ import annotations

import numpy as np
import pytest

from gncrepro.lq.loop_margins import siso_margins

A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, -2.0, -3.0]])  # s^3 + 3 s^2 + 2 s
B = np.array([[0.0], [0.0], [1.0]])
C = np.array([[2.0, 0.0, 0.0]])


@pytest.mark.parametrize(
    ("b", "c", "message"),
    [
        ([0.0, 0.0, True], C, r"^B must hold real numbers"),
        ([[0.0], [0.0], [True]], C, r"^B must hold real numbers"),
        (B, [True, 0.0, 0.0], r"^C must hold real numbers"),
        (B, [[True, 0.0, 0.0]], r"^C must hold real numbers"),
        ([[0.0], [0.0, 1.0], [1.0]], C, r"^B must be a real numeric array"),
        (B, [[2.0, 0.0], [0.0]], r"^C must be a real numeric array"),
    ],
)
def test_one_and_two_dimensional_b_c_are_refused_alike(b, c, message):
    with pytest.raises(ValueError, match=message):
        siso_margins(A, b, c)


def test_one_dimensional_lists_are_the_column_and_the_row():
    # documented shapes (n,) for B and C: the same loop as (n, 1) and (1, n); here
    # L = 2 / (s (s + 1) (s + 2)), upper gain margin 6 / 2 = 3 (Routh)
    m = siso_margins(A, [0, 0, 1], [2, 0, 0])
    assert m.gain_margin_up == pytest.approx(3.0, rel=1e-9)
    assert m.to_dict() == siso_margins(A, B, C).to_dict()
