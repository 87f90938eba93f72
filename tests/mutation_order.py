"""Test order and cap for mutation runs (docs/mutation.md); no effect on any other pytest run.

mutmut runs, for each mutant, the tests that called the mutated function in its recorded run,
with ``-x`` (it stops at the first failure), in no particular order.  Under a mutant (mutmut
sets ``MUTANT_UNDER_TEST`` to the mutant's name, ``...__mutmut_N``) this module

- runs those tests fastest first (the durations mutmut recorded in ``mutmut-stats.json``, in
  the mutants folder that is the working directory of the run), so a mutant that some fast
  test catches costs that test's time, not a compile of a C kernel;
- for a mutant of a module listed in :data:`TARGETS`, keeps only the tests of that module's
  own test files (the Riccati layer's mutants run the Riccati tests, not the C/GMRES tests
  that happen to solve a Riccati equation on the way) and the kill tests
  (:data:`KILL_TESTS`, whatever their file's name);
- leaves out the tests whose recorded duration exceeds ``GNCREPRO_MUTATION_MAX_TEST_S``
  seconds (default :data:`DEFAULT_CAP_S`; ``0`` or a negative value: no cap);
- leaves out the tests that ran the mutated function but not the statement the mutant changes
  (recorded in mutmut's clean pass, :mod:`mutation_lines`): with the same inputs they take the
  same path under the mutant, so this changes no verdict;

unless none would be left: then it keeps the fastest of the tests mutmut selected, so no mutant
is left untested by these filters.  They change verdicts only for a mutant that nothing but a
slow test, or another module's test, catches: it is then a survivor, which the run's record
lists (the cap is recorded in ``benchmarks/results/mutation.json``).
"""

from __future__ import annotations

import json
import os
import re
from collections import Counter
from pathlib import Path
from types import ModuleType

from mutation_lines import tests_reaching

#: tests that took longer than this in mutmut's recorded run are left out of each mutant's run
DEFAULT_CAP_S = 0.5
CAP_ENV = "GNCREPRO_MUTATION_MAX_TEST_S"
_durations: dict[str, float] = {}
#: mutated module prefix -> the test files (path prefixes) that target it, first match wins (the
#: kill tests, :data:`KILL_TESTS`, run for every module)
TARGETS = (
    ("gncrepro.lq.riccati.", ("tests/test_riccati", "tests/test_carex")),
    ("gncrepro.lq.poles.", ("tests/test_poles",)),
    ("gncrepro.rhc.", ("tests/test_rhc", "tests/test_tether", "tests/test_timings")),
)


#: the kill tests (written against survivors, each fast and aimed at a function): kept for a
#: mutant of any module, whatever their file is named (``test_compiled_...`` for ``rhc/``)
KILL_TESTS = "tests/mutation_kills/"


def _targets(mutant: str) -> tuple[str, ...] | None:
    for prefix, files in TARGETS:
        if mutant.startswith(prefix):
            return files
    return None


#: mutmut's recorded call graph (``function_dependencies``: each function -> the functions it
#: was called from) and the functions its recorded pass reached, read with the durations
_graph: dict[str, object] = {"callers": {}, "reached": frozenset()}


def _recorded_durations() -> dict[str, float]:
    """mutmut's recorded duration per test node id (seconds), read once per process (with
    its call graph, :data:`_graph`)."""
    if not _durations:
        try:
            data = json.loads(Path("mutmut-stats.json").read_text(encoding="utf-8"))
            _durations.update(data.get("duration_by_test", {}))
            _graph["callers"] = {
                k: tuple(v) for k, v in (data.get("function_dependencies") or {}).items()
            }
            _graph["reached"] = frozenset(data.get("tests_by_mangled_function_name") or ())
        except (OSError, ValueError, AttributeError, TypeError):
            pass
    return _durations


def cap_seconds() -> float | None:
    """The cap from ``GNCREPRO_MUTATION_MAX_TEST_S`` (seconds), ``None`` for no cap."""
    raw = os.environ.get(CAP_ENV, "").strip()
    try:
        cap = float(raw) if raw else DEFAULT_CAP_S
    except ValueError:
        raise ValueError(f"{CAP_ENV} must be a number of seconds, got {raw!r}") from None
    return cap if cap > 0 else None


