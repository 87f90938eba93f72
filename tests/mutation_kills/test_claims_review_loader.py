"""The ledger's YAML loader (mutation kills, review of tests/equivalent_mutants.md).

``load_claims`` reads with libyaml's parser where PyYAML has it and falls back to the
pure-Python ``SafeLoader`` where it does not. The two parsers are not interchangeable: YAML
allows a tab as the separation after ``key:`` (the spec's ``s-separate-in-line`` is spaces or
tabs), which libyaml accepts and PyYAML's pure-Python scanner refuses ("found character '\\t'
that cannot start any token"). So a ledger written with such tabs loads only through libyaml,
and the fallback is reached (and must work) only where libyaml is absent, simulated here by
removing ``yaml.CSafeLoader``.
"""

from __future__ import annotations

import pytest
import yaml

from gncrepro.pipeline.claims import load_claims

ENTRY = {
    "id": "tab-entry",
    "paper": "backbone",
    "equation": "Eq. 1",
    "statement": "a statement",
    "kind": "closed-form",
    "result": {"files": ["results/tables/x.json"], "key": "summary.err"},
    "reference": 0.0,
    "tolerance": 1.0e-12,
    "reason": "a reason",
}


def _tabbed_ledger() -> str:
    """The entry in block style with a tab (not a space) after each ``key:``."""
    return yaml.safe_dump([ENTRY], default_flow_style=None, sort_keys=False).replace(": ", ":\t")


@pytest.mark.skipif(not hasattr(yaml, "CSafeLoader"), reason="PyYAML without libyaml")
def test_ledger_with_tab_separators_loads_through_libyaml(tmp_path):
    text = _tabbed_ledger()
    assert ":\t" in text
    with pytest.raises(yaml.YAMLError):  # the pure-Python parser refuses it (the premise)
        yaml.load(text, Loader=yaml.SafeLoader)
    path = tmp_path / "claims.yaml"
    path.write_text(text, encoding="utf-8")
    assert load_claims(path) == [ENTRY]


def test_loader_falls_back_to_safe_loader_without_libyaml(tmp_path, monkeypatch):
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump([ENTRY]), encoding="utf-8")
    monkeypatch.delattr(yaml, "CSafeLoader", raising=False)
    assert load_claims(path) == [ENTRY]
