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


wildcard_constraints:
    plant="|".join(PLANTS),