#: the test modules among ``sys.modules`` (:func:`_test_modules`), by name, and the modules
#: looked at so far (name -> module)
_test_module_index: dict[str, dict] = {"seen": {}, "modules": {}}


def _test_modules() -> list:
    """The loaded modules whose file is in tests/; only the modules added or replaced in
    ``sys.modules`` since the last call are looked at (a look at each of some 3,000 modules'
    ``__file__`` costs about 0.01 s, which a mutant forked from a primed process,
    :func:`prime_for_mutants`, no longer spends: the tests import more after the priming)."""
    import sys

    here = str(Path(__file__).resolve().parent)
    seen, found = _test_module_index["seen"], _test_module_index["modules"]
    loaded = dict(sys.modules)
    for name in [name for name in found if loaded.get(name) is not found[name]]:
        del found[name]
    for name, mod in loaded.items():
        if seen.get(name) is not mod and (getattr(mod, "__file__", None) or "").startswith(here):
            found[name] = mod
    _test_module_index["seen"] = loaded
    return list(found.values())


def _in_clean_pass() -> bool:
    """Whether this is mutmut's clean pass: no mutant, in the mutants folder (where
    ``mutmut-stats.json`` is), in the process every mutant's run is forked from."""
    return os.environ.get("MUTANT_UNDER_TEST", None) == "" and Path("mutmut-stats.json").is_file()


def prime_for_mutants() -> bool:
    """In mutmut's clean pass (no mutant, in the mutants folder where ``mutmut-stats.json``
    is): read the recorded durations and find the test modules once, in the process every
    mutant's run is forked from; whether it did.

    Each mutant then inherits them instead of parsing the 5 MB stats file (0.03 to 0.07 s of a
    cheap mutant's 0.2 s, measured on the 2-core VM, docs/mutation.md) and looking through
    every loaded module.  The clean pass runs after mutmut has saved its stats, so the
    durations are the ones it selects the tests by."""
    if not _in_clean_pass():
        return False
    _durations.clear()
    _recorded_durations()
    _test_modules()
    return True


def release_free_memory() -> bool:
    """At the end of mutmut's clean pass (no mutant, in the mutants folder where
    ``mutmut-stats.json`` is): collect the garbage and hand the C heap's free pages back to the
    system (glibc's ``malloc_trim``; elsewhere only the collection); whether it trimmed.

    Every mutant's run is forked from this process.  On the 2-core VM a fork and its child's
    exit cost about 0.12 ms a megabyte of the parent's resident heap (its page tables are
    copied, then torn down), and after the recorded and the clean passes a third of that heap
    is free memory malloc keeps: trimming took a parent from 621 to 371 MB and its fork and
    exit from 62 to 49 ms (docs/mutation.md).  Nothing a test sees changes."""
    if not _in_clean_pass():
        return False
    import ctypes
    import gc

    gc.collect()
    try:
        trim = ctypes.CDLL(None).malloc_trim
    except (OSError, AttributeError):  # not glibc
        return False
    trim(0)
    return True


def _modules_that_run(modules: list, files: frozenset[str]) -> list:
    """Of the test modules ``modules``: those a mutant's run can call into, when it runs only
    the test files ``files`` (paths from the root, as in a node id, which a module's
    ``__file__`` ends with; empty: all of ``modules``): those files, every
    module that is not a test file (``conftest.py``, the shared ``_*.py`` set-up), and, again
    and again, each module one of these takes an object from (``from test_x import _problem``)
    or imports whole."""
    if not files:
        return modules
    by_name = {mod.__name__: mod for mod in modules}
    ends = tuple("/" + path.replace(os.sep, "/") for path in files)
    run = {
        id(mod): mod
        for mod in modules
        if mod.__file__.replace(os.sep, "/").endswith(ends)
        or not Path(mod.__file__).name.startswith("test_")
    }
    todo = list(run.values())
    while todo:
        for value in list(vars(todo.pop()).values()):
            name = getattr(
                value, "__name__" if isinstance(value, ModuleType) else "__module__", None
            )
            other = by_name.get(name) if isinstance(name, str) else None
            if other is not None and id(other) not in run:
                run[id(other)] = other
                todo.append(other)
    return list(run.values())


