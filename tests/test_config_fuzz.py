"""Configurations, property-tested (issue 30 §1; the README's "What is guaranteed").

Single leaves and pairs of leaves of both profiles are mutated (``config_mutations.py``:
types, signs, NaN, inf, huge values, empty lists, unknown strings and keys, missing keys).
Every mutation is either accepted, or refused before any job by a message naming its key
(or, for an item of a list, the list); never another exception. A sample of both kinds is
then dry-run by Snakemake itself: the accepted ones dry-run, the refused ones stop with the
key and no Python traceback. Values the schema accepts but no run would survive (10¹² samples,
10⁵ seeds) stop with an estimate and the key, unless ``--config force=true``.

The sample sizes are environment variables (``REDLEARN_FUZZ_SINGLE``, ``_PAIRS``, ``_DRY``,
``_SEED``); ``REDLEARN_FUZZ_SINGLE=all`` tries every single mutation in process.
"""

from __future__ import annotations

import functools
import os
import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from config_mutations import Mutation, apply, pair_mutations, single_mutations
from trees import SKIP as TREE_SKIP
from trees import copy_tree

from redlearn.config import ConfigError, validate_config
from redlearn.paths import profile_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PROFILES = ("quick", "full")
_single = os.environ.get("REDLEARN_FUZZ_SINGLE", "200")
N_SINGLE = None if _single == "all" else int(_single)
N_PAIRS = int(os.environ.get("REDLEARN_FUZZ_PAIRS", "60"))
N_DRY = int(os.environ.get("REDLEARN_FUZZ_DRY", "2"))
SEED = int(os.environ.get("REDLEARN_FUZZ_SEED", "0"))
SKIP = TREE_SKIP | {"tests", "bench"}  # a dry run reads neither


def _dotted(text: str) -> str:
    return re.sub(r"\[(\d+)\]", r".\1", text)


def names(message: str, mutation: Mutation) -> bool:
    """Whether ``message`` names the mutated key, or the list holding a mutated item
    (``ch4.seeds`` for ``ch4.seeds[1]``), as a whole key (``ch6.tasks.duration`` is not named
    by ``ch6.tasks.duration_max``)."""
    message = _dotted(message)
    path = list(mutation.path)
    keys = [".".join(map(str, path))]
    while len(path) > 1 and isinstance(path[-1], int):
        path.pop()
        keys.append(".".join(map(str, path)))
    return any(re.search(re.escape(k) + r"(?![A-Za-z0-9_])", message) for k in keys)


def outcome(config: dict, *mutations: Mutation) -> tuple[str, str]:
    """("accepted" | "refused", message) of validating ``config`` with ``mutations``; any
    exception other than a ConfigError fails the test."""
    mutated = apply(config, *mutations)
    try:
        validate_config(mutated, SCHEMA)
    except ConfigError as exc:
        return "refused", str(exc)
    return "accepted", ""


def cases(profile: str) -> list[tuple[Mutation, ...]]:
    config = profile_config(ROOT, profile)
    return ([(m,) for m in single_mutations(config, N_SINGLE, SEED)]
            + list(pair_mutations(config, N_PAIRS, SEED + 1)))


@pytest.mark.parametrize("profile", PROFILES)
def test_every_mutation_is_accepted_or_refused_naming_its_key(profile: str) -> None:
    config = profile_config(ROOT, profile)
    unnamed, counts = [], {"accepted": 0, "refused": 0}
    for mutations in cases(profile):
        verdict, message = outcome(config, *mutations)  # an exception fails here
        counts[verdict] += 1
        if verdict == "refused" and not any(names(message, m) for m in mutations):
            unnamed.append(f"{' & '.join(map(str, mutations))}: {message[:300]}")
    assert not unnamed, "refused without naming the key:\n" + "\n".join(unnamed[:20])
    assert counts["accepted"] and counts["refused"], counts  # the sample has both kinds


