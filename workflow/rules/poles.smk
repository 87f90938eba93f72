# LQR pole assignment with a nonnegative-definite weighting matrix (first note of the seed).

PA = config["pole_assignment"]
PA_EXAMPLES = {k: PA[k] for k in ("single_input", "multi_input_real", "multi_input_structural")}
PA_PLANTS = sorted({s["plant"] for s in PA_EXAMPLES.values() if "plant" in s})
# figures: one plot job per table; the reach table's two figures come from one job
PA_FIGURES = ["examples", "sweep", "reach", "path"]


rule pole_examples:
    input:
        models=expand("results/models/{plant}.json", plant=PA_PLANTS),
        code=code("pole_examples.py"),
    output:
        "results/tables/pole_assignment/examples.json",
    params:
        examples=PA_EXAMPLES,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/pole_examples.log",
    benchmark:
        "results/benchmarks/pole_examples.tsv"
    script:
        "../scripts/pole_examples.py"


rule pole_reach:
    input:
        model=f"results/models/{PA['damping_reach']['plant']}.json",
        code=code("pole_reach.py"),
    output:
        "results/tables/pole_assignment/reach.json",
    params:
        reach=PA["damping_reach"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/pole_reach.log",
    benchmark:
        "results/benchmarks/pole_reach.tsv"
    script:
        "../scripts/pole_reach.py"


rule pole_sweep:
    input:
        code=code("pole_sweep.py"),
    output:
        "results/tables/pole_assignment/sweep.json",
    params:
        sweep=PA["sweep"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/pole_sweep.log",
    benchmark:
        "results/benchmarks/pole_sweep.tsv"
    script:
        "../scripts/pole_sweep.py"


rule plot_pole_assignment:
    input:
        table="results/tables/pole_assignment/{figure}.json",
        code=lambda wc: code(f"plot_pole_{wc.figure}.py"),
    output:
        "results/figures/pole_assignment_{figure}.svg",
    wildcard_constraints:
        figure="examples|sweep",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_pole_{figure}.log",
    benchmark:
        "results/benchmarks/plot_pole_{figure}.tsv"
    script:
        "../scripts/plot_pole_{wildcards.figure}.py"


rule plot_pole_reach:
    input:
        table="results/tables/pole_assignment/reach.json",
        code=code("plot_pole_reach.py"),
    output:
        reach="results/figures/pole_assignment_reach.svg",
        path="results/figures/pole_assignment_path.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_pole_reach.log",
    benchmark:
        "results/benchmarks/plot_pole_reach.tsv"
    script:
        "../scripts/plot_pole_reach.py"


TARGETS += [f"results/tables/pole_assignment/{t}.json" for t in ("examples", "reach", "sweep")]
