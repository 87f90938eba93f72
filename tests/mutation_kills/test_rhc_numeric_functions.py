"""Kill tests (docs/mutation.md) for the numpy evaluation ``ocp_numeric.numeric_functions``:
which module's functions each lambdified function takes (its docstring: the rows ``math``
then ``numpy``, one point at a time; the costs vectorised), and the cache of the functions by
spec (made once per equal spec, the last ``_KEPT``; an unhashable spec made for itself).

A cost with ``erf`` (a function of C's math.h that numpy has not) is the fix this file comes
with: the costs were lambdified with ``"numpy"`` alone, which takes ``erf`` from ``math``,
whose functions refuse arrays, so ``stage_cost`` of a batch failed."""

import dataclasses
import types
import warnings

import numpy as np
import pytest
import scipy.special
import sympy as sp

from gncrepro.rhc import ocp_numeric
from gncrepro.rhc.ocp import OCP
from gncrepro.rhc.ocp_spec import ProblemSpec

q, u = sp.symbols("q u", real=True)
TWO_THIRDS, R32 = sp.Rational(2, 3), sp.Rational(3, 2)


@pytest.fixture(scope="module")
def ocp():
    # each row holds a square root of q or u: d/dq (2/3) q^(3/2) = sqrt(q)
    o = OCP.from_sympy([q], [u], [sp.sqrt(q) + u], TWO_THIRDS * (q**R32 + u**R32) + sp.erf(q),
                       TWO_THIRDS * q**R32 + sp.erf(q))  # fmt: skip
    o.f([1.0], [1.0]), o.hx([1.0], [1.0], [1.0]), o.hu([1.0], [1.0], [1.0])  # lambdified here
    o.phix([1.0]), o.stage_cost([1.0], [1.0]), o.terminal_cost([1.0]), o.dummy_cost([1.0])
    return o


def test_the_rows_take_maths_functions_first(ocp):
    # math.sqrt refuses a negative argument, where numpy's returns NaN with a warning
    for row in (lambda: ocp.f([-1.0], [1.0]), lambda: ocp.hx([-1.0], [1.0], [1.0]),
                lambda: ocp.hu([1.0], [-1.0], [1.0]), lambda: ocp.phix([-1.0])):  # fmt: skip
        with pytest.raises(ValueError, match="math domain error"):
            row()
    # and inside the domain the values (sqrt(q) + u; the derivative of the costs, erf's
    # 2 exp(-q^2) / sqrt(pi); rounding of terms of order 1)
    np.testing.assert_allclose(ocp.f([4.0], [0.5]), [2.5], rtol=1e-15)
    d_erf = 2 * np.exp(-16.0) / np.sqrt(np.pi)
    np.testing.assert_allclose(ocp.phix([4.0]), [2.0 + d_erf], rtol=1e-14)


def test_the_costs_are_vectorised_with_erf(ocp):
    x, uu = np.array([[0.25], [1.0], [4.0]]), np.array([1.0, 0.0, 2.25])
    ref = 2 / 3 * (x[:, 0] ** 1.5 + uu**1.5) + scipy.special.erf(x[:, 0])
    np.testing.assert_allclose(ocp.stage_cost(x, uu), ref, rtol=1e-14)  # rounding
    assert ocp.terminal_cost([4.0]) == pytest.approx(16 / 3 + scipy.special.erf(4.0), rel=1e-14)


# ---- the cache ---------------------------------------------------------------------------


def _spec(i):
    """A small hashable spec (frozen dataclass), distinct for each ``i``."""
    x, w, lam, p = (sp.Symbol("x_0"),), (sp.Symbol("w_0"),), (sp.Symbol("lam_0"),), ()
    e = x[0] + i * w[0]
    return ProblemSpec(x=x, w=w, lam=lam, p=p, nu=1, f=(e,), hx=(e,), hw=(e,), phix=(e,),
                       stage=e, phi=e, v_exprs=())  # fmt: skip


SPECS = [_spec(i) for i in range(33)]  # made once (an equal spec is a new object each time)


class Counting:
    """A ``lambdify`` that counts its calls and records what it was given."""

    def __init__(self):
        self.calls = []

    def __call__(self, args, expr, modules):
        self.calls.append((args, expr, modules))
        return len(self.calls)  # a distinct "function" per call


def test_equal_specs_share_their_functions(monkeypatch):
    monkeypatch.setattr(ocp_numeric, "_MADE", {})
    lam = Counting()
    first = ocp_numeric.numeric_functions(_spec(1), lam)
    assert len(lam.calls) == 7 and sorted(first) == ["f", "hw", "hx", "l", "phi", "phix", "v"]
    again = ocp_numeric.numeric_functions(_spec(1), lam)  # an equal spec, a new object
    assert len(lam.calls) == 7 and again == first and again is not first  # a copy of the dict
    ocp_numeric.numeric_functions(_spec(2), lam)
    assert len(lam.calls) == 14


def test_the_last_32_specs_are_kept(monkeypatch):
    monkeypatch.setattr(ocp_numeric, "_MADE", {})
    lam = Counting()
    for s in SPECS[:32]:
        ocp_numeric.numeric_functions(s, lam)
    ocp_numeric.numeric_functions(SPECS[0], lam)
    assert len(lam.calls) == 32 * 7  # all 32 kept
    ocp_numeric.numeric_functions(SPECS[32], lam)  # the 33rd: the cache starts again
    ocp_numeric.numeric_functions(SPECS[0], lam)
    assert len(lam.calls) == 34 * 7


def test_an_unhashable_spec_is_made_for_itself():
    s = types.SimpleNamespace(**{f.name: getattr(_spec(5), f.name)
                                 for f in dataclasses.fields(ProblemSpec)})  # fmt: skip
    with pytest.raises(TypeError):
        hash(s)
    lam = Counting()
    got = ocp_numeric.numeric_functions(s, lam)
    assert got["f"] == 1 and len(lam.calls) == 7
    args, expr, modules = lam.calls[0]  # f(x, w, p, t) of the spec's rows
    assert args == (s.x, s.w, s.p, s.t) and expr == list(s.f) and modules == ["math", "numpy"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert ocp_numeric.numeric_functions(s, lam)["f"] == 8  # made again: nothing kept
