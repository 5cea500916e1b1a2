"""Validation of the pipeline configuration against ``workflow/schemas/config.schema.yaml``.

The Snakefile calls :func:`validate_config` before any rule is defined, so a bad value stops
the pipeline before any job runs, with a message naming the key (``ch4.under.kp``).
Snakemake's own ``snakemake.utils.validate`` fills defaults too, but its message gives the
path as ``instance['ch4']['under']['kp']`` buried in a long dump of the schema.

``snakemake --config key=value`` parses nested values with YAML's BaseLoader, which makes
every scalar a string (``--config 'ch4={"under": {"kp": 2}}'`` gives ``'2'``). Strings found
where the schema expects a number, an integer, a boolean or an array are therefore read
again as YAML before validation; anything that still has the wrong type is an error.
"""

from __future__ import annotations

import copy
import functools
import math
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml
from jsonschema import Draft7Validator, validators

from redlearn.budget import budget_messages

__all__ = ["ConfigError", "load_schema", "validate_config", "key_path"]


class ConfigError(ValueError):
    """A configuration value violates the schema; the message names every offending key."""


def load_schema(schema_path: str | Path) -> dict[str, Any]:
    """Read a JSON schema written in YAML (or JSON); a fresh copy on every call."""
    return _per_version(_read_schema, schema_path)


def _per_version(read: Any, path: str | Path) -> dict[str, Any]:
    """A fresh copy of ``read(path, mtime_ns, size)``, a function cached per version of the
    file."""
    path = Path(path)
    stat = path.stat()
    return copy.deepcopy(read(str(path.resolve()), stat.st_mtime_ns, stat.st_size))


@functools.lru_cache(maxsize=4)
def _read_schema(path: str, mtime_ns: int, size: int) -> dict[str, Any]:
    """A YAML mapping's content (the schema, the full profile), parsed once per version of the
    file (libyaml's parser when PyYAML has it: the schema is 2,000 lines)."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    with open(path, encoding="utf-8") as fh:
        schema = yaml.load(fh, Loader=loader)  # noqa: S506 - a safe loader
    if not isinstance(schema, dict):
        raise ConfigError(f"{path} is not a mapping")
    return schema


def key_path(parts: Any) -> str:
    """Dotted name of a location in the config: ``['ch4', 'seeds', 1]`` -> ``ch4.seeds[1]``."""
    out = ""
    for part in parts:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "<root>"


def _with_defaults(validator_class: type) -> type:
    """A validator class that fills ``default`` values of missing properties while it checks."""
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema) -> Iterator[Any]:
        if isinstance(instance, dict):
            for name, subschema in properties.items():
                if isinstance(subschema, dict) and "default" in subschema:
                    instance.setdefault(name, copy.deepcopy(subschema["default"]))
        yield from validate_properties(validator, properties, instance, schema)

    return validators.extend(validator_class, {"properties": set_defaults})


_DefaultFillingValidator = _with_defaults(Draft7Validator)


def _resolve(schema: Mapping[str, Any], root: Mapping[str, Any]) -> Mapping[str, Any]:
    """Follow local ``#/definitions/...`` references (the only kind the config schema uses)."""
    while "$ref" in schema:
        ref = schema["$ref"]
        if not ref.startswith("#/"):
            return schema
        node: Any = root
        for part in ref[2:].split("/"):
            node = node[part]
        schema = node
    return schema


def _coerce_strings(value: Any, schema: Mapping[str, Any], root: Mapping[str, Any]) -> Any:
    """Re-read as YAML the strings that ``--config`` produced where a non-string is expected."""
    schema = _resolve(schema, root)
    expected = schema.get("type")
    if isinstance(value, str) and expected in ("number", "integer", "boolean", "array"):
        try:
            parsed = yaml.safe_load(value)
        except yaml.YAMLError:
            return value
        if parsed is None or isinstance(parsed, str):
            return value
        return _coerce_strings(parsed, schema, root)
    if isinstance(value, dict) and expected == "object":
        props = schema.get("properties", {})
        return {
            k: _coerce_strings(v, props[k], root) if k in props else v for k, v in value.items()
        }
    if isinstance(value, list) and expected == "array" and isinstance(schema.get("items"), dict):
        return [_coerce_strings(v, schema["items"], root) for v in value]
    return value


