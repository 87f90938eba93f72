"""Replay sampled mutants of a finished mutation run, forked as mutmut forks them, in two
variants side by side (docs/mutation.md): what a change to the process the mutants are forked
from costs or saves, paired mutant by mutant.

After ``python benchmarks/mutation_run.py`` has left ``mutants/`` (its ``mutmut-stats.json``
and the ``.meta`` records), from the project root:

Run: python benchmarks/mutation_replay.py --sample 160 --seed 7 --variant trim

The script runs one clean pass (no mutant, in the mutants folder, with the project's
``conftest.py`` hooks, as mutmut's main process does) over the tests of the sampled mutants'
functions.  Variant A forks each mutant's run from that process as it is; variant B from a
sibling forked after it and changed by ``--variant``:

- ``trim``: what ``mutation_order.release_free_memory`` does (the garbage collected, the C
  heap's free pages handed back);
- ``caches``: that, and sympy's, the test modules' and the library's caches emptied.

Each mutant runs in both, in a random order, with the arguments mutmut gives pytest; the
script prints the killed and surviving mutants' times per variant and any verdict that differs
(there should be none), and writes them to ``mutation_replay.json`` in the mutants folder
(git-ignored, beside the run it replays: a replay is no record of the project's).  The numbers
are wall times on whatever else the machine runs: pair them, do not compare them with another
run's.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import glob
import io
import json
import os
import pickle
import random
import statistics
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _pool(statuses=(0, 1)) -> list[tuple[str, int]]:
    pool = []
    for meta in glob.glob("src/**/*.py.meta", recursive=True):
        data = json.loads(Path(meta).read_text(encoding="utf-8"))
        codes = data.get("exit_code_by_key", {})
        pool += [
            (k, codes[k]) for k in data.get("durations_by_key", {}) if codes.get(k) in statuses
        ]
    return sorted(pool)


def _run_child(mutant: str, tests: list[str], pytest_args: list[str]) -> tuple[float, int]:
    """One mutant's run, forked from this process: (seconds from fork to reaped, exit code)."""
    import pytest
    from mutmut.mutation.trampoline import set_mutant_under_test

    t0 = time.perf_counter()
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:
        set_mutant_under_test(mutant)
        with contextlib.redirect_stdout(io.StringIO()):
            code = pytest.main(["--rootdir=.", "--tb=native", "-x", "-q", *tests, *pytest_args])
        os.write(write, str(int(code)).encode())
        os._exit(0)
    os.close(write)
    os.waitpid(pid, 0)
    out = os.read(read, 100)
    os.close(read)
    return time.perf_counter() - t0, int(out) if out else -11


def _change(variant: str) -> None:
    import mutation_order

    if variant == "caches":
        import sympy

        sympy.core.cache.clear_cache()
        mutation_order.clear_test_caches()
        mutation_order.clear_library_caches()
    mutation_order.release_free_memory()  # collects the garbage first


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=160, help="mutants to replay (default 160)")
    ap.add_argument("--seed", type=int, default=7, help="the sample's random seed (default 7)")
    ap.add_argument("--variant", choices=("trim", "caches"), default="trim")
    ap.add_argument("--mutants", default=str(ROOT / "mutants"), help="mutmut's mutants folder")
    args = ap.parse_args(argv)
    if args.sample < 1:
        ap.error(f"--sample must be a positive number of mutants, got {args.sample}")
    mutants = Path(args.mutants).resolve()
    if not (mutants / "mutmut-stats.json").is_file():
        ap.error(f"{mutants} has no mutmut-stats.json: run benchmarks/mutation_run.py first")
    os.chdir(mutants)
    sys.path[:0] = ["src", "tests"]
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    cfg = tomllib.loads(Path("pyproject.toml").read_text(encoding="utf-8"))["tool"]["mutmut"]
    extra = ["-p", "no:randomly", "-p", "no:random-order", *cfg.get("pytest_add_cli_args", [])]
    stats = json.loads(Path("mutmut-stats.json").read_text(encoding="utf-8"))
    by_function = stats["tests_by_mangled_function_name"]
    pool = _pool()
    if len(pool) < args.sample:
        ap.error(f"the run has {len(pool)} killed or surviving mutants, fewer than {args.sample}")
    rng = random.Random(args.seed)
    sample = rng.sample(pool, args.sample)

    def tests_of(mutant: str) -> list[str]:
        return sorted(by_function.get(mutant.rsplit("__mutmut_", 1)[0], ()))

    import pytest
    from mutmut.mutation.trampoline import set_mutant_under_test

    clean = sorted({t for mutant, _ in sample for t in tests_of(mutant)})
    set_mutant_under_test("")
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(io.StringIO()):
        code = pytest.main(["--rootdir=.", "--tb=native", "-q", *clean, *extra])
    print(f"clean pass: {len(clean)} tests, exit {code}, {time.perf_counter() - t0:.0f} s")
    if code != 0:
        return 1
    requests, replies = os.pipe(), os.pipe()
    sibling = os.fork()
    if sibling == 0:  # variant B: changed, then serving one mutant at a time
        os.close(requests[1])
        os.close(replies[0])
        _change(args.variant)
        gc.freeze()
        inbox, outbox = os.fdopen(requests[0], "rb"), os.fdopen(replies[1], "wb")
        while True:
            try:
                mutant, tests = pickle.load(inbox)
            except EOFError:
                os._exit(0)
            pickle.dump(_run_child(mutant, tests, extra), outbox)
            outbox.flush()
    os.close(requests[0])
    os.close(replies[1])
    gc.freeze()  # as mutmut's main process does before it forks the mutants
    outbox, inbox = os.fdopen(requests[1], "wb"), os.fdopen(replies[0], "rb")

    def run_b(mutant, tests):
        pickle.dump((mutant, tests), outbox)
        outbox.flush()
        return pickle.load(inbox)

    rows, differ = [], []
    for mutant, recorded in sample:
        name, tests = mutant.replace("__init__.", ""), tests_of(mutant)
        got = {}
        for variant in rng.sample(["A", "B"], 2):
            got[variant] = _run_child(name, tests, extra) if variant == "A" else run_b(name, tests)
        if (got["A"][1] == 0) != (got["B"][1] == 0):
            differ.append(mutant)
        rows.append(
            {"mutant": mutant, "recorded": recorded, "A_s": got["A"][0], "B_s": got["B"][0]}
        )
    outbox.close()
    os.waitpid(sibling, 0)
    summary = {"variant": args.variant, "seed": args.seed, "sample": args.sample}
    for variant in ("A", "B"):
        killed = [r[f"{variant}_s"] for r in rows if r["recorded"] == 1]
        kept = [r[f"{variant}_s"] for r in rows if r["recorded"] == 0]
        summary[variant] = {
            "killed": len(killed),
            "killed_median_s": round(statistics.median(killed), 4) if killed else None,
            "killed_sum_s": round(sum(killed), 2),
            "survived": len(kept),
            "survived_sum_s": round(sum(kept), 2),
        }
        print(f"{variant}: {summary[variant]}")
    summary["verdicts_that_differ"] = differ
    print(f"verdicts that differ: {len(differ)}")
    out = mutants / "mutation_replay.json"
    out.write_text(json.dumps({"summary": summary, "rows": rows}, indent=1) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
