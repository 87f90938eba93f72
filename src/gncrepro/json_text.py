"""The text of a result file: what ``json.dumps(obj, sort_keys=True, indent=1,
allow_nan=False)`` writes, byte for byte, made faster for long lists of numbers.

With ``indent`` set, the standard library encodes in Python, item by item (about 3 us a
number); the result files hold arrays of hundreds of thousands of numbers (the LQG Bode study
writes 5 MB).  :func:`dumps` writes the same layout (one item a line, one space of indent per
level, keys sorted, ``": "`` after a key, ``","`` between items) and joins a list whose items
are all floats (or all ints) in one call of ``str.join`` over ``float.__repr__`` (``int.__repr__``),
the functions ``json`` itself formats them with.  Anything else (other types, a non-string key,
a non-finite float) is left to :func:`json.dumps` (which then also raises what it raises), so
the text is always the standard library's.  ``tests/test_json_text.py`` compares the two on
every kind of value.
"""

from __future__ import annotations

import json
import math
from json.encoder import encode_basestring_ascii as _string

__all__ = ["dumps"]

_FLOAT = float.__repr__
_INT = int.__repr__


class _Unsupported(Exception):
    """A value :func:`dumps` leaves to ``json.dumps``."""


def dumps(obj) -> str:
    """``json.dumps(obj, sort_keys=True, indent=1, allow_nan=False)``, the same text.

    Parameters
    ----------
    obj : JSON-like
        dicts (string keys), lists, tuples, str, int, float, bool, None, nested.

    Returns
    -------
    str
        Without a trailing newline, as ``json.dumps``.

    Raises
    ------
    ValueError, TypeError
        As ``json.dumps`` (a non-finite float, a value of another type).

    See Also
    --------
    gncrepro.io.write_json : Writes it.
    """
    parts: list[str] = []
    try:
        _encode(obj, 0, parts)
    except _Unsupported:
        return json.dumps(obj, sort_keys=True, indent=1, allow_nan=False)
    return "".join(parts)


def _scalar(o) -> str:
    if isinstance(o, str):
        return _string(o)
    if o is None:
        return "null"
    if o is True:
        return "true"
    if o is False:
        return "false"
    if isinstance(o, int):
        return _INT(o)
    if isinstance(o, float):
        if not math.isfinite(o):
            raise _Unsupported
        return _FLOAT(o)
    raise _Unsupported


def _encode(o, level: int, parts: list) -> None:
    if isinstance(o, list | tuple):
        if not o:
            parts.append("[]")
            return
        inner = "\n" + " " * (level + 1)
        parts.append("[" + inner)
        kinds = set(map(type, o))
        if kinds == {float} and math.isfinite(sum(o)):  # a finite sum: every item finite
            parts.append(("," + inner).join(map(_FLOAT, o)))
        elif kinds == {int}:
            parts.append(("," + inner).join(map(_INT, o)))
        else:
            first = True
            for v in o:
                if not first:
                    parts.append("," + inner)
                first = False
                _value(v, level + 1, parts)
        parts.append("\n" + " " * level + "]")
        return
    if isinstance(o, dict):
        if not o:
            parts.append("{}")
            return
        if not all(isinstance(k, str) for k in o):
            raise _Unsupported
        inner = "\n" + " " * (level + 1)
        parts.append("{" + inner)
        first = True
        for k, v in sorted(o.items()):
            if not first:
                parts.append("," + inner)
            first = False
            parts.append(_string(k) + ": ")
            _value(v, level + 1, parts)
        parts.append("\n" + " " * level + "}")
        return
    parts.append(_scalar(o))


def _value(v, level: int, parts: list) -> None:
    if isinstance(v, list | tuple | dict):
        _encode(v, level, parts)
    else:
        parts.append(_scalar(v))
