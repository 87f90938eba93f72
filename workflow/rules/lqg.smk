# Campbell & Crawley Section IV: the LQG compensator and its asymptotes (seed Eqs. 18-30).


rule lqg_study:
    input:
        models=lqg_models,
        code=code("lqg_study.py"),
    output:
        "results/tables/lqg/{study}.json",
    wildcard_constraints:
        study="bode|selection",
    params:
        study=lambda wc: wc.study,
        cfg=lqg_cfg,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/lqg/{study}.log",
    benchmark:
        "results/benchmarks/lqg_study/{study}.tsv"
    script:
        "../scripts/lqg_study.py"


rule plot_lqg:
    input:
        table=lambda wc: f"results/tables/lqg/{LQG_FIGURES[wc.figure]}.json",
        code=code("plot_lqg.py"),
    output:
        "results/figures/lqg_{figure}.svg",
    wildcard_constraints:
        figure="|".join(LQG_FIGURES),
    params:
        figure=lambda wc: wc.figure,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_lqg/{figure}.log",
    benchmark:
        "results/benchmarks/plot_lqg/{figure}.tsv"
    script:
        "../scripts/plot_lqg.py"
