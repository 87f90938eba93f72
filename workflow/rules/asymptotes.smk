# Campbell & Crawley Section III: exact vs asymptotic LQR and Kalman gains (seed Eqs. 8-17).

rule asymptote_study:
    input:
        models=as_models,
        code=code("asymptote_study.py"),
    output:
        "results/tables/asymptotes/{study}.json",
    wildcard_constraints:
        study="|".join(AS_STUDIES),
    params:
        study=lambda wc: wc.study,
        cfg=as_cfg,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/asymptotes/{study}.log",
    benchmark:
        "results/benchmarks/asymptote_study/{study}.tsv"
    script:
        "../scripts/asymptote_study.py"


rule plot_asymptotes:
    input:
        table="results/tables/asymptotes/{study}.json",
        code=code("plot_asymptotes.py"),
    output:
        "results/figures/asymptotes_{study}.svg",
    wildcard_constraints:
        study="|".join(AS_STUDIES),
    params:
        figure=lambda wc: wc.study,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_asymptotes/{study}.log",
    benchmark:
        "results/benchmarks/plot_asymptotes/{study}.tsv"
    script:
        "../scripts/plot_asymptotes.py"
