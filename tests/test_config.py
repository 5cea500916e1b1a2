"""The config schema: shipped profiles validate, bad values stop the pipeline naming the key."""

from __future__ import annotations

import copy
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from trees import copy_project

from redlearn.config import ConfigError, key_path, load_schema, validate_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
CONFIGS = ROOT / "workflow" / "config"


def load(profile: str) -> dict[str, Any]:
    return yaml.safe_load((CONFIGS / f"{profile}.yaml").read_text(encoding="utf-8"))


def errors_of(cfg: dict[str, Any]) -> str:
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA)
    return str(info.value)


@pytest.mark.parametrize("profile", ["quick", "full"])
def test_shipped_configs_validate_unchanged(profile: str) -> None:
    cfg = load(profile)
    before = copy.deepcopy(cfg)
    assert validate_config(cfg, SCHEMA) == before  # complete files: no default added


def test_schema_defaults_are_full_yaml() -> None:
    assert validate_config({}, SCHEMA) == load("full")


def test_defaults_fill_missing_nested_keys() -> None:
    cfg = load("quick")
    del cfg["ch4"]["under"]["kp"]
    del cfg["control"]
    validate_config(cfg, SCHEMA)
    assert cfg["ch4"]["under"]["kp"] == 5.0
    assert cfg["control"] == {"sv_tol": 1.0e-6, "damping": 0.0}


def _objects(schema: dict[str, Any], root: dict[str, Any], where: str = "<root>"):
    if "$ref" in schema:
        node: Any = root
        for part in schema["$ref"][2:].split("/"):
            node = node[part]
        schema = node
    if schema.get("type") == "object":
        yield where, schema
        for name, sub in schema.get("properties", {}).items():
            yield from _objects(sub, root, f"{where}.{name}")
    if isinstance(schema.get("items"), dict):
        yield from _objects(schema["items"], root, f"{where}[]")


def test_every_object_rejects_unknown_keys() -> None:
    schema = load_schema(SCHEMA)
    objects = list(_objects(schema, schema))
    assert len(objects) >= 8
    for where, obj in objects:
        assert obj.get("additionalProperties") is False, where


def test_negative_gain_names_key() -> None:
    cfg = load("quick")
    cfg["ch4"]["under"]["kp"] = -1
    msg = errors_of(cfg)
    assert "config key 'ch4.under.kp': -1 is less than or equal to the minimum of 0" in msg


@pytest.mark.parametrize(
    ("section", "key"),
    [("full", "kp"), ("over", "duration"), ("full", "precision"), ("under", "precision")],
)
def test_zero_is_rejected_where_strictly_positive(section: str, key: str) -> None:
    cfg = load("quick")
    cfg["ch4"][section][key] = 0
    assert f"'ch4.{section}.{key}'" in errors_of(cfg)


def test_zero_dt_length_mass_rejected() -> None:
    cfg = load("quick")
    cfg["sim"]["dt"] = 0.0
    cfg["robot"]["lengths"][1] = 0.0
    cfg["robot"]["masses"][2] = -0.2
    msg = errors_of(cfg)
    for key in ("sim.dt", "robot.lengths[1]", "robot.masses[2]"):
        assert f"'{key}'" in msg


def test_damping_may_be_zero_not_negative() -> None:
    cfg = load("quick")
    cfg["control"]["damping"] = 0.0
    validate_config(cfg, SCHEMA)
    cfg["control"]["damping"] = -0.1
    assert "'control.damping'" in errors_of(cfg)
    cfg = load("quick")
    cfg["control"]["sv_tol"] = 0.0
    assert "'control.sv_tol'" in errors_of(cfg)


def test_unknown_key_is_named() -> None:
    cfg = load("quick")
    cfg["ch4"]["under"]["kd"] = 1.0
    cfg["typo_top"] = 3
    msg = errors_of(cfg)
    assert "config key 'ch4.under.kd': unknown key" in msg
    assert "config key 'typo_top': unknown key" in msg


