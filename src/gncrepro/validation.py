"""Argument checks shared by the library's public functions.

Every public numeric entry point refuses, before any work and in its own argument names,
what would otherwise be silently mangled or fail deep inside LAPACK: complex arrays where real
ones are meant (numpy would drop the imaginary part with only a warning), NaN or infinity,
empty arrays, wrong shapes, and asymmetric matrices that are meant to be symmetric.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "real_array",
    "real_matrix",
    "square_matrix",
    "symmetric_matrix",
    "finite_values",
    "refuse_non_numbers",
]

#: numpy dtype kinds refused where numbers are meant (numpy would coerce them): booleans,
#: strings, bytes and arbitrary objects (True -> 1.0, "1e3" -> 1000.0, a sympy number -> float).
_NOT_NUMBERS = {"b": "booleans", "U": "strings", "S": "bytes", "O": "objects", "V": "records"}


def _first_non_number_kind(value) -> str | None:
    """The dtype kind of the first boolean, string or bytes entry of a (nested) list or tuple
    (numpy would coerce ``[True, 2.0]`` to floats without a word), else ``None``."""
    for entry in value:
        if isinstance(entry, bool | np.bool_):
            return "b"
        if isinstance(entry, str | bytes):
            return "U" if isinstance(entry, str) else "S"
        if isinstance(entry, list | tuple):
            kind = _first_non_number_kind(entry)
            if kind is not None:
                return kind
    return None


def refuse_non_numbers(name: str, value) -> None:
    """A ``ValueError`` naming ``name`` when ``value`` holds booleans, strings or objects
    (also one boolean among numbers in a list: ``[True, 2.0]``)."""
    if isinstance(value, bool | np.bool_ | str | bytes):
        kind = "b" if isinstance(value, bool | np.bool_) else "U" if isinstance(value, str) else "S"
    elif isinstance(value, list | tuple) and _first_non_number_kind(value) is not None:
        kind = _first_non_number_kind(value)
    else:
        try:
            kind = np.asarray(value).dtype.kind
        except (TypeError, ValueError):
            return  # ragged or otherwise malformed: the conversion below names it
    if kind in _NOT_NUMBERS:
        raise ValueError(
            f"{name} must hold real numbers (int or float), got an array of "
            f"{_NOT_NUMBERS[kind]}: {value!r:.60}"
        )


def real_array(name: str, value, *, ndim: int | None = None, allow_empty: bool = False):
    """``value`` as a finite real float array, or a ``ValueError`` naming ``name``.

    Parameters
    ----------
    name : str
        The argument's name, used in the messages.
    value : array_like
    ndim : int, optional
        Required number of dimensions (a scalar is promoted when ``ndim`` is 1 or 2).
    allow_empty : bool
        Accept a zero-size array.
    """
    refuse_non_numbers(name, value)
    try:
        complex_value = type(value) is not float and np.iscomplexobj(value)
    except (TypeError, ValueError):  # ragged: the conversion below names it
        complex_value = False
    if complex_value:
        raise ValueError(f"{name} must be real, got a complex array")
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real numeric array, got {value!r:.60}") from exc
    if ndim is not None and arr.ndim != ndim:
        if arr.ndim < ndim:
            arr = arr.reshape((1,) * (ndim - arr.ndim) + arr.shape)
        else:
            raise ValueError(f"{name} must be {ndim}-D, got shape {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} must not be empty, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite (it has NaN or infinite entries)")
    return arr


def real_matrix(name: str, value, *, rows: int | None = None, cols: int | None = None):
    """A finite real 2-D array (a scalar as 1 x 1) with the given number of rows/columns."""
    arr = real_array(name, value, ndim=2)
    if rows is not None and arr.shape[0] != rows:
        raise ValueError(f"{name} must have {rows} rows, got shape {arr.shape}")
    if cols is not None and arr.shape[1] != cols:
        raise ValueError(f"{name} must have {cols} columns, got shape {arr.shape}")
    return arr


def square_matrix(name: str, value, n: int | None = None):
    """A finite real square matrix (of size ``n`` if given)."""
    arr = real_matrix(name, value)
    if arr.shape[0] != arr.shape[1]:
        raise ValueError(f"{name} must be square, got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name} must have shape ({n}, {n}), got {arr.shape}")
    return arr


def symmetric_matrix(name: str, value, n: int | None = None, rtol: float = 1e-12):
    """A finite real symmetric matrix (symmetrised exactly), or a ``ValueError``."""
    arr = square_matrix(name, value, n)
    absm = np.abs(arr)
    if (np.abs(arr - arr.T) > 1e-14 * max(1.0, absm.max()) + rtol * absm.T).any():
        raise ValueError(f"{name} must be symmetric")
    return 0.5 * (arr + arr.T)


def finite_values(name: str, value, *, allow_complex: bool = True) -> np.ndarray:
    """A non-empty 1-D array of finite (complex allowed) numbers, e.g. requested poles."""
    refuse_non_numbers(name, value)
    try:
        arr = np.array(value, dtype=complex if allow_complex else float).ravel()
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numbers, got {value!r:.60}") from exc
    if arr.size == 0:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (it has NaN or infinite entries)")
    return arr
