"""The mutation run's test order and cap (tests/mutation_order.py, docs/mutation.md)."""

import json
import os
from pathlib import Path
from types import SimpleNamespace

import mutation_order
import pytest


class _Hook:
    def __init__(self):
        self.deselected = []

    def pytest_deselected(self, items):
        self.deselected.extend(items)


def _setup(tmp_path, monkeypatch, durations, mutant="gncrepro.lq.x_f__mutmut_3"):
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": durations}))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(mutation_order, "_durations", {})
    monkeypatch.setenv("MUTANT_UNDER_TEST", mutant)
    monkeypatch.delenv(mutation_order.CAP_ENV, raising=False)
    items = [SimpleNamespace(nodeid=n) for n in durations]
    hook = _Hook()
    return SimpleNamespace(hook=hook), items, hook


def test_under_a_mutant_tests_run_fastest_first_and_slow_ones_are_left_out(tmp_path, monkeypatch):
    config, items, hook = _setup(tmp_path, monkeypatch, {"t::slow": 5.0, "t::b": 0.3, "t::a": 0.1})
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["t::a", "t::b"]  # 5 s > the 0.5 s default cap
    assert [i.nodeid for i in hook.deselected] == ["t::slow"]


def test_the_fastest_test_is_kept_when_all_are_over_the_cap(tmp_path, monkeypatch):
    config, items, hook = _setup(tmp_path, monkeypatch, {"t::c": 9.0, "t::d": 3.0})
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["t::d"]


def test_no_cap_keeps_every_test_and_outside_a_mutant_nothing_changes(tmp_path, monkeypatch):
    config, items, hook = _setup(tmp_path, monkeypatch, {"t::c": 9.0, "t::d": 3.0})
    monkeypatch.setenv(mutation_order.CAP_ENV, "0")
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["t::d", "t::c"]
    config, items, hook = _setup(tmp_path, monkeypatch, {"t::c": 9.0, "t::d": 3.0}, mutant="stats")
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["t::c", "t::d"] and not hook.deselected


def test_a_cap_that_is_not_a_number_is_refused_by_name(monkeypatch):
    monkeypatch.setenv(mutation_order.CAP_ENV, "fast")
    with pytest.raises(ValueError, match="GNCREPRO_MUTATION_MAX_TEST_S"):
        mutation_order.cap_seconds()


def test_a_mutant_of_a_targeted_module_runs_only_that_modules_tests(tmp_path, monkeypatch):
    durations = {"tests/test_rhc.py::t": 0.1, "tests/test_riccati.py::t": 0.5}
    mutant = "gncrepro.lq.riccati.core.x_refine__mutmut_3"
    config, items, hook = _setup(tmp_path, monkeypatch, durations, mutant=mutant)
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["tests/test_riccati.py::t"]
    # none of the module's own tests reaches it: the fastest selected test still runs
    durations = {"tests/test_rhc.py::t": 0.1, "tests/test_lqg.py::t": 0.05}
    config, items, hook = _setup(tmp_path, monkeypatch, durations, mutant=mutant)
    mutation_order.order_for_mutant(config, items)
    assert [i.nodeid for i in items] == ["tests/test_lqg.py::t"]


def test_under_a_mutant_the_test_modules_caches_are_emptied(tmp_path, monkeypatch):
    """A test helper's cache filled in mutmut's recorded run (the process every mutant's run is
    forked from) would hand the mutant what the unmutated code built: it is emptied under a
    mutant; a cache of a module outside tests/ is not."""
    import functools
    import sys
    import types

    calls = []

    @functools.cache
    def built():
        calls.append(1)
        return len(calls)

    inside = types.ModuleType("_cache_inside")
    inside.__file__ = mutation_order.__file__  # a module of tests/
    inside.built = built
    outside = types.ModuleType("_cache_outside")
    outside.__file__ = str(tmp_path / "elsewhere.py")
    outside.kept = functools.cache(lambda: 1)
    outside.kept()
    monkeypatch.setitem(sys.modules, "_cache_inside", inside)
    monkeypatch.setitem(sys.modules, "_cache_outside", outside)
    assert built() == 1 and built() == 1  # cached
    config, items, _ = _setup(tmp_path, monkeypatch, {"t::a": 0.1})
    mutation_order.order_for_mutant(config, items)
    assert built() == 2  # emptied: built again
    assert outside.kept.cache_info().currsize == 1


