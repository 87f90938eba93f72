"""The mutation run of the numerical core and the ledger in one command (docs/mutation.md).

Runs ``mutmut run`` over the configuration in ``pyproject.toml`` (``[tool.mutmut]``: the
modules, the test selection), timed, then writes ``benchmarks/results/mutation.json`` from
mutmut's records (:mod:`mutation_summary`).  Not part of ``.ci/run``: it takes about 52 minutes
on two cores (3,133 s for the record of 987e07d).

From the project root, with ``pip install -e .[mutation]`` done (every mutant from scratch; then
the record rendered into docs/benchmarks.md):

Run: python benchmarks/mutation_run.py --fresh
     python benchmarks/render_docs.py

``--fresh`` deletes ``mutants/`` (generated, git-ignored) first; without it (``python
benchmarks/mutation_run.py``) mutmut keeps its verdicts and re-checks only the mutants of edited
functions and the survivors that new tests reach.  The record keeps the wall time of the last
run from scratch (``full_run``) beside that of the latest run.  Extra arguments are passed to
``mutmut run`` (module patterns such as ``"gncrepro.rhc*"``); the record then covers what mutmut
checked.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: mutmut's workers, one a core of the 2-core VM.  Four were faster for cheap mutants (the models'
#: 999 at 16.7 mutants/s against 13.4 with two) but slower for the costly ones, which share the
#: cores' caches: the run of 06003ae with four took 3,184 s, its rhc mutants and Riccati
#: survivors 20 to 90 % more per mutant than with two (docs/mutation.md)
DEFAULT_WORKERS = 2
sys.path.insert(0, str(Path(__file__).resolve().parent))


def _mutmut() -> str:
    exe = shutil.which(
        "mutmut",
        path=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")]),
    )
    if exe is None:
        raise SystemExit(
            "mutation_run: mutmut is not installed in this environment; "
            "install the extra first: pip install -e .[mutation]"
        )
    return exe


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fresh", action="store_true", help="delete mutants/ and check every mutant")
    ap.add_argument(
        "--max-children",
        type=int,
        default=DEFAULT_WORKERS,
        help=f"parallel mutant workers (default: {DEFAULT_WORKERS})",
    )
    ap.add_argument("patterns", nargs="*", help="mutmut run's mutant name patterns (default: all)")
    args = ap.parse_args(argv)
    if args.max_children < 1:
        ap.error(f"--max-children must be a positive number of workers, got {args.max_children}")
    exe = _mutmut()
    if args.fresh and (ROOT / "mutants").exists():
        shutil.rmtree(ROOT / "mutants")
    cmd = [exe, "run", "--max-children", str(args.max_children), *args.patterns]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    # mutmut imports the mutated copy from mutants/src; a src/ on PYTHONPATH would shadow it
    env.pop("PYTHONPATH", None)
    t0 = time.perf_counter()
    rc = subprocess.run(cmd, cwd=ROOT, env=env, preexec_fn=lambda: os.nice(10)).returncode
    wall = time.perf_counter() - t0
    if rc != 0:
        print(f"mutation_run: mutmut run exited with {rc} after {wall:.0f} s", file=sys.stderr)
        return rc
    import mutation_summary

    # the record's machine description names the BLAS threads the mutants ran with
    os.environ["OPENBLAS_NUM_THREADS"] = env["OPENBLAS_NUM_THREADS"]

    shown = "python benchmarks/mutation_run.py" + (" --fresh" if args.fresh else "")
    if args.max_children != DEFAULT_WORKERS:
        shown += f" --max-children {args.max_children}"
    shown += "".join(f' "{p}"' for p in args.patterns)
    summary = ["--wall-s", f"{wall:.1f}", "--command", shown, "--workers", str(args.max_children)]
    return mutation_summary.main(summary + (["--fresh"] if args.fresh else []))


if __name__ == "__main__":
    sys.exit(main())
