"""An estimate of what a configuration costs, so that a value the schema accepts but no run
would survive (a bootstrap of 10¹² samples, 10⁶ seeds, an SSGPR of 10⁶ features) stops before
any job, naming the key, unless the user asks for it (``--config force=true``).

**Time.** The work of a stage grows at least linearly with each of its size keys (seeds,
trials, samples, iterations, durations, population sizes, ...): a key ``k`` times its full
profile's value (for a list, ``k`` times as many items, or items ``k`` times as large) makes
its config section about ``k`` times as long, and two such keys of one section multiply. The
estimate of a stage is the job-seconds the full profile measured there times the largest
factor of its sections; keys at or below the full profile's values count 1. It is a scaling
estimate, not a prediction: the point is the order of magnitude (hours against years).

**Memory.** A lower bound from the keys that size arrays: 8 bytes per sample and dimension of
a data set (at least two), SSGPR's D x D matrix (8·D² bytes), a camera frame (4 bytes a
pixel), XCSF's population (at least 16 doubles a classifier).

The limits: ``budget_cpu_hours`` (default 24 h of job time) and the machine's memory.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

__all__ = ["STAGE_JOB_SECONDS", "Cost", "size_factors", "estimate", "budget_messages"]

#: job-seconds of the full profile per stage, by the config section that sizes it (a fresh
#: clone at 7cbf188, ``redlearn timings``, 2 cores, on a day the machine ran 1.3x slow)
STAGE_JOB_SECONDS: dict[str, float] = {
    "ch4": 790.0, "ch5": 232.0, "ch5.vision": 416.0, "ch6": 952.0, "ch7": 2244.0,
}

#: the names of the keys that size the work (a key also counts when its parent's name does)
SIZE_KEY = re.compile(
    r"seeds|trials|samples|n_samples|.*_samples|n_test|n_eval|n_goals|n_jacobian|n_points|"
    r"draws|iterations|passes|duration|.*_duration|.*_time|bootstrap_.*|bootstraps|budgets|"
    r"checkpoints|max_pop|xcsf_sizes|n_features|warmup|fit_maxiter|dofs|movements|"
    r".*_movements|width|height|sequence|ik_points"
)
#: size keys whose items are labels, not sizes: only how many there are counts
LENGTH_ONLY = {"seeds", "sequence"}
#: keys whose value sizes an array, and the bytes a unit of them needs at least
MEMORY_BYTES = {
    "samples": lambda v: 16.0 * v,          # a data set: 8 bytes x (at least 2 dimensions)
    "n_features": lambda v: 8.0 * v * v,    # SSGPR's D x D matrix
    "max_pop": lambda v: 128.0 * v,         # XCSF: at least 16 doubles a classifier
}


@dataclass(frozen=True)
class Cost:
    """A configuration's estimated job time and least memory, with the keys that drive them."""

    cpu_hours: float
    memory_bytes: float
    #: (dotted key, its factor on its section's time), those of the costliest section first
    time_keys: tuple[tuple[str, float], ...]
    #: (dotted key, the bytes it needs at least), largest first
    memory_keys: tuple[tuple[str, float], ...]


def _float(v: int | float) -> float:
    """``v`` as a float; an integer too large for one is infinite (over any budget)."""
    try:
        return float(v)
    except OverflowError:
        return math.inf


