"""The library's process caches are emptied under a mutant (tests/mutation_order.py): a mutant's
run is forked from mutmut's main process, whose recorded pass filled them."""

import sys

import mutation_order as mo
import numpy as np
import sympy as sp

from gncrepro.rhc import codegen, ocp_numeric, open_loop
from gncrepro.rhc.ocp import OCP


def _filled():
    """Fill every cache in :data:`mutation_order.LIBRARY_CACHES` with a marker entry."""
    for module, name in mo.LIBRARY_CACHES:
        getattr(sys.modules[module], name)["marker"] = object()


def test_every_listed_cache_is_a_dict_of_the_library():
    # a renamed or removed cache would be skipped silently: each name must exist
    for module, name in mo.LIBRARY_CACHES:
        assert isinstance(getattr(sys.modules[module], name), dict), (module, name)


def test_clear_library_caches_empties_each_filled_cache():
    _filled()
    assert mo.clear_library_caches() == len(mo.LIBRARY_CACHES)
    assert not codegen._LOADED and not codegen._EXPRESSIONS
    assert not ocp_numeric._MADE and not open_loop._OPTIMA
    assert mo.clear_library_caches() == 0  # nothing left to empty


def test_order_for_mutant_empties_them_under_a_mutant_only(monkeypatch):
    config = type("Config", (), {})()
    monkeypatch.delenv("MUTANT_UNDER_TEST", raising=False)
    _filled()
    mo.order_for_mutant(config, [])
    assert "marker" in codegen._LOADED  # an ordinary run keeps them
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.rhc.ocp_spec.x_canonical_spec__mutmut_58")
    mo.order_for_mutant(config, [])
    assert not any(getattr(sys.modules[m], n) for m, n in mo.LIBRARY_CACHES)


def test_a_cleared_lambdify_cache_makes_the_functions_anew():
    # the hit the parent's cache gave: the same function objects; after the clearing, new ones
    p, u = sp.symbols("p u")
    ocp = OCP.from_sympy([p], [u], [u - p], (p**2 + u**2) / 2, p**2 / 2)
    first = ocp_numeric.numeric_functions(ocp.spec, sp.lambdify)
    assert ocp_numeric.numeric_functions(ocp.spec, sp.lambdify)["f"] is first["f"]
    mo.clear_library_caches()
    again = ocp_numeric.numeric_functions(ocp.spec, sp.lambdify)
    assert again["f"] is not first["f"]
    # the same expressions: f(x, w, p, t) = u - p at p = 2, u = 0.5 (the weights unused)
    w, prm = [0.5] * len(ocp.spec.w), [1.0] * len(ocp.spec.p)
    np.testing.assert_allclose(again["f"]([2.0], w, prm, 0.0), [-1.5], rtol=0, atol=0)
