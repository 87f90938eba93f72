"""Provenance of a build: git state, Python and package versions, configuration hash."""

from __future__ import annotations

import csv
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path

__all__ = ["git_state", "package_versions", "read_benchmarks", "PACKAGES"]

#: Packages whose versions the report lists.
PACKAGES = (
    "gncrepro",
    "numpy",
    "scipy",
    "control",
    "matplotlib",
    "jinja2",
    "snakemake",
    "pyyaml",
    "jsonschema",
)


def git_state(root: str | Path = ".") -> dict:
    """Commit and dirty flag of the checkout at ``root``.

    Returns
    -------
    dict
        ``{"commit": str, "dirty": bool | None}``; ``commit`` is ``"not a git checkout"`` and
        ``dirty`` is ``None`` outside a repository.  Untracked files count as dirty; ignored
        files (``results/``, ``.snakemake/``) do not.
    """

    def run(*args):
        return subprocess.run(
            ["git", *args], cwd=root, capture_output=True, text=True, check=True
        ).stdout.strip()

    try:
        commit = run("rev-parse", "HEAD")
        dirty = bool(run("status", "--porcelain"))
    except (OSError, subprocess.CalledProcessError):
        return {"commit": "not a git checkout", "dirty": None}
    return {"commit": commit, "dirty": dirty}


def package_versions() -> dict:
    """Python, platform and the versions of :data:`PACKAGES`."""
    out = {
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "machine": platform.machine(),
    }
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def read_benchmarks(bench_dir: str | Path) -> list[dict]:
    """Wall times from Snakemake ``benchmark:`` files under ``bench_dir``.

    Files are expected at ``<bench_dir>/<rule>/<job>.tsv`` (or ``<bench_dir>/<rule>.tsv``).

    Returns
    -------
    list of dict
        ``{"rule", "job", "seconds", "max_rss_mb"}``, sorted by rule then job.
    """
    rows = []
    bench_dir = Path(bench_dir)
    for f in sorted(bench_dir.rglob("*.tsv")):
        rel = f.relative_to(bench_dir)
        rule = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        job = rel.with_suffix("").as_posix()
        with open(f) as fh:
            recs = list(csv.DictReader(fh, delimiter="\t"))
        if not recs:
            continue
        rec = recs[-1]

        def num(key, rec=rec):
            try:
                return float(rec.get(key, "nan"))
            except ValueError:
                return float("nan")

        rows.append({"rule": rule, "job": job, "seconds": num("s"), "max_rss_mb": num("max_rss")})
    return rows
