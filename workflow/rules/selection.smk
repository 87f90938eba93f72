# Campbell & Crawley Section IV.B: the actuator/sensor selection insight on a beam.

SEL_FIGURES = ("scatter", "map")


rule selection_study:
    input:
        code=code("selection_study.py"),
    output:
        "results/tables/selection/study.json",
    params:
        cfg=config["selection"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/selection_study.log",
    benchmark:
        "results/benchmarks/selection_study.tsv"
    script:
        "../scripts/selection_study.py"


rule plot_selection:
    input:
        table="results/tables/selection/study.json",
        code=code("plot_selection.py"),
    output:
        [f"results/figures/selection_{f}.svg" for f in SEL_FIGURES],
    params:
        figures=list(SEL_FIGURES),
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_selection.log",
    benchmark:
        "results/benchmarks/plot_selection.tsv"
    script:
        "../scripts/plot_selection.py"


TARGETS += ["results/tables/selection/study.json"]
