"""Kill test (docs/mutation.md) for ``CompiledProblem.__init__``'s documented attribute
``library``: the path of the shared library it loaded (an existing file beside the generated
source, whose name carries the problem's)."""

import functools
from pathlib import Path

import pytest
import sympy as sp

from gncrepro.rhc import OCP


@functools.cache
def _problem():
    x, u = sp.symbols("x u")
    ocp = OCP.from_sympy([x], [u], [u - x], (x**2 + u**2) / 2, x**2)
    ocp.compiled  # noqa: B018  (built once, in the fixture's setup)
    return ocp


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def test_library_is_the_loaded_shared_library(ocp):
    mod = ocp.compiled
    lib, src = Path(mod.library), Path(mod.__file__)
    assert isinstance(mod.library, str) and lib.is_file() and src.is_file()
    assert lib.parent == src.parent and lib.suffix in (".so", ".dylib", ".dll")
    assert mod.__name__ in lib.name


def test_a_problem_built_from_its_files_names_them(ocp):
    """Built directly from the generated source and the library (``compile_problem`` passes a
    private copy and then names the cached file): ``library`` is the path given."""
    from gncrepro.rhc.clib import CompiledProblem

    mod = ocp.compiled
    again = CompiledProblem(mod.__name__, Path(mod.__file__), Path(mod.library))
    assert again.library == mod.library and again.__file__ == mod.__file__
    assert (again.NX, again.NU, again.NW) == (1, 1, 1)