def _describe(error: jsonschema.ValidationError) -> list[str]:
    """One message per offending key, each starting with ``config key '<dotted path>'``."""
    path = list(error.absolute_path)
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        return [
            f"config key '{key_path([*path, key])}': unknown key "
            f"(allowed here: {', '.join(allowed)})"
            for key in extra
        ]
    if error.validator == "required" and isinstance(error.instance, dict):
        missing = [k for k in error.validator_value if k not in error.instance]
        return [f"config key '{key_path([*path, k])}': required but missing" for k in missing]
    return [f"config key '{key_path(path)}': {error.message}"]


def validate_config(config: dict[str, Any], schema_path: str | Path) -> dict[str, Any]:
    """Validate ``config`` in place, fill the schema's defaults, and return it.

    Raises :class:`ConfigError` listing every violation, each naming its key, e.g.
    ``config key 'ch4.under.kp': -1 is less than or equal to the minimum of 0``.
    """
    schema = load_schema(schema_path)
    coerced = _coerce_strings(config, schema, schema)
    config.clear()
    config.update(coerced)
    validator = _DefaultFillingValidator(schema)
    messages: list[str] = []
    for error in sorted(validator.iter_errors(config), key=lambda e: key_path(e.absolute_path)):
        messages.extend(_describe(error))
    messages = _non_finite(config) + messages
    if not messages:
        messages = (_cross_checks(config) + _ch6_reading_checks(config, schema)
                    + _ch6_ssgpr_checks(config.get("ch6", {})))
    if not messages and not config.get("force", False):
        messages = budget_messages(config, _reference_config(schema_path),
                                   config.get("budget_cpu_hours", 24.0))
    if messages:
        raise ConfigError(
            f"invalid configuration ({len(messages)} problem(s)):\n  " + "\n  ".join(messages)
        )
    return config


def _non_finite(node: Any, path: tuple[Any, ...] = ()) -> list[str]:
    """A message for every NaN or infinite number of the config: no key takes one (JSON
    schema's bounds let NaN through, as every comparison with it is false)."""
    if isinstance(node, dict):
        return [m for k, v in node.items() for m in _non_finite(v, (*path, k))]
    if isinstance(node, list):
        return [m for i, v in enumerate(node) for m in _non_finite(v, (*path, i))]
    if isinstance(node, float) and not math.isfinite(node):
        return [f"config key '{key_path(path)}': {node} is not a finite number"]
    return []


def _reference_config(schema_path: str | Path) -> dict[str, Any]:
    """The full profile as shipped: the schema's defaults (which are full.yaml's values,
    tests/test_config.py), the reference of :mod:`redlearn.budget`'s estimate; not the
    user's full.yaml, which may be the very file that asks too much."""
    return _per_version(_defaults, schema_path)


@functools.lru_cache(maxsize=4)
def _defaults(path: str, mtime_ns: int, size: int) -> dict[str, Any]:
    defaults: dict[str, Any] = {}
    for _ in _DefaultFillingValidator(_read_schema(path, mtime_ns, size)).iter_errors(defaults):
        pass
    return defaults


