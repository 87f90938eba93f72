# Provenance and the self-contained HTML report.

FIGURES = {
    "riccati_accuracy": "results/figures/riccati_accuracy.svg",
    "root_locus": "results/figures/root_locus.svg",
    "root_locus_rates": "results/figures/root_locus_rates.svg",
    **{f"pole_assignment_{f}": f"results/figures/pole_assignment_{f}.svg" for f in PA_FIGURES},
    **{
        f"{area}_{f}": f"results/figures/{area}_{f}.svg"
        for area in STUDY_AREAS
        for f in registry.figures(area)
    },
    **{f"scale_{f}": f"results/figures/scale_{f}.svg" for f in SC_FIGURES},
    **{f"selection_{f}": f"results/figures/selection_{f}.svg" for f in SEL_FIGURES},
    "tether_runs": "results/figures/tether_runs.svg",
    "tether_feedback": "results/figures/tether_feedback.svg",
    "tether_sensitivity": "results/figures/tether_sensitivity.svg",
    "tether_fixed_final_time": "results/figures/tether_fixed_final_time.svg",
}


rule provenance:
    input:
        code=code("provenance.py"),
    output:
        "results/provenance.json",
    params:
        # Parameters, so that a new commit, a dirty tree or a config change reruns this job.
        git=GIT,
        config_hash=CONFIG_HASH,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/provenance.log",
    benchmark:
        "results/benchmarks/provenance.tsv"
    script:
        "../scripts/provenance.py"


rule report:
    input:
        template="report/template.html.j2",
        sections="report/sections.yaml",
        checks="results/checks.json",
        provenance="results/provenance.json",
        models=expand("results/models/{plant}.json", plant=PLANTS),
        figures=list(FIGURES.values()),
        tables=claim_inputs(load_claims(CLAIMS_FILE)),
        timings=expand("results/timings/scale/{family}.json", family=SC_FAMILIES),
        code=code("build_report.py"),
    output:
        "report/index.html",
    params:
        figures=FIGURES,
        title=config["report"]["title"],
        timestamp=config["report"]["timestamp"],
        benchmarks="results/benchmarks",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    script:
        "../scripts/build_report.py"


TARGETS += list(FIGURES.values())
