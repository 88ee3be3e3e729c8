"""The search space of a scenario: its randomizable parameters (cosim/scenarios/variation.py)
as bounded dimensions, to and from optuna, and the scenario tree with drawn values fixed.

A ``uniform: [lo, hi]`` is a float in [lo, hi]; a ``normal: {mean, std, low, high}`` is a float
in [low, high] (the search explores the bounds evenly: the normal's shape is not a prior of the
samplers, TPE's prior is its own, over the bounds); a ``choice: [...]`` is categorical, given to
optuna as the option's index (options may be any YAML value). Float values are rounded to 3
decimals like variant draws, and the rounded value is the one run and written.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cosim.scenarios.variation import walk_distributions

DECIMALS = 3  # as variation.py's draws


@dataclass(frozen=True)
class Param:
    """One randomizable parameter: its field path (as variation.distributions names it), the
    path's keys, and its bounds (floats) or options (choice)."""

    name: str
    keys: tuple
    kind: str  # uniform | normal | choice
    low: float = 0.0
    high: float = 0.0
    options: tuple = ()

    @property
    def categorical(self) -> bool:
        return self.kind == "choice"

    @property
    def width(self) -> float:
        """The span a float's distance is normalised by [its unit]."""
        return self.high - self.low

    def bounds_text(self) -> str:
        if self.categorical:
            return "{" + ", ".join(str(o) for o in self.options) + "}"
        return f"[{self.low:g}, {self.high:g}]" + (" (normal, searched evenly)" if self.kind == "normal" else "")


@dataclass(frozen=True)
class Space:
    """The parameters of one scenario tree, in document order."""

    params: tuple[Param, ...]

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.params]

    def optuna_distributions(self) -> dict:
        """{name: optuna distribution} for ``Study.ask(fixed_distributions=...)``."""
        import optuna

        out = {}
        for p in self.params:
            if p.categorical:
                out[p.name] = optuna.distributions.CategoricalDistribution(list(range(len(p.options))))
            else:
                out[p.name] = optuna.distributions.FloatDistribution(p.low, p.high)
        return out

    def decode(self, x: dict) -> dict:
        """optuna's raw params (floats, option indices) -> the scenario values run (rounded floats,
        the options themselves)."""
        out = {}
        for p in self.params:
            v = x[p.name]
            out[p.name] = copy.deepcopy(p.options[int(v)]) if p.categorical else round(float(v), DECIMALS)
        return out


def option_index(p: Param, value: Any) -> int:
    """The index of a choice's option (first equal one; -1 when it is none of them)."""
    return next((i for i, o in enumerate(p.options) if o == value), -1)


class SpaceError(ValueError):
    """A scenario that cannot be searched; the message names the file."""


def space_of(tree: dict, path: str | Path = "<scenario>") -> Space:
    """The search space of a raw scenario tree (as read from its YAML, distributions inline).
    Bounds are taken as declared; the tree is expected to have passed ``load_scenario`` (which
    checks every distribution)."""
    params = []
    for keys, node in walk_distributions(tree):  # the paths and order the variants draw
        name = ".".join(str(k) for k in keys)
        kind = next(k for k in ("uniform", "normal", "choice") if k in node)
        spec = node[kind]
        if kind == "choice":
            params.append(Param(name, keys, kind, options=tuple(spec)))
        elif kind == "uniform":
            params.append(Param(name, keys, kind, float(spec[0]), float(spec[1])))
        else:
            params.append(Param(name, keys, kind, float(spec["low"]), float(spec["high"])))
    if not params:
        raise SpaceError(f"{path}: no randomizable parameter to search (write a value as "
                         f"{{uniform: [lo, hi]}}, {{normal: {{mean, std, low, high}}}} or {{choice: [...]}})")
    return Space(tuple(params))


def fixed_tree(tree: dict, space: Space, values: dict) -> dict:
    """A copy of ``tree`` with each distribution replaced by its value in ``values`` (by name);
    everything else as it was."""
    out = copy.deepcopy(tree)
    for p in space.params:
        node = out
        for k in p.keys[:-1]:
            node = node[k]
        node[p.keys[-1]] = copy.deepcopy(values[p.name])
    return out
