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
        "results/figures/selection_{figure}.svg",
    wildcard_constraints:
        figure="|".join(SEL_FIGURES),
    params:
        figure=lambda wc: wc.figure,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_selection/{figure}.log",
    benchmark:
        "results/benchmarks/plot_selection/{figure}.tsv"
    script:
        "../scripts/plot_selection.py"


TARGETS += ["results/tables/selection/study.json"]
