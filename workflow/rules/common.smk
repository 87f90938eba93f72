# Helpers shared by the rules.
from gncrepro.claims import claim_inputs, load_claims
from gncrepro.config import config_hash
from gncrepro.depgraph import module_deps, script_deps
from gncrepro.studies import registry
from gncrepro.provenance import git_state

PLANTS = sorted(config["plants"])
# Every table, figure and model the pipeline makes: all of them are targets of rule all, so
# that a deleted intermediate file is rebuilt (Snakemake does not rebuild a missing file whose
# dependants are up to date unless it is a target).  Each rules file adds its own.
TARGETS = [f"results/models/{p}.json" for p in PLANTS]
# The figure job of each area (figures.smk): area -> {"inputs": {name: (kind, files)},
# "figures": {figure id: (module:function, [input names])}}; kinds: one, list, stems.
FIGURE_JOBS = {}
CLAIMS_FILE = "config/claims.yaml"
GIT = git_state(workflow.basedir)
CONFIG_HASH = config_hash(config)


def code(script):
    """The script and every gncrepro module it imports: a change to any reruns the job."""
    path = f"workflow/scripts/{script}"
    return [path, *script_deps(path)]


# Campbell & Crawley Sections III and IV: the study registry (gncrepro.studies.registry).
STUDY_AREAS = ("asymptotes", "lqg")


def study_models(wc):
    names = registry.plants(wc.area, wc.study, config[wc.area])
    return [f"results/models/{p}.json" for p in names]


def study_cfg(wc):
    return registry.params(wc.area, wc.study, config[wc.area])


def study_code(wc):
    """The study script, and the runner's module with everything it imports."""
    runner = registry.studies(wc.area)[wc.study].runner.split(":")[0]
    return sorted({*code("study.py"), *module_deps(runner)})


wildcard_constraints:
    plant="|".join(PLANTS),
