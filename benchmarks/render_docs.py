"""Render docs/benchmarks.md from the benchmark scripts and their results files.

Run:  python benchmarks/render_docs.py [--check]

Every number on the page is read from ``benchmarks/results/*.json``; what each benchmark
compares and the command that runs it come from its script's docstring.  Nothing is retyped, so
the page cannot drift from the files: ``tests/test_docs.py`` fails when the committed page
differs from this script's output (re-render after adding or rerunning a benchmark), and a
results file that no section below reads stops the rendering with its name.  ``--check``
exits with status 1 when the page is out of date instead of writing it.
"""

from __future__ import annotations

import argparse
import ast
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import render_sections  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
PAGE = ROOT / "docs" / "benchmarks.md"


def seconds(x) -> str:
    """A duration with a unit and 3 significant digits (``-`` for a missing value)."""
    if x is None:
        return "-"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if abs(x) >= scale or unit == "ns":
            return f"{x / scale:.3g} {unit}"
    raise AssertionError("unreachable")


def num(x) -> str:
    """A number with 3 significant digits."""
    return "-" if x is None else f"{x:.3g}"


def clause(text: str, cut: int = len("refused: ") + 90) -> str:
    """A text the benchmark cut at ``cut`` characters (bench_riccati.py keeps 90 characters of
    a refusal's message), ended at its last whole clause."""
    return text if len(text) < cut else text.rsplit(":", 1)[0] + " ..."