def clear_test_caches(files: frozenset[str] = frozenset()) -> int:
    """Empty the ``functools.cache``/``lru_cache`` caches that test modules define; the number
    emptied.  Given the test files a mutant's run has kept (paths from the root), only those of
    the modules it can call into (:func:`_modules_that_run`): the others' tests do not run.

    mutmut's recorded run executes every selected test in its own process and forks each
    mutant's run from it, so a test helper's cache filled there (a problem built once per
    process) would hand every mutant the object the unmutated code built, and a mutant of the
    builder would never run.  The library's own caches: :func:`clear_library_caches`."""
    import functools

    emptied = 0
    for mod in _modules_that_run(_test_modules(), files):
        for value in list(vars(mod).values()):
            if isinstance(value, functools._lru_cache_wrapper) and value.cache_info().currsize:
                value.cache_clear()
                emptied += 1
    return emptied


#: the library's process caches (module, name) in the mutated packages: objects made from a
#: problem, by its content, and LAPACK workspace sizes, by order (every module-level dict that
#: starts empty there; tests/test_mutation_order_library_caches.py finds them in the sources)
LIBRARY_CACHES = (
    ("gncrepro.lq.lyapunov", "_GEES_LWORK"),
    ("gncrepro.lq.poles.kernels", "_LWORK_GEEV"),
    ("gncrepro.lq.poles.kernels", "_LWORK_GEES"),
    ("gncrepro.rhc.codegen", "_LOADED"),
    ("gncrepro.rhc.codegen", "_EXPRESSIONS"),
    ("gncrepro.rhc.ocp_numeric", "_MADE"),
    ("gncrepro.rhc.open_loop", "_OPTIMA"),
)


#: the caches whose entry is a function of its key alone (sympy expressions, compared by
#: content), made by the one function that reads and fills it (mutmut's name of it) and what that
#: calls: a mutant of a function the maker never reached in the recorded pass, directly or
#: through what it calls (mutmut's call graph), finds in them what it would make itself, and keeps
#: them (:func:`caches_to_clear`).  The others are emptied under every mutant: ``_LOADED``'s
#: library names a file in a folder pytest may have removed, ``_OPTIMA`` runs a solver whose
#: code an OCP's closures carry, the LAPACK sizes are cheap to ask again.
MADE_BY = {
    ("gncrepro.rhc.codegen", "_EXPRESSIONS"): "gncrepro.rhc.codegen.x__expressions_text",
    ("gncrepro.rhc.ocp_numeric", "_MADE"): "gncrepro.rhc.ocp_numeric.x_numeric_functions",
}


def _callers_of(function: str) -> set[str]:
    """``function`` and every function it was called from, directly or not, in mutmut's
    recorded pass (:data:`_graph`)."""
    callers = _graph["callers"]
    seen, todo = {function}, [function]
    while todo:
        for caller in callers.get(todo.pop(), ()):
            if caller not in seen:
                seen.add(caller)
                todo.append(caller)
    return seen


def caches_to_clear(mutant: str) -> list[tuple[str, str]]:
    """The entries of :data:`LIBRARY_CACHES` a mutant's run empties: all, but a cache of
    :data:`MADE_BY` whose maker the recorded pass reached and that never reached the mutated
    function (while the maker runs, every function it reaches is recorded as called from it
    or from a function it reached).  Without a recorded call graph: all."""
    _recorded_durations()
    function = re.sub(r"__mutmut_\d+$", "", mutant)
    reached = _callers_of(function) if _graph["callers"] else None
    return [
        entry
        for entry in LIBRARY_CACHES
        if reached is None
        or entry not in MADE_BY
        or MADE_BY[entry] not in _graph["reached"]
        or MADE_BY[entry] in reached
    ]


def empty_caches_for_line_record() -> None:
    """Before mutmut's clean pass records which tests run which lines
    (:mod:`mutation_lines`): empty every test-module and library cache the recorded pass
    filled, so each test runs as it did there, and as under a mutant."""
    clear_test_caches()
    clear_library_caches()


