"""Kill tests (docs/mutation.md) for building a problem (``OCP.__init__``, ``from_sympy``'s
parameter vector, ``_numeric_bounds``): the parameter values are floats even when given as
integers (``with_params`` then sets a fraction, not its integer part), a parameter vector of the
wrong length is refused, equal bounds are refused by name, ``cache_dir`` reaches the compiler
(a stand-in for ``codegen.compile_problem``: no C is built), the shared ``fb_eps`` /
``dummy_weight`` of a per-bound list is its first entry (an empty list: 0.0, no smoothing), and
``ineq_eps`` defaults to 1e-8 (the inequality's Fischer-Burmeister row at ``g = mu = 0`` is
``-eps``)."""

import numpy as np
import pytest
import sympy as sp

import gncrepro.rhc.codegen as codegen
from gncrepro.rhc import OCP

x, u, u2, a, b = sp.symbols("x u u2 a b")


def _bounded(**kw):
    """``x' = u``, ``a <= u <= b`` with the parameters ``a = 0``, ``b = 1``."""
    return OCP.from_sympy([x], [u], [u], (x**2 + u**2) / 2, x**2 / 2, u_bounds=[(a, b)],
                          params={a: 0.0, b: 1.0}, **kw)  # fmt: skip


def _rebuilt(ocp, values):
    """The constructor called as ``from_sympy`` calls it, with other parameter values."""
    return OCP(ocp.spec, ocp._param_names, values, ocp.bound, ocp._bounds_exprs)


def test_integer_parameter_values_are_stored_as_floats():
    """Integers given to the constructor: ``p`` is float64, so ``with_params(a=0.25)`` sets
    0.25 (an integer array would store 0) and the bounds move to (0.25, 1)."""
    ocp = _rebuilt(_bounded(), [0, 1, 0, 1])  # a, b, _fb_eps, _dummy_weight
    assert ocp.p.dtype == np.float64
    moved = ocp.with_params(a=0.25)
    assert moved.params["a"] == 0.25
    assert moved.u_bounds == [(0.25, 1.0)]


@pytest.mark.parametrize("drop", [1, -1])
def test_a_parameter_vector_of_the_wrong_length_is_refused(drop):
    """One value per parameter of the spec: one too few or too many raises ``ValueError``
    (``zip(..., strict=True)``), it is not cut to the shorter of the two."""
    ocp = _bounded()
    values = ocp.p.tolist()
    values = values[:-1] if drop == 1 else values + [0.5]
    with pytest.raises(ValueError, match="zip"):
        _rebuilt(ocp, values)


def test_equal_bounds_are_refused_by_name():
    """``low < high`` is required: ``with_params`` making ``low = high = 1`` is refused naming
    ``u_bounds[0]``; ``low`` just below ``high`` is accepted."""
    ocp = _bounded()
    with pytest.raises(ValueError, match=r"u_bounds\[0\]: low = 1.0 must be < high = 1.0"):
        ocp.with_params(a=1.0)
    lo = float(np.nextafter(1.0, 0.0))
    assert ocp.with_params(a=lo).u_bounds == [(lo, 1.0)]


def test_cache_dir_is_where_the_module_is_built(monkeypatch, tmp_path):
    """``from_sympy(..., cache_dir=d)``: ``ocp.compiled`` asks the code generator for ``d``
    (recorded by a stand-in for ``compile_problem``); without it, for ``None``."""
    calls = []

    def spy(spec, path=None):
        calls.append((spec, path))
        return object()

    monkeypatch.setattr(codegen, "compile_problem", spy)
    ocp = _bounded(cache_dir=tmp_path)
    assert ocp.compiled is not None
    assert calls == [(ocp.spec, tmp_path)]
    assert _bounded().compiled is not None
    assert calls[1][1] is None


def test_a_per_bound_list_leaves_its_first_entry_as_the_shared_value():
    """Two bounded inputs with ``dummy_weight=[0.02, 0.03]``, ``fb_eps=[1e-6, 1e-7]``: each
    bounded input has its own value, the shared ``_dummy_weight`` / ``_fb_eps`` is the first
    entry (the comment in ``from_sympy``)."""
    bounds = [(-1, 1), (-2, 2)]
    ocp = OCP.from_sympy([x], [u, u2], [u + u2], (x**2 + u**2 + u2**2) / 2, x**2 / 2,
                         u_bounds=bounds, bound="dummy", dummy_weight=[0.02, 0.03])  # fmt: skip
    assert ocp.dummy_weights() == [0.02, 0.03]
    assert ocp.params["_dummy_weight"] == 0.02
    fb = OCP.from_sympy([x], [u, u2], [u + u2], (x**2 + u**2 + u2**2) / 2, x**2 / 2,
                        u_bounds=bounds, fb_eps=[1e-6, 1e-7])  # fmt: skip
    assert fb.params["_fb_eps"] == 1e-6
    assert fb.params["_fb_eps_u0"] == 1e-6 and fb.params["_fb_eps_u1"] == 1e-7


def test_an_empty_per_bound_list_without_bounds_is_accepted():
    """No bounded input: ``fb_eps=[]`` is one value per bounded input (none), accepted; the
    unused shared value is 0.0 (no smoothing), not an error."""
    ocp = OCP.from_sympy([x], [u], [u], (x**2 + u**2) / 2, x**2 / 2, fb_eps=[],
                         dummy_weight=[])  # fmt: skip
    assert ocp.params["_fb_eps"] == 0.0
    assert ocp.params["_dummy_weight"] == 0.0
    assert ocp.nw == 1


@pytest.fixture(scope="module")
def with_ineq():
    ocp = OCP.from_sympy([x], [u], [u], (x**2 + u**2) / 2, x**2 / 2, ineq=[u - 1])
    ocp.hu(np.zeros(1), np.zeros(2), np.zeros(1))  # lambdified here
    return ocp


def test_ineq_eps_defaults_to_1e_8(with_ineq):
    """``ineq=[u - 1]`` with the default ``ineq_eps``: at ``u = 1`` (``g = 0``) and ``mu = 0``
    the Fischer-Burmeister row ``mu - g - sqrt(mu^2 + g^2 + eps^2)`` is ``-1e-8``."""
    ocp = with_ineq
    assert ocp.params["_fb_eps_g0"] == 1e-8
    row = ocp.hu(np.zeros(1), np.array([1.0, 0.0]), np.zeros(1))
    assert row[1] == pytest.approx(-1e-8, rel=1e-6)
