"""The claims ledger: format validation, evaluation, and the failing exit status."""

import json

import pytest
import yaml

from gncrepro.claims import ClaimsError, evaluate_claims, load_claims, main, write_checks


def _entry(**kw):
    base = {
        "id": "x",
        "paper": "backbone",
        "equation": "Eq. 1",
        "statement": "s",
        "kind": "closed-form",
        "reason": "r",
        "result": {"files": ["t.json"], "key": "a.b"},
        "reference": 1.0,
        "tolerance": 0.1,
    }
    base.update(kw)
    return base


def _write(tmp_path, entries, value):
    (tmp_path / "t.json").write_text(json.dumps({"a": {"b": value}}))
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump(entries))
    return path


def test_shipped_ledger_is_valid(root):
    claims = load_claims(root / "config" / "claims.yaml")
    assert len(claims) >= 10
    assert all(c["kind"] != "regression" or c["reason"] for c in claims)


@pytest.mark.parametrize("value, passed", [(1.05, True), (0.95, True), (1.2, False), (None, False)])
def test_tolerance_decides(tmp_path, value, passed):
    path = _write(tmp_path, [_entry()], value)
    (res,) = evaluate_claims(load_claims(path), tmp_path)
    assert res["passed"] is passed
    assert res["verdict"] == ("pass" if passed else "FAIL")


def test_range_and_paper_verdicts(tmp_path):
    entries = [
        _entry(id="p1", kind="paper", range=[0.0, 2.0], reference=None),
        _entry(id="p2", kind="paper", range=[5.0, 6.0], reading="open-loop damping"),
        _entry(id="p3", kind="paper", range=[0.0, 2.0], reading="open-loop damping"),
    ]
    for e in entries:
        e.pop("reference", None)
        e.pop("tolerance", None)
    path = _write(tmp_path, entries, 1.0)
    res = {r["id"]: r for r in evaluate_claims(load_claims(path), tmp_path)}
    assert res["p1"]["verdict"] == "reproduced"
    assert res["p2"]["verdict"] == "not reproduced"
    assert res["p3"]["verdict"] == "reproduced under reading"
    assert not any(r["enforced"] for r in res.values())


def test_missing_file_or_key_fails_with_reason(tmp_path):
    path = _write(tmp_path, [_entry(result={"files": ["t.json"], "key": "a.zz"})], 1.0)
    (res,) = evaluate_claims(load_claims(path), tmp_path)
    assert not res["passed"] and "zz" in res["error"]


@pytest.mark.parametrize(
    "bad, match",
    [
        ({"kind": "vibes"}, "kind must be one of"),
        ({"paper": "other"}, "paper must be one of"),
        ({"range": [0, 1]}, "either reference and tolerance, or range"),
        ({"result": {"files": ["a", "b"], "key": "k"}}, "single"),
    ],
)
def test_malformed_ledger_is_refused(tmp_path, bad, match):
    path = _write(tmp_path, [_entry(**bad)], 1.0)
    with pytest.raises(ClaimsError, match=match):
        load_claims(path)


def test_cli_exit_status(tmp_path, capsys):
    path = _write(tmp_path, [_entry()], 1.0)
    out = tmp_path / "checks.json"
    write_checks(path, out, tmp_path)
    assert main([str(out)]) == 0
    assert "1 passed, 0 failed" in capsys.readouterr().out
    path = _write(tmp_path, [_entry()], 3.0)
    write_checks(path, out, tmp_path)
    assert main([str(out)]) == 1
    assert main([str(tmp_path / "missing.json")]) == 2