def test_wrong_type_is_named() -> None:
    cfg = load("quick")
    cfg["ch4"]["full"]["duration"] = "ten seconds"
    cfg["ch4"]["over"]["task2_goal"] = [0.45]
    msg = errors_of(cfg)
    assert "config key 'ch4.full.duration': 'ten seconds' is not of type 'number'" in msg
    assert "'ch4.over.task2_goal'" in msg


@pytest.mark.parametrize(
    ("seeds", "where"),
    [([], "ch4.seeds"), ([0, -1], "ch4.seeds[1]"), ([0, 1.5], "ch4.seeds[1]"),
     ([1, 1], "ch4.seeds")],
)
def test_seeds_non_empty_unique_non_negative_integers(seeds: list, where: str) -> None:
    cfg = load("quick")
    cfg["ch4"]["seeds"] = seeds
    assert f"'{where}'" in errors_of(cfg)


def test_models_enum() -> None:
    cfg = load("quick")
    cfg["ch4"]["models"] = ["analytic", "gpr"]
    assert "config key 'ch4.models[1]': 'gpr' is not one of" in errors_of(cfg)


def test_strings_from_command_line_are_read_as_yaml() -> None:
    # snakemake --config parses nested values as strings
    cfg = load("quick")
    cfg["ch4"]["under"]["kp"] = "2.5"
    cfg["ch4"]["seeds"] = ["0", "3"]
    validate_config(cfg, SCHEMA)
    assert cfg["ch4"]["under"]["kp"] == 2.5
    assert cfg["ch4"]["seeds"] == [0, 3]
    cfg["ch4"]["under"]["kp"] = "fast"
    assert "'ch4.under.kp': 'fast' is not of type 'number'" in errors_of(cfg)


def test_key_path() -> None:
    assert key_path(["ch4", "seeds", 1]) == "ch4.seeds[1]"
    assert key_path([]) == "<root>"


# ------------------------------------------------------------------ through Snakemake
def _snakemake(cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "1", *args],
        cwd=cwd, capture_output=True, text=True, timeout=300,
    )


def test_snakemake_stops_on_bad_config_before_any_job(tmp_path: Path) -> None:
    project = copy_project(tmp_path)
    good = _snakemake(project, "-n", "--configfile", "workflow/config/quick.yaml")
    assert good.returncode == 0, good.stderr + good.stdout  # the copy itself is sound

    bad = load("quick")
    bad["ch4"]["under"]["kp"] = -1
    (project / "bad.yaml").write_text(yaml.safe_dump(bad))
    # A real run, not a dry run: if validation let this through, jobs would start.
    proc = _snakemake(project, "--configfile", "bad.yaml")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "ch4.under.kp" in out
    assert "Job stats" not in out and "rule ch4_" not in out
    assert not (project / "results").exists()


def test_command_line_configfile_wins_over_directive(tmp_path: Path) -> None:
    project = copy_project(tmp_path)
    cfg = load("quick")
    cfg["profile"] = "probe"
    cfg["ch4"]["seeds"] = [7]
    (project / "probe.yaml").write_text(yaml.safe_dump(cfg))
    proc = _snakemake(project, "-n", "--configfile", "probe.yaml")
    assert proc.returncode == 0, proc.stderr
    assert "results/probe/ch4/analytic/under/seed7/metrics.json" in proc.stdout
    assert "analytic/under/seed0" not in proc.stdout and "results/full" not in proc.stdout


def test_lwpr_model_needs_a_reading() -> None:
    cfg = load("quick")
    del cfg["ch4"]["lwpr"]["readings"]["lwpr_raw"]
    msg = errors_of(cfg)
    assert "ch4.models.2" in msg and "lwpr_raw" in msg and "ch4.lwpr.readings" in msg


def test_reading_params_are_lwpr_params() -> None:
    cfg = load("quick")
    cfg["ch4"]["lwpr"]["readings"]["lwpr_raw"]["params"]["norm_inn"] = 1.0
    assert "ch4.lwpr.readings.lwpr_raw.params" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch4"]["lwpr"]["readings"]["lwpr_raw"]["params"]["norm_in"] = -1.0
    assert "ch4.lwpr.readings.lwpr_raw.params.norm_in" in errors_of(cfg)


