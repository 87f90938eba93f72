# Campbell & Crawley at scale: the Section III asymptotes on structure families with many modes.

SC = config["scale"]
SC_FAMILIES = sorted(SC["families"])
# figure -> the files it reads besides the tables (the design-cost panel reads the timings)
SC_FIGURES = {"asymptotes": [], "design": ["timings"]}


rule scale_study:
    input:
        code=code("scale_study.py"),
    output:
        table="results/tables/scale/{family}.json",
        timing="results/timings/scale/{family}.json",
    wildcard_constraints:
        family="|".join(SC_FAMILIES),
    params:
        spec=lambda wc: SC["families"][wc.family],
        modes=SC["modes"],
        kappa=SC["kappa"],
        theta=SC["theta"],
        check_modes=SC["check_modes"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/scale/{family}.log",
    benchmark:
        "results/benchmarks/scale_study/{family}.tsv"
    script:
        "../scripts/scale_study.py"


rule plot_scale:
    input:
        tables=expand("results/tables/scale/{family}.json", family=SC_FAMILIES),
        timings=lambda wc: (
            expand("results/timings/scale/{family}.json", family=SC_FAMILIES)
            if "timings" in SC_FIGURES[wc.figure]
            else []
        ),
        code=code("plot_scale.py"),
    output:
        "results/figures/scale_{figure}.svg",
    wildcard_constraints:
        figure="|".join(SC_FIGURES),
    params:
        figure=lambda wc: wc.figure,
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_scale/{figure}.log",
    benchmark:
        "results/benchmarks/plot_scale/{figure}.tsv"
    script:
        "../scripts/plot_scale.py"


TARGETS += expand("results/tables/scale/{family}.json", family=SC_FAMILIES)
TARGETS += expand("results/timings/scale/{family}.json", family=SC_FAMILIES)