def test_the_tests_that_killed_a_functions_mutants_run_first_for_its_next_mutants(
    tmp_path, monkeypatch
):
    durations = {"tests/t.py::a": 0.1, "tests/t.py::b": 0.2, "tests/t.py::c": 0.3}
    _setup(tmp_path, monkeypatch, durations, mutant="gncrepro.lq.x_f__mutmut_3")
    assert mutation_order.kept_node_ids("gncrepro.lq.x_f__mutmut_3", list(durations)) == [
        "tests/t.py::a",
        "tests/t.py::b",
        "tests/t.py::c",
    ]
    mutation_order.note_kill("tests/t.py::c")  # mutant 3 killed by c, then mutant 4 by b twice
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.lq.x_f__mutmut_4")
    mutation_order.note_kill("tests/t.py::b")
    mutation_order.note_kill("tests/t.py::b")
    assert mutation_order.killers("gncrepro.lq.x_f__mutmut_9") == ["tests/t.py::b", "tests/t.py::c"]
    assert mutation_order.kept_node_ids("gncrepro.lq.x_f__mutmut_9", list(durations)) == [
        "tests/t.py::b",
        "tests/t.py::c",
        "tests/t.py::a",
    ]
    # another function's mutants keep the duration order
    assert mutation_order.kept_node_ids("gncrepro.lq.x_g__mutmut_1", list(durations))[0] == (
        "tests/t.py::a"
    )


def test_kills_are_noted_only_under_a_mutant_and_only_in_mutmuts_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.lq.x_f__mutmut_3")
    mutation_order.note_kill("tests/t.py::a")  # no mutmut-stats.json here: a worktree, not mutants/
    assert not (tmp_path / mutation_order.KILLS_DIR).exists()
    (tmp_path / "mutmut-stats.json").write_text("{}")
    monkeypatch.setenv("MUTANT_UNDER_TEST", "stats")
    mutation_order.note_kill("tests/t.py::a")
    assert not (tmp_path / mutation_order.KILLS_DIR).exists()


def test_in_the_recorded_run_each_test_is_credited_with_what_its_fixtures_set_up_called(
    monkeypatch,
):
    hits: set[str] = {"f_before"}  # mutmut's set of the current test's hits
    monkeypatch.setattr(mutation_order, "_stats_hits", lambda: hits)
    monkeypatch.setattr(mutation_order, "_fixture_hits", {})
    fixture = object()
    saved = mutation_order.begin_fixture_setup()
    hits.add("x_build")  # the module-scoped fixture builds a problem for the first test
    mutation_order.end_fixture_setup(fixture, saved)
    assert hits == {"f_before", "x_build"}  # the first test keeps both
    hits.clear()  # mutmut credits them and starts the next test, which reuses the fixture
    item = SimpleNamespace(
        _fixtureinfo=SimpleNamespace(name2fixturedefs={"problem": (fixture,), "tmp_path": ()})
    )
    mutation_order.credit_fixtures(item)
    assert hits == {"x_build"}


def test_outside_the_recorded_run_fixtures_credit_nothing(monkeypatch):
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.lq.x_f__mutmut_3")
    assert mutation_order.begin_fixture_setup() is None
    mutation_order.end_fixture_setup(object(), None)  # no error, nothing noted
    item = SimpleNamespace(_fixtureinfo=SimpleNamespace(name2fixturedefs={}))
    mutation_order.credit_fixtures(item)


def test_only_under_a_mutant_the_inherited_objects_are_frozen(monkeypatch):
    import gc

    calls = []
    monkeypatch.setattr(gc, "freeze", lambda: calls.append(1))
    for outside in ("", "stats", "list_all_tests"):
        monkeypatch.setenv("MUTANT_UNDER_TEST", outside)
        assert mutation_order.freeze_inherited_objects() is False
    assert calls == []  # the recorded pass and an ordinary pytest run collect as usual
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.lq.lyapunov.x_real_schur__mutmut_3")
    assert mutation_order.freeze_inherited_objects() is True
    assert calls == [1]


def test_the_clean_pass_primes_what_every_forked_mutant_would_otherwise_read_again(
    tmp_path, monkeypatch
):
    """mutmut's clean pass (no mutant, in its folder) reads the recorded durations and finds the
    test modules once, so the mutants forked from that process inherit them; outside the mutants
    folder, or in the recorded (stats) pass, nothing is read."""
    import sys

    _setup(tmp_path, monkeypatch, {"t::a": 0.25}, mutant="")
    monkeypatch.setattr(mutation_order, "_test_module_index", {"seen": {}, "modules": {}})
    mutation_order.order_for_mutant(SimpleNamespace(hook=_Hook()), [])
    assert mutation_order._durations == {"t::a": 0.25}
    assert mutation_order._test_module_index["seen"].keys() == sys.modules.keys()
    assert (
        mutation_order._test_module_index["modules"]["mutation_order"]
        is sys.modules["mutation_order"]
    )
    # a later mutant reads nothing: the file may even be gone
    (tmp_path / "mutmut-stats.json").unlink()
    monkeypatch.setenv("MUTANT_UNDER_TEST", "gncrepro.lq.x_f__mutmut_3")
    assert mutation_order.kept_node_ids("gncrepro.lq.x_f__mutmut_3", ["t::a"]) == ["t::a"]
    assert mutation_order._durations == {"t::a": 0.25}
    # the recorded pass, and a folder without mutmut's stats, prime nothing
    monkeypatch.setattr(mutation_order, "_durations", {})
    monkeypatch.setenv("MUTANT_UNDER_TEST", "stats")
    assert not mutation_order.prime_for_mutants()
    monkeypatch.setenv("MUTANT_UNDER_TEST", "")
    assert not mutation_order.prime_for_mutants() and mutation_order._durations == {}


