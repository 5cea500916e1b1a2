"""Mutations of a profile's configuration for the property test of ``test_config_fuzz.py``.

A mutation changes one leaf (or one mapping) of the merged configuration, or two at once: a
wrong type, a sign, NaN, inf, a huge or an absurdly huge value, an empty list, an unknown
string, an unknown key, a missing key. Each is named by the dotted keys it touches, so the test
can ask that the refusal names them.
"""

from __future__ import annotations

import copy
import math
import random
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from redlearn.config import key_path

__all__ = ["Mutation", "leaves", "mutations_of", "apply", "single_mutations", "pair_mutations"]

Path = tuple[Any, ...]


@dataclass(frozen=True)
class Mutation:
    """``value`` put at ``path`` (``DELETE`` removes the key); ``label`` says what it is."""

    path: Path
    value: Any
    label: str

    @property
    def key(self) -> str:
        return key_path(self.path)

    def __str__(self) -> str:
        return f"{self.key} <- {self.label}"


DELETE = object()
HUGE_INT = 10**12


def leaves(node: Any, path: Path = ()) -> Iterator[tuple[Path, Any]]:
    """Every (path, value) of the config whose value is not a mapping, and every mapping too
    (to which a key can be added or from which one can be removed), list items included."""
    if isinstance(node, dict):
        if path:
            yield path, node
        for key, value in node.items():
            yield from leaves(value, (*path, key))
    elif isinstance(node, list):
        yield path, node
        for i, value in enumerate(node[:2]):  # the first two items stand for the others
            yield from leaves(value, (*path, i))
    else:
        yield path, node


def mutations_of(path: Path, value: Any) -> list[Mutation]:
    """The mutations of one place of the config holding ``value``."""
    out: list[Mutation] = []

    def add(new: Any, label: str) -> None:
        out.append(Mutation(path, new, label))

    if isinstance(value, dict):
        add({**value, "no_such_key": 1}, "an unknown key")
        if value:
            first = next(iter(value))
            add({k: v for k, v in value.items() if k != first}, f"without {first!r}")
        add([], "a list")
        return out
    if isinstance(path[-1], str):
        add(DELETE, "deleted")
    if isinstance(value, bool):
        add("maybe", "an unknown string")
        add(2, "the number 2")
    elif isinstance(value, int):
        add(-value - 1, "negative")
        add(0, "zero")
        add(HUGE_INT, "10**12")
        add(value + 0.5, "a fraction")
        add("twelve", "a string")
    elif isinstance(value, float):
        add(-value if value else -1.0, "negative")
        add(0.0, "zero")
        add(math.nan, "NaN")
        add(math.inf, "inf")
        add(-math.inf, "-inf")
        add(1e12 * (abs(value) or 1.0), "huge")
        add("1e-3x", "a string")
    elif isinstance(value, str):
        add("no_such_thing", "an unknown string")
        add("", "an empty string")
        add(3, "a number")
    elif isinstance(value, list):
        add([], "an empty list")
        if value and all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            add(list(range(10**5)), "10**5 items")
            add([*value, value[0]], "a repeated item")
        elif value:
            add([*value, value[0]], "a repeated item")
        add("a", "a string")
    elif value is None:
        add("no_such_thing", "a string")
        add(-1, "-1")
    return out


def apply(config: dict[str, Any], *mutations: Mutation) -> dict[str, Any]:
    """A deep copy of ``config`` with ``mutations`` applied in order (a mutation whose place a
    previous one removed is skipped)."""
    out = copy.deepcopy(config)
    for m in mutations:
        node: Any = out
        try:
            for part in m.path[:-1]:
                node = node[part]
        except (KeyError, IndexError, TypeError):
            continue
        if not isinstance(node, (dict, list)):
            continue
        if m.value is DELETE:
            if isinstance(node, dict):
                node.pop(m.path[-1], None)
        elif isinstance(node, list) and not (
                isinstance(m.path[-1], int) and m.path[-1] < len(node)):
            continue
        else:
            node[m.path[-1]] = copy.deepcopy(m.value)
    return out


def all_mutations(config: dict[str, Any]) -> list[Mutation]:
    """Every single mutation of ``config``, in the order of its keys."""
    return [m for path, value in leaves(config) for m in mutations_of(path, value)]


def single_mutations(config: dict[str, Any], n: int | None, seed: int) -> list[Mutation]:
    """``n`` single mutations drawn without replacement by ``seed`` (all when ``n`` is None)."""
    every = all_mutations(config)
    if n is None or n >= len(every):
        return every
    return random.Random(seed).sample(every, n)


def pair_mutations(config: dict[str, Any], n: int, seed: int) -> list[tuple[Mutation, Mutation]]:
    """``n`` pairs of mutations at two different keys, drawn by ``seed``."""
    every = all_mutations(config)
    rng = random.Random(seed)
    pairs: list[tuple[Mutation, Mutation]] = []
    while len(pairs) < n:
        a, b = rng.sample(every, 2)
        if a.path[: len(b.path)] != b.path and b.path[: len(a.path)] != a.path:
            pairs.append((a, b))
    return pairs
