"""A bad presentation field is refused naming the ledger file, the entry's index and its id
(mutation kill; the contract of ``load_claims``: "raise ClaimsError naming the entry and
field")."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from gncrepro.pipeline.claims import ClaimsError, load_claims

LEDGER = Path(__file__).resolve().parents[2] / "config" / "claims.yaml"


def test_bad_role_names_file_entry_and_id(tmp_path):
    entries = yaml.safe_load(LEDGER.read_text(encoding="utf-8"))[:2]
    entries[1]["role"] = "mine"
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump(entries), encoding="utf-8")
    where = f"{path}: entry 1 ({entries[1]['id']}): role must be one of"
    with pytest.raises(ClaimsError, match=re.escape(where)):
        load_claims(path)