def test_the_kill_tests_run_for_a_mutant_of_any_targeted_module_whatever_their_name(
    tmp_path, monkeypatch
):
    """A kill test is aimed at a function and named by its helper (``test_compiled_...`` for a
    mutant of ``rhc/compiled.py``, ``test_moves_...`` for ``lq/poles/moves.py``): the module
    filter must not drop it (the run of 18cc9b3 dropped such files, which a check in a fresh
    process reported as killing)."""
    durations = {
        "tests/test_riccati.py::t": 0.1,
        "tests/mutation_kills/test_compiled_s9_init.py::t": 0.05,
        "tests/mutation_kills/test_moves_x.py::t": 0.2,
    }
    mutant = "gncrepro.rhc.compiled.xǁCompiledCGMRESǁresidual_T__mutmut_6"
    _setup(tmp_path, monkeypatch, durations, mutant=mutant)
    assert mutation_order.kept_node_ids(mutant, list(durations)) == [
        "tests/mutation_kills/test_compiled_s9_init.py::t",
        "tests/mutation_kills/test_moves_x.py::t",
    ]


def test_a_mutant_empties_the_caches_of_the_test_modules_its_kept_files_can_call_into(
    tmp_path, monkeypatch
):
    """Only the kept files' modules, what they take objects from (``from test_b import _p``,
    again and again) and the modules that are not test files (shared set-up) can run, so only
    their caches are emptied; another test file's cache is left to its tests, which do not run."""
    import functools
    import types

    def module(name, **attrs):
        mod = types.ModuleType(name)
        mod.__file__ = str(tmp_path / "tests" / f"{name}.py")
        vars(mod).update(attrs)
        return mod

    def cache(owner):
        fn = functools.cache(lambda: object())
        fn.__module__ = owner
        fn()
        return fn

    b_p, c_p, d_p = cache("test_b"), cache("test_c"), cache("test_d")
    b = module("test_b", _p=b_p, helper=module)
    c = module("test_c", _p=c_p)
    d = module("test_d", _p=d_p)
    shared = module("_shared", d=d)  # a whole module imported by the set-up
    a = module("test_a", _p=b_p)  # kept: takes test_b's builder
    mods = [a, b, c, d, shared]
    run = mutation_order._modules_that_run(mods, frozenset({"tests/test_a.py"}))
    assert sorted(mod.__name__ for mod in run) == ["_shared", "test_a", "test_b", "test_d"]
    assert mutation_order._modules_that_run(mods, frozenset()) == mods  # not narrowed: all
    monkeypatch.setattr(mutation_order, "_test_modules", lambda: mods)
    assert mutation_order.clear_test_caches(frozenset({"tests/test_a.py"})) == 2
    emptied = [mod._p.cache_info().currsize == 0 for mod in (b, c, d)]
    assert emptied == [True, False, True]  # test_c's tests do not run


def _resident_mb() -> float:
    fields = Path("/proc/self/statm").read_text().split()
    return int(fields[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.mark.skipif(
    not Path("/proc/self/statm").is_file() or os.confstr("CS_GNU_LIBC_VERSION") is None,
    reason="needs Linux's /proc and glibc's malloc_trim",
)
def test_the_clean_pass_gives_the_free_heap_back_before_the_forks(tmp_path, monkeypatch):
    """mutmut forks every mutant's run from the process of its clean pass; the pages malloc
    keeps free there cost each fork and exit their page tables.  At the end of the clean pass
    (no mutant, in the mutants folder) the free heap is handed back: 100 MB of 1 KB blocks
    (above pymalloc's 512 bytes, so glibc's), freed, are resident until then and gone after
    (at least 60 MB of the 100: glibc keeps a little of each arena)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mutmut-stats.json").write_text("{}")
    # under a mutant, in mutmut's recorded pass and outside a mutants folder: nothing
    for name in ("gncrepro.lq.x_f__mutmut_3", "stats"):
        monkeypatch.setenv("MUTANT_UNDER_TEST", name)
        assert not mutation_order.release_free_memory()
    monkeypatch.setenv("MUTANT_UNDER_TEST", "")
    (tmp_path / "mutmut-stats.json").unlink()
    assert not mutation_order.release_free_memory()
    (tmp_path / "mutmut-stats.json").write_text("{}")
    blocks = [bytearray(1024) for _ in range(100 * 1024)]
    keep = bytearray(1024)  # allocated last: the heap's top stays in use, as in a real pass
    del blocks
    before = _resident_mb()
    assert mutation_order.release_free_memory()
    assert before - _resident_mb() >= 60.0
    del keep
