"""Kill tests (docs/mutation.md) for ``CPrinter._print_Pow`` (``gncrepro.rhc.cexpr``): the C text
of powers evaluated (as a Python expression: C's ``*``, ``/``, ``sqrt``, ``pow`` on doubles mean
what Python's float operators and ``math`` functions mean) against sympy's own evaluation at 30
digits, and the printer's documented form (module docstring): integer powers 2 to 4 as products,
the power -1 as a division, -1/2 as ``1.0/sqrt``; higher powers are left to ``pow``, which keeps
them correctly rounded where a product of five factors is not."""

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc.cexpr import CPrinter

x, y = sp.symbols("x y")
R = sp.Rational
C_MATH = {"sqrt": math.sqrt, "pow": math.pow, "sin": math.sin, "cbrt": np.cbrt, "exp": math.exp}
POINTS = [(0.7, 1.9), (1.3, 0.45), (2.6, 3.1)]  # positive: every power below is real

POWERS = [x**2, (x + y) ** 3, (x * y) ** 4, (x - y) ** 2 * (x + 2) ** 3, (2 * x) ** 2, x**5,
          x**6, x**-1, (x + y) ** -1, sp.sin(x) ** -1, (x * y) ** -1, x**-2, (x + y) ** -2,
          (x + y) ** -3, x ** R(-1, 2), (x + y) ** R(-1, 2), (x * y) ** R(-1, 2), x ** R(1, 2),
          x ** R(5, 2), x ** R(-3, 2), x ** R(-1, 3), x ** R(1, 3), x**y, (x + 1) ** (-y),
          1 / (x**2 + y**2) ** R(3, 2)]  # fmt: skip


def c_value(expr, xv, yv):
    text = CPrinter().doprint(expr)
    return eval(text, {"__builtins__": {}}, {**C_MATH, "x": xv, "y": yv})  # noqa: S307


@pytest.mark.parametrize("expr", POWERS, ids=str)
def test_printed_power_has_the_value_of_the_power(expr):
    for xv, yv in POINTS:
        ref = float(expr.evalf(30, subs={x: sp.Float(xv, 30), y: sp.Float(yv, 30)}))
        # a handful of double roundings (a product of up to 5 factors, a division, pow)
        assert c_value(expr, xv, yv) == pytest.approx(ref, rel=1e-14)


def test_printed_form_of_small_powers():
    pr = CPrinter()
    for n in (2, 3, 4):
        for base, text in ((x, "x"), (x + y, "(x + y)")):
            # a product of n copies of the (parenthesised) base, no library call
            assert pr.doprint(base**n) == "(" + "*".join([text] * n) + ")"
    assert "pow" not in pr.doprint(x**-1) and pr.doprint(x**-1) == "1.0/x"
    assert pr.doprint((x + y) ** -1) == "1.0/(x + y)"
    assert pr.doprint(x ** R(-1, 2)) == "(1.0/sqrt(x))"
    assert pr.doprint((x + y) ** R(-1, 2)) == "(1.0/sqrt(x + y))"
    for e in (5, -2, R(1, 2), R(-3, 2), R(-1, 3)):  # none of them a product or 1.0/sqrt
        assert "1.0/sqrt" not in pr.doprint(x**e) and "x*x" not in pr.doprint(x**e)


def test_fifth_power_is_correctly_rounded():
    """``x**5`` is printed as ``pow(x, 5)``: C's ``pow`` (glibc: correctly rounded in practice,
    documented < 1 ulp) stays within 1 ulp of the exact value, which a product of five factors
    (four roundings) exceeds for about one point in ten on [0.5, 2]."""
    code = compile(CPrinter().doprint(x**5), "<C>", "eval")
    with mpmath.workprec(200):  # the exact fifth power of a double (265 bits) to 200 bits
        for xv in np.random.default_rng(1).uniform(0.5, 2.0, size=200).tolist():
            exact = mpmath.mpf(xv) ** 5
            got = eval(code, {"__builtins__": {}}, {**C_MATH, "x": xv})  # noqa: S307
            assert abs(mpmath.mpf(got) - exact) <= math.ulp(float(exact))  # 1 ulp: pow's bound
