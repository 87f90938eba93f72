"""Deterministic reading and writing of result files (JSON with sorted keys).

numpy is imported only where an array is made: the Snakefile imports this module (through
:mod:`gncrepro.pipeline.claims`) on every run, and a no-op rebuild should not pay numpy's import.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "ResultFileError",
    "to_jsonable",
    "write_json",
    "read_json",
    "lookup",
    "complex_array",
    "float_array",
]


class ResultFileError(ValueError):
    """A result file that is truncated, empty or not JSON (a job killed while writing it, or an
    edit); the message names the file and the way out."""


def to_jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays (complex too) and tuples to plain JSON types.

    Complex arrays become ``{"re": [...], "im": [...]}``; non-finite floats become ``None``.
    """
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_jsonable(v) for v in obj]
    np_ = sys.modules.get("numpy")  # not imported: no object can be a numpy one
    if np_ is not None and isinstance(obj, np_.ndarray):
        if np_.iscomplexobj(obj):
            return {"re": to_jsonable(obj.real.tolist()), "im": to_jsonable(obj.imag.tolist())}
        if obj.dtype.kind in "biu" or (obj.dtype.kind == "f" and np_.isfinite(obj).all()):
            return obj.tolist()  # plain bools, ints or finite floats: nothing to convert
        return to_jsonable(obj.tolist())
    if np_ is not None and isinstance(obj, np_.generic):
        return to_jsonable(obj.item())
    if isinstance(obj, complex):
        return {"re": to_jsonable(obj.real), "im": to_jsonable(obj.imag)}
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    return obj


def write_json(path: str | Path, obj: Any) -> None:
    """Write ``obj`` as JSON with sorted keys and a trailing newline (byte-stable)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from gncrepro.json_text import dumps  # json.dumps(..., sort_keys, indent=1), faster

    text = dumps(to_jsonable(obj))
    path.write_text(text + "\n")


def read_json(path: str | Path) -> Any:
    """Read a JSON file.

    Raises
    ------
    ResultFileError
        If it is empty, truncated or not JSON, naming the file and what to do.
    OSError
        If it cannot be opened.
    """
    with open(path) as fh:
        try:
            return json.load(fh)
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise ResultFileError(
                f"{path} is empty, truncated or not JSON ({exc}): delete it and run "
                f"'snakemake --cores 2' again, or rebuild it with 'snakemake --cores 2 -R {path}'"
            ) from None


def lookup(obj: Any, key: str) -> Any:
    """Follow a dotted key (``"a.b.0.c"``; integers index lists) into nested JSON."""
    node = obj
    for part in key.split("."):
        if isinstance(node, list):
            node = node[int(part)]
        elif isinstance(node, dict):
            if part not in node:
                raise KeyError(f"{key!r}: no key {part!r} (have: {', '.join(sorted(node))})")
            node = node[part]
        else:
            raise KeyError(f"{key!r}: cannot index {type(node).__name__} with {part!r}")
    return node


def complex_array(d: Any) -> np.ndarray:
    """Inverse of :func:`to_jsonable` for complex arrays (``{"re": ..., "im": ...}``)."""
    import numpy as np

    if isinstance(d, dict) and set(d) == {"re", "im"}:
        re = np.array(d["re"], dtype=float)
        im = np.array(d["im"], dtype=float)
        return re + 1j * im
    return np.asarray(d, dtype=complex)


def float_array(d: Any) -> np.ndarray:
    """A JSON list (``None`` for non-finite) back to a float array (``nan``)."""
    import numpy as np

    return np.array(d, dtype=float)
