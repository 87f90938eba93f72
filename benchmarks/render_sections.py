"""Sections of docs/benchmarks.md for the newer benchmarks (used by render_docs.py; the CAREX
table is also printed by bench_carex.py --summary).

Every number is read from the results file's own fields.
"""

from __future__ import annotations


def _us(x) -> str:
    return "-" if x is None else f"{x * 1e6:.3g}"


def _ratio(x) -> str:
    return "-" if x is None else f"{x:.2f}"


def _ok(check) -> str:
    if not check:
        return "-"
    return "succeeds" if check.get("success") else "fails"


def _speed(loop) -> list[str]:
    """The machine's speed before and after a run (a 10^7-iteration loop), if recorded."""
    if not loop:
        return []
    return [f"Machine speed (a 10^7-iteration loop) before and after: {loop[0]:.2f} s, "
            f"{loop[1]:.2f} s.", ""]  # fmt: skip


def rhc_examples(d: dict, table) -> list[str]:
    """``benchmarks/results/rhc_examples.json``: time per update and closed-loop agreement."""
    peer = d["peer"]
    flags = peer["flags"] if isinstance(peer["flags"], str) else " ".join(peer["flags"])
    out = [
        f"The peer: {peer['repository']} at {peer['commit']} ({peer['licence']}), built by "
        f"{peer['compiler']} with `{flags}`. Time per update in microseconds (the "
        "gncrepro loop includes the plant step), and the example's task check on each closed "
        "loop, with the largest state difference from the peer's single and multiple shooting:",
        "",
    ]
    rows = []
    for name, e in d["examples"].items():
        rows.append([
            name, f"{e['N']}, {e['kmax']}, {e['nw']}", _us(e["gncrepro_loop_s"]),
            _us(e["gncrepro_call_s"]), _us(e["peer_single_s"]), _us(e["peer_multiple_s"]),
            _ratio(e["loop_ratio_to_single"]), _ratio(e["call_ratio_to_single"]),
            _ok(e.get("check_gncrepro")), _ok(e.get("check_peer_single")),
            _ok(e.get("check_peer_multiple")),
            f"{e['max_abs_x_diff_single']:.2g}, {e['max_abs_x_diff_multiple']:.2g}",
        ])  # fmt: skip
    head = ["example", "N, kmax, unknowns per step", "gncrepro loop", "gncrepro per call",
            "peer single", "peer multiple", "loop / single", "call / single", "task: gncrepro",
            "peer single", "peer multiple", "max abs x diff: single, multiple"]  # fmt: skip
    out += table(head, rows)
    out += _rhc_multiple(d, table)
    notes = [f"- {n}: {e['model_note']}" for n, e in d["examples"].items() if e.get("model_note")]
    if notes:
        out += ["The models:", "", *notes, ""]
    return out + _speed(d.get("loop_seconds_before_after"))


def _rhc_multiple(d: dict, table) -> list[str]:
    """The multiple-shooting rows of ``rhc_examples.json`` (if recorded)."""
    ex = {n: e for n, e in d["examples"].items() if "check_gncrepro_multiple" in e}
    if not ex:
        return []

    def dx(e, key):
        return "-" if e.get(key) is None else f"{e[key]:.2g}"

    rows = [[n, _us(e.get("gncrepro_multiple_loop_s")), _us(e["peer_multiple_s"]),
             _ratio(e.get("multiple_loop_ratio_to_peer_multiple")),
             _ok(e["check_gncrepro_multiple"]), _ok(e.get("check_peer_multiple")),
             dx(e, "max_abs_x_diff_multiple_to_peer_multiple"),
             dx(e, "max_abs_x_diff_multiple_to_single")] for n, e in ex.items()]  # fmt: skip
    head = ["example", "gncrepro multiple (loop)", "peer multiple", "ratio",
            "task: gncrepro multiple", "peer multiple", "max abs x diff to the peer's multiple",
            "to gncrepro's single"]  # fmt: skip
    return ["Multiple shooting (`CGMRESSettings(shooting=\"multiple\")`, "
            "`gncrepro.rhc.multiple_shooting`) against the peer's; `-`: the run diverged:",
            "", *table(head, rows)]  # fmt: skip


