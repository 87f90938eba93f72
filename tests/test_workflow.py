"""The workflow end to end, in a temporary copy of the project (small sweeps for speed)."""

import os
import re
import subprocess
import sys

import pytest
import yaml

pytestmark = pytest.mark.workflow


def _snakemake(cwd, *args, check=True):
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        env=env,
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {args} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def _planned_jobs(cwd) -> dict[str, int]:
    out = _snakemake(cwd, "-n").stdout
    if "Nothing to be done" in out:
        return {}
    table = out.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


def _planned_jobs_with(cwd, *args) -> dict[str, int]:
    out = _snakemake(cwd, "-n", *args).stdout
    if "Nothing to be done" in out:
        return {}
    table = out.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


def _edit_config(cwd, edit):
    path = cwd / "config" / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    edit(cfg)
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))


@pytest.fixture(scope="module")
def project(tmp_path_factory, copy_project, small_config):
    dst = copy_project(tmp_path_factory.mktemp("project"))

    _edit_config(dst, small_config)
    return dst


@pytest.mark.slow  # Snakemake started on the test project (3.5-5 s): bare pytest's budget
def test_dry_run_lists_every_rule(project):
    jobs = _planned_jobs(project)
    assert jobs["model"] == 12
    assert jobs["tether_run"] == 2 and jobs["tether_physics"] == 1
    assert jobs["tether_feedback"] == 1 and jobs["tether_sensitivity"] == 1
    assert jobs["tether_fixed_final_time"] == 1
    # Sections III and IV: 6 + 1 studies, one rule each (gncrepro.papers.registry)
    for study in ("expensive", "readings", "multimode", "hankel", "cheap", "low_noise"):
        assert jobs[f"asymptotes_{study}"] == 1, study
    assert jobs["lqg_bode"] == 1
    # one figure job per area draws all of the area's figures (figures.smk)
    for area in ("backbone", "pole_assignment", "asymptotes", "lqg", "scale", "selection",
                 "tether"):  # fmt: skip
        assert jobs[f"plot_{area}"] == 1, area
    assert jobs["selection_study"] == 1
    assert jobs["rhc_compile"] == 1 and jobs["rhc_lq_check"] == 1
    assert jobs["root_locus"] == 1 and jobs["riccati_check"] == 1  # one job over the plants
    assert jobs["scale_study"] == 2
    assert jobs["pole_examples"] == 1 and jobs["pole_reach"] == 1 and jobs["pole_sweep"] == 1
    for rule in (
        "check",
        "report",
        "provenance",
    ):
        assert jobs[rule] == 1, rule


def test_full_run_builds_report_and_checks(project):
    _snakemake(project)
    html = (project / "report" / "index.html").read_text()
    for needle in (
        "Plants (seed Eq. 1",
        "root-locus",
        "Per-rule wall times",
        "config hash",
        "not a git checkout",
        "single_mode_mixed",
        '<svg class="figure" role="img"',
    ):
        assert needle in html, needle
    for plant in ("single_mode_position", "three_mode_dense", "two_mode_noncollocated"):
        assert (project / "results" / "models" / f"{plant}.json").is_file()
    # With the small sweeps every enforced check still holds (the asymptotes are reached).
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "gncrepro.pipeline.claims",
            str(project / "results" / "checks.json"),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout
    assert _planned_jobs(project) == {}  # no-op rebuild


def test_report_is_light_with_unique_ids_and_section_counts(project):
    """The built report: under its size bound, every id once, verdict counts from checks.json."""
    from collections import Counter

    from gncrepro.pipeline.report import MAX_REPORT_BYTES

    report = project / "report" / "index.html"
    if not report.exists():  # run on its own, without the full-run test before it
        _snakemake(project)
    html = report.read_text()
    assert len(html.encode()) < MAX_REPORT_BYTES
    assert "<img" not in html and "data:image/svg" not in html  # inline SVG, not data URIs
    ids = Counter(re.findall(r'\sid="([^"]*)"', html))
    assert max(ids.values()) == 1, [i for i, n in ids.items() if n > 1]
    assert {m[1] for m in re.finditer(r'(?:href="#|url\(#)([^")]*)', html)} <= set(ids)
    summary = yaml.safe_load((project / "results" / "checks.json").read_text())["summary"]
    ledger = yaml.safe_load((project / "config" / "claims.yaml").read_text())
    _assert_cards_count_their_rows(html, summary)
    # every ledger entry has its anchored row, every figure its number
    assert {f"claim-{c['id']}" for c in ledger} <= set(ids)
    assert all(re.search(rf'id="{f}" data-num', html) for f in ids if f.startswith("fig-"))
    _assert_no_history_words(html)