def _numbers(value: Any) -> list[float] | None:
    """The numbers of a size value (a number, or a list of numbers), or None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return [_float(value)]
    if isinstance(value, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                       for v in value):
        return [_float(v) for v in value]
    return None


def _factor(value: Any, reference: Any, length_only: bool = False) -> float:
    """How many times the work of ``reference`` the value ``value`` asks for (at least 1); with
    ``length_only``, only the number of items counts."""
    new, ref = _numbers(value), _numbers(reference)
    if new is None or ref is None or not new or not ref:
        return 1.0
    if any(math.isinf(v) for v in new):
        return math.inf  # an integer beyond a float (NaN and inf floats are refused before)
    factor = 1.0
    if isinstance(reference, list):
        factor *= max(1.0, len(new) / len(ref))
    top, ref_top = max(abs(v) for v in new), max(abs(v) for v in ref)
    if ref_top > 0 and not length_only:
        factor *= max(1.0, top / ref_top)
    return factor


def _walk(node: Any, ref: Any, path: tuple[str, ...]) -> Iterator[tuple[tuple[str, ...], Any, Any]]:
    """(path, value, the reference's value) of every size key present in both."""
    if not isinstance(node, Mapping) or not isinstance(ref, Mapping):
        return
    for key, value in node.items():
        if key not in ref:
            continue
        here = (*path, str(key))
        if isinstance(value, Mapping):
            yield from _walk(value, ref[key], here)
        elif SIZE_KEY.fullmatch(str(key)) or (path and SIZE_KEY.fullmatch(path[-1])):
            yield here, value, ref[key]


def _stage(path: tuple[str, ...]) -> str | None:
    """The longest stage of :data:`STAGE_JOB_SECONDS` that ``path`` lies in."""
    for n in range(len(path), 0, -1):
        name = ".".join(path[:n])
        if name in STAGE_JOB_SECONDS:
            return name
    return None


def size_factors(config: Mapping[str, Any], reference: Mapping[str, Any]
                 ) -> dict[tuple[str, ...], float]:
    """Per size key of ``config``, its factor over ``reference`` (the full profile); only the
    keys above 1."""
    return {path: f for path, value, ref in _walk(config, reference, ())
            if (f := _factor(value, ref, path[-1] in LENGTH_ONLY)) > 1.0}


def _memory(config: Mapping[str, Any]) -> dict[str, float]:
    """Per key that sizes an array (:data:`MEMORY_BYTES`, a camera frame), the bytes it needs
    at least."""
    out: dict[str, float] = {}

    def visit(node: Any, path: tuple[str, ...]) -> None:
        if isinstance(node, Mapping):
            for key, value in node.items():
                visit(value, (*path, str(key)))
            return
        numbers = _numbers(node)
        if not numbers or not path or any(math.isnan(v) for v in numbers):
            return
        name, parent = path[-1], path[-2] if len(path) > 1 else ""
        for unit, need in MEMORY_BYTES.items():
            if name == unit or name.endswith("_" + unit) or parent == unit:
                out[".".join(path)] = need(max(numbers))
    visit(config, ())
    camera = config.get("ch5", {}).get("vision", {}).get("camera")
    if isinstance(camera, Mapping):
        w, h = _numbers(camera.get("width")), _numbers(camera.get("height"))
        if w and h and not math.isnan(w[0] * h[0]):
            out["ch5.vision.camera.width"] = 4.0 * w[0] * h[0]  # a frame, 4 bytes a pixel
    return out


def estimate(config: Mapping[str, Any], reference: Mapping[str, Any]) -> Cost:
    """The configuration's :class:`Cost` against the full profile's ``reference`` config."""
    factors = size_factors(config, reference)
    sections: dict[tuple[str, ...], float] = {}
    for path, f in factors.items():
        sections[path[:-1]] = sections.get(path[:-1], 1.0) * f
    stage_factor = dict.fromkeys(STAGE_JOB_SECONDS, 1.0)
    for section, f in sections.items():
        stage = _stage(section)
        if stage is not None:
            stage_factor[stage] = max(stage_factor[stage], f)
    seconds = sum(STAGE_JOB_SECONDS[s] * stage_factor[s] for s in STAGE_JOB_SECONDS)

    def weight(path: tuple[str, ...]) -> float:
        """The job-seconds the key's section asks for: the keys that drive the total first."""
        stage = _stage(path[:-1])
        return STAGE_JOB_SECONDS[stage] * sections[path[:-1]] if stage else 0.0

    memory = _memory(config)
    return Cost(
        cpu_hours=seconds / 3600.0,
        memory_bytes=max(memory.values(), default=0.0),
        time_keys=tuple((".".join(p), factors[p])
                        for p in sorted(factors, key=lambda p: (-weight(p), -factors[p]))),
        memory_keys=tuple(sorted(memory.items(), key=lambda kv: -kv[1])),
    )


def machine_memory() -> float:
    """This machine's physical memory, bytes (inf when unknown)."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return math.inf


def _bytes(n: float) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if n < 1000:
            return f"{n:.3g} {unit}"
        n /= 1000
    return f"{n:.3g} EB"


def budget_messages(config: Mapping[str, Any], reference: Mapping[str, Any],
                    max_cpu_hours: float, memory: float | None = None) -> list[str]:
    """Messages for a configuration over its time or memory budget, each naming the key (empty
    when it fits). ``memory`` defaults to this machine's."""
    memory = machine_memory() if memory is None else memory
    cost = estimate(config, reference)
    how = "set --config force=true to run it anyway"
    messages: list[str] = []
    if cost.cpu_hours > max_cpu_hours:
        keys = ", ".join(f"{k} x{f:.3g}" for k, f in cost.time_keys[:3])
        messages.append(
            f"config key '{cost.time_keys[0][0]}': the run would take about "
            f"{cost.cpu_hours:.3g} CPU-hours of jobs (the full profile's measured job-seconds "
            f"scaled by {keys}), over budget_cpu_hours = {max_cpu_hours:g}; {how}"
        )
    big = [(k, b) for k, b in cost.memory_keys if b > memory]
    for key, need in big[:3]:
        messages.append(
            f"config key '{key}': needs at least {_bytes(need)} of memory, more than this "
            f"machine's {_bytes(memory)}; {how}"
        )
    return messages
