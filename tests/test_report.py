"""Figures and report: byte-stable, self-contained, numbers from results."""

import re

import numpy as np
import pytest

from gncrepro.figures.root_locus import plot_root_locus
from gncrepro.figures.style import save_svg
from gncrepro.io import read_json, to_jsonable, write_json
from gncrepro.linsys import log_sweep
from gncrepro.models import modal_model
from gncrepro.report import build_report, sci
from gncrepro.studies.root_locus import single_mode_root_locus


@pytest.fixture(scope="module")
def table():
    m = modal_model([1.0], [0.01], [1.0], c_zq=[1.0], c_zqd=[1.0], name="single_mode_mixed")
    return to_jsonable(single_mode_root_locus(m, [0.0, 0.01], log_sweep(1e-4, 1e4, 4)))


def test_svg_is_byte_stable(tmp_path, table):
    a, b = tmp_path / "a.svg", tmp_path / "b.svg"
    save_svg(plot_root_locus([table]), a)
    save_svg(plot_root_locus([table]), b)
    assert a.read_bytes() == b.read_bytes()
    text = a.read_text()
    assert "<dc:date>" not in text  # no date metadata
    assert "<text" not in text  # text drawn as paths: no fonts needed at view time


def test_json_is_sorted_and_stable(tmp_path):
    write_json(tmp_path / "x.json", {"b": np.float64(1.0), "a": np.array([1 + 2j])})
    text = (tmp_path / "x.json").read_text()
    assert text.index('"a"') < text.index('"b"')
    assert read_json(tmp_path / "x.json")["a"] == {"im": [2.0], "re": [1.0]}


def test_sci_format():
    assert sci(1.234e-8) == "1.2e-08"
    assert sci(0.25) == "0.25"
    assert sci(135.0) == "135"
    assert sci(None) == "n/a"
    assert sci([1.0, 2.0]) == "[1, 2]"


def _mini_results(tmp_path, table):
    (tmp_path / "results" / "benchmarks" / "root_locus").mkdir(parents=True)
    (tmp_path / "results" / "benchmarks" / "root_locus" / "x.tsv").write_text(
        "s\th:m:s\tmax_rss\n1.25\t0:00:01\t80.0\n"
    )
    save_svg(plot_root_locus([table]), tmp_path / "fig.svg")
    checks = {
        "claims": [
            {
                "id": "c1",
                "paper": "backbone",
                "equation": "Eq. 6",
                "statement": "<b>s</b>",
                "kind": "closed-form",
                "reason": "r",
                "reference": 0.0,
                "tolerance": 1e-12,
                "result": {"files": ["t.json"], "key": "k"},
                "value": 3.5e-16,
                "values": [3.5e-16],
                "passed": True,
                "enforced": True,
                "verdict": "pass",
                "error": None,
            }
        ],
        "summary": {
            k: {
                "checks_passed": 1 if k == "backbone" else 0,
                "checks_failed": 0,
                "reproduced": 0,
                "reproduced_under_reading": 0,
                "not_reproduced": 0,
                "errata": 0,
            }
            for k in ("backbone", "pole-assignment", "campbell-crawley", "tether")
        },
    }
    write_json(tmp_path / "checks.json", checks)
    write_json(
        tmp_path / "prov.json",
        {"git": {"commit": "abc", "dirty": False}, "config_hash": "h", "versions": {"numpy": "2"}},
    )
    m = modal_model([1.0], [0.01], [1.0], c_zq=[1.0], name="p")
    d = m.to_dict()
    d["description"] = "a plant"
    write_json(tmp_path / "p.json", d)
    (tmp_path / "sections.yaml").write_text(
        "sections:\n"
        "  - id: backbone\n    title: Backbone\n    paper: backbone\n    show_models: true\n"
        "    intro: \"<p>gain error {{ value('c1') | sci }}</p>\"\n"
        "    figures:\n      - id: fig\n        caption: \"cap {{ value('c1') | sci }}\"\n"
        "        code: [src/x.py]\n"
    )


def _build(tmp_path, root, **kw):
    return build_report(
        template=root / "report" / "template.html.j2",
        sections=tmp_path / "sections.yaml",
        checks=tmp_path / "checks.json",
        provenance=tmp_path / "prov.json",
        models=[tmp_path / "p.json"],
        figures={"fig": tmp_path / "fig.svg"},
        benchmarks_dir=tmp_path / "results" / "benchmarks",
        title="T",
        root=tmp_path,
        **kw,
    )


def test_report_is_deterministic_and_self_contained(tmp_path, root, table):
    _mini_results(tmp_path, table)
    a, b = _build(tmp_path, root), _build(tmp_path, root)
    assert a == b
    assert "report built" not in a
    assert "report built" in _build(tmp_path, root, timestamp="2026-01-01 00:00:00 UTC")
    # Self-contained: images are data URIs, no scripts, no external resources.
    assert re.findall(r'<img src="(\w+):', a) == ["data"]
    assert "<script" not in a and "<link" not in a and "@import" not in a
    assert not re.search(r'(src|href)="(https?:)?//', a)
    # Numbers come from the results; statements are escaped (autoescape on).
    assert "gain error 3.5e-16" in a and "cap 3.5e-16" in a
    assert "&lt;b&gt;s&lt;/b&gt;" in a
    assert "All 1 enforced checks pass" in a
    assert "1.25" in a  # rule time from the benchmark file


def test_report_refuses_unknown_claim(tmp_path, root, table):
    _mini_results(tmp_path, table)
    text = (tmp_path / "sections.yaml").read_text().replace("value('c1')", "value('nope')", 1)
    (tmp_path / "sections.yaml").write_text(text)
    with pytest.raises(KeyError, match="nope"):
        _build(tmp_path, root)