#: Words of the project's own history, which a reader of the page has no use for.
HISTORY_WORDS = r"\b(issue|issues|session|sessions|today|today's|earlier|yesterday|lately|now on)\b"


def _assert_no_history_words(html: str) -> None:
    """No word of the project's history in the page's text (tags and figures left out)."""
    text = re.sub(r"<svg.*?</svg>|<style.*?</style>|<[^>]+>", " ", html, flags=re.S)
    found = sorted({m[0].lower() for m in re.finditer(HISTORY_WORDS, text, re.I)})
    assert not found, found


def _assert_cards_count_their_rows(html: str, summary: dict) -> None:
    """Each paper's card, its errata table and its summary row give checks.json's counts."""
    for paper, counts in summary.items():
        row = html.split(f'<tr data-paper="{paper}">')[1].split("</tr>")[0]
        for key, n in re.findall(r'data-count="(\w+)">(?:<a [^>]*>)?(\d+)', row):
            assert int(n) == counts[key], (paper, key)
        card = html.split(f'<div class="card" id="verdicts-{paper}">')[1]
        line = card.split('<p class="verdicts">')[1].split("</p>")[0]
        for key, n in re.findall(r'data-count="(\w+)">(?:Own checks: )?(\d+) ', line):
            assert int(n) == counts[key], (paper, key)
        errata = card.split('<div id="errata-')[1].split("</table>")[0] if counts["errata"] else ""
        assert errata.count("<tr><td>") == counts["errata"], paper  # the table's rows


@pytest.mark.slow
def test_config_edit_reruns_exactly_the_affected_jobs(project):
    _snakemake(project)  # complete first (also when the slow tests run alone)
    _edit_config(project, lambda c: c["root_locus"].update(zeta=[0.0, 0.02, 0.1]))
    jobs = _planned_jobs(project)
    # provenance records the config hash, so it (and the report) legitimately rerun.
    assert jobs == {
        "root_locus": 1,
        "plot_backbone": 1,
        "check": 1,
        "provenance": 1,
        "report": 1,
        "all": 1,
    }
    _snakemake(project)
    _edit_config(project, lambda c: c["plants"]["three_mode_dense"].update(omega=[1.0, 1.04, 1.1]))
    # three_mode_dense feeds the multimode and Hankel studies of Section III
    assert _planned_jobs(project) == {
        "model": 1,
        "asymptotes_multimode": 1,
        "asymptotes_hankel": 1,
        "plot_asymptotes": 1,
        "check": 1,
        "provenance": 1,
        "report": 1,
        "all": 1,
    }
    _snakemake(project)


@pytest.mark.slow  # 4-5 s: several Snakemake runs (bare pytest stays under 3 min)
def test_pole_reach_edit_reruns_that_study_only(project):
    good = (project / "config" / "config.yaml").read_text()
    try:
        _edit_config(
            project, lambda c: c["pole_assignment"]["damping_reach"].update(trace_level=0.03)
        )
        assert _planned_jobs(project) == {
            "pole_reach": 1,
            "plot_pole_assignment": 1,
            "check": 1,
            "provenance": 1,
            "report": 1,
            "all": 1,
        }
    finally:  # a dry run only: restoring the config leaves nothing to do
        (project / "config" / "config.yaml").write_text(good)
    assert _planned_jobs(project) == {}


@pytest.mark.slow
def test_tether_study_edit_reruns_that_study_only(project):
    _snakemake(project)  # complete first (also when the slow tests run alone)
    _edit_config(project, lambda c: c["tether"]["fixed_final_time"].update(N=[10, 20, 30]))
    assert _planned_jobs(project) == {
        "tether_fixed_final_time": 1,
        "plot_tether": 1,
        "check": 1,
        "provenance": 1,
        "report": 1,
        "all": 1,
    }
    _snakemake(project)


