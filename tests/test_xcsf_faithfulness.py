"""Faithfulness of the XCSF port to the Java XCSF the thesis used (SPEC.md, "The Java XCSF
itself, run here on the thesis's kinematics setting"), test-sized.

The protocol (redlearn.learners.xcsf.protocol: 3-link arm, z = q/2π, x = q̇, y = ν, ε₀ 0.1, 350
micro-classifiers, compaction type 1 from iteration 100,000 of 150,000) runs for RUNS seeds,
the first of the 20 that bench/bench_xcsf_faithfulness.py runs. A faithful port's mean over
RUNS runs falls, at each checkpoint, within three standard errors of the Java mean, the standard
error being the Java run-to-run standard deviation / √RUNS (the two implementations have the
same run-to-run spread; both were measured). On top of that the thesis' qualitative claims are
checked: the population saturates, compaction brings the macro count down to the tens, and the
errors stay below predicting zero.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from redlearn.learners.xcsf import protocol as proto

RUNS = 4


@pytest.fixture(scope="module")
def summary() -> dict:
    return proto.summarise([proto.run(seed) for seed in range(RUNS)])


def band(java: tuple[float, float]) -> tuple[float, float]:
    mean, sd = java
    half = 3.0 * sd / math.sqrt(RUNS)
    return mean - half, mean + half


@pytest.mark.parametrize("checkpoint", proto.CHECKPOINTS)
def test_mae_in_the_java_band(summary: dict, checkpoint: int) -> None:
    lo, hi = band(proto.JAVA_MAE[checkpoint])
    mean = summary["mae"][checkpoint][0]
    assert lo <= mean <= hi, f"MAE {mean:.4f} at {checkpoint}, Java band [{lo:.4f}, {hi:.4f}]"
    assert mean < proto.ZERO_MAE


@pytest.mark.parametrize("checkpoint", proto.CHECKPOINTS)
def test_macro_count_in_the_java_band(summary: dict, checkpoint: int) -> None:
    lo, hi = band(proto.JAVA_MACRO[checkpoint])
    mean = summary["macro"][checkpoint][0]
    assert lo <= mean <= hi, f"macro {mean:.1f} at {checkpoint}, Java band [{lo:.1f}, {hi:.1f}]"


def test_jacobian_error_in_the_java_band(summary: dict) -> None:
    lo, hi = band(proto.JAVA_JACOBIAN_ERROR)
    mean = summary["jacobian_error"][0]
    assert lo <= mean <= hi, f"Jacobian error {mean:.3f}, Java band [{lo:.3f}, {hi:.3f}]"
    assert mean < 1.0  # better than predicting zero


def test_compaction_shrinks_the_population_to_the_tens(summary: dict) -> None:
    macro = {c: m for c, (m, _) in summary["macro"].items()}
    assert min(macro[5_000], macro[50_000], macro[100_000]) > 300  # saturated, before
    assert 10 <= macro[105_000] <= 99 and macro[150_000] < macro[105_000]
    assert 10 <= macro[150_000] <= 30
    mae = {c: m for c, (m, _) in summary["mae"].items()}
    assert mae[105_000] < mae[100_000]  # condensation first lowers the error (Java: too)


def test_run_to_run_spread_is_the_java_one(summary: dict) -> None:
    """Our standard deviations over RUNS runs are of the Java's order (a factor 3 either way
    covers the sampling spread of a standard deviation from 4 runs)."""
    for c in proto.CHECKPOINTS:
        for ours, java in ((summary["mae"][c][1], proto.JAVA_MAE[c][1]),
                           (summary["macro"][c][1], proto.JAVA_MACRO[c][1])):  # fmt: skip
            assert java / 3.0 <= ours <= java * 3.0, (c, ours, java)
    assert np.isfinite(summary["iter_per_s"])