@functools.cache
def _dry_cases(profile: str) -> list[tuple[str, tuple[Mutation, ...]]]:
    """``N_DRY`` accepted and ``N_DRY`` refused mutations, drawn by ``SEED``; no huge list
    (10⁵ items take Snakemake's YAML reader long; the budget test has one)."""
    config = profile_config(ROOT, profile)
    by_verdict: dict[str, list] = {"accepted": [], "refused": []}
    for mutations in cases(profile):
        if any(m.label.endswith("items") for m in mutations):
            continue
        by_verdict[outcome(config, *mutations)[0]].append(mutations)
    rng = random.Random(SEED + 2)
    return [(v, ms) for v, pool in by_verdict.items()
            for ms in rng.sample(pool, min(N_DRY, len(pool)))]


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The workflow without tests, docs, outputs (what a dry run reads)."""
    return copy_tree(tmp_path_factory.mktemp("fuzz") / "tree", SKIP)


def dry_run(tree: Path, config: dict, *args: str) -> subprocess.CompletedProcess:
    """``snakemake -n`` with ``config`` as the whole configuration (both profile files, so
    that a key it lacks is missing, not full.yaml's)."""
    folder = tree / "workflow" / "config"
    text = yaml.safe_dump(config, sort_keys=False)
    for name in ("full.yaml", f"{config.get('profile', 'full')}.yaml"):
        if (folder / name).is_file():
            (folder / name).write_text(text, encoding="utf-8")
    profile = config.get("profile") if isinstance(config.get("profile"), str) else "full"
    configfile = folder / f"{profile}.yaml"
    if not configfile.is_file():
        configfile = folder / "full.yaml"
    return subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile",
                           str(configfile), *args], cwd=tree, capture_output=True, text=True)


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("index", range(2 * N_DRY))
def test_a_mutation_dry_runs_or_stops_before_any_job(tree: Path, tmp_path: Path,
                                                     profile: str, index: int) -> None:
    chosen = _dry_cases(profile)
    if index >= len(chosen):
        pytest.skip("fewer cases of this kind")
    verdict, mutations = chosen[index]
    local = shutil.copytree(tree, tmp_path / "tree")
    done = dry_run(local, apply(profile_config(ROOT, profile), *mutations))
    out = done.stdout + done.stderr
    what = " & ".join(map(str, mutations))
    assert "Traceback" not in out, f"{what}: a traceback\n{out[-3000:]}"
    if verdict == "accepted":
        assert done.returncode == 0, f"{what} is accepted but does not dry-run:\n{out[-3000:]}"
    else:
        assert done.returncode != 0, f"{what} is refused in process but dry-runs"
        assert any(names(out, m) for m in mutations), f"{what}: key not named\n{out[-2000:]}"
    assert not (local / "results").exists()


def test_a_bootstrap_of_a_trillion_samples_stops_with_an_estimate_unless_forced(
        tree: Path, tmp_path: Path) -> None:
    tree = shutil.copytree(tree, tmp_path / "tree")
    config = profile_config(ROOT, "quick")
    config["ch6"]["id_bootstrap"]["n_samples"] = 10**12
    done = dry_run(tree, config)
    out = done.stdout + done.stderr
    assert done.returncode != 0 and "Traceback" not in out
    assert "ch6.id_bootstrap.n_samples" in out and "CPU-hours" in out and "force=true" in out
    forced = dry_run(tree, config, "--config", "force=true")
    assert forced.returncode == 0, (forced.stdout + forced.stderr)[-3000:]


def test_a_hundred_thousand_seeds_stop_with_an_estimate() -> None:
    config = profile_config(ROOT, "quick")
    config["ch4"]["xcsf"]["seeds"] = list(range(10**5))
    with pytest.raises(ConfigError, match=r"ch4\.xcsf\.seeds.*CPU-hours"):
        validate_config(config, SCHEMA)
    config = profile_config(ROOT, "quick")
    config["ch4"]["ssgpr"]["params"]["n_features"] = 10**6  # a D x D matrix of 8 TB
    with pytest.raises(ConfigError, match=r"ch4\.ssgpr\.params\.n_features.*memory"):
        validate_config(config, SCHEMA)
    config["force"] = True
    validate_config(config, SCHEMA)  # asked for: accepted


def test_the_shipped_profiles_are_within_budget() -> None:
    from redlearn.budget import estimate

    full = profile_config(ROOT, "full")
    for profile in PROFILES:
        cost = estimate(validate_config(profile_config(ROOT, profile), SCHEMA), full)
        assert cost.cpu_hours < 2 and cost.time_keys == ()