def _cross_checks(config: dict[str, Any]) -> list[str]:
    """Constraints between keys that the schema cannot state, each naming its key."""
    messages: list[str] = []
    ch4 = config.get("ch4", {})
    readings = ch4.get("lwpr", {}).get("readings", {})
    for i, model in enumerate(ch4.get("models", [])):
        if model.startswith("lwpr") and model not in readings:
            messages.append(
                f"config key 'ch4.models.{i}': LWPR model {model!r} has no reading in "
                f"ch4.lwpr.readings (known: {', '.join(sorted(readings)) or 'none'})"
            )
    for name in ch4.get("ablation", {}).get("variants", {}):
        if re.fullmatch(r"n\d+", name):
            messages.append(
                f"config key 'ch4.ablation.variants.{name}': names n<samples> are the "
                "bootstrap-length settings; choose another name"
            )
    boot6 = config.get("ch6", {}).get("id_bootstrap", {})
    if {"stability_window", "n_samples"} <= set(boot6):
        window, n = boot6["stability_window"], boot6["n_samples"]
        if isinstance(window, int) and isinstance(n, int) and 2 * window > n:
            messages.append(
                f"config key 'ch6.id_bootstrap.stability_window': {window} must be at most half "
                f"of ch6.id_bootstrap.n_samples ({n}): the last window is compared with the one "
                "before"
            )
        every = boot6.get("eval_every")
        if isinstance(window, int) and isinstance(every, int) and every > window:
            messages.append(
                f"config key 'ch6.id_bootstrap.eval_every': {every} must be at most "
                f"ch6.id_bootstrap.stability_window ({window}), so the window holds a checkpoint"
            )
    ch6 = config.get("ch6", {})
    tasks6 = ch6.get("tasks", {})
    ch4_models = ch4.get("models", [])
    for i, reading in enumerate(tasks6.get("kinematics_readings", [])):
        if reading not in readings or reading not in ch4_models:
            messages.append(
                f"config key 'ch6.tasks.kinematics_readings.{i}': {reading!r} is not an LWPR "
                f"reading run in chapter 4 (ch4.models with ch4.lwpr.readings)"
            )
    lw = ch4.get("lwpr", {})
    budgets = {lw.get("bootstrap_under"), lw.get("bootstrap_combined"),
               *ch4.get("ablation", {}).get("bootstraps", [])} - {None}
    n_kin = tasks6.get("kinematics_samples")
    if tasks6.get("kinematics_readings") and budgets and n_kin not in budgets:
        messages.append(
            f"config key 'ch6.tasks.kinematics_samples': {n_kin} is not one of chapter 4's "
            f"bootstrap lengths ({', '.join(str(b) for b in sorted(budgets))})"
        )
    joint_reading = ch6.get("joint", {}).get("reading")
    if joint_reading is not None and readings and joint_reading not in readings:
        messages.append(
            f"config key 'ch6.joint.reading': {joint_reading!r} is not a reading of "
            f"ch4.lwpr.readings ({', '.join(sorted(readings))})"
        )
    pert = ch6.get("perturbation", {})
    for i, learner in enumerate(pert.get("learners", [])):
        if learner.split("_")[0] not in ch6.get("models", [learner.split("_")[0]]):
            messages.append(
                f"config key 'ch6.perturbation.learners.{i}': {learner!r} is not in ch6.models"
            )
    lengths = config.get("robot", {}).get("lengths", [])
    gx, h = pert.get("goals_x"), pert.get("height")
    if len(lengths) >= 2 and isinstance(gx, list) and isinstance(h, int | float):
        inner, outer = abs(lengths[0] - lengths[1]), lengths[0] + lengths[1]
        for i, x in enumerate(gx):
            r = (float(x) ** 2 + float(h) ** 2) ** 0.5
            if not inner < r < outer:
                messages.append(
                    f"config key 'ch6.perturbation.goals_x.{i}': the goal ({x}, {h}) is {r:.3f} m "
                    f"from the base (ch6.perturbation.height {h}), outside the reach "
                    f"({inner:.3f}, {outer:.3f}) m of the 2-DOF arm of robot.lengths"
                )
    xid = config.get("ch6", {}).get("xcsf_id", {})
    window, n = xid.get("stability_window"), xid.get("iterations")
    if isinstance(window, int) and isinstance(n, int) and window >= n:
        messages.append(
            f"config key 'ch6.xcsf_id.stability_window': {window} must be less than "
            f"ch6.xcsf_id.iterations ({n})"
        )
    messages += _ch5_checks(config.get("ch5", {}))
    messages += _ch4_ssgpr_checks(ch4)
    return messages


def _ssgpr_param_checks(params: Mapping[str, Any], key: str, n_joints: int,
                        n_in: int) -> list[str]:
    """An SSGPR parameter section of a model with ``n_in`` inputs whose first ``n_joints`` are
    the joint angles: the encoding's angles are joints, per-input length scales are one per
    input, and a warm-up without a fit is given its scales."""
    messages: list[str] = []
    encoding, angles = params.get("encoding", "raw"), params.get("angle_dims")
    if encoding == "sincos" and not angles:
        messages.append(f"config key '{key}.angle_dims': encoding sincos needs the joints "
                        f"that are angles (e.g. {list(range(n_joints))})")
    if encoding == "raw" and angles:
        messages.append(f"config key '{key}.angle_dims': only used with encoding sincos")
    for i, a in enumerate(angles or []):
        if isinstance(a, int) and not 0 <= a < n_joints:
            messages.append(f"config key '{key}.angle_dims.{i}': {a} is not a joint of the "
                            f"{n_joints}-DOF arm (0 to {n_joints - 1})")
        elif a in (angles or [])[:i]:
            messages.append(f"config key '{key}.angle_dims.{i}': joint {a} listed twice")
    ell = params.get("length_scale")
    if isinstance(ell, list) and len(ell) != n_in:
        messages.append(f"config key '{key}.length_scale': one per input ({n_in}), got "
                        f"{len(ell)}")
    if params.get("warmup") == 0:
        for k in ("length_scale", "signal_std", "noise_std"):
            if params.get(k) is None:
                messages.append(f"config key '{key}.{k}': {key}.warmup 0 learns from the first "
                                "sample, so it must be given (null asks for a fit)")
    return messages


