# Campbell & Crawley Sections III and IV: one table per study, figures drawn from the tables.
# Which studies, plants, config keys and figures: gncrepro.studies.registry.


rule study:
    input:
        models=study_models,
        code=study_code,
    output:
        "results/tables/{area}/{study}.json",
    wildcard_constraints:
        area="|".join(STUDY_AREAS),
        study="|".join(s.name for s in registry.STUDIES),
    params:
        area=lambda wc: wc.area,
        study=lambda wc: wc.study,
        cfg=study_cfg,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/study/{area}/{study}.log",
    benchmark:
        "results/benchmarks/study/{area}/{study}.tsv"
    script:
        "../scripts/study.py"


rule plot_study:
    input:
        table=lambda wc: f"results/tables/{wc.area}/{registry.figures(wc.area)[wc.figure]}.json",
        code=study_figure_code,
    output:
        "results/figures/{area}_{figure}.svg",
    wildcard_constraints:
        area="|".join(STUDY_AREAS),
        figure="|".join(f for s in registry.STUDIES for f in s.figures),
    params:
        area=lambda wc: wc.area,
        figure=lambda wc: wc.figure,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_study/{area}/{figure}.log",
    benchmark:
        "results/benchmarks/plot_study/{area}/{figure}.tsv"
    script:
        "../scripts/plot_study.py"


TARGETS += [f"results/tables/{s.area}/{s.name}.json" for s in registry.STUDIES]
