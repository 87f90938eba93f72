"""Which tests ran each statement of the mutated functions in a mutation run's clean pass
(docs/mutation.md); no effect on any other pytest run.

mutmut hands each mutant the tests that *called* the mutated function in its recorded pass.
Many of them never run the mutated statement (another branch, an early return): with the same
inputs, such a test takes the same path under the mutant and cannot tell it apart.  This module

- records, during mutmut's clean pass (``MUTANT_UNDER_TEST`` empty, in mutmut's main process,
  after its recorded pass, from the same cold caches), with coverage.py (a dependency of
  mutmut), the lines each test ran in the mutated functions, a fixture's set-up credited to
  every test that uses the fixture (:func:`start_recording` ... :func:`finish_recording`);
- maps them to the lines of the original source (mutmut runs a copy of each function, its
  ``__mutmut_orig``, elsewhere in the mutated file), checking the copy's text line by line;
- answers, under a mutant, which of the recorded tests ran the statement that holds the
  mutated code (:func:`tests_reaching`), from the span mutmut notes for each mutant.

The record lives in the main process only, which every mutant's run is forked from, and covers
the tests the clean pass ran (every test of a mutated function; a test it did not run is kept).
It says nothing (``None``: keep every test) for a mutant in its
function's signature (defaults are evaluated at import), in a statement without code of its own,
in a function whose copy does not match the source, or in a function that reads one of the
library's process caches (:data:`mutation_order.LIBRARY_CACHES`): a mutant's run empties them,
so such a function can run lines under a mutant that it skipped in the clean pass.
"""

from __future__ import annotations

import ast
import json
import os
import re
from pathlib import Path

ORIG = "__mutmut_orig"
#: ``0`` turns the recording and the selection by line off (mutmut's selection by function, as
#: before; for comparison)
SWITCH_ENV = "GNCREPRO_MUTATION_BY_LINE"

#: the recording in progress: the coverage object and the config that started it, the context
#: stack (test id, then fixtures being set up), the tests that ran, the fixtures each test uses
_rec: dict = {"cov": None, "owner": None, "stack": [], "tests": set(), "uses": {}, "each": None}
#: the record: function key -> original line -> test ids; the tests recorded; function key ->
#: (original file, lines with code of the copy); mutant -> the original lines of its statement
_index: dict = {"lines": {}, "tests": set(), "functions": {}, "statements": {}}


def enabled() -> bool:
    """Whether the selection by line is on (:data:`SWITCH_ENV` is not ``0``)."""
    return os.environ.get(SWITCH_ENV, "").strip() != "0"


def _recording() -> bool:
    return _rec["cov"] is not None


def start_recording(config, empty_caches=None, before_each_test=None) -> bool:
    """In mutmut's clean pass, at ``pytest_configure``: call ``empty_caches`` (so the tests run
    from the same cold caches as in the recorded pass), then start coverage.py on ``src/`` of
    the mutants folder (the working directory), no config file, no data file; whether it did.
    ``before_each_test`` is called as each test starts, before its fixtures are set up.

    The test modules' own caches (:func:`mutation_order.clear_test_caches`, the intended
    ``before_each_test``) must be emptied there: a helper cached in a test module and called by
    two fixtures runs once, during the first one's set-up, so its lines would be credited to
    that fixture's tests alone; mutmut's clean pass runs its tests in an order that changes
    from run to run (a set of node ids), so which tests those are would change too, and a
    mutant that only the other fixture's tests catch survives one run and is killed in the
    next (``rhc.ocp_spec.canonical_spec`` mutants 188 and 189: docs/mutation.md).

    Not in the recorded pass: coverage.py makes the tests 2.5 times slower (median), and mutmut
    keeps that pass's durations, which the cap on a test's duration reads
    (:func:`mutation_order.cap_seconds`)."""
    if os.environ.get("MUTANT_UNDER_TEST", None) != "" or _recording() or not enabled():
        return False
    src = Path("src").resolve()
    if not src.is_dir() or not Path("mutmut-stats.json").is_file():
        return False
    try:
        import coverage
    except ImportError:
        return False
    if empty_caches is not None:
        empty_caches()
    cov = coverage.Coverage(data_file=None, config_file=False, source=[str(src)], branch=False)
    _rec.update(cov=cov, owner=config, stack=[], tests=set(), uses={}, each=before_each_test)
    cov.start()
    return True


def _switch() -> None:
    _rec["cov"].switch_context(_rec["stack"][-1] if _rec["stack"] else "")


def enter(context: str) -> None:
    """Lines run from now on are credited to ``context`` (a test's node id, or a fixture's
    ``fixture:<id>``), until :func:`leave`."""
    if _recording():
        if "::" in context and _rec["each"] is not None:
            _rec["each"]()
        _rec["stack"].append(context)
        if "::" in context:
            _rec["tests"].add(context)
        _switch()