def _ch4_ssgpr_checks(ch4: dict[str, Any]) -> list[str]:
    """Chapter 4's SSGPR models (3 inputs q): :func:`_ssgpr_param_checks`, and, when ssgpr
    runs, its warm-up ends within the shortest bootstrap (else the §4.3.1 model would still
    predict a zero Jacobian)."""
    params = ch4.get("ssgpr", {}).get("params", {})
    key = "ch4.ssgpr.params"
    messages = _ssgpr_param_checks(params, key, 3, 3)
    warmup = params.get("warmup")
    lw = ch4.get("lwpr", {})
    for name in ("bootstrap_under", "bootstrap_combined"):
        n = lw.get(name)
        if ("ssgpr" in ch4.get("models", []) and isinstance(warmup, int)
                and isinstance(n, int) and warmup > n):
            messages.append(f"config key '{key}.warmup': {warmup} is longer than the bootstrap "
                            f"of ch4.lwpr.{name} ({n})")
            break
    return messages


def _ch6_ssgpr_checks(ch6: dict[str, Any]) -> list[str]:
    """Chapter 6's SSGPR inverse dynamics (inputs q, q̇, q̈ of the 3-DOF arm, 9; the
    perturbation's 2-DOF arm reads the same parameters, so angles must be among its 2 joints
    there): :func:`_ssgpr_param_checks` of each stage's merged parameters."""
    messages: list[str] = []
    section = ch6.get("learners", {}).get("ssgpr", {})
    base = dict(section.get("params", {}))
    stages = [("ch6.learners.ssgpr.params", base, 3, 9),
              ("ch6.learners.ssgpr.online_params", {**base, **section.get("online_params", {})},
               3, 9)]
    if "ssgpr" in ch6.get("models", []):
        stages.append(("ch6.perturbation.ssgpr",
                       {**base, **ch6.get("perturbation", {}).get("ssgpr", {})}, 2, 6))
    for key, params, joints, n_in in stages:
        messages += _ssgpr_param_checks(params, key, joints, n_in)
    return messages


#: the chapter 6 models that are not readings, and the definition of each reading learner's
#: parameters in the schema
_CH6_BUILTIN = ("analytic", "lwpr", "xcsf")
_CH6_LEARNER_DEFS = {"lwpr": "lwpr_id_overrides", "ssgpr": "ssgpr_params",
                     "semiparametric": "semiparametric_params"}


def _ch6_reading_checks(config: dict[str, Any], schema: Mapping[str, Any]) -> list[str]:
    """ch6.models names built-in models or readings of ch6.readings; a reading's id_params
    are its learner's parameters; ARBORIS's impedance needs its integration."""
    messages: list[str] = []
    ch6 = config.get("ch6", {})
    readings = ch6.get("readings", {}) or {}
    for i, model in enumerate(ch6.get("models", [])):
        if model not in _CH6_BUILTIN and model not in readings:
            messages.append(
                f"config key 'ch6.models.{i}': {model!r} is neither a built-in model "
                f"({', '.join(_CH6_BUILTIN)}) nor a reading of ch6.readings (known: "
                f"{', '.join(sorted(readings)) or 'none'})")
    for name, section in readings.items():
        key = f"ch6.readings.{name}"
        if name in (*_CH6_BUILTIN, "lwpr_task") or name.startswith("kin_") or "_kin_" in name:
            messages.append(f"config key '{key}': the name {name!r} is taken (built-in models, "
                            "lwpr_task and the kin_ conditions)")
        learner = section.get("learner", "lwpr")
        sub = {"$ref": f"#/definitions/{_CH6_LEARNER_DEFS[learner]}",
               "definitions": schema.get("definitions", {})}
        for err in jsonschema.Draft7Validator(sub).iter_errors(section.get("id_params", {})):
            where = key_path([*key.split("."), "id_params", *err.absolute_path])
            messages.append(f"config key '{where}': {err.message} (a {learner} parameter)")
        if section.get("impedance") and section.get("integration", "pybullet") != "arboris":
            messages.append(f"config key '{key}.impedance': ARBORIS's controller impedance needs "
                            f"{key}.integration: arboris (PyBullet takes torques only)")
        refine = section.get("refine", {}) or {}
        if learner != "lwpr" and ({"w_gen", "init_D"} & set(refine)):
            messages.append(f"config key '{key}.refine': w_gen and init_D are LWPR settings")
    return messages


def _multiple(a: float, b: float) -> bool:
    k = round(a / b)
    return k >= 0 and abs(k * b - a) <= 1e-9 * max(1.0, abs(a))