def cache_names() -> tuple[str, ...]:
    """The names of :data:`LIBRARY_CACHES` (a function that reads one gets no line record)."""
    return tuple(name for _, name in LIBRARY_CACHES)


def clear_library_caches(mutant: str | None = None) -> int:
    """Empty the library's process caches (:data:`LIBRARY_CACHES`) that mutmut's main process
    filled in its recorded and clean passes (those of modules it imported); the number emptied.

    A mutant's run is forked from that process, and a cache's key is the problem's content,
    not the active mutant: a hit hands the mutant what the unmutated code made (its compiled
    library, lambdified functions, open-loop optimum), so a mutant of the code behind the cache
    never runs; and ``codegen._LOADED``'s library names its C source in the recorded pass's
    ``tmp_path``, which pytest has removed a few sessions later, so a test that reads
    ``ocp.compiled.__file__`` fails on every mutant that leaves the problem's key unchanged
    (15 equivalent mutants of ``ocp_spec`` and ``constraints`` reported caught by
    ``test_every_printable_problem_builds_and_equals_numpy[unused_input]``'s
    ``FileNotFoundError``).  Under ``mutant``: only those :func:`caches_to_clear` names."""
    import sys

    emptied = 0
    for module, name in LIBRARY_CACHES if mutant is None else caches_to_clear(mutant):
        cache = getattr(sys.modules.get(module), name, None)
        if cache:
            cache.clear()
            emptied += 1
    return emptied


#: the tests that killed a mutant, noted per mutated function (one node id a line, in the mutants
#: folder mutmut runs in); the next mutants of that function run them first
KILLS_DIR = "mutation-kills"


def _kills_file(mutant: str) -> Path:
    return Path(KILLS_DIR) / (re.sub(r"__mutmut_\d+$", "", mutant) + ".txt")


def killers(mutant: str) -> list[str]:
    """The tests that killed earlier mutants of ``mutant``'s function, most kills first."""
    try:
        lines = _kills_file(mutant).read_text(encoding="utf-8").splitlines()
    except OSError:
        return []
    counts = Counter(line for line in lines if line)
    return sorted(counts, key=lambda nodeid: -counts[nodeid])


def note_kill(nodeid: str) -> None:
    """Under a mutant, in mutmut's mutants folder only (where ``mutmut-stats.json`` is): note
    that test ``nodeid`` failed, i.e. killed the mutant (appended; the workers write whole
    short lines, which appends keep apart)."""
    mutant = _mutant()
    if not mutant or not Path("mutmut-stats.json").is_file():
        return
    path = _kills_file(mutant)
    path.parent.mkdir(exist_ok=True)
    with path.open("a", encoding="utf-8") as fh:
        fh.write(nodeid + "\n")


def kept_node_ids(mutant: str, node_ids: list[str]) -> list[str]:
    """The node ids a mutant's run keeps (``node_ids`` unchanged when nothing was recorded):
    those of the mutated module's own test files (:data:`TARGETS`) and the kill tests
    (:data:`KILL_TESTS`) whose recorded duration is within the cap, less those mutmut's clean
    pass saw run its function but not the statement it changes
    (:func:`mutation_lines.tests_reaching`: the same inputs take the same path), or else the
    fastest of ``node_ids``; in the order the tests that killed
    earlier mutants of the same function (:func:`killers`) first, then fastest first.  The
    order changes no verdict (with ``-x`` any failing test kills, a survivor runs them all),
    only how soon a killed mutant stops."""
    durations = _recorded_durations()
    if not durations or not node_ids:
        return list(node_ids)
    ordered = sorted(node_ids, key=lambda nodeid: durations.get(nodeid, 0.0))
    cap = cap_seconds()
    files = _targets(mutant)
    kept = [
        nodeid
        for nodeid in ordered
        if (cap is None or durations.get(nodeid, 0.0) <= cap)
        and (files is None or nodeid.startswith(files) or nodeid.startswith(KILL_TESTS))
    ]
    reach = tests_reaching(mutant)
    if reach is not None:
        ran, recorded = reach
        kept = [nodeid for nodeid in kept if nodeid in ran or nodeid not in recorded]
    kept = kept or ordered[:1]
    first = {nodeid: rank for rank, nodeid in enumerate(killers(mutant))}
    if first:
        kept.sort(key=lambda nodeid: first.get(nodeid, len(first)))
    return kept


