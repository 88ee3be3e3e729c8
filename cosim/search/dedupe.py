"""Failures grouped into distinct failures.

Two failures are the same when they have the same reason (the first takeover's, or
``collision``) and their parameters are closer than a threshold (default 0.1): the distance is
Euclidean over the parameters, each float normalised by its bound width ((a - b) / (high -
low)), each choice contributing 1 when the options differ. Grouping is greedy in trial order: a
failure joins the first distinct failure whose *representative* (its first trial) is the same by
that rule, else it starts a new one. Comparing against the representative only (not every
member) keeps a chain of near neighbours from merging failures far apart.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.search.space import Space, option_index

THRESHOLD = 0.1


@dataclass(frozen=True)
class Distinct:
    """One distinct failure: its representative trial (the first), reason and members (trials)."""

    id: str
    trial: int
    reason: str
    members: tuple[int, ...]


def distance(space: Space, a: dict, b: dict) -> float:
    """The normalised parameter distance between two sets of scenario values (see the module)."""
    total = 0.0
    for p in space.params:
        if p.categorical:
            total += float(option_index(p, a[p.name]) != option_index(p, b[p.name]))
        elif p.width > 0:
            total += ((float(a[p.name]) - float(b[p.name])) / p.width) ** 2
    return math.sqrt(total)


def trial_id(trial: int) -> str:
    return f"t{trial:04d}"


def dedupe(space: Space, failures: list[tuple[int, str, dict]], threshold: float = THRESHOLD) -> list[Distinct]:
    """Distinct failures of ``(trial, reason, values)`` failures, grouped in trial order."""
    groups: list[tuple[int, str, dict, list[int]]] = []
    for trial, reason, values in sorted(failures, key=lambda f: f[0]):
        for rep, rep_reason, rep_values, members in groups:
            if reason == rep_reason and distance(space, values, rep_values) < threshold:
                members.append(trial)
                break
        else:
            groups.append((trial, reason, values, [trial]))
    return [Distinct(trial_id(rep), rep, reason, tuple(members)) for rep, reason, _, members in groups]
