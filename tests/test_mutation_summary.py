"""The mutation record's bookkeeping (benchmarks/mutation_summary.py) on a made-up mutants folder:
which survivors an equivalence argument covers, and which argued mutants a test caught anyway."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import mutation_summary  # noqa: E402

# mutmut's exit codes for the two statuses used here (mutmut.stats.status_by_exit_code)
STATUS = {0: "survived", 1: "killed"}


def _folder(tmp_path, n: int, equivalents: str) -> Path:
    """A mutants folder of ``x_refine``'s mutants 1 to ``n`` (even: survived, odd: killed) and
    an equivalents file of ``equivalents`` under the Riccati core's heading (returned)."""
    meta = tmp_path / "src" / "gncrepro" / "lq" / "riccati" / "core.py.meta"
    meta.parent.mkdir(parents=True)
    codes = {f"gncrepro.lq.riccati.core.x_refine__mutmut_{k}": k % 2 for k in range(1, n + 1)}
    meta.write_text(json.dumps({"exit_code_by_key": codes}))
    listed = tmp_path / "equivalent_mutants.md"
    listed.write_text("# Equivalent\n\n## gncrepro.lq.riccati.core\n\n" + equivalents)
    return listed


@pytest.fixture
def mutants(tmp_path, monkeypatch):
    monkeypatch.setattr(mutation_summary, "_status", STATUS.__getitem__)
    # _2 and _4 survived (even: exit 0), _3 was killed, _5 to _6 mixes both
    listed = _folder(
        tmp_path,
        6,
        "- `x_refine__mutmut_2`, `_3`: an argument.\n- `x_refine__mutmut_5` to `_6`: another.\n",
    )
    return mutation_summary.collect(tmp_path, listed)["lq/riccati"]


def test_argued_survivors_leave_the_denominator_and_caught_ones_are_flagged(mutants):
    name = "gncrepro.lq.riccati.core.x_refine__mutmut_{}".format
    assert mutants["survivors"] == [name(k) for k in (2, 4, 6)]
    assert mutants["survivors_listed_equivalent"] == 2  # _2 and _6
    assert mutants["survivors_unargued"] == [name(4)]
    # argued equivalent, but a test told them apart: the list is wrong there
    assert mutants["listed_but_caught"] == [name(3), name(5)]
    # 3 caught of 6 checked; without the 2 argued survivors 3 of 4 (exact fractions)
    assert mutants["score"] == 0.5
    assert mutants["score_without_equivalents"] == 0.75


def test_a_run_that_ends_by_sigabrt_is_a_crash_caught_and_named(tmp_path, monkeypatch):
    """mutmut leaves a mutant whose run ends by SIGABRT (exit code -6) "suspicious", which the
    record would count as a survivor; it is a crash of the mutated code, as the segfaults
    mutmut counts as caught: caught, and listed by name (``aborted``)."""
    # mutmut's own statuses of the other codes (mutmut.stats.status_by_exit_code; mutmut is
    # not in the test extra)
    statuses = {**STATUS, -11: "segfault", -6: "suspicious"}
    monkeypatch.setattr(mutation_summary, "_mutmut_status", statuses.__getitem__)
    meta = tmp_path / "src" / "gncrepro" / "rhc" / "clib.py.meta"
    meta.parent.mkdir(parents=True)
    name = "gncrepro.rhc.clib.xǁCompiledProblemǁ_mem__mutmut_{}".format
    codes = {name(1): 1, name(2): -6, name(3): -11, name(4): 0}
    meta.write_text(json.dumps({"exit_code_by_key": codes}))
    listed = tmp_path / "equivalent_mutants.md"
    listed.write_text("# Equivalent\n")
    rhc = mutation_summary.collect(tmp_path, listed)["rhc"]
    assert rhc["aborted"] == [name(2)] and rhc["suspicious"] == 0
    assert rhc["killed"] == 3 and rhc["survivors"] == [name(4)]
    assert rhc["score"] == 0.75  # 3 caught of 4


def test_survivors_in_practically_equivalent_entries_count_against_the_strict_score(
    tmp_path, monkeypatch
):
    """An entry (a ``- `` item, with its continuation lines) that calls a mutant "practically
    equivalent" concedes a test could tell it apart by the last bits: its survivors leave the
    usual score's denominator but count against the strict one."""
    monkeypatch.setattr(mutation_summary, "_status", STATUS.__getitem__)
    listed = _folder(
        tmp_path,
        8,
        "- `x_refine__mutmut_2`: exact, whatever the input.\n"
        "- `x_refine__mutmut_4`, `_6`: the last bits only;\n  Practically\n  equivalent.\n"
        "- `x_refine__mutmut_8`: exact again.\n",
    )
    name = "gncrepro.lq.riccati.core.x_refine__mutmut_{}".format
    assert mutation_summary.practically_equivalent(listed) == {name(4), name(6)}
    m = mutation_summary.collect(tmp_path, listed)["lq/riccati"]
    assert m["survivors_listed_equivalent"] == 4 and m["survivors_practically_equivalent"] == 2
    # 4 caught of 8 checked: all 4 argued out 4/4; only the 2 strict ones out 4/6 (exact)
    assert m["score_without_equivalents"] == 1.0
    assert m["score_strict"] == 4 / 6


def test_the_rendered_record_says_whether_mutants_ran_only_the_tests_of_their_statement():
    """benchmarks.md states the selection the run used: the cap always, the selection by line
    (tests/mutation_lines.py) only when the record says it was on."""
    import render_sections

    module = {"mutants": 2, "killed": 1, "timeouts": 0, "survived": 1, "no_tests": 0,
              "not_checked": 0, "score": 0.5, "files": {}, "survivors": []}  # fmt: skip
    total = {"killed_or_timeout": 1, "checked": 2, "score": 0.5}
    record = {"tool": "mutmut", "tool_version": "3", "commit": "abc", "command": "run",
              "max_test_s": 0.5, "modules": {"models": module}, "total": total}  # fmt: skip

    def table(head, rows):
        return [" | ".join(head)] + [" | ".join(r) for r in rows]

    with_lines = "\n".join(render_sections.mutation(dict(record, by_line=True), table))
    without = "\n".join(render_sections.mutation(record, table))
    assert "did not run the statement it changes there (tests/mutation_lines.py)." in with_lines
    assert "mutation_lines" not in without
    assert "over 0.5 s in the recorded run (tests/mutation_order.py)." in without