def leave() -> None:
    """Back to the context before the last :func:`enter`."""
    if _recording() and _rec["stack"]:
        _rec["stack"].pop()
        _switch()


def fixture_context(fixturedef) -> str:
    return f"fixture:{id(fixturedef)}"


def note_fixtures(item) -> None:
    """The fixtures test ``item`` uses: their set-up's lines count as the test's."""
    if _recording():
        _rec["uses"][item.nodeid] = {
            fixture_context(fd) for fds in item._fixtureinfo.name2fixturedefs.values() for fd in fds
        }


def _code_lines(code) -> set[int]:
    """The lines with code of ``code`` and of the functions, lambdas and comprehensions in it."""
    lines = {line for _, _, line in code.co_lines() if line is not None}
    for const in code.co_consts:
        if hasattr(const, "co_lines"):
            lines |= _code_lines(const)
    return lines


def _orig_functions(module) -> dict[str, object]:
    """mutmut's copies of the original functions in a mutated module: key (mutmut's name of the
    function, ``module.x_f`` or ``module.xǁClassǁmethod``) -> function."""
    found = {}
    holders = [vars(module)] + [vars(v) for v in vars(module).values() if isinstance(v, type)]
    for holder in holders:
        for name, value in list(holder.items()):
            if not (isinstance(name, str) and name.endswith(ORIG)):
                continue
            func = getattr(value, "__func__", None) or getattr(value, "fget", None) or value
            if hasattr(func, "__code__"):
                found[f"{module.__name__}.{name[: -len(ORIG)]}"] = func
    return found


def _plain_name(key: str) -> str:
    name = key.rsplit(".", 1)[1]
    return name.rsplit("ǁ", 1)[1] if "ǁ" in name else name[2:]


def _original_defs(tree: ast.Module) -> dict[str, int]:
    """First line (decorators included) of each top-level function and method, by mutmut's
    function name without the module (``x_f``, ``xǁClassǁmethod``)."""
    defs = {}
    for node in tree.body:
        inner = []
        if isinstance(node, ast.ClassDef):
            inner = [(f"xǁ{node.name}ǁ", n) for n in node.body]
        for prefix, fn in [("x_", node)] + inner:
            if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                defs[prefix + fn.name] = min([fn.lineno] + [d.lineno for d in fn.decorator_list])
    return defs


def _match_copies(module, path: Path, root: Path, mutated_lines: list[str]) -> dict:
    """For each copied function of ``module`` (its file ``path`` in the mutants folder
    ``root``, read as ``mutated_lines``) whose copy matches the original source (the same path
    one folder up) line by line: key -> (original file, offset from the copy's lines to the
    original's, the copy's lines with code)."""
    try:
        original = root.parent / path.relative_to(root)
        original_lines = original.read_text(encoding="utf-8").splitlines()
        defs = _original_defs(ast.parse("\n".join(original_lines)))
    except (OSError, ValueError, SyntaxError):
        return {}
    mapped = {}
    for key, func in _orig_functions(module).items():
        first = defs.get(key.rsplit(".", 1)[1])
        if first is None:
            continue
        offset = func.__code__.co_firstlineno - first
        lines = _code_lines(func.__code__)
        copy_name, plain = key.rsplit(".", 1)[1] + ORIG, _plain_name(key)
        if all(
            0 < line - offset <= len(original_lines)
            and line <= len(mutated_lines)
            and mutated_lines[line - 1].replace(copy_name, plain)
            == original_lines[line - offset - 1]
            for line in lines
        ):
            mapped[key] = (str(original), offset, {line - offset for line in lines})
    return mapped


