"""Build the self-contained HTML report from result files (no numerics, no plotting).

The report reads only files: model JSONs, ``checks.json``, ``provenance.json``, figure SVGs,
the ``benchmark:`` files of the rules, and the tracked texts in ``report/sections.yaml``.
Figures are embedded as base64 SVG ``<img>`` tags; nothing is fetched at view time.  Section
texts and captions are Jinja2 templates themselves, so every number they quote comes from the
results (``{{ value('claim-id') | sci }}`` or ``{{ result('results/...json', 'a.b') | sci }}``),
never from the text.
"""

from __future__ import annotations

import base64
import math
from pathlib import Path
from typing import Any

import jinja2
import yaml

from gncrepro.claims import PAPERS
from gncrepro.io import lookup, read_json
from gncrepro.provenance import read_benchmarks

__all__ = ["build_report", "sci"]


def sci(x: Any, digits: int = 2) -> str:
    """Format a number compactly: ``1.2e-08``, ``0.25``, ``135``; lists element-wise."""
    if x is None:
        return "n/a"
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, list):
        return "[" + ", ".join(sci(v, digits) for v in x) + "]"
    if isinstance(x, dict) and set(x) == {"re", "im"}:
        re, im = x["re"], x["im"]
        return f"{sci(re, digits)} {'+' if im >= 0 else '-'} {sci(abs(im), digits)}j"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if not math.isfinite(x):
            return str(x)
        if x == 0:
            return "0"
        if 1e-3 <= abs(x) < 1e4:
            return f"{x:.{digits + 1}g}"
        return f"{x:.{digits - 1}e}"
    return str(x)


def _svg_data_uri(path: Path) -> str:
    return "data:image/svg+xml;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _scalar_if_single(v: Any) -> Any:
    return v[0] if isinstance(v, list) and len(v) == 1 else v


def _model_rows(model_files: list[Path]) -> list[dict]:
    """One row per mode; single-input/single-output coefficients shown as scalars."""
    rows = []
    for f in model_files:
        d = read_json(f)
        mod = d["modal"]
        for i, (w, z) in enumerate(zip(mod["omega"], mod["zeta"], strict=True)):
            rows.append(
                {
                    "plant": d["name"],
                    "description": d.get("description", ""),
                    "mode": i + 1,
                    "n_modes": len(mod["omega"]),
                    "omega": w,
                    "zeta": z,
                    "b_u": _scalar_if_single(mod["b_u"][i]),
                    "b_w": _scalar_if_single(mod["b_w"][i]),
                    "c_zq": _scalar_if_single([row[i] for row in mod["c_zq"]]),
                    "c_zqd": _scalar_if_single([row[i] for row in mod["c_zqd"]]),
                    "c_yq": _scalar_if_single([row[i] for row in mod["c_yq"]]),
                    "c_yqd": _scalar_if_single([row[i] for row in mod["c_yqd"]]),
                }
            )
    return rows


def build_report(
    *,
    template: str | Path,
    sections: str | Path,
    checks: str | Path,
    provenance: str | Path,
    models: list[str | Path],
    figures: dict[str, str | Path],
    benchmarks_dir: str | Path,
    title: str,
    timestamp: str | None = None,
    root: str | Path = ".",
) -> str:
    """Render the report to an HTML string.

    Parameters
    ----------
    template : path
        The Jinja2 page template (``report/template.html.j2``).
    sections : path
        YAML with the section texts, figure captions and code links (``report/sections.yaml``).
    checks, provenance : path
        ``results/checks.json`` and ``results/provenance.json``.
    models : list of path
        ``results/models/<plant>.json`` files.
    figures : dict
        Figure id -> SVG path.
    benchmarks_dir : path
        Directory of Snakemake ``benchmark:`` files.
    title : str
    timestamp : str, optional
        Printed in the provenance section when given (the report is otherwise byte-stable).
    root : path
        Project root, for the relative code links.

    Returns
    -------
    str
        The complete, self-contained HTML document.
    """
    env = _environment()
    checks_doc = read_json(checks)
    helpers = _template_helpers(checks_doc, root)
    with open(sections) as fh:
        sec_doc = yaml.safe_load(fh)
    rendered = [
        _render_section(env, sec, checks_doc["claims"], figures, helpers)
        for sec in sec_doc["sections"]
    ]
    bench = read_benchmarks(benchmarks_dir)
    summary = checks_doc["summary"]
    page = env.from_string(Path(template).read_text())
    return page.render(
        title=title,
        papers=[{"key": k, "name": PAPERS[k], **summary[k]} for k in PAPERS],
        n_enforced=sum(c["enforced"] for c in checks_doc["claims"]),
        n_failed=sum(c["enforced"] and not c["passed"] for c in checks_doc["claims"]),
        n_paper_claims=sum(not c["enforced"] for c in checks_doc["claims"]),
        build_seconds=sum(b["seconds"] for b in bench),
        sections=rendered,
        all_claims=checks_doc["claims"],
        models=_model_rows([Path(m) for m in models]),
        provenance=read_json(provenance),
        rule_times=_rule_times(bench),
        timestamp=timestamp,
        **helpers,
    )


def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["sci"] = sci
    return env


def _template_helpers(checks_doc: dict, root) -> dict:
    """``value``, ``claim`` and ``result`` for the section texts and captions."""
    by_id = {c["id"]: c for c in checks_doc["claims"]}

    def claim(cid: str):
        if cid not in by_id:
            raise KeyError(f"report text refers to unknown claim {cid!r}")
        return by_id[cid]

    def value(cid: str):
        return claim(cid)["value"]

    def result(path: str, key: str):
        """A value from a result file (declared among the report rule's inputs)."""
        return lookup(read_json(Path(root) / path), key)

    return {"value": value, "claim": claim, "result": result}


def _render_section(env, sec: dict, claims: list[dict], figures: dict, helpers: dict) -> dict:
    """One section: its intro and figure captions rendered (they are tracked, trusted HTML
    whose numbers come from the results), its figures embedded, its claims selected."""

    def render_text(text: str):
        return jinja2.utils.markupsafe.Markup(env.from_string(text).render(**helpers))

    figs = []
    for fig in sec.get("figures", []):
        fid = fig["id"]
        if fid not in figures:
            raise KeyError(f"section {sec['id']!r} shows figure {fid!r}, which was not built")
        figs.append(
            {
                "id": fid,
                "uri": _svg_data_uri(Path(figures[fid])),
                "caption": render_text(fig["caption"]),
                "alt": fig.get("alt", fid),
                "code": fig.get("code", []),
            }
        )
    prefix = sec.get("claim_prefix", "")
    mine = [c for c in claims if c["paper"] == sec.get("paper") and c["id"].startswith(prefix)]
    return {
        "id": sec["id"],
        "title": sec["title"],
        "status": sec.get("status"),
        "intro": render_text(sec.get("intro", "")),
        "figures": figs,
        "claims": mine,
        "show_models": sec.get("show_models", False),
    }


def _rule_times(bench: list[dict]) -> list[dict]:
    """Jobs, total and longest seconds per rule, from the ``benchmark:`` files."""
    by_rule: dict[str, dict] = {}
    for b in bench:
        r = by_rule.setdefault(
            b["rule"], {"rule": b["rule"], "jobs": 0, "seconds": 0.0, "max_seconds": 0.0}
        )
        r["jobs"] += 1
        r["seconds"] += b["seconds"]
        r["max_seconds"] = max(r["max_seconds"], b["seconds"])
    return sorted(by_rule.values(), key=lambda r: r["rule"])
