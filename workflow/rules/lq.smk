# Riccati layer checks and the single-mode LQR root locus.


rule riccati_check:
    input:
        model="results/models/{plant}.json",
        code=code("riccati_check.py"),
    output:
        "results/tables/riccati_check/{plant}.json",
    params:
        zeta=config["riccati_check"]["zeta"],
        weight=config["riccati_check"]["weight"],
        residual_tol=config["riccati_check"]["residual_tol"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/riccati_check/{plant}.log",
    benchmark:
        "results/benchmarks/riccati_check/{plant}.tsv"
    script:
        "../scripts/riccati_check.py"


rule plot_riccati_check:
    input:
        tables=expand(
            "results/tables/riccati_check/{plant}.json",
            plant=config["riccati_check"]["plants"],
        ),
        code=code("plot_riccati_check.py"),
    output:
        "results/figures/riccati_accuracy.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_riccati_check.log",
    benchmark:
        "results/benchmarks/plot_riccati_check.tsv"
    script:
        "../scripts/plot_riccati_check.py"


rule root_locus:
    input:
        model="results/models/{plant}.json",
        code=code("root_locus.py"),
    output:
        "results/tables/root_locus/{plant}.json",
    params:
        zeta=config["root_locus"]["zeta"],
        rho=config["root_locus"]["rho"],
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/root_locus/{plant}.log",
    benchmark:
        "results/benchmarks/root_locus/{plant}.tsv"
    script:
        "../scripts/root_locus.py"


rule plot_root_locus:
    input:
        tables=expand(
            "results/tables/root_locus/{plant}.json", plant=config["root_locus"]["plants"]
        ),
        code=code("plot_root_locus.py"),
    output:
        "results/figures/root_locus.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_root_locus.log",
    benchmark:
        "results/benchmarks/plot_root_locus.tsv"
    script:
        "../scripts/plot_root_locus.py"


rule plot_root_locus_rates:
    input:
        tables=expand(
            "results/tables/root_locus/{plant}.json", plant=config["root_locus"]["plants"]
        ),
        code=code("plot_root_locus_rates.py"),
    output:
        "results/figures/root_locus_rates.svg",
    conda:
        "../envs/gncrepro.yaml"
    log:
        "results/logs/plot_root_locus_rates.log",
    benchmark:
        "results/benchmarks/plot_root_locus_rates.tsv"
    script:
        "../scripts/plot_root_locus_rates.py"


TARGETS += expand("results/tables/riccati_check/{plant}.json", plant=config["riccati_check"]["plants"])
TARGETS += expand("results/tables/root_locus/{plant}.json", plant=config["root_locus"]["plants"])