def table(header: list[str], rows: list[list[str]]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return out + [""]


def machine(m: dict | None) -> str:
    if not m:
        return "Machine: not recorded in the file."
    threads = m.get("OPENBLAS_NUM_THREADS")
    text = (
        f"Machine: {m.get('cpu')}, {m.get('cores')} cores, Python {m.get('python')}, "
        f"{m.get('platform')}, OPENBLAS_NUM_THREADS={threads if threads else 'unset'}."
    )
    date = m.get("date_utc")
    return text + (f" Date: {date}." if date else " Date: not recorded in the file.")


def script_summary(script: str) -> tuple[str, list[str]]:
    """What a benchmark compares (its docstring's first paragraph) and its ``Run:`` lines."""
    doc = ast.get_docstring(ast.parse((ROOT / "benchmarks" / script).read_text())) or ""
    lines = doc.splitlines()
    summary = " ".join(line.strip() for line in doc.split("\n\n")[0].splitlines())
    run: list[str] = []
    for i, line in enumerate(lines):
        if line.startswith("Run:"):
            run.append(line[len("Run:") :].strip())
            for nxt in lines[i + 1 :]:  # continuation lines are indented
                if not nxt.startswith(" "):
                    break
                run.append(nxt.strip())
            break
    return summary, run


def load(name: str) -> dict:
    return json.loads((RESULTS / name).read_text())


# --- one function per results file: Markdown lines from that file's own fields ---


def riccati(d: dict) -> list[str]:
    out = [f"Problem: {d['problem']}. Median time per solve:", ""]
    sizes = sorted({r["n_states"] for r in d["results"]})
    for problem in ("lqr", "kalman"):
        rows = [r for r in d["results"] if r["problem"] == problem]
        solvers = list(dict.fromkeys(r["solver"] for r in rows))
        cell = {(r["solver"], r["n_states"]): r for r in rows}
        body = [
            [f"`{s}`"] + [seconds(cell[s, n]["median_s"]) if (s, n) in cell else "-" for n in sizes]
            for s in solvers
        ]
        out += table([f"{problem}: states"] + [str(n) for n in sizes], body)
    ratio = {tuple(k.rsplit("_", 1)): v for k, v in d["ratio_to_floor"].items()}  # lqr_400
    order = sorted(ratio, key=lambda k: (k[0] != "lqr", int(k[1])))
    out += [
        "Ratio of `gncrepro.lqr` / `gncrepro.kalman` to the floor: "
        + ", ".join(f"{p} at n = {n}: {num(ratio[p, n])}" for p, n in order)
        + ".",
        "",
        f"The other solvers' solutions, checked by the same verification, at n = {sizes[-1]}:",
        "",
    ]
    checked = [r for r in d["results"] if "check" in r and r["n_states"] == sizes[-1]]
    body = [
        [
            r["problem"],
            f"`{r['solver']}`",
            clause(r["check"]),
            num(r["gain_difference_to_gncrepro"]),
        ]
        for r in checked
    ]
    return out + table(["problem", "solver", "check", "gain difference to gncrepro"], body)


def selection(d: dict) -> list[str]:
    clr = d["closed_loop_response"]
    body = [[name, seconds(v["median_s"]), str(v["repeats"])] for name, v in sorted(clr.items())]
    return [
        f"{d['pairs']} actuator/sensor pairs x {d['frequencies']} frequencies at the weight "
        f"{num(d['weight'])}.",
        "",
        *table(["closed-loop responses", "median", "repeats"], body),
        f"Speed-up {num(d['speedup'])}x; largest relative difference "
        f"{num(d['max_relative_difference'])}. The LQG gains took {seconds(d['lqg_gains_s'])}; "
        f"the whole study {seconds(d['whole_study_s'])}.",
        "",
    ]


def pole_assignment(d: dict) -> list[str]:
    body = [
        [
            str(r["n_states"]),
            str(r["n_inputs"]),
            f"{r['problems']} x {r['repeats']}",
            seconds(r["median_least_gain_s"]),
            seconds(r["median_first_weight_s"]),
            seconds(r["median_control_place_s"]),
            num(r["worst_pole_error"]),
        ]
        for r in d["results"]
    ]
    head = ["states", "inputs", "problems x repeats", "default (least gain)"]
    head += ["`criterion=None`", "`control.place`", "worst pole error"]
    load_avg = d.get("load_average_1min_start_end")
    out = ["Medians per pole assignment:", "", *table(head, body)]
    if load_avg:
        out += [f"Load average (1 min) at the start and end: {num(load_avg[0])}, "
                f"{num(load_avg[1])}.", ""]  # fmt: skip
    return out


def lqr_sweeps(d: dict) -> list[str]:
    body = [
        [
            str(r["n_states"]),
            seconds(r["gncrepro_lqr_s"]),
            seconds(r["control_lqr_s"]),
            num(r["gncrepro_solves_per_s"]),
            num(r["control_solves_per_s"]),
            num(r.get("closed_form_solves_per_s")),
            num(r["max_residual"]),
        ]
        for r in d["results"]
    ]
    head = ["states", "`gncrepro.lqr`", "`control.lqr`", "gncrepro solves/s"]
    head += ["control solves/s", "closed form solves/s", "largest residual"]
    sweeps = ", ".join(f"{r['study']} {seconds(r['seconds'])}" for r in d["section_iii_sweeps"])
    return [
        *table(head, body),
        f"Section III sweeps (wall time of their jobs): {sweeps}; total "
        f"{seconds(d['section_iii_total_s'])}.",
        "",
    ]


def bode(d: dict) -> list[str]:
    body = [
        [
            r["plant"],
            str(r["points"]),
            seconds(r["gncrepro_s"]),
            seconds(r["control_frequency_response_s"]),
            num(r["max_rel_difference"]),
        ]
        for r in d["results"]
    ]
    head = ["plant", "frequencies", "batched", "`control.frequency_response`", "largest rel. diff."]
    return [*table(head, body), f"The whole Bode study: {seconds(d['bode_study_s'])}.", ""]


def _cgmres_rows(rows: list[dict], kernel: str) -> list[str]:
    others = [o for o in ("ipopt", "sqp") if all(o in r for r in rows)]
    body = []
    for r in rows:
        k = r[kernel]
        cells = [str(r["N"]), str(r["kmax"]), seconds(k["per_update_in_loop_s"])]
        cells += [seconds(k["per_update_call_s"]), seconds(r["numpy"]["per_update_call_s"])]
        cells += [seconds(r[o]["per_update_median_s"]) for o in others]
        cells += [num(k["closed_loop_cost"])] + [num(r[o]["closed_loop_cost"]) for o in others]
        body.append(cells)
    names = {"ipopt": "IPOPT", "sqp": "SQP"}
    head = ["N", "kmax", f"{kernel}: in loop", f"{kernel}: per call", "numpy (per call)"]
    head += [names[o] for o in others] + [f"cost ({kernel})"]
    return table(head + [f"cost ({names[o]})" for o in others], body)


def _compile(c: dict, what: str) -> list[str]:
    body = [
        [when, seconds(c[when]["import_s"]), seconds(c[when]["two_problems_s"])]
        for when in ("cold", "cached")
    ]
    return table([f"compile ({what})", "import", "both tether problems"], body)


def cgmres(d: dict, kernel: str = "compiled") -> list[str]:
    case = d["case"]
    out = [
        f"Case: deployment {case['deployment']['start']} -> {case['deployment']['target']}, "
        f"{num(case['orbits'])} orbits, dt {case['dt']}, start: {case['start']}. Time per "
        "control update (medians):",
        "",
        *_cgmres_rows(d["rows"], kernel),
    ]
    sweep = d.get("kmax_sweep_N20")
    if sweep:
        body = [
            [str(r["kmax"]), seconds(r[kernel]["per_update_in_loop_s"])]
            for r in sweep  # the sweep's rows hold the kernel's times only
        ]
        out += table(["kmax (N = 20)", f"{kernel}: in loop"], body)
    out += _compile(d["compile"], f"{kernel} kernel")
    if "compile_numba_before" in d:
        out += _compile(d["compile_numba_before"], "numba kernel, as recorded before")
    notes = []
    if "casadi" in d:
        notes.append(f"CasADi {d['casadi']}.")
    if "loop_s_before_after" in d:
        before, after = d["loop_s_before_after"]
        notes.append(
            f"Machine speed (a 10^7-iteration Python loop) before and after: {num(before)} s, "
            f"{num(after)} s."
        )
    if "loaded" in d:
        notes.append(f"Note in the file: {d['loaded']}.")
    return out + ([" ".join(notes), ""] if notes else [])


def cgmres_specialised(d: dict) -> list[str]:
    out = [f"What: {d['what']}.", "", f"Note in the file: {d['loaded']}.", ""]
    body = [
        [str(r["N"]), str(r["kmax"]), seconds(r["per_update_in_loop_s"]),
         seconds(r["per_update_call_s"])]
        for r in d["rows"]
    ]  # fmt: skip
    out += table(["N", "kmax", "in loop", "per call"], body)
    same = d["same_method_as_cgmres_json"]
    out += [f"Timed as `bench_cgmres.py` times the library: {same['what']}.", ""]
    body = [
        [str(r["N"]), seconds(r["per_update_in_loop_s"]), seconds(r["per_update_call_s"])]
        for r in same["rows"]
    ]
    return out + table(["N", "in loop", "per call"], body)


def pipeline(d: dict) -> list[str]:
    out = [f"{d['note']}.", ""]
    body = []
    for r in d["runs"]:
        loop = r.get("loop_s_before_after")
        state = r.get("machine_state") or (
            f"loop {num(loop[0])} s / {num(loop[1])} s" if loop else "-"
        )
        body.append(
            [
                r["commit"],
                seconds(r["cold_median_s"]),
                seconds(r.get("cold_without_priorities_median_s")),
                seconds(r["noop_median_s"]),
                state,
            ]
        )
    # "cold, no priorities": runs from before the job priorities were removed paired each cold
    # build with one in Snakemake's own order (the gain was within the machine's noise)
    head = ["commit", "cold build", "cold, no priorities", "no-op build", "machine speed"]
    out += table(head, body)
    latest = d["latest"]
    paired = latest.get("cold_without_priorities_median_s")
    paired = f" (without priorities {seconds(paired)})" if paired is not None else ""
    out += [
        f"Latest (commit {latest['commit']}): cold {seconds(latest['cold_median_s'])}{paired}, "
        f"no-op {seconds(latest['noop_median_s'])}. {machine(d['runs'][-1].get('machine'))}",
        "",
    ]
    return out


#: script -> (results file, renderer, title); then the files kept from earlier measurements.
BENCHMARKS = [
    ("bench_riccati.py", "riccati.json", riccati, "Riccati solves"),
    (
        "bench_carex.py",
        "carex.json",
        lambda d: render_sections.carex(d, table),
        "The Riccati layer on CAREX",
    ),
    ("bench_lqr_sweeps.py", "lqr_sweeps.json", lqr_sweeps, "LQR solves per second"),
    ("bench_pole_assignment.py", "pole_assignment.json", pole_assignment, "Pole assignment"),
    (
        "bench_pole_testproblems.py",
        "pole_testproblems.json",
        lambda d: render_sections.pole_testproblems(d, table),
        "Pole assignment on the published test problems",
    ),
    ("bench_bode.py", "bode.json", bode, "LQG frequency responses"),
    ("bench_selection.py", "selection.json", selection, "The selection study"),
    ("bench_cgmres.py", "cgmres.json", cgmres, "C/GMRES on the tether"),
    (
        "bench_rhc_loop.py",
        "rhc_loop.json",
        lambda d: render_sections.rhc_loop(d, table),
        "The compiled loop and a user's plant",
    ),
    (
        "bench_rhc_examples.py",
        "rhc_examples.json",
        lambda d: render_sections.rhc_examples(d, table),
        "gncrepro.rhc against the C++ peer on its examples",
    ),
    ("bench_pipeline.py", "pipeline.json", pipeline, "The whole pipeline"),
    (
        "mutation_run.py",
        "mutation.json",
        lambda d: render_sections.mutation(d, table),
        "Mutation testing of the numerical core and the ledger",
    ),
]
EARLIER = [
    ("cgmres_c.json", cgmres, "the C kernel, run in the same session as the numba kernel"),
    (
        "cgmres_numba_before.json",
        lambda d: cgmres(d, kernel="numba"),
        "the numba kernel the C kernel replaced",
    ),
    ("cgmres_specialised_before.json", cgmres_specialised, "the hand-written tether kernel"),
]


def render() -> str:
    known = {f for _, f, _, _ in BENCHMARKS} | {f for f, _, _ in EARLIER}
    unread = sorted(p.name for p in RESULTS.glob("*.json") if p.name not in known)
    if unread:
        raise SystemExit(
            f"render_docs: no section reads {', '.join(unread)}: add one to "
            "benchmarks/render_docs.py"
        )
    out = [
        "# Benchmarks",
        "",
        "<!-- generated by `python benchmarks/render_docs.py` from benchmarks/results/*.json;",
        "     do not edit: tests/test_docs.py checks that this page equals its output -->",
        "",
        "Each script in `benchmarks/` times the library against what a user would otherwise",
        "reach for, in the same run, and writes its medians and the machine to",
        "`benchmarks/results/`. The numbers below are read from those files. The machine's speed",
        "varies (a shared VM's by up to a factor of two within an hour), so compare numbers",
        "within one file rather than across files.",
        "",
    ]
    for script, name, fn, title in BENCHMARKS:
        summary, run = script_summary(script)
        d = load(name)
        out += [f"## {title}", "", summary, ""]
        out += ["```sh", *run, "```", ""]
        out += [f"From `benchmarks/results/{name}`:", ""]
        out += fn(d)
        if name != "pipeline.json":
            out += [machine(d.get("machine")), ""]
    out += ["## Earlier measurements", "", "Kept for comparison with the current kernel:", ""]
    for name, fn, what in EARLIER:
        d = load(name)
        out += [f"### `{name}`: {what}", "", *fn(d), machine(d.get("machine")), ""]
    return "\n".join(out).rstrip("\n") + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if the page is out of date")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        if not PAGE.exists() or PAGE.read_text() != text:
            print(f"{PAGE} is out of date: run python benchmarks/render_docs.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(text)
    print(f"wrote {PAGE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
