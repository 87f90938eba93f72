"""Cold and no-op build times of the pipeline (median of 3), in a temporary copy.

Run:  python benchmarks/bench_pipeline.py
Writes benchmarks/results/pipeline.json.  Each cold build starts from a copy without
results/, report/index.html or .snakemake/; each no-op build follows a complete one.
"""

import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COPY = ["Snakefile", "config", "workflow", "report", "src", "profiles"]


def fresh_copy(dst: Path) -> None:
    for name in COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(
                src, dst / name, ignore=shutil.ignore_patterns("__pycache__", "index.html")
            )
        else:
            shutil.copy2(src, dst / name)


def timed(cwd: Path) -> float:
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "-q"],
        cwd=cwd,
        check=True,
        capture_output=True,
    )
    return time.perf_counter() - t0


def main():
    cold, noop = [], []
    for _ in range(3):
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            fresh_copy(d)
            cold.append(timed(d))
            noop.append(timed(d))
    out = {
        "machine": machine(),
        "cold_s": cold,
        "noop_s": noop,
        "cold_median_s": statistics.median(cold),
        "noop_median_s": statistics.median(noop),
    }
    print(json.dumps(out, indent=1))
    path = Path(__file__).resolve().parent / "results" / "pipeline.json"
    path.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
