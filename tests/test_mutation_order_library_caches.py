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


def _graph(monkeypatch, callers, reached):
    monkeypatch.setattr(mo, "_durations", {"t::a": 0.1})  # read: no file is looked for
    monkeypatch.setattr(mo, "_graph", {"callers": callers, "reached": frozenset(reached)})


def test_a_cache_made_from_its_key_is_kept_for_a_mutant_its_maker_never_reaches(monkeypatch):
    """``_EXPRESSIONS`` and ``_MADE`` hold what their maker computes from the key alone: a
    mutant of a function the maker never reached (mutmut's recorded call graph, callee ->
    callers) would compute the same, so they are kept; one the maker reaches, even through
    another function, empties them; the other caches are emptied under every mutant."""
    expressions = ("gncrepro.rhc.codegen", "_EXPRESSIONS")
    made = ("gncrepro.rhc.ocp_numeric", "_MADE")
    maker_e, maker_m = mo.MADE_BY[expressions], mo.MADE_BY[made]
    callers = {
        "gncrepro.rhc.cexpr.x_helper": ("gncrepro.rhc.codegen.x_inner",),
        "gncrepro.rhc.codegen.x_inner": (maker_e, "gncrepro.rhc.ocp.xǁOCPǁ__init__"),
        "gncrepro.rhc.simulate.x_run": ("gncrepro.rhc.closed_loop.x_loop",),
    }
    _graph(monkeypatch, callers, {maker_e, maker_m})
    others = [entry for entry in mo.LIBRARY_CACHES if entry not in mo.MADE_BY]
    assert mo.caches_to_clear("gncrepro.rhc.simulate.x_run__mutmut_4") == others
    # reached from _EXPRESSIONS' maker through codegen.x_inner: that one is emptied as well
    cleared = mo.caches_to_clear("gncrepro.rhc.cexpr.x_helper__mutmut_17")
    assert expressions in cleared and made not in cleared
    # the maker itself
    assert made in mo.caches_to_clear(maker_m + "__mutmut_1")
    # a maker the recorded pass never reached (renamed, say): its cache is emptied
    _graph(monkeypatch, callers, {maker_e})
    assert made in mo.caches_to_clear("gncrepro.rhc.simulate.x_run__mutmut_4")
    # no call graph recorded: every cache is emptied
    _graph(monkeypatch, {}, {maker_e, maker_m})
    assert mo.caches_to_clear("gncrepro.rhc.simulate.x_run__mutmut_4") == list(mo.LIBRARY_CACHES)


def test_each_cache_maker_is_the_function_that_reads_and_fills_it():
    # the argument of MADE_BY holds only for the function whose body holds the cache's lookup
    # and its filling; a renamed or moved maker must fail here, not keep a cache silently
    import ast
    import inspect

    for (module, name), maker in mo.MADE_BY.items():
        assert maker.startswith(module + ".x_"), maker
        func = getattr(sys.modules[module], maker[len(module) + 3 :])
        tree = ast.parse(inspect.getsource(func).strip())
        names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        assert name in names, (maker, name)
        stores = [
            n
            for n in ast.walk(tree)
            if isinstance(n, ast.Subscript)
            and isinstance(n.ctx, ast.Store)
            and getattr(n.value, "id", None) == name
        ]
        assert stores, (maker, name)