@pytest.mark.slow
def test_diverging_run_stops_naming_case_and_time(project):
    _snakemake(project)  # complete first (also when the slow tests run alone)
    tables = project / "results" / "tables" / "tether"
    figure = project / "results" / "figures" / "tether_runs_deployment.svg"
    fig_stamp = figure.stat().st_mtime_ns
    good = (project / "config" / "config.yaml").read_text()
    try:
        _edit_config(project, lambda c: c["tether"].update(f_bound=1e-30))
        # --keep-going: every tether job diverges at t = 0, and which one Snakemake starts first
        # (and so whose failure stops a plain run) depends on its scheduling order
        proc = _snakemake(
            project, "--keep-going", "results/figures/tether_runs_deployment.svg", check=False
        )
        msg = proc.stdout + proc.stderr
        assert proc.returncode != 0
        failed = re.findall(r"tether case '(\w+) (deployment|retrieval) [^']*' diverged", msg)
        assert failed, msg
        assert "at t = 0.0000 (0.000 orbits" in msg, msg
        # the failed runs leave no table, and no figure was drawn from them
        for formulation, case in failed:
            assert not (tables / f"{case}_{formulation}.json").exists()
        assert figure.stat().st_mtime_ns == fig_stamp
    finally:
        (project / "config" / "config.yaml").write_text(good)
    _snakemake(project)


@pytest.mark.slow
def test_module_edit_reruns_its_dependants(project):
    _snakemake(project)  # complete first (also when the slow tests run alone)
    mod = project / "src" / "gncrepro" / "papers" / "backbone" / "figures" / "root_locus.py"
    mod.write_text(mod.read_text() + "\n# edited by the test\n")
    jobs = _planned_jobs(project)
    # the backbone's root-locus figure module is imported by the backbone figures and (for its
    # labels) by the Section III figures; no study, model or check job imports it.
    assert jobs == {
        "plot_backbone": 1,
        "plot_asymptotes": 1,
        "report": 1,
        "all": 1,
    }
    _snakemake(project)


@pytest.mark.slow  # 10-13 s: several Snakemake runs (bare pytest stays under 3 min)
def test_bad_config_stops_before_any_job_and_keeps_results(project):
    report = project / "report" / "index.html"
    before = (report.read_bytes(), report.stat().st_mtime_ns)
    tables = sorted((project / "results").rglob("*.json"))
    stamps = [t.stat().st_mtime_ns for t in tables]
    cases = [
        (
            lambda c: c["plants"]["single_mode_mixed"].update(zeta=[-0.01]),
            "plants.single_mode_mixed.zeta[0]",
        ),
        (lambda c: c["root_locus"]["rho"].update(min=0.0), "root_locus.rho.min"),
        (
            lambda c: c["plants"]["three_mode_spaced"]["omega"].__setitem__(0, 0.0),
            "plants.three_mode_spaced.omega[0]",
        ),
        (lambda c: c["root_locus"]["plants"].append("nope"), "root_locus.plants[3]"),
        (lambda c: c["riccati_check"].update(zeta=["abc"]), "riccati_check.zeta[0]"),
        (
            lambda c: c["plants"]["single_mode_mixed"].update(zeta=[float("nan")]),
            "plants.single_mode_mixed.zeta[0] = nan: must be a finite number",
        ),
        (lambda c: c["tether"].update(N=20.0), "tether.N = 20.0: must be an integer"),
    ]
    good = (project / "config" / "config.yaml").read_text()
    try:
        for edit, field in cases:
            (project / "config" / "config.yaml").write_text(good)
            _edit_config(project, edit)
            proc = _snakemake(project, check=False)
            assert proc.returncode != 0, field
            msg = proc.stdout + proc.stderr
            assert field in msg and "Nothing was run" in msg, msg
            assert "Job stats" not in msg
    finally:
        (project / "config" / "config.yaml").write_text(good)
    assert (report.read_bytes(), report.stat().st_mtime_ns) == before
    assert [t.stat().st_mtime_ns for t in tables] == stamps