def finish_recording(config, cache_names: tuple[str, ...] = ()) -> bool:
    """At the end of the clean pass (``pytest_unconfigure`` of the config that started it):
    stop coverage.py, add what it saw to the record and find each mutant's statement
    (:func:`prime`, with ``cache_names``); whether it did."""
    if not _recording() or config is not _rec["owner"]:
        return False
    import sys

    cov = _rec["cov"]
    cov.stop()
    root = Path("src").resolve().parent
    by_file: dict[str, dict[int, tuple[str, int]]] = {}
    for module in list(sys.modules.values()):
        file = getattr(module, "__file__", None) or ""
        if not file.startswith(str(root / "src")):
            continue
        for key, (original, offset, lines) in _match_copies(
            module, Path(file), root, Path(file).read_text(encoding="utf-8").splitlines()
        ).items():
            _index["functions"][key] = (original, lines)
            owner = by_file.setdefault(str(Path(file).resolve()), {})
            for line in lines:
                owner[line + offset] = (key, line)
    users: dict[str, set[str]] = {}
    for test, fixtures in _rec["uses"].items():
        for fixture in fixtures:
            users.setdefault(fixture, set()).add(test)
    import warnings

    with warnings.catch_warnings():  # "no data was collected": no mutated function ran
        warnings.simplefilter("ignore")
        data = cov.get_data()
    for file in data.measured_files():
        owner = by_file.get(str(Path(file).resolve()))
        if not owner:
            continue
        for line, contexts in data.contexts_by_lineno(file).items():
            if line not in owner:
                continue
            key, original_line = owner[line]
            tests = _index["lines"].setdefault(key, {}).setdefault(original_line, set())
            for context in contexts:
                if "::" in context and not context.startswith("fixture:"):
                    tests.add(context)
                else:
                    tests |= users.get(context, set())
    _index["tests"] |= _rec["tests"]
    _rec.update(cov=None, owner=None, stack=[], tests=set(), uses={}, each=None)
    prime(cache_names)
    return True


def statement_lines(tree: ast.Module, first: int, last: int) -> frozenset[int] | None:
    """The lines of the innermost statement of ``tree`` that holds source lines ``first`` to
    ``last`` (for a compound statement whose header holds them, its header's lines: a run
    that reaches the statement runs one of them); ``None`` for a top-level function's or a
    method's own header (its defaults are evaluated at import) or outside every function."""
    best, best_parent = None, None
    todo = [(tree, None)]
    while todo:
        node, parent = todo.pop()
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.stmt, ast.excepthandler, ast.match_case)):
                start = getattr(child, "lineno", None) or child.pattern.lineno
                start = min([start] + [d.lineno for d in getattr(child, "decorator_list", [])])
                end = getattr(child, "end_lineno", None) or child.body[-1].end_lineno
                if start <= first and last <= end:
                    best, best_parent = (child, start, end), node
                    todo.append((child, node))
            elif not isinstance(child, ast.expr):
                todo.append((child, parent))
    if best is None:
        return None
    node, start, end = best
    body = getattr(node, "body", None)
    if isinstance(body, list) and body and last < body[0].lineno:
        end = body[0].lineno - 1  # the header: `if test:`, `for x in it:`, `def f(a=1):`
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and isinstance(
            best_parent, (ast.Module, ast.ClassDef)
        ):
            return None
    return frozenset(range(start, end + 1))


def _key(mutant: str) -> str:
    return re.sub(r"__mutmut_\d+$", "", mutant.replace("__init__.", ""))


def _reads_a_cache(original_lines: list[str], lines: set[int], names: tuple[str, ...]) -> bool:
    text = "\n".join(original_lines[min(lines) - 1 : max(lines)])
    return any(re.search(rf"\b{re.escape(name)}\b", text) for name in names)


def prime(cache_names: tuple[str, ...] = ()) -> int:
    """At the end of mutmut's clean pass (its main process, in the mutants folder): the
    original lines of the statement each mutant of a recorded function changes,
    from the spans mutmut notes (``src/**/*.py.meta``); the number of mutants with lines.
    Functions whose source names one of ``cache_names`` get none (module docstring)."""
    if not _index["lines"]:
        return 0
    trees: dict[str, tuple[ast.Module, list[str]]] = {}
    statements = _index["statements"]
    for meta in Path("src").rglob("*.py.meta"):
        try:
            spans = json.loads(meta.read_text(encoding="utf-8")).get("source_span_by_key") or {}
        except (OSError, ValueError, AttributeError):
            continue
        for mutant, span in spans.items():
            info = _index["functions"].get(_key(mutant))
            if info is None or not span:
                continue
            original, code_lines = info
            if original not in trees:
                text = Path(original).read_text(encoding="utf-8")
                trees[original] = (ast.parse(text), text.splitlines())
            tree, original_lines = trees[original]
            if _reads_a_cache(original_lines, code_lines, cache_names):
                continue
            lines = statement_lines(tree, span[0], span[2])
            if lines and lines & code_lines:
                statements[mutant.replace("__init__.", "")] = lines & code_lines
    return len(statements)


def tests_reaching(mutant: str) -> tuple[set[str], set[str]] | None:
    """Under a mutant: (the tests that ran the statement it changes in the clean pass, every
    test the record covers), or ``None`` when the record cannot tell (module docstring): then every
    test may reach it."""
    lines = _index["statements"].get(mutant)
    if not lines:
        return None
    by_line = _index["lines"].get(_key(mutant), {})
    reach: set[str] = set()
    for line in lines:
        reach |= by_line.get(line, set())
    return reach, _index["tests"]
