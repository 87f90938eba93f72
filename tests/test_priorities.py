"""Job priorities: each rule's critical path from measured times, kept in step with the
workflow's rule graph."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from gncrepro import cluster
from gncrepro.priorities import PRIORITIES_FILE, levels, parse_rulegraph, priorities, render

ROOT = Path(__file__).resolve().parents[1]

# Snakemake's rulegraph format: numbered nodes with labels, edges dependency -> dependant.
DOT = """digraph snakemake_dag {
    graph[bgcolor=white, margin=0];
	0[label = "all", color = "0.00 0.6 0.85", style="rounded"];
	1[label = "report", color = "0.35 0.6 0.85", style="rounded"];
	2[label = "plot", color = "0.02 0.6 0.85", style="rounded"];
	3[label = "study", color = "0.52 0.6 0.85", style="rounded"];
	4[label = "model", color = "0.05 0.6 0.85", style="rounded"];
	1 -> 0
	2 -> 1
	3 -> 2
	3 -> 1
	4 -> 3
	4 -> 1
}
"""


def test_the_rule_graph_is_read_as_consumers_per_rule():
    assert parse_rulegraph(DOT) == {
        "all": set(),
        "report": {"all"},
        "plot": {"report"},
        "study": {"plot", "report"},
        "model": {"study", "report"},
    }


def test_a_level_is_the_longest_measured_path_to_the_end():
    """Hand-computed: report 0.5; plot 2 + 0.5; study 1 + max(2.5, 0.5); model 0.25 + 3.5."""
    secs = {"report": 0.5, "plot": 2.0, "study": 1.0, "model": 0.25}
    lv = levels(parse_rulegraph(DOT), secs)
    assert lv == {"all": 0.0, "report": 0.5, "plot": 2.5, "study": 3.5, "model": 3.75}
    assert priorities(parse_rulegraph(DOT), secs) == {
        "model": 38,  # round(37.5) to even: Python's round
        "plot": 25,
        "report": 5,
        "study": 35,
    }


def test_a_cycle_or_a_broken_graph_is_refused():
    with pytest.raises(ValueError, match="cycle"):
        levels({"a": {"b"}, "b": {"a"}}, {"a": 1.0, "b": 1.0})
    with pytest.raises(ValueError, match="no rule"):
        parse_rulegraph("digraph {}")
    with pytest.raises(ValueError, match="undeclared"):
        parse_rulegraph('0[label = "a"];\n0 -> 7\n')


def test_the_file_is_yaml_highest_first(tmp_path):
    text = render({"a": 3, "b": 10}, "a test")
    assert yaml.safe_load(text) == {"a": 3, "b": 10}
    assert text.index("b:") < text.index("a:")


def test_the_command_writes_the_file_from_benchmarks_and_a_saved_graph(tmp_path):
    bench = tmp_path / "results" / "benchmarks"
    for rel, s in [("report.tsv", 0.5), ("plot.tsv", 2.0), ("study/x/y.tsv", 1.0),
                   ("model/a.tsv", 0.25), ("model/b.tsv", 0.1)]:  # fmt: skip
        (bench / rel).parent.mkdir(parents=True, exist_ok=True)
        (bench / rel).write_text(f"s\th:m:s\tmax_rss\n{s}\t0:00:01\tNA\n")
    (tmp_path / "dot").write_text(DOT)
    out = tmp_path / "p.yaml"
    argv = ["priorities", "--benchmarks", str(bench), "--rulegraph", str(tmp_path / "dot")]
    assert cluster.main([*argv, "--out", str(out)]) == 0
    assert yaml.safe_load(out.read_text()) == {"model": 38, "plot": 25, "report": 5, "study": 35}


@pytest.mark.workflow
def test_the_workflow_s_priorities_name_every_rule_and_outrank_their_consumers():
    """A rule added without measuring it, or a dependency that reverses the order, fails
    here (a stale file only orders jobs worse; this keeps it from going stale silently)."""
    dot = subprocess.run(
        [sys.executable, "-m", "snakemake", "--rulegraph", "--forceall", "--quiet", "all"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    consumers = parse_rulegraph(dot)
    prio = yaml.safe_load((ROOT / PRIORITIES_FILE).read_text())
    assert set(prio) == set(consumers) - {"all"}
    for rule, users in consumers.items():
        for user in users - {"all"}:
            assert prio[rule] >= prio[user], (rule, user)
