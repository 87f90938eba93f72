"""What a mutant's pytest run collects (tests/mutation_collect.py, docs/mutation.md)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import mutation_collect
import mutation_order

HERE = Path(__file__).resolve().parent
MUTANT = "gncrepro.lq.x_f__mutmut_3"


def _setup(tmp_path, monkeypatch, durations, mutant=MUTANT):
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": durations}))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(mutation_order, "_durations", {})
    monkeypatch.setattr(mutation_collect, "_state", dict(mutation_collect._state))
    monkeypatch.setenv("MUTANT_UNDER_TEST", mutant)
    monkeypatch.delenv(mutation_order.CAP_ENV, raising=False)


def test_under_a_mutant_only_the_kept_ids_and_their_files_are_collected(tmp_path, monkeypatch):
    durations = {
        "tests/test_rhc.py::t": 0.1,
        "tests/test_riccati.py::slow": 0.9,
        "tests/test_riccati.py::b[2]": 0.3,
        "tests/test_riccati.py::a": 0.2,
    }
    _setup(tmp_path, monkeypatch, durations, mutant="gncrepro.lq.riccati.core.x_refine__mutmut_3")
    config = SimpleNamespace(args=list(durations), rootpath=tmp_path)
    mutation_collect.narrow_args(config)
    # another module's test and the one over the 0.5 s cap are not collected; another file is
    # not even looked at
    assert config.args == ["tests/test_riccati.py::a", "tests/test_riccati.py::b[2]"]
    assert not mutation_collect.ignores(tmp_path / "tests" / "test_riccati.py")
    assert not mutation_collect.ignores(tmp_path / "tests")
    assert not mutation_collect.ignores(tmp_path / "tests" / "conftest.py")
    assert mutation_collect.ignores(tmp_path / "tests" / "test_rhc.py")
    assert mutation_collect.ignores(tmp_path / "tests" / "mutation_kills")
    assert mutation_collect.ignores(tmp_path / "tests" / "mutation_kills" / "conftest.py")
    # a folder or a file on the command line (not mutmut's node ids) is left alone
    config = SimpleNamespace(args=["tests/test_riccati.py::a", "tests"], rootpath=tmp_path)
    mutation_collect.narrow_args(config)
    assert config.args == ["tests/test_riccati.py::a", "tests"]
    assert not mutation_collect.ignores(tmp_path / "tests" / "test_rhc.py")
    # outside a mutant nothing changes
    monkeypatch.setenv("MUTANT_UNDER_TEST", "stats")
    config = SimpleNamespace(args=list(durations), rootpath=tmp_path)
    mutation_collect.narrow_args(config)
    assert config.args == list(durations)
    assert mutation_collect.selected([]) is None


def test_under_a_mutant_a_module_makes_items_only_of_the_tests_its_ids_name(tmp_path, monkeypatch):
    """A module makes no items of the functions no kept id names (they would never be
    selected), while a class's methods, another module and any run outside a mutant are
    collected as usual."""

    class Module:  # pytest's collector of a test file, by its class name
        nodeid = "tests/test_riccati.py"

    class Class:
        nodeid = "tests/test_riccati.py::TestX"

    durations = {
        "tests/test_riccati.py::test_a[1-x]": 0.1,
        "tests/test_riccati.py::TestX::test_m": 0.1,
        "tests/test_riccati.py::test_slow": 0.9,
    }
    _setup(tmp_path, monkeypatch, durations, mutant="gncrepro.lq.riccati.core.x_refine__mutmut_3")
    mutation_collect.narrow_args(SimpleNamespace(args=list(durations), rootpath=tmp_path))
    assert mutation_collect.collects(Module(), "test_a")
    assert mutation_collect.collects(Module(), "TestX")
    assert not mutation_collect.collects(Module(), "test_slow")  # over the cap: not kept
    assert not mutation_collect.collects(Module(), "test_other")
    assert mutation_collect.collects(Class(), "test_anything")
    other = Module()
    other.nodeid = "tests/test_rhc.py"
    assert mutation_collect.collects(other, "test_other")
    monkeypatch.setenv("MUTANT_UNDER_TEST", "stats")
    mutation_collect.narrow_args(SimpleNamespace(args=list(durations), rootpath=tmp_path))
    assert mutation_collect.collects(Module(), "test_other")


def test_the_selected_items_are_the_kept_ids_in_the_kept_order(tmp_path, monkeypatch):
    durations = {"t.py::a[1]": 0.3, "t.py::a[2]": 0.1, "t.py::b": 0.2}
    _setup(tmp_path, monkeypatch, durations)
    mutation_collect.narrow_args(SimpleNamespace(args=list(durations), rootpath=tmp_path))
    items = [
        SimpleNamespace(nodeid=n) for n in ("t.py::a[1]", "t.py::a[2]", "t.py::a[3]", "t.py::b")
    ]
    # a[3] came with the file but no id names it; the rest run fastest first
    assert [i.nodeid for i in mutation_collect.selected(items)] == [
        "t.py::a[2]",
        "t.py::b",
        "t.py::a[1]",
    ]


_TESTS = """
import pytest

@pytest.mark.parametrize("k", [1, 2, 3])
def test_p(k):
    pass

def test_a():
    pass

def test_b():
    pass

class TestC:
    def test_m(self):
        pass
"""


def test_a_mutants_pytest_session_runs_the_kept_ids_in_order_and_collects_nothing_else(tmp_path):
    """The real thing: pytest under a mutant, in a mutmut-like folder with the project's
    conftest, runs exactly the kept node ids, fastest first; a parametrised test's other case,
    a test over the cap and a file that fails on import (never collected) change nothing."""
    tests = tmp_path / "tests"
    (tests / "other").mkdir(parents=True)
    for name in ("conftest.py", "mutation_order.py", "mutation_collect.py", "mutation_lines.py"):
        shutil.copy(HERE / name, tests / name)
    (tests / "test_x.py").write_text(_TESTS)
    (tests / "test_broken.py").write_text("raise RuntimeError('collected')\n")
    (tests / "other" / "test_other.py").write_text("raise RuntimeError('collected')\n")
    durations = {
        "tests/test_x.py::test_p[1]": 0.1,
        "tests/test_x.py::test_p[3]": 0.05,
        "tests/test_x.py::test_a": 0.2,
        "tests/test_x.py::test_b": 0.9,
        "tests/test_x.py::TestC::test_m": 0.01,
        "tests/test_broken.py::test_z": 0.9,
    }
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": durations}))
    env = dict(os.environ, MUTANT_UNDER_TEST=MUTANT)
    env.pop(mutation_order.CAP_ENV, None)
    args = ["-p", "no:cacheprovider", "--rootdir=.", "-v", "-x", *durations]
    out = subprocess.run(
        [sys.executable, "-m", "pytest", *args],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    ran = [line.split()[0] for line in out.stdout.splitlines() if line.endswith("%]")]
    assert ran == [
        "tests/test_x.py::TestC::test_m",
        "tests/test_x.py::test_p[3]",
        "tests/test_x.py::test_p[1]",
        "tests/test_x.py::test_a",
    ]
