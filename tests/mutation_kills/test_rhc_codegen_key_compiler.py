"""Kill test (docs/mutation.md) for ``problem_key``'s compiler part: the key follows the
compiler command that builds the library (``cache_trust.compiler_command``: ``$CC`` split as a
shell would, else ``cc``), so the spellings of the same command (``CC`` unset, empty, ``cc``)
share one key, hence one cached library, and another command has another key."""

import pytest
import sympy as sp

from gncrepro.cache_trust import compiler_command
from gncrepro.rhc import OCP, codegen

x1, x2, u1 = sp.symbols("x1 x2 u1")


@pytest.fixture(scope="module")
def spec():
    return OCP.from_sympy([x1, x2], [u1], [x2, -x1 + u1], (x1**2 + u1**2) / 2, x1**2).spec


def test_one_compiler_command_one_key(spec, monkeypatch):
    monkeypatch.delenv("CC", raising=False)
    unset = codegen.problem_key(spec)
    for text in ("", "cc"):
        monkeypatch.setenv("CC", text)
        assert compiler_command()[0].endswith("cc")  # the same compiler, resolved on PATH
        assert codegen.problem_key(spec) == unset  # so the same key: the cache is shared
    monkeypatch.setenv("CC", "cc -O0")  # another command (a flag more): another library
    assert codegen.problem_key(spec) != unset
