"""What an interrupted run left behind: the outputs Snakemake marked incomplete.

Snakemake marks each output of a job as incomplete when the job starts and clears the mark
when it finishes, in ``.snakemake/incomplete/`` (one empty file per output, named by the
output's path in URL-safe base64).  A run stopped by SIGKILL, a lost terminal or a crash keeps
the marks; the next run rebuilds those outputs (the project's default profile sets
``rerun-incomplete``), and :func:`recovery_message` says so before any job starts.
"""

from __future__ import annotations

import base64
import binascii
from pathlib import Path

__all__ = ["incomplete_outputs", "recovery_message"]


def incomplete_outputs(workdir: str | Path = ".") -> list[str]:
    """Outputs marked incomplete in ``workdir``'s ``.snakemake/incomplete`` (sorted paths,
    relative to ``workdir`` as Snakemake records them; an unreadable mark is skipped)."""
    marks = Path(workdir) / ".snakemake" / "incomplete"
    found = []
    for mark in marks.iterdir() if marks.is_dir() else ():
        try:
            found.append(base64.urlsafe_b64decode(mark.name.encode()).decode())
        except (binascii.Error, UnicodeDecodeError, ValueError):
            continue
    return sorted(found)


def recovery_message(workdir: str | Path = ".", limit: int = 8) -> str | None:
    """One message naming the outputs an interrupted run left incomplete (``None``: none)."""
    files = incomplete_outputs(workdir)
    if not files:
        return None
    shown = ", ".join(files[:limit]) + (
        f" and {len(files) - limit} more" if len(files) > limit else ""
    )
    return (
        f"gncrepro: an earlier run was interrupted; rebuilding the {len(files)} output(s) it "
        f"left incomplete ({shown}) and everything downstream of them "
        "(profiles/default: rerun-incomplete)."
    )
