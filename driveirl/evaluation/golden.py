"""Golden planner decisions: recorded planner inputs and the decisions a planner made on them.

A faster planner must make the same decisions (issue 19). The golden set is a list of
*sequences*, each the planning steps of one closed-loop run of a scenario family, sampled over
the run (``tools/record_golden_decisions.py`` records them with SUMO; nothing here imports it).
Replaying a sequence feeds its inputs, in order, to a fresh planner after ``reset(map, route)``,
so the planner's own state (its tracked route position) evolves the same way on every replay.
The decisions kept per input: the chosen index, the safe mask, the scores (-inf where filtered)
and the status. The same choice is the same trajectory: where proposals are duplicates (two
accelerations or radii that give the same path, bit for bit), scores equal to 1e-6 make the
index among them arbitrary, so the test accepts any index whose proposal is bit-identical.

Storage: one ``pickle`` of plain dicts, lists, tuples, numbers, strings and numpy arrays
(no classes of this project, so renaming one does not break the file), lzma-compressed. A
sequence holds its static map (lanes, crosswalks) and route once; each input its signals; road
users are pooled per sequence (the runner's history holds the very same snapshots as earlier
inputs, so each snapshot is stored once).
"""
from __future__ import annotations

import dataclasses
import lzma
import pickle
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from driveirl.api import Agents, EgoState, Lane, MapContext, PlannerInput, Route, Signal

FORMAT = "driveirl.golden/1"


def _fields(obj) -> dict:
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}


class SequenceEncoder:
    """Encodes the inputs of one run (one map, one route) into plain data."""

    def __init__(self, name: str, map_: MapContext, route: Route):
        self.name = name
        self.lanes = map_.lanes
        self.static = {
            "lanes": [_fields(lane) for lane in map_.lanes],
            "crosswalks": [np.asarray(c) for c in map_.crosswalks],
            "lane_index": dict(map_.lane_index),
            "route": _fields(route),
        }
        self._route = route
        self._pool: dict[int, int] = {}  # id(Agents) -> index into agents
        self._keep: list[Agents] = []  # holds the pooled snapshots alive (ids stay unique)
        self.agents: list[dict] = []
        self.inputs: list[dict] = []

    def _agents(self, a: Agents) -> int:
        i = self._pool.get(id(a))
        if i is None:
            i = self._pool[id(a)] = len(self.agents)
            self._keep.append(a)
            self.agents.append({k: (tuple(v) if k == "ids" else np.array(v)) for k, v in _fields(a).items()})
        return i

    def add(self, inp: PlannerInput) -> None:
        if inp.map.lanes is not self.lanes or inp.route is not self._route:
            raise ValueError(f"golden sequence {self.name}: the map's lanes or the route changed within a run")
        self.inputs.append({
            "step": int(inp.step), "t": float(inp.t), "ego": _fields(inp.ego),
            "agents": self._agents(inp.agents),
            "signals": [_fields(s) for s in inp.map.signals],
            "ego_history": [_fields(e) for e in inp.ego_history],
            "agents_history": [self._agents(a) for a in inp.agents_history],
        })

    def encoded(self) -> dict:
        return {"name": self.name, **self.static, "agents": self.agents, "inputs": self.inputs}


@dataclasses.dataclass(frozen=True)
class Sequence:
    """One decoded run: its map (without signals), route and inputs in planning order."""

    name: str
    map: MapContext
    route: Route
    inputs: tuple[PlannerInput, ...]


def decode(seq: dict) -> Sequence:
    lanes = tuple(Lane(**lane) for lane in seq["lanes"])
    base = MapContext(lanes=lanes, crosswalks=tuple(seq["crosswalks"]), lane_index=dict(seq["lane_index"]))
    route = Route(**seq["route"])
    pool = [Agents(**a) for a in seq["agents"]]
    inputs = tuple(
        PlannerInput(step=d["step"], t=d["t"], ego=EgoState(**d["ego"]), agents=pool[d["agents"]],
                     map=dataclasses.replace(base, signals=tuple(Signal(**s) for s in d["signals"])), route=route,
                     ego_history=tuple(EgoState(**e) for e in d["ego_history"]),
                     agents_history=tuple(pool[i] for i in d["agents_history"]))
        for d in seq["inputs"])
    return Sequence(seq["name"], base, route, inputs)


def decisions(planner_factory: Callable[[], object], seq: Sequence, proposals: bool = False) -> list[dict]:
    """Replay one sequence on a fresh planner: per input, {chosen, safe, scores, status}, and
    with ``proposals`` the proposals' xy (P, T, 2) [m] too (not stored in the golden file)."""
    planner = planner_factory()
    planner.reset(seq.map, seq.route)
    out = []
    for inp in seq.inputs:
        res = planner.plan(inp)
        out.append({"chosen": int(res.chosen), "status": str(getattr(res.status, "value", res.status)),
                    "safe": None if res.safe_mask is None else np.asarray(res.safe_mask, bool).copy(),
                    "scores": None if res.scores is None else np.asarray(res.scores, np.float64).copy()})
        if proposals:
            out[-1]["proposals_xy"] = res.proposals_xy
    return out


def save(path: Path, sequences: Iterable[dict], planners: dict[str, dict], results: dict[str, list]) -> None:
    """Write the golden file: encoded sequences, the planner options by config name, and per
    config name the decisions (one list per sequence)."""
    blob = {"format": FORMAT, "sequences": list(sequences), "planners": planners, "results": results}
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(path).with_suffix(".tmp")
    with lzma.open(tmp, "wb", preset=9) as f:
        pickle.dump(blob, f, protocol=5)
    tmp.replace(path)


def load(path: Path) -> dict:
    with lzma.open(path, "rb") as f:
        blob = pickle.load(f)
    if blob.get("format") != FORMAT:
        raise ValueError(f"{path}: not a golden decision file of format {FORMAT}")
    return blob
