# Helpers shared by the rules.
from gncrepro.claims import claim_inputs, load_claims
from gncrepro.config import config_hash
from gncrepro.depgraph import script_deps
from gncrepro.provenance import git_state

PLANTS = sorted(config["plants"])
CLAIMS_FILE = "config/claims.yaml"
GIT = git_state(workflow.basedir)
CONFIG_HASH = config_hash(config)


def code(script):
    """The script and every gncrepro module it imports: a change to any reruns the job."""
    path = f"workflow/scripts/{script}"
    return [path, *script_deps(path)]


# Campbell & Crawley Section III: study -> (plant lists it reads, config keys it uses)
AS = config["asymptotes"]
AS_STUDIES = {
    "expensive": (["single_mode_plants"], ["single_mode_plants", "zeta", "rho"]),
    "readings": (["single_mode_plants"], ["single_mode_plants", "readings_rho",
                                          "readings_zeta_max", "readings_zeta_points",
                                          "zeta_light"]),
    "multimode": (["multimode_plants"], ["multimode_plants", "multimode_rho"]),
    "hankel": (["hankel_plants"], ["hankel_plants", "hankel_rho"]),
    "cheap": (["cheap_plants"], ["cheap_plants", "cheap_rho"]),
    "low_noise": (["low_noise_plants"], ["low_noise_plants", "theta"]),
}


def as_models(wc):
    lists = AS_STUDIES[wc.study][0]
    names = sorted({p for key in lists for p in AS[key]})
    return [f"results/models/{p}.json" for p in names]


def as_cfg(wc):
    return {k: AS[k] for k in AS_STUDIES[wc.study][1]}


# Section IV figures -> the table each one reads
LQG_FIGURES = {"bode": "bode", "convergence": "bode", "closed_loop": "bode",
               "selection": "selection"}


LQG_KEYS = {
    "bode": ["bode_plants", "omega", "low_gain", "high_gain", "convergence_weights"],
    "selection": ["selection_plant", "selection", "omega"],
}


def lqg_cfg(wc):
    return {k: config["lqg"][k] for k in LQG_KEYS[wc.study]}


def lqg_models(wc):
    cfg = config["lqg"]
    names = cfg["bode_plants"] if wc.study == "bode" else [cfg["selection_plant"]]
    return [f"results/models/{p}.json" for p in sorted(set(names))]


wildcard_constraints:
    plant="|".join(PLANTS),
