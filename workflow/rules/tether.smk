# Kokubun, Anazawa & Fujii: tethered subsatellite, real-time optimal feedback (issue 5).

# The settings every run shares (solver, weights, baselines); each study adds its own section,
# so that editing one study's section reruns that study only.
TETHER_SOLVER_CFG = {
    k: v
    for k, v in config["tether"].items()
    if k not in ("deployment", "retrieval", "formulations", "perturbation", "sensitivity",
                 "fixed_final_time")
}


rule tether_run:
    input:
        code=code("tether_run.py"),
    output:
        "results/tables/tether/{case}_{formulation}.json",
    wildcard_constraints:
        case="deployment|retrieval",
        formulation="deviation|eq3",
    params:
        case=lambda wc: config["tether"][wc.case],
        cfg=TETHER_SOLVER_CFG,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/tether/{case}_{formulation}.log",
    benchmark:
        "results/benchmarks/tether_run/{case}_{formulation}.tsv"
    script:
        "../scripts/tether_run.py"


rule tether_physics:
    input:
        code=code("tether_physics.py"),
    output:
        "results/tables/tether/physics.json",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/tether/physics.log",
    benchmark:
        "results/benchmarks/tether_physics.tsv"
    script:
        "../scripts/tether_physics.py"


rule plot_tether:
    input:
        runs=expand(
            "results/tables/tether/{case}_{formulation}.json",
            case=["deployment", "retrieval"],
            formulation=config["tether"]["formulations"],
        ),
        code=code("plot_tether.py"),
    output:
        "results/figures/tether_runs.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_tether.log",
    benchmark:
        "results/benchmarks/plot_tether.tsv"
    script:
        "../scripts/plot_tether.py"


rule tether_feedback:
    input:
        code=code("tether_feedback.py"),
    output:
        "results/tables/tether/feedback.json",
    params:
        case=config["tether"]["deployment"],
        perturbation=config["tether"]["perturbation"],
        cfg=TETHER_SOLVER_CFG,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/tether/feedback.log",
    benchmark:
        "results/benchmarks/tether_feedback.tsv"
    script:
        "../scripts/tether_feedback.py"


rule plot_tether_feedback:
    input:
        table="results/tables/tether/feedback.json",
        code=code("plot_tether_feedback.py"),
    output:
        "results/figures/tether_feedback.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_tether_feedback.log",
    benchmark:
        "results/benchmarks/plot_tether_feedback.tsv"
    script:
        "../scripts/plot_tether_feedback.py"


rule tether_sensitivity:
    input:
        code=code("tether_sensitivity.py"),
    output:
        "results/tables/tether/sensitivity.json",
    params:
        case=config["tether"]["deployment"],
        grid=config["tether"]["sensitivity"],
        cfg=TETHER_SOLVER_CFG,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/tether/sensitivity.log",
    benchmark:
        "results/benchmarks/tether_sensitivity.tsv"
    script:
        "../scripts/tether_sensitivity.py"


rule plot_tether_sensitivity:
    input:
        table="results/tables/tether/sensitivity.json",
        code=code("plot_tether_sensitivity.py"),
    output:
        "results/figures/tether_sensitivity.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_tether_sensitivity.log",
    benchmark:
        "results/benchmarks/plot_tether_sensitivity.tsv"
    script:
        "../scripts/plot_tether_sensitivity.py"


rule tether_fixed_final_time:
    input:
        code=code("tether_fixed_final_time.py"),
    output:
        "results/tables/tether/fixed_final_time.json",
    params:
        study=config["tether"]["fixed_final_time"],
        cfg=TETHER_SOLVER_CFG,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/tether/fixed_final_time.log",
    benchmark:
        "results/benchmarks/tether_fixed_final_time.tsv"
    script:
        "../scripts/tether_fixed_final_time.py"


rule plot_tether_fixed_final_time:
    input:
        table="results/tables/tether/fixed_final_time.json",
        code=code("plot_tether_fixed_final_time.py"),
    output:
        "results/figures/tether_fixed_final_time.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_tether_fixed_final_time.log",
    benchmark:
        "results/benchmarks/plot_tether_fixed_final_time.tsv"
    script:
        "../scripts/plot_tether_fixed_final_time.py"


TARGETS += expand(
    "results/tables/tether/{case}_{formulation}.json",
    case=("deployment", "retrieval"),
    formulation=("deviation", "eq3"),
)
TARGETS += [
    f"results/tables/tether/{t}.json"
    for t in ("physics", "feedback", "sensitivity", "fixed_final_time")
]