def rhc_loop(d: dict, table) -> list[str]:
    """``benchmarks/results/rhc_loop.json``: the compiled loop against a user's Python plant."""
    rows = [
        [name, str(e["N"]), _us(e["compiled_loop_s"]), _us(e["update_call_s"]),
         _us(e["plant_call_s"]), _us(e["python_plant_loop_s"]), _us(e["python_overhead_s"])]
        for name, e in d["per_update_medians"].items()
    ]  # fmt: skip
    head = ["problem", "N", "compiled loop", "one update call", "the user's plant call",
            "loop with the plant in Python", "the library's overhead"]  # fmt: skip
    out = ["Medians per update, in microseconds:", "", *table(head, rows)]
    return out + _speed(d.get("loop_seconds_before_after"))


def _fmt(x) -> str:
    return "-" if x is None else f"{x:.1e}"


def summary(rows) -> list[str]:
    """The table of the report: per case, the best other solver's error, gncrepro's error,
    its bound, whether it refused, and whether the target holds (gncrepro within 10x of the
    best where any solver reaches 1e-9; a refusal only where no solver does)."""
    by_case: dict[str, list[dict]] = {}
    for r in rows:
        by_case.setdefault(r["case"], []).append(r)
    lines = [
        "| case | n | best other (error) | gncrepro error | error_bound | method | refused | "
        "target |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for case, rs in by_case.items():
        others = [r for r in rs if r["solver"] != "gncrepro" and r.get("error") is not None]
        best = min(others, key=lambda r: r["error"]) if others else None
        g = next(r for r in rs if r["solver"] == "gncrepro")
        ge, gb = g.get("error"), g.get("error_bound")
        if best is None or best["error"] > 1e-9:
            target = (
                "n/a"
                if best is None or ge is None
                else ("ok" if ge <= 1e-9 or ge <= 10 * best["error"] else "worse")
            )
        else:
            target = "ok" if ge is not None and ge <= 10 * max(best["error"], 1e-16) else "MISSED"
        lines.append(
            f"| {case} | {g['n']} | "
            + (f"{best['solver']} {best['error']:.1e}" if best else "-")
            + f" | {_fmt(ge)} | {_fmt(gb)} | {g.get('method', '-')} | "
            + f"{'yes' if g['refused'] else 'no'} | {target} |"
        )
    return lines


def carex(d: dict, table) -> list[str]:
    """``benchmarks/results/carex.json``: every CAREX case, the best other solver against
    gncrepro (its error, error bound and method) and the issue's target per case."""
    solvers = sorted({r["solver"] for r in d["rows"]})
    out = [
        f"Error: {d['error_norm']}. Solvers: {', '.join(solvers)}. Target: gncrepro within "
        "10x of the best error wherever a solver reaches 1e-9, a refusal only where none does.",
        "",
        *summary(d["rows"]),
        "",
        *_speed([d["loop_seconds_before"], d["loop_seconds_after"]]),
    ]
    return out


def pole_testproblems(d: dict, table) -> list[str]:
    """``benchmarks/results/pole_testproblems.json``: the pole assignment on the published test
    problems against control.place, per problem (medians) and overall."""
    rows = []
    for p in d["problems"]:
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(p["outcomes"].items()))
        rows.append([p["problem"], str(p["n"]), str(p["m"]), str(p["requests"]), outcomes,
                     f"{p['median_seconds'] * 1e3:.3g}", f"{p['median_place_seconds'] * 1e3:.3g}",
                     _ratio(p["median_ratio"]), str(p["place_raised"])])  # fmt: skip
    head = ["problem", "n", "m", "requests", "outcomes", "median ms", "place median ms",
            "median ratio", "place raised"]  # fmt: skip
    out = [
        f"{len(d['requests'])} requests on {len(d['problems'])} problems (their own targets and "
        f"LQR-reachable ones at the scales {', '.join(f'{s:g}' for s in d['scales'])}); "
        f"median time ratio to control.place {d['median_ratio_all']:.2f} over all requests, "
        f"{d['median_ratio_reachable']:.2f} on the LQR-reachable ones, "
        f"{d['median_ratio_source_targets']:.2f} on the problems' own targets:",
        "",
        *table(head, rows),
    ]
    load = d.get("load_average_1min_start_end")
    if load:
        out += [f"Load average (1 min) at the start and the end: {load[0]:.1f}, {load[1]:.1f}.", ""]
    return out


