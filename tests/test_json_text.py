"""gncrepro.json_text.dumps against the standard library's json.dumps (the text it must equal,
byte for byte: result files are compared byte for byte between builds)."""

from __future__ import annotations

import enum
import json

import numpy as np
import pytest

from gncrepro.io import to_jsonable
from gncrepro.json_text import dumps


def _reference(obj):
    return json.dumps(obj, sort_keys=True, indent=1, allow_nan=False)


class _Level(enum.IntEnum):
    LOW = 1


class _F(float):
    pass


CASES = [
    0,
    -3,
    2.5,
    -0.0,
    1e300,
    5e-324,
    True,
    None,
    'é " \\ \n tab\t',
    [],
    {},
    [[]],
    {"a": []},
    {"a": {}},
    [1.0, 2.5, -0.0, 1e-310, 1.7976931348623157e308],
    [1, 2, 3, -(10**30)],
    [True, False, 1, 0],
    [1.0, 2, None, "x"],
    [1e308, 1e308],  # the sum overflows: the item-by-item path
    [_F(1.5), 2.0],
    [_Level.LOW, 2],
    (1.0, (2.0, 3.0)),
    {"b": 1, "a": [1.0, {"z": None, "y": [0.1, 0.2]}], "c": {"k": "v"}},
    {"é": 1.0, "a b": [[1.0, 2.0], [3.0, 4.0]]},
    np.linspace(-3, 3, 101).tolist(),
    np.arange(12.0).reshape(3, 4).tolist(),
]


@pytest.mark.parametrize("obj", CASES, ids=range(len(CASES)))
def test_same_text_as_json(obj):
    assert dumps(obj) == _reference(obj)


def test_random_nested_structures():
    rng = np.random.default_rng(0)  # random values and layouts: every path of the encoder
    for _ in range(200):
        obj = {
            "x": (
                rng.normal(size=int(rng.integers(0, 6))) * 10.0 ** rng.integers(-300, 300)
            ).tolist(),
            "n": rng.integers(-5, 5, size=int(rng.integers(0, 4))).tolist(),
            "m": {str(int(k)): float(rng.normal()) for k in rng.integers(0, 9, size=3)},
            "mixed": [float(rng.normal()), None, int(rng.integers(9)), [float(rng.normal())]],
        }
        assert dumps(obj) == _reference(obj)


@pytest.mark.parametrize("bad", [float("nan"), [1.0, float("inf")], {"a": -float("inf")}])
def test_non_finite_raises_as_json(bad):
    with pytest.raises(ValueError):
        _reference(bad)
    with pytest.raises(ValueError):
        dumps(bad)


def test_other_types_raise_as_json():
    with pytest.raises(TypeError):
        dumps([object()])
    with pytest.raises(TypeError):
        dumps({"a": {1, 2}})


def test_non_string_keys_as_json():
    obj = {2: "a", 1: [1.0]}  # sortable non-string keys: json's own conversion
    assert dumps(obj) == _reference(obj)
    with pytest.raises(TypeError):  # unsortable ones: json's error
        dumps({1: "a", None: 0})


def test_to_jsonable_arrays_unchanged():
    # the shortcut for real arrays gives what the element-by-element conversion gave
    for a in (np.arange(5), np.array([True, False]), np.linspace(0, 1, 7).reshape(7, 1),
              np.array([1.0, np.nan, np.inf]), np.array([1 + 2j, 3.0]), np.float32([0.1, 2.0]),
              np.zeros((0, 3)), np.uint8([1, 255])):  # fmt: skip
        got = to_jsonable(a)
        if np.iscomplexobj(a):
            ref = {"re": a.real.tolist(), "im": a.imag.tolist()}
        else:
            ref = [None if isinstance(v, float) and not np.isfinite(v) else v
                   for v in np.ravel(a).tolist()]  # fmt: skip
            got = np.ravel(np.array(got, dtype=object)).tolist() if a.ndim > 1 else got
        assert got == ref
        assert _reference(to_jsonable(a)) == dumps(to_jsonable(a))
