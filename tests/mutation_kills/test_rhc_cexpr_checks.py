"""Kill tests (docs/mutation.md) for ``gncrepro.rhc.cexpr``'s checks: ``check_printable`` names the
row (``f[i]``, ``H_x[i]``, ``H_w[j]``, ``phi_x[i]``: its docstring) and says why, with the first
line of the printer's own message; ``check_expression`` takes "a sympy expression or a number"
(a 0-d numpy array is a number) and refuses a sequence as not one (its documented message)."""

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP
from gncrepro.rhc.cexpr import check_expression, check_printable

p, v, u = sp.symbols("p v u")
COST = (p**2 + v**2 + u**2) / 2

#: (f[1], l, phi), the row whose C text fails first, and the first line of the printer's reason
ROWS = [
    (sp.besselj(0, p) + u, COST, p**2, "f[1]", "besselj"),
    (sp.Heaviside(p) * p + u, COST, p**2, "H_x[0]", "DiracDelta"),  # d/dp of Heaviside(p) p
    (u, COST + sp.Heaviside(u) * u, p**2, "H_w[0]", "DiracDelta"),  # the cost's d/du only
    (u, COST, sp.Heaviside(p) * p**2, "phi_x[0]", "DiracDelta"),  # the terminal cost's d/dp
]


@pytest.fixture(scope="module")
def specs():
    return [OCP.from_sympy([p, v], [u], [v, f1], l, phi).spec for f1, l, phi, _, _ in ROWS]  # noqa: E741


@pytest.mark.parametrize("k", range(len(ROWS)))
def test_the_row_that_cannot_be_printed_is_named_with_the_printers_reason(specs, k):
    _, _, _, label, what = ROWS[k]
    with pytest.raises(ValueError) as info:
        check_printable(specs[k])
    msg = str(info.value)
    assert msg.startswith(f"{label} = ")  # the row, then the expression in the user's symbols
    # the printer's reason, its first line whole ("Unsupported by <class ...>: besselj")
    assert (
        f"cannot be compiled to C (Unsupported by <class 'gncrepro.rhc.cexpr.CPrinter'>: {what})"
        in msg
    )
    # and not its second line (sympy's advice to set 'strict' to False, which is not ours)
    assert "\n" not in msg and "strict" not in msg


def test_the_reason_is_the_printers_whole_first_line():
    spec = OCP.from_sympy([p, v], [u], [v, sp.Piecewise((p, p > 0)) + u], COST, p**2).spec
    with pytest.raises(ValueError) as info:
        check_printable(spec)
    # sympy's message about the missing (expr, True) branch, whole (its first line, many words)
    assert "(All Piecewise expressions must contain an (expr, True) statement" in str(info.value)
    assert "\n" not in str(info.value)


def test_a_number_is_taken_and_a_sequence_is_not_one():
    # a 0-d numpy array is a number: the Float of its value, as a numpy scalar is
    for e in (np.array(2.5), np.float64(2.5)):
        s = check_expression("f[0]", e)
        assert isinstance(s, sp.Float) and float(s) == 2.5
    for e in (np.array([1.0, 2.0]), [1, 2]):
        with pytest.raises(ValueError, match=r"^f\[0\] must be a sympy expression or a number"):
            check_expression("f[0]", e)
