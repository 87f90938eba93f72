"""Configuration validation: JSON schema with defaults, plus cross-field checks.

Every problem found is reported at once, each naming the field (a dotted path into
``config/config.yaml``) and what is allowed, before any job runs.
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml

__all__ = [
    "ConfigError",
    "load_schema",
    "validate_config",
    "load_config",
    "config_hash",
    "SINGLE_MODE_STUDIES",
]

#: Studies whose plants must have exactly one mode.
SINGLE_MODE_STUDIES = ("riccati_check", "root_locus")
#: Studies that name plants under a ``plants`` list.
PLANT_STUDIES = ("riccati_check", "root_locus")

_SCHEMA_PATH = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


class ConfigError(ValueError):
    """A configuration is invalid.  ``problems`` lists one message per offending field."""

    def __init__(self, problems: list[str], source: str = "config"):
        self.problems = problems
        lines = "\n".join(f"  - {p}" for p in problems)
        super().__init__(f"invalid {source} ({len(problems)} problem(s)):\n{lines}")


def load_schema(path: str | Path | None = None) -> dict:
    """Load the YAML schema (default: ``workflow/schemas/config.schema.yaml``)."""
    with open(path or _SCHEMA_PATH) as fh:
        return yaml.safe_load(fh)


def _field(path: Iterable[Any]) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top level)"


def _resolve(schema: dict, root: dict) -> dict:
    while "$ref" in schema:
        ref = schema["$ref"]
        node = root
        for part in ref.lstrip("#/").split("/"):
            node = node[part]
        merged = {**node, **{k: v for k, v in schema.items() if k != "$ref"}}
        schema = merged
    return schema


def _allowed(err, root: dict) -> str:
    v, val = err.validator, err.validator_value
    schema = _resolve(err.schema, root)
    if v == "minimum":
        rule = f"must be >= {val}"
    elif v == "exclusiveMinimum":
        rule = f"must be > {val}"
    elif v == "maximum":
        rule = f"must be <= {val}"
    elif v == "exclusiveMaximum":
        rule = f"must be < {val}"
    elif v == "type":
        rule = f"must be of type {val if isinstance(val, str) else ' or '.join(val)}"
    elif v == "enum":
        rule = f"must be one of {', '.join(map(repr, val))}"
    elif v == "required":
        missing = err.message.split("'")[1] if "'" in err.message else err.message
        return f"missing required key '{missing}'"
    elif v == "additionalProperties":
        allowed = sorted(schema.get("properties", {}))
        return f"{err.message}; allowed keys: {', '.join(allowed)}"
    elif v == "minItems":
        rule = f"must have at least {val} item(s)"
    elif v == "pattern":
        rule = f"must match {val!r}"
    elif v == "oneOf":
        rule = "must be a number or a list of numbers"
    else:
        rule = err.message
    desc = schema.get("description")
    return f"{rule} ({desc.strip()})" if desc else rule


def _with_defaults(validator_cls, root: dict):
    """Extend a jsonschema validator class so that ``default`` values are filled in."""
    from jsonschema import validators

    validate_properties = validator_cls.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for prop, sub in properties.items():
                sub = _resolve(sub, root)
                if "default" in sub and prop not in instance:
                    instance[prop] = copy.deepcopy(sub["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return validators.extend(validator_cls, {"properties": set_defaults})


def _cross_checks(cfg: dict) -> list[str]:
    problems: list[str] = []
    plants = cfg.get("plants", {}) or {}
    per_mode = ("zeta", "b_u", "b_w", "c_zq", "c_zqd", "c_yq", "c_yqd")
    for name, p in plants.items():
        if not isinstance(p, dict) or not isinstance(p.get("omega"), list):
            continue
        m = len(p["omega"])
        for key in per_mode:
            val = p.get(key)
            if not isinstance(val, list):
                continue
            nested = any(isinstance(x, list) for x in val)
            if key in ("b_u", "b_w"):
                # (modes,) or (modes, inputs)
                if len(val) != m:
                    problems.append(
                        f"plants.{name}.{key}: has {len(val)} entries but omega has {m} modes "
                        f"(allowed: one entry per mode, each a number or a list over inputs)"
                    )
                elif nested and len({len(x) if isinstance(x, list) else -1 for x in val}) != 1:
                    problems.append(f"plants.{name}.{key}: rows must all have the same length")
            elif key.startswith("c_") and nested:
                # (outputs, modes)
                for j, row in enumerate(val):
                    if not isinstance(row, list) or len(row) != m:
                        problems.append(
                            f"plants.{name}.{key}[{j}]: must be a list of {m} numbers "
                            f"(one per mode, as omega)"
                        )
            elif len(val) != m:
                problems.append(
                    f"plants.{name}.{key}: has {len(val)} entries but omega has {m} modes "
                    f"(allowed: one number per mode)"
                )
    for study in PLANT_STUDIES:
        sect = cfg.get(study)
        if not isinstance(sect, dict):
            continue
        for i, pname in enumerate(sect.get("plants", []) or []):
            if pname not in plants:
                problems.append(_unknown_plant(f"{study}.plants[{i}] = {pname!r}", plants))
            elif study in SINGLE_MODE_STUDIES and len(plants[pname].get("omega", [])) != 1:
                problems.append(
                    f"{study}.plants[{i}] = {pname!r}: this study needs a single-mode plant, "
                    f"{pname!r} has {len(plants[pname]['omega'])} modes"
                )
        for key, rng in sect.items():
            if isinstance(rng, dict) and {"min", "max"} <= set(rng):
                lo, hi = rng["min"], rng["max"]
                if isinstance(lo, int | float) and isinstance(hi, int | float) and lo >= hi:
                    problems.append(f"{study}.{key}: min ({lo}) must be < max ({hi})")
    problems += _pole_example_checks(cfg, plants)
    problems += _asymptote_checks(cfg, plants)
    problems += _lqg_checks(cfg, plants)
    problems += _tether_checks(cfg)
    return problems


def _tether_checks(cfg: dict) -> list[str]:
    """Manoeuvres must change the length and end where the tension bound can hold them."""
    t = cfg.get("tether")
    if not isinstance(t, dict):
        return []
    problems = []
    t_max = (t.get("weights") or {}).get("T_max")
    for name in ("deployment", "retrieval", "fixed_final_time"):
        m = t.get(name)
        if not isinstance(m, dict) or not {"start", "target"} <= set(m):
            continue
        if m["start"] == m["target"]:
            problems.append(f"tether.{name}: start and target are both {m['start']} (no manoeuvre)")
        if isinstance(t_max, int | float) and 3 * m["target"] >= t_max:
            problems.append(
                f"tether.{name}.target = {m['target']}: its stationkeeping tension 3 * target = "
                f"{3 * m['target']:g} is not below tether.weights.T_max = {t_max:g} "
                f"(allowed: target < T_max / 3)"
            )
    ns = (t.get("fixed_final_time") or {}).get("N")
    if isinstance(ns, list) and any(b <= a for a, b in zip(ns[:-1], ns[1:], strict=True)):
        problems.append(f"tether.fixed_final_time.N = {ns}: must be strictly increasing")
    return problems


def _lqg_checks(cfg: dict, plants: dict) -> list[str]:
    problems: list[str] = []
    sect = cfg.get("lqg")
    if not isinstance(sect, dict):
        return problems

    def n_out(p, key):
        v = p.get(key)
        if not isinstance(v, list) or not v:
            return 0
        return len(v) if isinstance(v[0], list) else 1

    def n_in(p):
        v = p.get("b_u", [])
        return len(v[0]) if v and isinstance(v[0], list) else 1

    for i, pname in enumerate(sect.get("bode_plants", []) or []):
        where = f"lqg.bode_plants[{i}] = {pname!r}"
        if pname not in plants:
            problems.append(_unknown_plant(where, plants))
            continue
        p = plants[pname]
        if n_in(p) != 1 or max(n_out(p, "c_yq"), n_out(p, "c_yqd")) != 1:
            problems.append(f"{where}: Section IV's SISO forms need one input and one sensor")
        if any(z <= 0 for z in p["zeta"]):
            problems.append(f"{where}: every mode must be damped (zeta > 0)")
    sp = sect.get("selection_plant")
    if sp is not None and sp not in plants:
        problems.append(_unknown_plant(f"lqg.selection_plant = {sp!r}", plants))
    om = sect.get("omega")
    if isinstance(om, dict) and om.get("min", 0) >= om.get("max", 1):
        problems.append(f"lqg.omega: min ({om['min']}) must be < max ({om['max']})")
    return problems


#: Plant lists of the ``asymptotes`` section whose plants must have one mode.
ASYMPTOTE_SINGLE_MODE_LISTS = ("single_mode_plants", "cheap_plants")


def _asymptote_checks(cfg: dict, plants: dict) -> list[str]:
    problems: list[str] = []
    sect = cfg.get("asymptotes")
    if not isinstance(sect, dict):
        return problems
    for key, val in sect.items():
        if not key.endswith("_plants") or not isinstance(val, list):
            continue
        for i, pname in enumerate(val):
            where = f"asymptotes.{key}[{i}] = {pname!r}"
            if pname not in plants:
                problems.append(_unknown_plant(where, plants))
            elif key in ASYMPTOTE_SINGLE_MODE_LISTS and len(plants[pname]["omega"]) != 1:
                problems.append(f"{where}: this study needs a single-mode plant")
            elif key in ("multimode_plants", "hankel_plants") and any(
                z <= 0 for z in plants[pname]["zeta"]
            ):
                problems.append(f"{where}: gramians need every mode damped (zeta > 0)")
    for key in ("rho", "readings_rho", "multimode_rho", "hankel_rho", "cheap_rho", "theta"):
        rng = sect.get(key)
        if isinstance(rng, dict) and rng.get("min", 0) >= rng.get("max", 1):
            problems.append(f"asymptotes.{key}: min ({rng['min']}) must be < max ({rng['max']})")
    return problems


POLE_EXAMPLES = ("single_input", "multi_input_real", "multi_input_structural")


def _pole_example_checks(cfg: dict, plants: dict) -> list[str]:
    problems: list[str] = []
    sect = cfg.get("pole_assignment")
    if not isinstance(sect, dict):
        return problems
    for ex in POLE_EXAMPLES:
        spec = sect.get(ex)
        if not isinstance(spec, dict):
            continue
        where = f"pole_assignment.{ex}"
        has_plant = "plant" in spec
        has_ab = "A" in spec or "B" in spec
        if has_plant == has_ab:
            problems.append(f"{where}: give either 'plant' or both 'A' and 'B'")
            continue
        if ("targets" in spec) == ("target_damping" in spec):
            problems.append(f"{where}: give either 'targets' or 'target_damping'")
            continue
        if has_plant:
            if spec["plant"] not in plants:
                problems.append(_unknown_plant(f"{where}.plant = {spec['plant']!r}", plants))
                continue
            n = 2 * len(plants[spec["plant"]]["omega"])
        else:
            A, B = spec.get("A"), spec.get("B")
            if A is None or B is None:
                problems.append(f"{where}: needs both 'A' and 'B'")
                continue
            n = len(A)
            if any(len(row) != n for row in A):
                problems.append(f"{where}.A: must be square ({n} rows of {n} numbers)")
            if len(B) != n or len({len(row) for row in B}) != 1:
                problems.append(f"{where}.B: must have {n} rows of equal length")
            if "target_damping" in spec:
                problems.append(f"{where}.target_damping: only for a 'plant' example")
        if "targets" in spec:
            count = sum(2 if im > 0 else 1 for _, im in spec["targets"])
            if count != n:
                problems.append(
                    f"{where}.targets: give {n} poles counting conjugates (an [re, im] pair "
                    f"with im > 0 counts twice), got {count}"
                )
    reach = sect.get("damping_reach")
    if isinstance(reach, dict):
        where = "pole_assignment.damping_reach"
        if reach.get("plant") not in plants:
            problems.append(_unknown_plant(f"{where}.plant = {reach.get('plant')!r}", plants))
        else:
            zeta = plants[reach["plant"]]["zeta"]
            less = (reach.get("refusals") or {}).get("less_damped")
            if less is not None and less >= min(zeta):
                problems.append(
                    f"{where}.refusals.less_damped = {less}: must be below the plant's smallest "
                    f"damping ratio {min(zeta)} (a request meant to be infeasible)"
                )
        lv = reach.get("levels") or {}
        if lv.get("min", 0) > lv.get("max", 1):
            problems.append(f"{where}.levels: min ({lv['min']}) must be <= max ({lv['max']})")
    for i, size in enumerate((sect.get("sweep") or {}).get("sizes", [])):
        if isinstance(size, list) and len(size) == 2 and size[1] > size[0]:
            problems.append(
                f"pole_assignment.sweep.sizes[{i}] = {size}: inputs must not exceed states"
            )
    return problems


def _unknown_plant(where: str, plants: dict) -> str:
    return f"{where}: unknown plant (allowed: one of {', '.join(sorted(plants))})"


def validate_config(config: dict, schema: dict | None = None, *, source: str = "config") -> dict:
    """Validate ``config`` against the schema, fill in defaults, and cross-check fields.

    Parameters
    ----------
    config : dict
        The parsed configuration; it is modified in place (defaults filled in).
    schema : dict, optional
        The schema (default: :func:`load_schema`).
    source : str
        Name used in the error message (e.g. ``"config/config.yaml"``).

    Returns
    -------
    dict
        ``config`` itself, with defaults.

    Raises
    ------
    ConfigError
        Listing every problem, each with the field's dotted path and what is allowed.
    """
    from jsonschema import Draft202012Validator

    schema = schema or load_schema()
    cls = _with_defaults(Draft202012Validator, schema)
    validator = cls(schema)
    if not isinstance(config, dict):
        raise ConfigError(["(top level): must be a mapping of sections"], source)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path)))
    problems = []
    for err in errors:
        value = (
            ""
            if err.validator in ("required", "additionalProperties")
            else (f" = {err.instance!r}" if not isinstance(err.instance, dict | list) else "")
        )
        problems.append(f"{_field(err.path)}{value}: {_allowed(err, schema)}")
    if not problems:
        problems = _cross_checks(config)
    if problems:
        raise ConfigError(problems, source)
    return config


def load_config(path: str | Path, schema: dict | None = None) -> dict:
    """Read and validate a YAML configuration file (see :func:`validate_config`)."""
    with open(path) as fh:
        cfg = yaml.safe_load(fh) or {}
    return validate_config(cfg, schema, source=str(path))


def config_hash(config: dict) -> str:
    """SHA-256 of the canonical JSON form of a (validated) configuration."""
    blob = json.dumps(config, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha256(blob).hexdigest()