#: functions hit while each fixture was set up in mutmut's recorded (stats) run, by fixture
_fixture_hits: dict[int, set[str]] = {}


def _stats_hits() -> set[str] | None:
    """mutmut's set of the functions the current test has hit, during its recorded run only."""
    if os.environ.get("MUTANT_UNDER_TEST") != "stats":
        return None
    try:
        from mutmut.state import state
    except ImportError:
        return None
    return state()._stats


def begin_fixture_setup() -> set[str] | None:
    """In the recorded run: set aside the current test's hits so far (returned)."""
    hits = _stats_hits()
    if hits is None:
        return None
    saved = set(hits)
    hits.clear()
    return saved


def end_fixture_setup(fixturedef, saved: set[str] | None) -> None:
    """In the recorded run: note the functions hit while ``fixturedef`` was set up, and give
    the current test back its earlier hits."""
    hits = _stats_hits()
    if hits is None or saved is None:
        return
    _fixture_hits.setdefault(id(fixturedef), set()).update(hits)
    hits.update(saved)


def credit_fixtures(item) -> None:
    """In the recorded run: credit test ``item`` with the functions its fixtures' set-up hit.

    mutmut credits a function to the tests that call it while it records, so a module- or
    session-scoped fixture (a problem built once for a file's tests) credits its builder to
    the first test alone, and a mutant of the builder runs only that test (the four C/GMRES
    examples' builders: 523 survivors of one run, each caught by its own example's test)."""
    hits = _stats_hits()
    if hits is None:
        return
    for fixturedefs in item._fixtureinfo.name2fixturedefs.values():
        for fixturedef in fixturedefs:
            hits.update(_fixture_hits.get(id(fixturedef), ()))


def _mutant() -> str:
    mutant = os.environ.get("MUTANT_UNDER_TEST", "")
    return mutant if "__mutmut_" in mutant else ""


def freeze_inherited_objects() -> bool:
    """Under a mutant: move every object the process holds to the garbage collector's permanent
    generation (:func:`gc.freeze`); whether it did.

    mutmut forks each mutant's run from its main process, which holds every module and the
    recorded pass's state; each full collection in the child (pytest's own at the end of a
    session, the automatic ones during the tests) would walk all of it, touching, and so
    copying, the pages the fork shares: 0.09 s of a cheap mutant's 0.43 s (measured on a
    2-core VM, docs/mutation.md).  Frozen objects are never collected; they are those of the
    parent, which outlives the child anyway, so no test sees a difference."""
    if not _mutant():
        return False
    import gc

    gc.freeze()
    return True


def in_order(items: list, node_ids: list[str]) -> list:
    """The ``items`` whose node id is among ``node_ids``, in that order (an id's items in
    their collected order)."""
    by_id: dict[str, list] = {}
    for item in items:
        by_id.setdefault(item.nodeid, []).append(item)
    return [item for nodeid in node_ids for item in by_id.get(nodeid, ())]


def order_for_mutant(config, items: list) -> None:
    """Under a mutant: empty the test modules' and the library's caches
    (:func:`clear_test_caches`, :func:`clear_library_caches`), sort
    ``items`` fastest first, keep the mutated module's own tests and drop those over the cap
    (in place; :func:`kept_node_ids`).  In mutmut's clean pass: :func:`prime_for_mutants`."""
    mutant = _mutant()
    if not mutant:
        prime_for_mutants()
        return
    from mutation_collect import kept_files

    clear_test_caches(kept_files())
    clear_library_caches(mutant)
    if not items:
        return
    from mutation_collect import selected

    keep = selected(items)
    if keep is None:  # not narrowed (a file or a folder on the command line)
        keep = in_order(items, kept_node_ids(mutant, list(dict.fromkeys(i.nodeid for i in items))))
    kept = {id(item) for item in keep}
    drop = [item for item in items if id(item) not in kept]
    if drop:
        config.hook.pytest_deselected(items=drop)
    items[:] = keep
