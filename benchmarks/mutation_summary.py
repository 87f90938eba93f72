"""Mutation testing (mutmut 3) of the numerical core (lq/, rhc/, models/) and the ledger
(pipeline/claims.py): per module, how many one-line bugs the targeted tests catch.

Reads the per-file records mutmut leaves in ``mutants/`` (``<file>.py.meta``: each mutant's exit
code) after ``mutmut run``, groups them by module and writes
``benchmarks/results/mutation.json``: per module the mutants, killed, survived, timeouts, those
no selected test reaches, those not yet checked, the score ``(killed + timeouts) / checked`` and
the survivors' names (``mutmut show NAME`` prints each one's diff); and, with the survivors that
``tests/equivalent_mutants.md`` argues to be equivalent left out of the checked mutants, the usual
mutation score ``score_without_equivalents`` and the survivors still unargued.
Not part of .ci/run (slow);
docs/mutation.md explains the set-up.

A module group with no mutant checked in ``mutants/`` keeps its entry of the previous record
(marked ``recorded_at`` with that record's commit).  ``--wall-s`` records the run's wall time;
``--fresh`` says the run checked every mutant from scratch, whose wall time is kept as
``full_run`` until the next such run (a later re-check of what changed keeps it).  ``--wall``
(repeatable) records a module group's own wall time where groups were run apart.  The cap on
a test's duration under a mutant (``GNCREPRO_MUTATION_MAX_TEST_S``, tests/mutation_order.py)
is recorded from the environment.

Usually called by ``python benchmarks/mutation_run.py`` (docs/mutation.md), which runs mutmut.
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from collections import defaultdict
from importlib.metadata import version
from pathlib import Path

from _machine import machine

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "mutation.json"
#: module groups, first match wins (paths relative to src/gncrepro/)
GROUPS = [
    ("lq/riccati", "lq/riccati/"),
    ("lq/poles", "lq/poles/"),
    ("lq (other)", "lq/"),
    ("rhc", "rhc/"),
    ("models", "models/"),
    ("pipeline/claims.py", "pipeline/claims.py"),
]
DEFAULT_COMMAND = "python benchmarks/mutation_run.py"


EQUIVALENT = ROOT / "tests" / "equivalent_mutants.md"


def listed_equivalents(path: Path = EQUIVALENT) -> set[str]:
    """The mutant names ``tests/equivalent_mutants.md`` argues to be equivalent, in full
    (``gncrepro.<section>.<name>``): a backticked ``name__mutmut_N`` under a ``## gncrepro.X``
    heading, the backticked ``_M`` that follow it (the same function), and ``_M`` to ``_K``."""
    return _names(path.read_text(encoding="utf-8").splitlines())


def practically_equivalent(path: Path = EQUIVALENT) -> set[str]:
    """The names of :func:`listed_equivalents` in an entry (a ``- `` item and its lines) that
    calls any of its mutants "practically equivalent" (a difference a test could see only in
    the original's last bits): an upper bound of those argued so, as an entry can argue others
    strictly beside them."""
    names: set[str] = set()
    heading, entry = "", []
    for line in [*path.read_text(encoding="utf-8").splitlines(), "## end"]:
        if line.startswith(("## ", "- ")) and entry:
            if re.search(r"practically\s+equivalent", " ".join(entry), re.IGNORECASE):
                names |= _names([heading, *entry])
            entry = []
        if line.startswith("## "):
            heading = line
        elif line.startswith("- ") or entry:
            entry.append(line)
    return names


def _names(lines) -> set[str]:
    names: set[str] = set()
    section, current = "", ""
    for line in lines:
        if line.startswith("## "):
            section = line[3:].strip() if line[3:].startswith("gncrepro.") else ""
            current = ""
            continue
        if not section:
            continue
        for token in re.findall(r"`([^`]+)`", line):
            if re.fullmatch(r"[\w.ǁ]+__mutmut_\d+", token):
                current = f"{section}.{token.rsplit('__mutmut_', 1)[0]}"
                names.add(f"{section}.{token}")
            elif current and re.fullmatch(r"_\d+", token):
                names.add(f"{current}__mutmut{token}")
        for a, b in re.findall(r"`(?:[\wǁ.]+__mutmut)?_(\d+)` to `_(\d+)`", line):
            names.update(f"{current}__mutmut_{k}" for k in range(int(a), int(b) + 1))
    return names


#: mutmut's statuses of a mutant some test told apart from the code, and ``aborted``
CAUGHT = ("killed", "caught by type check", "segfault", "aborted", "timeout")
#: the exit code of a mutant's run that ended by SIGABRT.  mutmut 3.10 counts a run killed by
#: SIGSEGV (-11) or SIGKILL (-9) as a segfault (caught) but leaves SIGABRT "suspicious"; it is
#: the same kind of end: the mutated code crashed the process the clean pass ran in without
#: fault (the mutants of ``CompiledProblem._mem`` that drop the check of ``mem``'s size let
#: the C kernel write past it, and glibc's heap checks abort the process, where an earlier run
#: saw the test fail first: docs/mutation.md)
ABORTED = -6


def _group(rel: str) -> str | None:
    for name, prefix in GROUPS:
        if rel.startswith(prefix):
            return name
    return None


def _mutmut_status(code) -> str:
    from mutmut.stats import status_by_exit_code

    return status_by_exit_code[code]


def _status(code) -> str:
    """mutmut's status of exit code ``code``, but ``aborted`` for :data:`ABORTED`."""
    return "aborted" if code == ABORTED else _mutmut_status(code)


def collect(mutants_dir: Path, equivalents: Path = EQUIVALENT) -> dict:
    """Per module group: counts of each status, the survivors' names (sorted), and those of the
    mutants ``equivalents`` argues equivalent, split into survivors and caught."""
    base = mutants_dir / "src" / "gncrepro"
    modules: dict = {}
    for meta in sorted(base.rglob("*.py.meta")):
        rel = meta.relative_to(base).as_posix()[: -len(".meta")]
        group = _group(rel)
        if group is None:
            continue
        codes = json.loads(meta.read_text())["exit_code_by_key"]
        m = modules.setdefault(
            group,
            {"files": {}, "counts": defaultdict(int), "survivors": [], "caught": [], "aborted": []},
        )
        per_file = defaultdict(int)
        for name, code in codes.items():
            status = _status(code)
            m["counts"][status] += 1
            per_file[status] += 1
            if status in ("survived", "no tests", "suspicious"):
                m["survivors"].append(name)
            elif status in CAUGHT:
                m["caught"].append(name)
                if status == "aborted":
                    m["aborted"].append(name)
        if codes:  # per file: mutants, checked, killed or timed out
            m["files"][rel] = {
                "mutants": len(codes),
                "checked": len(codes) - per_file["not checked"] - per_file["skipped"],
                "killed_or_timeout": sum(per_file[k] for k in CAUGHT),
            }
    equivalent = listed_equivalents(equivalents)
    practical = practically_equivalent(equivalents)
    out = {}
    for name, _ in GROUPS:
        if name not in modules:
            continue
        c = modules[name]["counts"]
        total = sum(c.values())
        killed = c["killed"] + c["caught by type check"] + c["segfault"] + c["aborted"]
        checked = total - c["not checked"] - c["skipped"]
        out[name] = {
            "files": modules[name]["files"],
            "mutants": total,
            "killed": killed,
            "survived": c["survived"],
            "timeouts": c["timeout"],
            "no_tests": c["no tests"],
            "suspicious": c["suspicious"],
            "aborted": sorted(modules[name]["aborted"]),
            "not_checked": c["not checked"],
            "score": (killed + c["timeout"]) / checked if checked else None,
            "survivors": sorted(modules[name]["survivors"]),
            "survivors_listed_equivalent": len(set(modules[name]["survivors"]) & equivalent),
            "survivors_unargued": sorted(set(modules[name]["survivors"]) - equivalent),
            # argued equivalent, yet a test told it apart: a wrong argument or a stale name
            "listed_but_caught": sorted(set(modules[name]["caught"]) & equivalent),
        }
        argued = out[name]["survivors_listed_equivalent"]
        # the usual mutation score: equivalent mutants (argued in tests/equivalent_mutants.md)
        # are no bug a test could catch, so they leave the denominator
        out[name]["score_without_equivalents"] = (
            (killed + c["timeout"]) / (checked - argued) if checked > argued else None
        )
        # the strict score: the survivors in "practically equivalent" entries count against it
        survivors = set(modules[name]["survivors"])
        practically = len(survivors & equivalent & practical)
        out[name]["survivors_practically_equivalent"] = practically
        strict = argued - practically
        out[name]["score_strict"] = (
            (killed + c["timeout"]) / (checked - strict) if checked > strict else None
        )
    return out


def _timeout_multiplier() -> float:
    """mutmut's ``timeout_multiplier`` in ``[tool.mutmut]`` (its default 15 when not set): a
    mutant's CPU limit is ``2 x multiplier x (recorded time of its tests + 1 s)``."""
    import tomllib

    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return float(cfg.get("tool", {}).get("mutmut", {}).get("timeout_multiplier", 15.0))


def _cap():
    """The cap on a test's recorded duration under a mutant (tests/mutation_order.py), seconds;
    ``None`` for no cap."""
    sys.path.insert(0, str(ROOT / "tests"))
    from mutation_order import cap_seconds

    return cap_seconds()


def _by_line() -> bool:
    """Whether the selection by line was on (tests/mutation_lines.py: a mutant ran only the
    tests that ran its statement in the recorded pass)."""
    sys.path.insert(0, str(ROOT / "tests"))
    from mutation_lines import enabled

    return enabled()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mutants", default=str(ROOT / "mutants"), help="mutmut's mutants folder")
    ap.add_argument("--command", default=DEFAULT_COMMAND, help="the command that was run")
    ap.add_argument("--wall-s", type=float, default=None, help="wall time of the run, seconds")
    ap.add_argument(
        "--fresh", action="store_true", help="the run checked every mutant from scratch"
    )
    ap.add_argument("--commit", default=None, help="the commit the run tested (default: HEAD)")
    ap.add_argument("--workers", type=int, default=None, help="mutmut's --max-children in the run")
    ap.add_argument(
        "--wall",
        action="append",
        default=[],
        metavar="GROUP=SECONDS",
        help="measured wall time of one module group's run (repeatable)",
    )
    args = ap.parse_args(argv)
    walls = {}
    for item in args.wall:
        group, sep, seconds = item.partition("=")
        if not sep or group not in dict(GROUPS):
            ap.error(
                f"--wall {item!r}: expected GROUP=SECONDS with GROUP one of {list(dict(GROUPS))}"
            )
        walls[group] = float(seconds)
    modules = collect(Path(args.mutants))
    if not modules:
        print(f"mutation_summary: no mutmut records under {args.mutants}", file=sys.stderr)
        return 1
    commit = (
        args.commit
        or subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True
        ).stdout.strip()
    )
    previous = json.loads(OUT.read_text()) if OUT.exists() else {}
    for name, m in list(modules.items()):
        old = previous.get("modules", {}).get(name, {})
        same = previous.get("commit") == commit
        checked_now = m["mutants"] - m["not_checked"]
        checked_before = old.get("mutants", 0) - old.get("not_checked", 0)
        if checked_now == 0 and checked_before > 0:
            # not run this time: keep the earlier record, marked with its commit
            modules[name] = dict(old, recorded_at=old.get("recorded_at", previous.get("commit")))
            continue
        m["wall_s"] = walls.get(name, old.get("wall_s") if same else None)
    checked = sum(m["mutants"] - m["not_checked"] for m in modules.values())
    caught = sum(m["killed"] + m["timeouts"] for m in modules.values())
    full_run = previous.get("full_run")
    if args.fresh:
        full_run = {
            "commit": commit,
            "wall_s": args.wall_s,
            "workers": args.workers,
            "date_utc": machine()["date_utc"],
        }
    doc = {
        "full_run": full_run,
        "commit": commit,
        "tool": "mutmut",
        "tool_version": version("mutmut"),
        "command": args.command,
        "wall_s": args.wall_s,
        "workers": args.workers,
        "max_test_s": _cap(),
        "by_line": _by_line(),
        "timeout_multiplier": _timeout_multiplier(),
        "machine": machine(),
        "modules": modules,
        "total": {
            "mutants": sum(m["mutants"] for m in modules.values()),
            "checked": checked,
            "killed_or_timeout": caught,
            "score": caught / checked if checked else None,
        },
    }
    OUT.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    for name, m in modules.items():
        score = "-" if m["score"] is None else f"{100 * m['score']:.1f} %"
        net = m.get("score_without_equivalents")
        net = "-" if net is None else f"{100 * net:.1f} %"
        print(
            f"{name:<20} {m['mutants']:>5} mutants, {m['killed']:>5} killed, "
            f"{m['survived']:>4} survived, {m['timeouts']:>3} timeouts, "
            f"{m['no_tests']:>3} no tests, {m['not_checked']:>5} not checked: {score} "
            f"({net} without the {m.get('survivors_listed_equivalent', 0)} argued equivalent; "
            f"{len(m.get('survivors_unargued', []))} unargued)"
        )
        if m.get("listed_but_caught"):
            print(f"  argued equivalent but caught (fix tests/equivalent_mutants.md): "
                  f"{', '.join(m['listed_but_caught'])}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
