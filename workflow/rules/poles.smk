# LQR pole assignment with a nonnegative-definite weighting matrix (first note of the seed).

PA = config["pole_assignment"]
PA_EXAMPLES = {k: PA[k] for k in ("single_input", "multi_input_real", "multi_input_structural")}
PA_PLANTS = sorted({s["plant"] for s in PA_EXAMPLES.values() if "plant" in s})


rule pole_examples:
    input:
        models=expand("results/models/{plant}.json", plant=PA_PLANTS),
        code=code("pole_examples.py"),
    output:
        "results/tables/pole_assignment/examples.json",
    params:
        examples=PA_EXAMPLES,
        damping_reach=PA["damping_reach"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/pole_examples.log",
    benchmark:
        "results/benchmarks/pole_examples.tsv"
    script:
        "../scripts/pole_examples.py"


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


rule plot_pole_examples:
    input:
        table="results/tables/pole_assignment/examples.json",
        code=code("plot_pole_examples.py"),
    output:
        "results/figures/pole_assignment_examples.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_pole_examples.log",
    benchmark:
        "results/benchmarks/plot_pole_examples.tsv"
    script:
        "../scripts/plot_pole_examples.py"


rule plot_pole_vs_place:
    input:
        table="results/tables/pole_assignment/examples.json",
        code=code("plot_pole_vs_place.py"),
    output:
        "results/figures/pole_assignment_vs_place.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_pole_vs_place.log",
    benchmark:
        "results/benchmarks/plot_pole_vs_place.tsv"
    script:
        "../scripts/plot_pole_vs_place.py"


rule plot_pole_sweep:
    input:
        table="results/tables/pole_assignment/sweep.json",
        code=code("plot_pole_sweep.py"),
    output:
        "results/figures/pole_assignment_sweep.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_pole_sweep.log",
    benchmark:
        "results/benchmarks/plot_pole_sweep.tsv"
    script:
        "../scripts/plot_pole_sweep.py"


TARGETS += ["results/tables/pole_assignment/examples.json", "results/tables/pole_assignment/sweep.json"]
