"""What an interrupted run left (gncrepro.recovery), on a fabricated .snakemake folder."""

import base64

from gncrepro.recovery import incomplete_outputs, recovery_message


def _mark(root, path):
    marks = root / ".snakemake" / "incomplete"
    marks.mkdir(parents=True, exist_ok=True)
    (marks / base64.urlsafe_b64encode(path.encode()).decode()).touch()


def test_no_marks_no_message(tmp_path):
    assert incomplete_outputs(tmp_path) == [] and recovery_message(tmp_path) is None


def test_marks_are_decoded_sorted_and_named(tmp_path):
    for p in ("results/tables/b.json", "results/figures/a b.svg", "results/tables/a.json"):
        _mark(tmp_path, p)
    (tmp_path / ".snakemake" / "incomplete" / "not base64 !").touch()  # skipped, not fatal
    assert incomplete_outputs(tmp_path) == [
        "results/figures/a b.svg", "results/tables/a.json", "results/tables/b.json"
    ]  # fmt: skip
    msg = recovery_message(tmp_path, limit=2)
    assert "rebuilding the 3 output(s)" in msg and "and 1 more" in msg
    assert "results/figures/a b.svg" in msg and "rerun-incomplete" in msg