def test_duplicate_key_is_refused_with_its_line(project):
    path = project / "config" / "config.yaml"
    good = path.read_text()
    try:
        path.write_text(good.replace("scale:\n", "scale:\n  kappa: 0.2\n", 1))
        proc = _snakemake(project, "-n", check=False)
        msg = proc.stdout + proc.stderr
        assert proc.returncode != 0 and "duplicate key 'kappa'" in msg, msg
        assert "config/config.yaml:" in msg and "Nothing was run" in msg
    finally:
        path.write_text(good)


@pytest.mark.slow  # 6 s: several Snakemake runs (bare pytest stays under 3 min)
def test_nested_override_and_a_no_value_edit(project):
    _snakemake(project)  # up to date first (a no-op after the earlier tests)
    # 'tether={N: ...}' arrives as strings: typed and accepted (only the tether jobs rerun)
    override = "tether={fixed_final_time: {N: [10, 20, 50]}}"
    jobs = _planned_jobs_with(project, "--config", override)
    assert jobs.get("tether_fixed_final_time") == 1 and "model" not in jobs, (
        jobs,
        _snakemake(project, "-n", "--config", override).stdout[-3000:],
    )
    # key order and 1 for 1.0 change no value: nothing reruns
    path = project / "config" / "config.yaml"
    good = path.read_text()
    try:
        cfg = yaml.safe_load(good)
        cfg["plants"]["single_mode_mixed"]["omega"] = [1]
        cfg["scale"] = dict(reversed(list(cfg["scale"].items())))
        path.write_text(yaml.safe_dump(cfg, sort_keys=False))
        assert _planned_jobs(project) == {}
    finally:
        path.write_text(good)


@pytest.mark.slow
def test_deleted_figure_and_table_are_rebuilt(project):
    _snakemake(project)  # complete first (also when the slow tests run alone)
    fig = project / "results" / "figures" / "lqg_bode.svg"
    table = project / "results" / "tables" / "tether" / "physics.json"
    fig.unlink()
    table.unlink()
    jobs = _planned_jobs(project)
    assert jobs.get("plot_lqg") == 1 and jobs.get("tether_physics") == 1, jobs
    _snakemake(project)
    assert fig.is_file() and table.is_file()


def test_lint_is_clean(project):
    proc = _snakemake(project, "--lint", check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr


# 3-5 s of Snakemake runs: opt-in (pytest -m slow; .ci/run runs it), for the bare suite's budget
@pytest.mark.slow
def test_kernel_template_edit_reruns_every_compiled_job(project):
    # the generated problems are built from rhc/kernel.c (read by rhc/codegen.py, which names
    # it in __depends__): the rules list it among their inputs, so an edit reruns the compile
    # job and every job that runs C/GMRES, and nothing else
    mod = project / "src" / "gncrepro" / "rhc" / "kernel.c"
    good = mod.read_text()
    try:
        mod.write_text(good + "\n/* edited by the test */\n")
        jobs = _planned_jobs(project)
    finally:
        mod.write_text(good)
    assert jobs == {
        "rhc_compile": 1,
        "rhc_lq_check": 1,
        "tether_run": 2,
        "tether_feedback": 1,
        "tether_sensitivity": 1,
        "tether_fixed_final_time": 1,
        "tether_physics": 1,
        "plot_tether": 1,
        "check": 1,
        "report": 1,
        "all": 1,
    }
    assert _planned_jobs(project) == {}  # restored: checksums match again


def _outputs(project, sub):
    return {p.relative_to(project): p.read_bytes() for p in (project / sub).rglob("*.json")}


@pytest.mark.slow
def test_a_plain_run_completes_what_a_killed_run_left_incomplete(project):
    """The state SIGKILL leaves (an output marked incomplete in .snakemake/incomplete): the
    plain `snakemake --cores 2` of the README rebuilds it through the default profile
    (profiles/default: rerun-incomplete) and says so; without the profile Snakemake refuses."""
    import base64

    _snakemake(project)  # complete
    table = "results/tables/pole_assignment/examples.json"
    before = (project / table).read_bytes()
    marks = project / ".snakemake" / "incomplete"
    marks.mkdir(parents=True, exist_ok=True)
    (marks / base64.urlsafe_b64encode(table.encode()).decode()).touch()
    refused = _snakemake(project, "--workflow-profile", "none", "-n", check=False)
    assert refused.returncode != 0 and "IncompleteFilesException" in refused.stdout + refused.stderr
    proc = _snakemake(project)
    assert "rebuilding the 1 output(s) it left incomplete" in proc.stderr
    assert table in proc.stderr
    assert not any(marks.iterdir())
    assert (project / table).read_bytes() == before  # the same bytes again
    assert _planned_jobs(project) == {}


@pytest.mark.slow
def test_sigkill_then_unlock_and_a_plain_run_restores_identical_results(project):
    """SIGKILL of Snakemake and its job mid-run: the next run is refused with Snakemake's
    lock message (it names --unlock, as the README says); after `--unlock` a plain run
    rebuilds what was lost, byte for byte."""
    import signal
    import time

    _snakemake(project)
    before = _outputs(project, "results/tables")
    for p in (project / "results" / "tables" / "tether").glob("deployment_*.json"):
        p.unlink()
    log = project / "results" / "logs" / "tether_run" / "deployment.log"
    log.unlink()
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "2"], cwd=project,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                            start_new_session=True)  # fmt: skip
    deadline = time.time() + 120
    while time.time() < deadline and not (log.is_file() and "deployment" in log.read_text()):
        time.sleep(0.05)  # the job has started (its log is written as it runs)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    locked = _snakemake(project, check=False)
    assert locked.returncode != 0 and "--unlock" in locked.stdout + locked.stderr
    _snakemake(project, "--unlock")
    _snakemake(project)
    assert _outputs(project, "results/tables") == before
    assert _planned_jobs(project) == {}


