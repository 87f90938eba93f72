"""The library's process caches are emptied under a mutant (tests/mutation_order.py): a mutant's
run is forked from mutmut's main process, whose recorded pass filled them."""

import sys

import mutation_order as mo
import numpy as np
import sympy as sp

import gncrepro.lq.lyapunov  # noqa: F401  (the modules of every listed cache, imported)
import gncrepro.lq.poles.kernels  # noqa: F401
from gncrepro.rhc import codegen, ocp_numeric, open_loop
from gncrepro.rhc.ocp import OCP


def _filled():
    """Fill every cache in :data:`mutation_order.LIBRARY_CACHES` with a marker entry."""
    for module, name in mo.LIBRARY_CACHES:
        getattr(sys.modules[module], name)["marker"] = object()


def _empty_module_dicts() -> set[tuple[str, str]]:
    """(module, name) of each module-level name bound to an empty dict in the mutated packages'
    sources (pyproject's only_mutate): ``_NAME: ... = {}`` or ``= OrderedDict()``."""
    import re
    from pathlib import Path

    src = Path(__file__).resolve().parents[1] / "src"
    found = set()
    for pkg in ("gncrepro/lq", "gncrepro/rhc", "gncrepro/models", "gncrepro/pipeline/claims.py"):
        base = src / pkg
        for path in [base] if base.suffix else sorted(base.rglob("*.py")):
            module = ".".join(path.relative_to(src).with_suffix("").parts)
            text = path.read_text(encoding="utf-8")
            pattern = (
                r"^(\w+)\s*(?::[^=\n]*)?=\s*(?:\{\}|dict\(\)|(?:collections\.)?OrderedDict\(\))\s*$"
            )
            for name in re.findall(pattern, text, re.M):
                found.add((module, name))
    return found


def test_every_cache_of_the_mutated_packages_is_listed():
    # a new module-level cache missing from the list would hand mutants the parent's objects
    assert _empty_module_dicts() <= set(mo.LIBRARY_CACHES), _empty_module_dicts() - set(
        mo.LIBRARY_CACHES
    )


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
