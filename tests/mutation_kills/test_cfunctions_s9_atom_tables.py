"""Kill tests (docs/mutation.md) for the atom tables of ``gncrepro.rhc.cfunctions``: which powers
``_reciprocals``, ``_shared_atoms``, ``_time_atoms`` and ``_use_atoms`` treat as reciprocals,
and the form of the ``(r, 1 / b)`` definitions ``_reciprocals`` returns.

Their docstrings name the negative integer powers ``b^-n`` only.  sympy folds ``b^0`` to 1
when it evaluates, so a zero power reaches these helpers only as written with
``evaluate=False``: these tests hand them one, beside a genuine reciprocal or call, and check
that it is neither a reciprocal nor replaced.
"""

import sympy as sp

from gncrepro.rhc.cfunctions import _reciprocals, _shared_atoms, _time_atoms, _use_atoms

x, y, t = sp.symbols("x_0 x_1 t", real=True)
ZERO = sp.Pow(x, 0, evaluate=False)  # x^0 as written (sympy would fold it to 1)


def test_a_zero_power_is_not_a_reciprocal_of_reciprocals():
    out, defs = _reciprocals([ZERO, 1 / (x + 1)])
    # docstring: only b^-n gets a symbol r = 1/b; x^0 is kept, 1/(x+1) becomes r0
    assert len(defs) == 1
    r, d = defs[0]
    assert d.base == x + 1 and d.exp == -1
    assert out == [ZERO, r]


def test_a_zero_power_is_not_a_shared_reciprocal():
    fwd = [sp.sin(x), ZERO]
    back = [sp.cos(x) * sp.sin(x), ZERO]
    # the only call both steps evaluate is sin(x); x^0 is no reciprocal 1/x to store
    assert _shared_atoms(fwd, back, {x}) == [sp.sin(x)]


def test_a_zero_power_of_the_time_is_not_a_time_atom():
    exprs = [sp.sin(2 * t) * x, sp.Pow(t, 0, evaluate=False)]
    # docstring: calls, symbolic or fractional powers and reciprocals 1/b of the time: sin(2t)
    # only (t^0 has an integer exponent that is not negative)
    assert _time_atoms(exprs, t, set()) == [sp.sin(2 * t)]


def test_a_zero_power_of_a_shared_base_is_not_replaced():
    q = sp.Symbol("q_0", real=True)
    out = _use_atoms([x**-2, ZERO], [1 / x], [q])
    # docstring: the reciprocal powers b^-n become q^n; x^0 is not one and stays as it is
    assert out[0] == q**2
    assert out[1] == ZERO and out[1].has(x) and not out[1].has(q)


def test_the_definition_of_a_reciprocal_is_a_division_by_its_base():
    b = sp.exp(x)
    e = sp.Pow(b, -2, evaluate=False)  # 1/exp(x)^2 as written
    out, defs = _reciprocals([e])
    # docstring: the (r, 1 / b) definitions, one division per base b; evaluated, 1/exp(x)
    # would become exp(-x), another library call instead of the division
    assert len(defs) == 1
    r, d = defs[0]
    assert out == [r**2]
    assert isinstance(d, sp.Pow) and d.base == b and d.exp == -1
    assert not d.has(-x)
