"""Kill tests (docs/mutation.md) for the body ``gncrepro.rhc.cfunctions._function`` prints: the
common subexpressions ``sympy.cse`` finds with its basic optimizations (a sign or a common
factor taken out, so that ``y - x`` and ``3 x + 3 y`` share ``x - y`` and ``x + y``), and the
reciprocal symbols of ``_reciprocals`` declared real (so that sympy's simplifications of real
values still apply after the rewrite).

The body is straight-line C over doubles; it is run here as Python (the same IEEE operations)
and compared with the rows evaluated by sympy, and its arithmetic is counted from the text.
"""

import math
import re

import pytest
import sympy as sp

from gncrepro.rhc.cfunctions import _function, _reciprocals

x, y, w = sp.symbols("x_0 x_1 w_0", real=True)
INPUTS = {x: "x[0]", y: "x[1]", w: "w[0]"}
POINT = {"x": [0.7, -1.9], "w": [1.3]}
C_MATH = {"sin": math.sin, "cos": math.cos, "exp": math.exp, "sqrt": math.sqrt,
          "pow": math.pow, "fabs": math.fabs}  # fmt: skip


def body(rows):
    """The statements of ``_function``'s ``void f(double *o)`` for ``rows``."""
    text = _function("void f(double *o)", INPUTS, writes=[("o", rows)])
    lines = text.strip().split("\n")
    assert lines[:2] == ["static inline void f(double *o)", "{"] and lines[-1] == "}"
    return [s.strip() for s in lines[2:-1]]


def run(lines, n):
    """The ``n`` outputs of the statements, run as Python at ``POINT``."""
    env = {**C_MATH, **POINT, "o": [None] * n}
    for s in lines:
        m = re.fullmatch(r"(?:const double (\w+)|o\[(\d+)\]) = (.+);", s)
        assert m, s
        v = eval(m.group(3), env)  # noqa: S307 (the generator's own arithmetic)
        if m.group(1):
            env[m.group(1)] = v
        else:
            env["o"][int(m.group(2))] = v
    return env["o"]


def reference(rows):
    at = {x: POINT["x"][0], y: POINT["x"][1], w: POINT["w"][0]}
    return [float(sp.N(r.subs(at), 30)) for r in rows]


def arithmetic(lines):
    """``(+ and binary -, *)`` counted over the statements after the input reads."""
    work = [s.split(" = ", 1)[1] for s in lines if not re.search(r"= [xw]\[\d\];$", s)]
    text = " ".join(work)
    return len(re.findall(r"\w\)? [+-] ", text)), text.count("*")


def test_a_common_factor_is_taken_out_so_the_sum_is_shared():
    rows = [3 * x + 3 * y, sp.exp(x + y)]
    lines = body(rows)
    # cse's basic optimizations (factor_terms): 3x + 3y = 3 (x + y), and x + y is common
    # with exp(x + y): one addition and one multiplication in all (not two and two)
    assert arithmetic(lines) == (1, 1)
    assert run(lines, 2) == pytest.approx(reference(rows), rel=1e-15)


def test_a_sign_is_taken_out_so_the_product_is_shared():
    rows = [w * (x - y), w * (y - x)]
    lines = body(rows)
    # cse's basic optimizations (sub_pre): w (y - x) = -(w (x - y)): one subtraction and one
    # product shared by both rows (a negation is no multiplication)
    assert arithmetic(lines) == (1, 1)
    assert run(lines, 2) == pytest.approx(reference(rows), rel=1e-15)


def test_the_reciprocal_symbols_are_real():
    _, defs = _reciprocals([1 / (x + y), sp.sin(x) / (x**2 + 1) ** 2])
    # r = 1/b of a real row value b is real (where it is finite): the symbol says so
    assert len(defs) == 2 and all(r.is_real is True for r, _ in defs)


def test_the_square_of_a_modulus_of_a_real_value_needs_no_fabs():
    rows = [sp.Abs(y + 1 / (x + y)) ** 2]
    lines = body(rows)
    # with r = 1/(x + y) real, |y + r|^2 = (y + r)^2: sympy drops the modulus, no fabs call
    assert not any("fabs" in s for s in lines)
    assert run(lines, 1) == pytest.approx(reference(rows), rel=1e-14)