def test_ablation_variant_names_and_values() -> None:
    cfg = load("quick")
    cfg["ch4"]["ablation"]["variants"]["n5000"] = {"learn": False}
    assert "ch4.ablation.variants.n5000" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch4"]["ablation"]["variants"]["odd"] = {"feedback": "perceived"}
    assert "ch4.ablation.variants.odd.feedback" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch4"]["lwpr"]["feedback"] = "estimated"
    assert "ch4.lwpr.feedback" in errors_of(cfg)


def test_bad_chapter_6_values_are_named() -> None:
    cfg = load("quick")
    cfg["ch6"]["id_bootstrap"]["params"]["norm_in"] = [6.28, 10.0]
    assert "ch6.id_bootstrap.params.norm_in" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["id_bootstrap"]["stability_window"] = 4000  # more than half of 6,000 samples
    assert "config key 'ch6.id_bootstrap.stability_window'" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["xcsf_id"]["stability_window"] = cfg["ch6"]["xcsf_id"]["iterations"]
    assert "config key 'ch6.xcsf_id.stability_window'" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["tasks"]["kp2"] = -0.5
    assert "ch6.tasks.kp2" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["tasks"]["velocity_gain"] = 0.0
    assert "ch6.tasks.velocity_gain" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["tasks"]["force"] = 30.0  # not a key (yet): a typo must not pass silently
    assert "ch6.tasks" in errors_of(cfg) and "force" in errors_of(cfg)


def test_bad_chapter_6_learner_values_are_named() -> None:
    """Chapter 6's SSGPR sections (issue 26): angles among the arm's joints (the 2-DOF arm's
    under the force), a warm-up of 0 with its scales, and the readings' bounds positive."""
    cfg = load("quick")
    cfg["ch6"]["learners"]["ssgpr"]["params"].update(encoding="sincos", angle_dims=[0, 1, 2])
    errors = errors_of(cfg)  # fine on the 3-DOF arm, not on the perturbation's 2-DOF arm
    assert "'ch6.perturbation.ssgpr.angle_dims.2'" in errors
    assert "'ch6.learners.ssgpr.params.angle_dims" not in errors
    cfg = load("quick")
    cfg["ch6"]["learners"]["ssgpr"]["online_params"]["warmup"] = 0
    assert ("'ch6.learners.ssgpr.online_params.length_scale': "
            "ch6.learners.ssgpr.online_params.warmup 0") in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["learners"]["ssgpr"]["params"]["encoding"] = "sincos"
    assert "'ch6.learners.ssgpr.params.angle_dims': encoding sincos needs" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["tasks"]["error_bound"] = 0.0
    assert "ch6.tasks.error_bound" in errors_of(cfg)


def test_bad_perturbation_values_are_named() -> None:
    cfg = load("quick")
    cfg["ch6"]["perturbation"]["force"] = -30.0  # a negative magnitude
    assert "ch6.perturbation.force" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["perturbation"]["force_direction"] = "sideways"
    assert "ch6.perturbation.force_direction" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["perturbation"]["force_magnitude"] = 30.0  # not a key
    assert "ch6.perturbation" in errors_of(cfg) and "force_magnitude" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["perturbation"]["height"] = 0.05  # (±0.4, 0.05) is 0.403 m away: reachable
    cfg["ch6"]["perturbation"]["goals_x"] = [-0.95, 0.4]  # 0.951 m: beyond 0.9 m
    assert "config key 'ch6.perturbation.goals_x.0'" in errors_of(cfg)
    cfg = load("quick")
    cfg["ch6"]["models"] = ["analytic", "lwpr"]
    assert "config key 'ch6.perturbation.learners.2'" in errors_of(cfg)  # xcsf
    cfg = load("quick")
    cfg["ch6"]["perturbation"]["lwpr"]["w_prune"] = 0.0
    assert "ch6.perturbation.lwpr.w_prune" in errors_of(cfg)
