"""What a mutant's pytest run collects in a mutation run (docs/mutation.md); no effect on any
other pytest run.

mutmut starts one pytest session per mutant (forked from its main process, so the modules are
already imported) with the node ids of the tests that reached the mutated function.  About
0.1 s of a cheap mutant's run was pytest finding those ids, not running them (measured on the
2-core VM, docs/mutation.md).  Under a mutant (``MUTANT_UNDER_TEST`` names one,
``...__mutmut_N``) this module

- keeps, before collection, only the node ids that :func:`mutation_order.kept_node_ids`
  keeps (:func:`narrow_args`);
- looks only at their files, the folders that hold them and the ``conftest.py`` files on the
  way (:func:`ignores`), not at the other 300 files of ``tests/`` (pytest makes a node of each
  file in a folder it enters, whichever it needs);
- makes items only of the test functions and classes the ids name (:func:`collects`);
- runs exactly the items whose node id is a kept id, in the kept order (:func:`selected`).

So a mutant runs the same tests as with its ids on the command line, in the same order.
"""

from __future__ import annotations

from pathlib import Path

from mutation_order import _mutant, in_order, kept_node_ids

#: under a mutant (:func:`narrow_args`): the kept node ids in run order, the test functions and
#: classes each test file's ids name (file node id -> names), and the absolute paths collected
_state: dict[str, object] = {"kept": [], "wanted": {}, "files": frozenset(), "dirs": frozenset()}


def narrow_args(config) -> None:
    """Under a mutant, before collection: keep only the command line's node ids that
    :func:`mutation_order.kept_node_ids` keeps (a mutant of the Riccati layer is handed about
    550 ids, of which it runs about 310), and note them, the names they give in each file and
    the paths to collect.  Arguments that are not all node ids (a folder, a file) are left
    alone, and nothing is narrowed.

    The ids stay on the command line: with their files instead, pytest took 0.12 s instead of
    0.09 s for a cheap mutant (median of 60, docs/mutation.md)."""
    _state.update(kept=[], wanted={}, files=frozenset(), dirs=frozenset())
    mutant = _mutant()
    args = config.args
    if not mutant or not args or not all("::" in arg for arg in args):
        return
    kept = kept_node_ids(mutant, list(args))
    wanted: dict[str, set[str]] = {}
    for nodeid in kept:
        path, _, rest = nodeid.partition("::")
        wanted.setdefault(path, set()).add(rest.split("::")[0].split("[")[0])
    root = Path(str(getattr(config, "rootpath", None) or Path.cwd()))
    files = {root / path for path in wanted}
    _state.update(
        kept=kept,
        wanted=wanted,
        files=frozenset(files),
        dirs=frozenset(parent for path in files for parent in path.parents),
    )
    args[:] = kept


def ignores(collection_path) -> bool:
    """Whether a mutant's run skips ``collection_path`` (absolute): under narrowed arguments
    (:func:`narrow_args`), every path but the kept test files, the folders that hold them and
    their ``conftest.py`` and ``__init__.py`` files."""
    if not _state["kept"]:
        return False
    path = Path(collection_path)
    if path in _state["files"] or path in _state["dirs"]:
        return False
    return not (path.name in ("conftest.py", "__init__.py") and path.parent in _state["dirs"])


def collects(collector, name: str) -> bool:
    """Whether ``collector`` (a test module) makes items of its attribute ``name``: under
    narrowed arguments, only the functions and classes the kept ids name.

    Not making the others changes nothing that runs (:func:`selected` would drop them).
    Outside a mutant, in a module no id names, and inside a class, everything is collected."""
    wanted = _state["wanted"]
    if not wanted:
        return True
    names = wanted.get(getattr(collector, "nodeid", None))
    return names is None or name in names or type(collector).__name__ != "Module"


def kept_files() -> frozenset[str]:
    """The test files of the kept ids (paths from the root, as in a node id); empty when
    nothing was narrowed."""
    return frozenset(_state["wanted"])


def selected(items: list) -> list | None:
    """Under narrowed arguments: the collected ``items`` whose node id is a kept id, in the
    kept order (a parametrised test's other cases, which the file brought in, are not among
    them); ``None`` when nothing was narrowed."""
    return in_order(items, _state["kept"]) if _state["kept"] else None
