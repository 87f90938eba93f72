"""Kill tests (docs/mutation.md) for where ``gncrepro.rhc.codegen.compile_problem`` puts its
temporary files on a cache miss: the library is built into a temporary file in the checked cache
folder (not the system's temporary folder, which :mod:`gncrepro.cache_trust` does not check),
hidden and named after the library it becomes (``.<name>.so.XXXXXX.tmp``, the convention of every
temporary the cache writes: ``_replace``, ``write_manifest``), and the verified bytes are loaded
from a private copy in the same folder named after the problem.  The compiler and the loader are
replaced by recorders (no C is built): what is checked is the paths they are given."""

import os
import re
import tempfile
from pathlib import Path
from types import SimpleNamespace

import pytest
import sympy as sp

from gncrepro.rhc import OCP, codegen

x1, x2, u1 = sp.symbols("x1 x2 u1")
FAKE = b"\x7fELF not really a library"  # passes _build's magic check; never loaded


@pytest.fixture(scope="module")
def spec():
    return OCP.from_sympy([x1, x2], [u1], [x2, -x1 + u1], (x1**2 + u1**2) / 2, x1**2).spec


@pytest.fixture
def recorded(spec, tmp_path, monkeypatch):
    """``compile_problem(spec, tmp_path / "cache")`` on a cache miss (the process cache
    emptied), with the system's temporary folder moved to ``tmp_path / "elsewhere"``; returns
    the cache folder, the problem's name and what the build and the load were given."""
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(elsewhere))
    monkeypatch.setattr(codegen, "_LOADED", {})
    seen = {}

    def build(source, tmp):
        seen["build"] = (Path(source), Path(tmp), sorted(os.listdir(elsewhere)))
        return FAKE

    def load(name, source, library):
        library = Path(library)
        seen["load"] = (name, Path(source), library, library.read_bytes(),
                        sorted(os.listdir(elsewhere)))  # fmt: skip
        return SimpleNamespace(__name__=name)

    monkeypatch.setattr(codegen, "_build", build)
    monkeypatch.setattr(codegen, "CompiledProblem", load)
    cache = tmp_path / "cache"
    problem = codegen.compile_problem(spec, cache)
    name = f"gncrepro_ocp_{codegen.problem_key(spec)}"
    return SimpleNamespace(cache=cache, name=name, problem=problem, elsewhere=elsewhere, **seen)


def test_the_library_is_built_into_a_hidden_temporary_in_the_cache_folder(recorded):
    """The compiler writes into the checked cache folder (a build in the system's temporary
    folder would be read back from a folder nobody checked), under a hidden name of the
    library's own ending in ``.tmp`` (a build killed midway leaves no file that a reader of
    ``gncrepro_ocp_*.so`` takes for a library); the source it builds is the cache's."""
    source, tmp, others = recorded.build
    assert source == recorded.cache / f"{recorded.name}.c"
    assert tmp.parent == recorded.cache
    assert re.fullmatch(rf"\.{recorded.name}\.so\.[^.]+\.tmp", tmp.name), tmp.name
    assert others == []  # nothing in the system's temporary folder
    assert not tmp.exists()  # removed after the build, the bytes renamed into place
    assert (recorded.cache / f"{recorded.name}.so").read_bytes() == FAKE


def test_the_verified_bytes_are_loaded_from_a_private_copy_in_the_cache_folder(recorded):
    """``load_private_copy`` writes the bytes to a file of the checked folder named after the
    problem (``.<name>.XXXXXX.load.so``: the name the process's mappings and ``ctypes``'s errors
    show), not to the system's temporary folder; the object returned is the loaded one, with the
    cache's library as its ``library``."""
    name, source, path, data, others = recorded.load
    assert name == recorded.name and source == recorded.cache / f"{recorded.name}.c"
    assert path.parent == recorded.cache
    assert re.fullmatch(rf"\.{recorded.name}\.[^.]+\.load\.so", path.name), path.name
    assert data == FAKE and others == []
    assert not path.exists()  # the private copy is removed once loaded
    assert recorded.problem.__name__ == recorded.name
    assert recorded.problem.library == str(recorded.cache / f"{recorded.name}.so")
