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


# One figure job per study: its figures draw the same table with the same module, so they
# always rebuild together anyway; one process saves the start-up and imports of the others.
for _s in registry.STUDIES:

    rule:
        name:
            f"plot_{_s.area}_{_s.name}"
        input:
            table=f"results/tables/{_s.area}/{_s.name}.json",
            code=sorted({*code("plot_study.py"), *module_deps(f"gncrepro.figures.{_s.area}")}),
        output:
            [f"results/figures/{_s.area}_{f}.svg" for f in _s.figures],
        params:
            area=_s.area,
            figures=list(_s.figures),
        conda:
            "../envs/gncrepro.yaml"
        log:
            f"results/logs/plot_study/{_s.area}_{_s.name}.log",
        benchmark:
            f"results/benchmarks/plot_study/{_s.area}_{_s.name}.tsv"
        script:
            "../scripts/plot_study.py"


TARGETS += [f"results/tables/{s.area}/{s.name}.json" for s in registry.STUDIES]