def _ch5_checks(ch5: dict[str, Any]) -> list[str]:
    """Chapter 5: joint limits ordered, every stage's models run (LWPR variants of
    ch5.init.variants, xcsf in ch5.models) and start postures within the limits, the stiffness
    sweep's reference setting, the control period and the robot's latency multiples of the
    physics step."""
    messages: list[str] = []
    for i, (lo, hi) in enumerate(ch5.get("arm", {}).get("limits_deg", [])):
        if not hi > lo:
            messages.append(f"config key 'ch5.arm.limits_deg.{i}': the upper bound ({hi}) must "
                            f"exceed the lower ({lo})")
    variants = ch5.get("init", {}).get("variants", {})
    lims = ch5.get("arm", {}).get("limits_deg", [])
    for stage in ("tasks", "numpad", "circle", "refine"):
        section = ch5.get(stage, {})
        for i, m in enumerate(section.get("models", [])):
            if m not in ("analytic", "xcsf") and variants and m not in variants:
                messages.append(f"config key 'ch5.{stage}.models.{i}': {m!r} is not a variant "
                                f"of ch5.init.variants ({', '.join(sorted(variants))})")
            if m == "xcsf" and "xcsf" not in ch5.get("models", ["xcsf"]):
                messages.append(f"config key 'ch5.{stage}.models.{i}': xcsf is not in "
                                "ch5.models")
        q0 = section.get("initial_posture_deg", [])
        if len(lims) == len(q0):
            for i, (v, (lo, hi)) in enumerate(zip(q0, lims, strict=True)):
                if not lo <= v <= hi:
                    messages.append(f"config key 'ch5.{stage}.initial_posture_deg.{i}': {v} "
                                    f"is outside ch5.arm.limits_deg.{i} [{lo}, {hi}]")
    for key in ("gain_scales", "torque_scales"):
        scales = ch5.get("stiffness", {}).get(key)
        if isinstance(scales, list) and scales and 1.0 not in [float(v) for v in scales]:
            messages.append(f"config key 'ch5.stiffness.{key}': must include 1 (the backend's "
                            "own setting, the reference of the sweep)")
    dt = ch5.get("dt")
    for name, section in ch5.get("backends", {}).items():
        sim_dt = section.get("sim_dt")
        if isinstance(dt, (int, float)) and isinstance(sim_dt, (int, float)) and sim_dt > 0:
            if not _multiple(float(dt), float(sim_dt)) or sim_dt > dt:
                messages.append(f"config key 'ch5.backends.{name}.sim_dt': {sim_dt} must divide "
                                f"ch5.dt ({dt})")
            lat = section.get("latency")
            if isinstance(lat, (int, float)) and not _multiple(float(lat), float(sim_dt)):
                messages.append(f"config key 'ch5.backends.{name}.latency': {lat} must be a "
                                f"multiple of its sim_dt ({sim_dt})")
    messages += _ch5_vision_checks(ch5)
    return messages


def _ch5_vision_checks(ch5: dict[str, Any]) -> list[str]:
    """The vision stage's bodies exist, its seeds have their §5.2 LWPR models, a vision-refined
    model is learnt when a run uses it, the babbling posture is within the limits."""
    vision = ch5.get("vision", {})
    messages = []
    bodies = vision.get("bodies", {})
    for i, b in enumerate(vision.get("run_bodies", [])):
        if b not in bodies:
            messages.append(f"config key 'ch5.vision.run_bodies.{i}': {b!r} is not one of "
                            f"ch5.vision.bodies ({', '.join(sorted(bodies))})")
    init_seeds = set(ch5.get("init", {}).get("seeds", []))
    for i, s in enumerate(vision.get("seeds", []) if "lwpr" in ch5.get("models", []) else []):
        if s not in init_seeds:
            messages.append(f"config key 'ch5.vision.seeds.{i}': seed {s} has no §5.2 model "
                            f"(ch5.init.seeds: {sorted(init_seeds)})")
    learners = vision.get("learn", {}).get("learners", [])
    if learners and "lwpr_refined" not in learners:
        messages.append("config key 'ch5.vision.learn.learners': must include lwpr_refined "
                        "(the §5.2 model refined on vision: the loops' lwpr_vision model)")
    lims = ch5.get("arm", {}).get("limits_deg", [])
    for i, v in enumerate(vision.get("babble", {}).get("posture_deg", [])):
        if i < len(lims) and not lims[i][0] <= v <= lims[i][1]:
            messages.append(f"config key 'ch5.vision.babble.posture_deg.{i}': {v} is outside "
                            f"ch5.arm.limits_deg.{i} {lims[i]}")
    return messages