@pytest.mark.slow
def test_sigint_stops_a_long_compiled_job_within_seconds(project):
    """Ctrl-C (SIGINT to the process group, as a terminal sends it) during a tether run of
    about 40 s: Snakemake and the job are gone within 5 s (the compiled closed loop
    returns to Python every ~0.1 s), no lock is left and the job's outputs are removed."""
    _snakemake(project)  # complete first (also when the slow tests run alone)
    import signal
    import time

    for p in (project / "results" / "tables" / "tether").glob("retrieval_*.json"):
        p.unlink()
    log = project / "results" / "logs" / "tether_run" / "retrieval.log"
    log.unlink()
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    args = [sys.executable, "-m", "snakemake", "--cores", "1", "--config",
            "tether={orbits: 50, dt: 0.0005}", "budget={job_seconds: 1000}",
            "--allowed-rules", "tether_run", "--",
            "results/tables/tether/retrieval_deviation.json"]  # fmt: skip

    def default_sigint():  # as from a terminal (see tests/test_rhc.py)
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    proc = subprocess.Popen(args, cwd=project, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=env, text=True, start_new_session=True,
                            preexec_fn=default_sigint)  # fmt: skip
    deadline = time.time() + 120
    while time.time() < deadline and not (log.is_file() and "t = " in log.read_text()):
        time.sleep(0.05)  # inside the closed loop (the first progress line is printed)
    assert proc.poll() is None, proc.stdout.read()
    t0 = time.perf_counter()
    os.killpg(proc.pid, signal.SIGINT)
    out, _ = proc.communicate(timeout=60)
    stopped = time.perf_counter() - t0
    assert stopped < 5.0, f"{stopped:.1f} s\n{out}"
    assert not (project / "results/tables/tether/retrieval_deviation.json").exists()
    assert not list((project / ".snakemake" / "locks").glob("*"))
    _snakemake(project)  # the default config again: rebuilds the two retrieval tables


@pytest.mark.slow
def test_every_figure_of_the_build_is_legible(project):
    # issue 24's reading check on the build's own figures: no two distinctions that only a
    # colour separates and that a deuteranopia simulation merges, and no text below 9 pt as
    # shown (gncrepro.papers.legibility); draws every figure again (about 20 s)
    from gncrepro.pipeline.figure_check import check_build

    if not (project / "results" / "checks.json").is_file():
        _snakemake(project)
    assert check_build(project) == []
