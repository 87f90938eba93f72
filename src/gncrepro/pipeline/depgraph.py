"""Which ``gncrepro`` source files a workflow script imports (for Snakemake inputs).

Snakemake does not see Python imports, so each rule lists the package modules its script
imports, directly or transitively, among its inputs; an edit to one of them then reruns exactly
the jobs that use it.  The imports are found statically (``ast``), with the standard library
only, so the Snakefile can call this cheaply at parse time.  A module that reads a data file of
the package at run time (a template) names it in a module-level tuple ``__depends__`` (paths
relative to the module's folder), and the file counts as one of the module's sources.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

__all__ = ["script_deps", "module_deps", "import_table", "preload", "deps_table", "preload_deps"]

_PKG = "gncrepro"
_SRC = Path(__file__).resolve().parents[2]  # .../src


@cache
def _module_path(name: str) -> Path | None:
    parts = name.split(".")
    base = _SRC.joinpath(*parts)
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


def _data_files(tree: ast.Module, path: Path) -> list[Path]:
    """The files of a module-level ``__depends__ = ("name", ...)``."""
    out = []
    for node in tree.body:
        if isinstance(node, ast.Assign | ast.AnnAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(isinstance(t, ast.Name) and t.id == "__depends__" for t in targets):
                out += [path.parent / v for v in ast.literal_eval(node.value)]
    return out


@cache
def _parse(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), filename=str(path))


#: Source files of modules found earlier (:func:`preload_deps`), by module name.
_PRELOADED_DEPS: dict[str, tuple[str, ...]] = {}

#: Imports and data files found earlier (:func:`preload`), by path: ``(imports, data files)``.
_PRELOADED: dict[str, tuple[frozenset[str], list[Path]]] = {}


def _module_data(path: Path) -> list[Path]:
    if str(path) in _PRELOADED:
        return _PRELOADED[str(path)][1]
    return _data_files(_parse(path), path)


@cache
def _imports(path: Path, modname: str | None) -> frozenset[str]:
    if str(path) in _PRELOADED:
        return _PRELOADED[str(path)][0]
    tree = _parse(path)
    found: set[str] = set()
    pkg = None
    if modname is not None:
        pkg = modname if path.name == "__init__.py" else modname.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level and pkg is not None:
                base = pkg.split(".")
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            found.add(mod)
            found.update(f"{mod}.{a.name}" for a in node.names)  # "from pkg import submodule"
    return frozenset(m for m in found if m == _PKG or m.startswith(_PKG + "."))


def _with_parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[: k + 1]) for k in range(len(parts))]


@cache
def module_deps(name: str) -> tuple[str, ...]:
    """Source files (relative to the project root) of module ``name`` and all it imports."""
    if name in _PRELOADED_DEPS:
        return _PRELOADED_DEPS[name]
    if _PRELOADED_DEPS and _module_path(name) is None:
        # a name inside a module ("gncrepro.io.read_json", from "from gncrepro.io import
        # read_json"): the files of the module that holds it, rather than a walk of the graph
        parent = name.rpartition(".")[0]
        if parent in _PRELOADED_DEPS:
            return _PRELOADED_DEPS[parent]
    seen: set[str] = set()
    stack = [name]
    files: set[Path] = set()
    while stack:
        mod = stack.pop()
        for m in _with_parents(mod):
            if m in seen:
                continue
            seen.add(m)
            p = _module_path(m)
            if p is None:
                continue
            files.add(p)
            files.update(_module_data(p))
            stack.extend(_imports(p, m))
    root = _SRC.parent
    return tuple(sorted(str(f.relative_to(root)) for f in files))


def script_deps(script: str | Path) -> list[str]:
    """Package source files imported (transitively) by a workflow script.

    Parameters
    ----------
    script : str or Path
        Path of the script (e.g. ``workflow/scripts/run_study.py``).

    Returns
    -------
    list of str
        Paths relative to the project root, sorted (e.g. ``src/gncrepro/lq/riccati/solve.py``).
    """
    out: set[str] = set()
    for mod in sorted(_imports(Path(script), None)):
        out.update(module_deps(mod))
    return sorted(out)


def _modname(path: Path) -> str:
    parts = list(path.relative_to(_SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def import_table(scripts: list[str | Path]) -> dict:
    """The imports and data files of every package module and of ``scripts``, as JSON-able
    data for :func:`preload` (what a parse-time cache keeps between runs)."""
    out = {}
    for p in sorted((_SRC / _PKG).rglob("*.py")):
        out[str(p)] = [sorted(_imports(p, _modname(p))), [str(f) for f in _module_data(p)]]
    for s in scripts:
        s = Path(s)
        out[str(s)] = [sorted(_imports(s, None)), []]
    return out


def preload(table: dict) -> None:
    """Take the results of :func:`import_table` instead of parsing the files again."""
    for path, (imports, data) in table.items():
        _PRELOADED[path] = (frozenset(imports), [Path(f) for f in data])


def deps_table() -> dict[str, list[str]]:
    """:func:`module_deps` of every package module, as JSON-able data for
    :func:`preload_deps` (what a parse-time cache keeps between runs)."""
    mods = sorted({_modname(p) for p in (_SRC / _PKG).rglob("*.py")})
    return {m: list(module_deps(m)) for m in mods}


def preload_deps(table: dict[str, list[str]]) -> None:
    """Take the results of :func:`deps_table` instead of walking the imports again."""
    _PRELOADED_DEPS.update((m, tuple(files)) for m, files in table.items())
