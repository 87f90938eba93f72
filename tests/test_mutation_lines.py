"""Which tests ran the statement a mutant changes (tests/mutation_lines.py, docs/mutation.md)."""

import ast
import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import mutation_lines
import mutation_order

HERE = Path(__file__).resolve().parent

_SOURCE = '''"""A module."""

_CACHE = {}


def f(a, b=2):
    if a > 0:
        return a + b
    c = a - b
    return c


def g(a):
    return a * 2


def h(a):
    if a in _CACHE:
        return _CACHE[a]
    return a


class K:
    @classmethod
    def m(cls, x):
        if x:
            return 1
        return 0
'''

#: the module as mutmut rewrites it, in miniature: a trampoline in each function's place and the
#: original function copied, renamed, further down (g's copy does not match its source)
_MUTATED = '''"""A module."""

_CACHE = {}


def f(a, b=2):
    return x_f__mutmut_orig(a, b)


def g(a):
    return x_g__mutmut_orig(a)


def h(a):
    return x_h__mutmut_orig(a)


class K:
    @classmethod
    def m(cls, x):
        return cls.xǁKǁm__mutmut_orig(x)

    # padding, as mutmut's mutants would be


    @classmethod
    def xǁKǁm__mutmut_orig(cls, x):
        if x:
            return 1
        return 0


# padding


def x_f__mutmut_orig(a, b=2):
    if a > 0:
        return a + b
    c = a - b
    return c


def x_g__mutmut_orig(a):
    return a * 3


def x_h__mutmut_orig(a):
    if a in _CACHE:
        return _CACHE[a]
    return a
'''

_TESTS = """
import functools

import pytest
from pkg.mod import K, f, g, h


@pytest.fixture(scope="module")
def negative():
    return f(-1)


@functools.cache
def _built():
    return f(-2)


@pytest.fixture(scope="module")
def first():
    return _built()


@pytest.fixture(scope="module")
def second():
    return _built()


def test_first(first):
    assert first == -4


def test_second(second):
    assert second == -4


def test_positive():
    assert f(1) == 3


def test_negative(negative):
    assert negative == -3


def test_negative_again(negative):
    assert negative == -3


def test_k():
    assert K.m(1) == 1
    assert g(1) == 3 and h(1) == 1


def test_nothing():
    pass
"""

_DRIVER = """
import json, os, sys
import pytest
sys.path[:0] = ["src", "tests"]
os.environ["MUTANT_UNDER_TEST"] = "stats"
assert pytest.main(["-p", "no:cacheprovider", "--rootdir=.", "-q", "tests/test_m.py"]) == 0
import mutation_lines
assert not mutation_lines._index["lines"]  # the recorded pass records no lines
open("mutmut-stats.json", "w").write("{}")
os.environ["MUTANT_UNDER_TEST"] = ""  # the clean pass does
import mutation_order
mutation_order.LIBRARY_CACHES = (("pkg.mod", "_CACHE"),)
assert pytest.main(["-p", "no:cacheprovider", "--rootdir=.", "-q", "tests/test_m.py"]) == 0
out = {}
for name in sys.argv[1:]:
    reach = mutation_lines.tests_reaching(name)
    out[name] = None if reach is None else [sorted(reach[0]), sorted(reach[1])]
print("RESULT" + json.dumps(out))
"""


def _span(line):
    return [line, 4, line, 9]