def mutation(d: dict, table) -> list[str]:
    """``benchmarks/results/mutation.json``: the mutation score per module of the numerical
    core and the ledger (docs/mutation.md), with the survivors left."""
    rows = []
    for name, m in d["modules"].items():
        score = "-" if m["score"] is None else f"{100 * m['score']:.1f} %"
        listed = m.get("survivors_listed_equivalent")
        if listed and m["score"] is not None:
            rest = m.get("score_without_equivalents")
            if rest is None:  # a record from before the field
                rest = (m["killed"] + m["timeouts"]) / (m["mutants"] - m["not_checked"] - listed)
            unargued = m.get("survivors_unargued")
            strict = m.get("score_strict")
            score += (
                f" ({100 * rest:.1f} % without the {listed} listed equivalent"
                + (
                    f", {100 * strict:.1f} % with the {m['survivors_practically_equivalent']} "
                    'in "practically equivalent" entries counted'
                    if strict is not None
                    else ""
                )
                + (f"; {len(unargued)} unargued)" if unargued is not None else ")")
            )
        counts = [m[k] for k in ("mutants", "killed", "timeouts", "survived", "no_tests")]
        wall = m.get("wall_s")
        wall = "-" if wall is None else f"{wall / 60:.0f} min"
        if m.get("recorded_at"):
            wall = f"earlier run, commit {m['recorded_at']}"
        rows.append([name, *map(str, counts), str(m["not_checked"]), score, wall])
    head = ["module", "mutants", "killed", "timeouts", "survived", "no test reaches it",
            "not checked", "score (killed + timeouts) / checked", "wall time"]  # fmt: skip
    t = d["total"]
    total = "-" if t["score"] is None else f"{100 * t['score']:.1f} %"
    out = [
        f"{d['tool']} {d['tool_version']} at commit {d['commit']}: `{d['command']}`"
        + (f" ({d['wall_s'] / 60:.0f} min)" if d.get("wall_s") else "")
        + f". Over all modules: {t['killed_or_timeout']} of {t['checked']} checked mutants "
        f"killed ({total})."
        + (
            " Each mutant ran its selected tests fastest first, leaving out those that took "
            f"over {d['max_test_s']:g} s in the recorded run (tests/mutation_order.py)"
            + (
                " and those that did not run the statement it changes there "
                "(tests/mutation_lines.py)."
                if d.get("by_line")
                else "."
            )
            if d.get("max_test_s")
            else ""
        ),
        "",
    ]
    full = d.get("full_run")
    if full and full.get("wall_s"):
        out += [
            f"The last run from scratch (`python benchmarks/mutation_run.py --fresh`, commit "
            f"{full['commit']}, {full['date_utc']} UTC) took {full['wall_s'] / 60:.0f} min on "
            f"{d['machine'].get('cores', '?')} cores"
            + (f", with {full['workers']} mutmut workers." if full.get("workers") else "."),
            "",
        ]
    out += table(head, rows)
    files = [(f, c) for m in d["modules"].values() for f, c in m["files"].items() if c["checked"]]
    if files:
        out += ["Per file, where mutants were checked (a file with unchecked mutants was not "
                "finished in the recorded run):", ""]  # fmt: skip
        rows = [
            [f, str(c["mutants"]), str(c["checked"]), str(c["killed_or_timeout"]),
             f"{100 * c['killed_or_timeout'] / c['checked']:.1f} %"]
            for f, c in files
        ]  # fmt: skip
        out += table(["file", "mutants", "checked", "killed or timeout", "score"], rows)
    left = [(name, m["survivors"]) for name, m in d["modules"].items() if m["survivors"]]
    if left:
        out += ["Survivors (`mutmut show` with `gncrepro.` before the name prints its diff; "
                "the equivalent ones are argued in tests/equivalent_mutants.md):", ""]  # fmt: skip
        for name, s in left:
            shown = ", ".join(f"`{x.removeprefix('gncrepro.')}`" for x in s[:40])
            more = f" and {len(s) - 40} more" if len(s) > 40 else ""
            out.append(f"- {name} ({len(s)}): {shown}{more}")
        out.append("")
    return out
