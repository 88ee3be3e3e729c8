"""Randomizable scenario parameters, written inline in a scenario YAML.

Any value may be a distribution instead of a constant::

    gap_m: {uniform: [3, 20], default: 8}
    decel_mps2: {normal: {mean: 5, std: 1.5, low: 3, high: 8}}
    side: {choice: [left, right]}

``resolve(tree, rng=None)`` replaces every distribution by a value: its ``default`` when ``rng``
is None (what ``cosim run`` uses), else a draw from ``rng``. Without a default, uniform gives its
midpoint, normal its mean and choice its first option. Draws are taken in document order, so one
rng seed gives one variant. Normal draws are clipped to [low, high] (both required: every
distribution is bounded). Uniform and normal draws are rounded to 3 decimals so variants print
and hash stably.
"""
from __future__ import annotations

import copy
import zlib

import numpy as np

KINDS = ("uniform", "normal", "choice")


class VariationError(ValueError):
    """A malformed distribution; the message names the field path."""


def is_distribution(node) -> bool:
    return isinstance(node, dict) and len(set(node) & set(KINDS)) == 1 and set(node) <= set(KINDS) | {"default"}


def _number(x, where: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise VariationError(f"field '{where}': expected a number, got {x!r}")
    return float(x)


def _draw(node: dict, rng: np.random.Generator | None, where: str):
    kind = next(k for k in KINDS if k in node)
    spec = node[kind]
    if kind == "choice":
        if not isinstance(spec, list) or not spec:
            raise VariationError(f"field '{where}.choice': expected a non-empty list of options")
        if rng is None:
            return copy.deepcopy(node.get("default", spec[0]))
        return copy.deepcopy(spec[int(rng.integers(len(spec)))])
    if kind == "uniform":
        if not isinstance(spec, list) or len(spec) != 2:
            raise VariationError(f"field '{where}.uniform': expected [low, high]")
        lo, hi = _number(spec[0], where + ".uniform"), _number(spec[1], where + ".uniform")
        centre = (lo + hi) / 2.0
    else:
        if not isinstance(spec, dict) or set(spec) != {"mean", "std", "low", "high"}:
            raise VariationError(f"field '{where}.normal': expected {{mean, std, low, high}}")
        mean, std = _number(spec["mean"], where + ".normal.mean"), _number(spec["std"], where + ".normal.std")
        lo, hi = _number(spec["low"], where + ".normal.low"), _number(spec["high"], where + ".normal.high")
        if std < 0:
            raise VariationError(f"field '{where}.normal.std': expected >= 0, got {std}")
        centre = mean
    if lo > hi:
        raise VariationError(f"field '{where}.{kind}': low {lo} is above high {hi}")
    if rng is None:
        value = _number(node.get("default", centre), where + ".default")
        if not lo <= value <= hi:
            raise VariationError(f"field '{where}.default': {value} is outside [{lo}, {hi}]")
        return node["default"] if "default" in node else round(centre, 3)
    x = rng.uniform(lo, hi) if kind == "uniform" else np.clip(rng.normal(centre, std), lo, hi)
    return round(float(x), 3)


def resolve(tree, rng: np.random.Generator | None = None, where: str = ""):
    """A copy of ``tree`` with every distribution replaced by a value (see the module doc)."""
    if is_distribution(tree):
        return _draw(tree, rng, where or "<root>")
    if isinstance(tree, dict):
        return {k: resolve(v, rng, f"{where}.{k}" if where else str(k)) for k, v in tree.items()}
    if isinstance(tree, list):
        return [resolve(v, rng, f"{where}.{i}" if where else str(i)) for i, v in enumerate(tree)]
    return tree


def walk_distributions(tree, keys: tuple = ()):
    """(keys, node) of every distribution in ``tree``, in document order: the keys (dict keys and
    list indices) lead from the root to it."""
    if is_distribution(tree):
        yield keys, tree
        return
    items = tree.items() if isinstance(tree, dict) else enumerate(tree) if isinstance(tree, list) else ()
    for k, v in items:
        yield from walk_distributions(v, keys + (k,))


def distributions(tree) -> list[str]:
    """Field paths of every distribution in ``tree`` (what a variant changes), e.g.
    ``events.0.action.gap_m``."""
    return [".".join(str(k) for k in keys) for keys, _ in walk_distributions(tree)]


def variant_rng(name: str, variant: int, seed: int = 0) -> np.random.Generator:
    """The generator of variant ``variant`` of scenario ``name`` under a suite ``seed``."""
    return np.random.default_rng([zlib.crc32(name.encode()), int(seed), int(variant)])