def test_a_recorded_pass_tells_which_tests_ran_each_mutated_statement(tmp_path):
    """The real thing: pytest in a mutmut-like mutants folder, its recorded pass and then its
    clean pass with coverage.py: each test's lines, a module fixture's set-up credited to both
    tests that use it, a helper cached in the test module credited to both fixtures that call
    it, mapped from mutmut's copies back to the source, per mutated statement;
    a function that reads a library cache (here ``_CACHE``) gets no record."""
    (tmp_path / "src" / "pkg").mkdir(parents=True)
    (tmp_path / "src" / "pkg" / "__init__.py").write_text("")
    (tmp_path / "src" / "pkg" / "mod.py").write_text(_SOURCE)
    mutants = tmp_path / "mutants"
    (mutants / "src" / "pkg").mkdir(parents=True)
    (mutants / "src" / "pkg" / "__init__.py").write_text("")
    (mutants / "src" / "pkg" / "mod.py").write_text(_MUTATED)
    spans = {
        "pkg.mod.x_f__mutmut_1": _span(7),  # `a > 0`: every test that calls f
        "pkg.mod.x_f__mutmut_2": _span(8),  # `a + b`: the positive case only
        "pkg.mod.x_f__mutmut_3": _span(9),  # `a - b`: in the fixture's set-up
        "pkg.mod.x_f__mutmut_4": [6, 11, 6, 14],  # the default b=2: evaluated at import
        "pkg.mod.x_g__mutmut_1": _span(14),  # the copy differs from the source
        "pkg.mod.x_h__mutmut_1": _span(20),  # h reads a process cache
        "pkg.mod.xǁKǁm__mutmut_1": _span(28),  # `return 0`: no test gets there
    }
    meta = {"source_span_by_key": spans}
    (mutants / "src" / "pkg" / "mod.py.meta").write_text(json.dumps(meta))
    (mutants / "tests").mkdir()
    for name in ("conftest.py", "mutation_order.py", "mutation_collect.py", "mutation_lines.py"):
        shutil.copy(HERE / name, mutants / "tests" / name)
    (mutants / "tests" / "test_m.py").write_text(_TESTS)
    (mutants / "driver.py").write_text(_DRIVER)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MUTANT_UNDER_TEST")}
    out = subprocess.run(
        [sys.executable, "driver.py", *spans],
        cwd=mutants,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    got = json.loads(out.stdout.split("RESULT", 1)[1])
    t = "tests/test_m.py::"
    every = sorted(t + n for n in ("test_first", "test_k", "test_negative",
                                   "test_negative_again", "test_nothing", "test_positive",
                                   "test_second"))  # fmt: skip
    # a helper cached in the test module and called by two fixtures' set-ups runs for each:
    # the clean pass empties the test modules' caches before every test (in mutmut's
    # clean pass the tests run in an order that changes from run to run, so the first caller,
    # the only one the helper's lines would be credited to, changes too)
    built = [t + "test_first", t + "test_second"]
    assert got["pkg.mod.x_f__mutmut_1"] == [
        sorted([t + "test_negative", t + "test_negative_again", t + "test_positive", *built]),
        every,
    ]
    assert got["pkg.mod.x_f__mutmut_2"] == [[t + "test_positive"], every]
    assert got["pkg.mod.x_f__mutmut_3"] == [
        sorted([t + "test_negative", t + "test_negative_again", *built]),
        every,
    ]
    assert got["pkg.mod.xǁKǁm__mutmut_1"] == [[], every]
    # the record cannot tell: every test may reach these
    assert got["pkg.mod.x_f__mutmut_4"] is None
    assert got["pkg.mod.x_g__mutmut_1"] is None
    assert got["pkg.mod.x_h__mutmut_1"] is None


_STATEMENTS = textwrap.dedent("""
    def f(a, b=2):
        x = call(a,
                 b)
        if (a and
                b):
            y = 1
        elif a:
            pass
        for i in range(
                a):
            def inner(c=3):
                return c
        try:
            z = 1
        except (ValueError,
                KeyError):
            z = 2
        return lambda q: q + 1


    class C:
        @staticmethod
        def m(k=1):
            return k
""")


def test_the_statement_of_a_mutated_line_is_the_innermost_one_or_its_header():
    """A mutant's lines: the whole simple statement, a compound statement's header (a run that
    reaches it runs one of those lines), none for a function's own signature."""
    tree = ast.parse(_STATEMENTS)

    def lines(first, last=None):
        got = mutation_lines.statement_lines(tree, first, last or first)
        return None if got is None else sorted(got)

    assert lines(4) == [3, 4]  # the second line of a two-line call: the whole statement
    assert lines(6) == [5, 6]  # an `if` test over two lines: its header
    assert lines(7) == [7]
    assert lines(8) == [8]  # `elif a:` is a nested if's header
    assert lines(11) == [10, 11]  # the iterable of a `for`
    assert lines(12) == [12]  # a nested function's default: its `def` runs in f
    assert lines(13) == [13]
    assert lines(17) == [16, 17]  # an `except` clause over two lines
    assert lines(19) == [19]  # a lambda's body: the statement that holds it
    assert lines(2) is None  # f's own default, evaluated at import
    assert lines(23) is None  # a method's decorator
    assert lines(24) is None  # a method's default
    assert lines(25) == [25]
    assert lines(1) is None  # outside every statement


def test_a_test_that_never_ran_the_mutated_statement_is_not_kept(tmp_path, monkeypatch):
    """kept_node_ids drops the recorded tests that ran the function but not the statement,
    keeps the tests the record does not cover, and keeps the fastest test when none is left."""
    durations = {"tests/t.py::a": 0.1, "tests/t.py::b": 0.2, "tests/t.py::new": 0.3}
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": durations}))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(mutation_order, "_durations", {})
    monkeypatch.delenv(mutation_order.CAP_ENV, raising=False)
    index = {
        "lines": {"pkg.x_f": {5: {"tests/t.py::b"}, 6: {"tests/t.py::a"}}},
        "tests": {"tests/t.py::a", "tests/t.py::b"},
        "functions": {},
        "statements": {"pkg.x_f__mutmut_1": frozenset({5}), "pkg.x_f__mutmut_2": frozenset({7})},
    }
    monkeypatch.setattr(mutation_lines, "_index", index)
    ids = list(durations)
    assert mutation_order.kept_node_ids("pkg.x_f__mutmut_1", ids) == [
        "tests/t.py::b",
        "tests/t.py::new",  # not in the record: it may reach line 5
    ]
    index["tests"].add("tests/t.py::new")
    assert mutation_order.kept_node_ids("pkg.x_f__mutmut_1", ids) == ["tests/t.py::b"]
    # no recorded test ran line 7: the fastest test still runs (the mutant survives it)
    assert mutation_order.kept_node_ids("pkg.x_f__mutmut_2", ids) == ["tests/t.py::a"]
    # a mutant the record says nothing about keeps every test, fastest first
    assert mutation_order.kept_node_ids("pkg.x_f__mutmut_3", ids) == ids


def test_the_recording_runs_only_in_the_clean_pass_and_can_be_turned_off(tmp_path, monkeypatch):
    """Only mutmut's clean pass, in a mutants folder, starts coverage.py (after emptying the
    caches); GNCREPRO_MUTATION_BY_LINE=0 keeps mutmut's selection by function there too."""
    (tmp_path / "src").mkdir()
    (tmp_path / "mutmut-stats.json").write_text("{}")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(mutation_lines, "_rec", dict(mutation_lines._rec, cov=None))
    monkeypatch.setattr(
        mutation_lines, "_index", {k: type(v)() for k, v in mutation_lines._index.items()}
    )
    emptied = []
    config = object()
    for under in ("gncrepro.lq.x_f__mutmut_1", "stats"):  # a mutant; the recorded pass
        monkeypatch.setenv("MUTANT_UNDER_TEST", under)
        assert not mutation_lines.start_recording(config, lambda u=under: emptied.append(u))
    monkeypatch.setenv("MUTANT_UNDER_TEST", "")  # the clean pass
    monkeypatch.setenv(mutation_lines.SWITCH_ENV, "0")
    assert not mutation_lines.start_recording(config, lambda: emptied.append("off"))
    assert not emptied
    monkeypatch.delenv(mutation_lines.SWITCH_ENV)
    assert mutation_lines.start_recording(config, lambda: emptied.append("clean"))
    assert emptied == ["clean"]
    assert not mutation_lines.finish_recording(object())  # another session's end: not its own
    assert mutation_lines.finish_recording(config)
    assert not mutation_lines._recording()
