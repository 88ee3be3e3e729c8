"""Latency benchmark of one DriveIRL planning step on a synthetic scene (``driveirl bench``).

Scene: a straight 3-lane road (400 m, lanes 3.5 m apart, 15.6 m/s limit), the ego on the
middle lane 0.5 m off its centreline (so every Dubins radius yields its own path) at 10 m/s,
``n_agents`` road users at seeded random positions around it (about 1 in 8 a pedestrian on
the sidewalks, the rest vehicles on the lanes, no overlaps), 1 s of ego history. The proposal
grid is 5 Dubins radii x ceil(n_proposals / 5) accelerations evenly spaced over -5 .. +1.5
m/s^2. Times the whole ``plan()`` call on ``threads`` torch threads after ``warmup`` calls;
also the first call alone (``first_call_ms``) and, before it, importing and building the planner
(``import_and_build_s``: in a fresh process, as ``driveirl bench`` is, the start-up a run pays).
``--planner NAME`` times another registered planner (e.g. ``pdm_closed``) on the same scene with
its own proposals (``--proposals`` and ``--no-safety-filter`` are DriveIRL's), in the same JSON
plus its name.
"""
from __future__ import annotations

import json
import math
import sys
import time
import warnings

import numpy as np

from driveirl.api import AgentKind, Agents, EgoState, Lane, MapContext, PlannerInput, Route
from driveirl.planning.generation import ProposalConfig
from driveirl.geometry import arc_length, resample

LANE_W = 3.5  # [m]
ROAD_L = 400.0  # [m]
V_LIMIT = 15.6  # [m/s]


def synthetic_scene(n_agents: int = 40, seed: int = 0, ego_v: float = 10.0,
                    ego_offset: float = 0.5):
    """(PlannerInput, MapContext, Route) of the benchmark scene."""
    rng = np.random.default_rng(seed)
    lanes = []
    for i, y in enumerate((-LANE_W, 0.0, LANE_W)):
        c = resample(np.array([[0.0, y], [ROAD_L, y]]), 1.0)
        lanes.append(Lane(id=f"L{i}", centerline=c, width=LANE_W, speed_limit=V_LIMIT,
                          left=f"L{i + 1}" if i < 2 else None, right=f"L{i - 1}" if i > 0 else None))
    map_ = MapContext(lanes=tuple(lanes), lane_index={l.id: k for k, l in enumerate(lanes)})
    rc = lanes[1].centerline
    route = Route(lane_ids=("L1",), centerline=rc, s=arc_length(rc),
                  speed_limit=np.full(len(rc), V_LIMIT))
    ex = 100.0
    ego = EgoState(t=10.0, x=ex, y=ego_offset, yaw=0.0, v=ego_v, a=0.0, steering=0.0)
    hist = tuple(EgoState(t=10.0 - 0.1 * k, x=ex - ego_v * 0.1 * k, y=ego_offset, yaw=0.0,
                          v=ego_v, a=0.0, steering=0.0) for k in range(10, 0, -1))

    n = n_agents
    kind = np.zeros(n, np.int8)
    xy = np.zeros((n, 2))
    yaw = np.zeros(n)
    v = np.zeros(n)
    length = np.full(n, 4.6)
    width = np.full(n, 1.9)
    lane = np.full(n, -1, np.int32)
    lane_s = np.zeros(n)
    occupied: dict[int, list[float]] = {0: [], 1: [ex], 2: []}  # keep clear of the ego
    for i in range(n):
        if i % 8 == 7:  # pedestrian on a sidewalk, walking along or across
            kind[i] = AgentKind.PEDESTRIAN
            side = rng.choice([-1.0, 1.0])
            xy[i] = [ex + rng.uniform(-30, 80), side * (1.5 * LANE_W + 1.5)]
            yaw[i] = rng.choice([0.0, np.pi, -side * np.pi / 2])
            v[i] = rng.uniform(0.5, 1.5)
            length[i], width[i] = 0.5, 0.6
            continue
        for _ in range(100):
            li = int(rng.integers(0, 3))
            x = ex + rng.uniform(-60, 120)
            if all(abs(x - o) > 8.0 for o in occupied[li]):
                break
        occupied[li].append(x)
        lane[i] = li
        xy[i] = [x, (li - 1) * LANE_W]
        lane_s[i] = x
        v[i] = rng.uniform(3.0, 15.0)
    agents = Agents(ids=tuple(f"a{i}" for i in range(n)), kind=kind, xy=xy, yaw=yaw, v=v,
                    a=np.zeros(n), length=length, width=width, lane=lane, lane_s=lane_s,
                    valid=np.ones(n, bool))
    inp = PlannerInput(step=100, t=10.0, ego=ego, agents=agents, map=map_, route=route,
                       ego_history=hist)
    return inp, map_, route


def bench_config(n_proposals: int, n_radii: int = 5) -> ProposalConfig:
    base = ProposalConfig()
    radii = base.radii[:n_radii]
    n_acc = max(1, math.ceil(n_proposals / len(radii)))
    acc = tuple(float(a) for a in np.round(np.linspace(-5.0, 1.5, n_acc), 4))
    return ProposalConfig(accelerations=acc, radii=radii)


def run_bench(n_proposals: int = 150, n_agents: int = 40, iters: int = 200, warmup: int = 20,
              threads: int = 1, seed: int = 0, safety_filter: bool = True, planner: str = "driveirl") -> dict:
    """plan() timings of ``planner`` on the synthetic scene: DriveIRL with ``n_proposals``
    proposals; another registered planner (``--planner``, e.g. pdm_closed) with its own
    proposals, ``threads`` capping BLAS threads (the rule-based planners use numpy only)."""
    inp, map_, route = synthetic_scene(n_agents, seed)
    t_import = time.perf_counter()
    if planner == "driveirl":
        from driveirl.planning.planner import DriveIRLPlanner

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            built = DriveIRLPlanner(proposal_cfg=bench_config(n_proposals),
                                    safety_filter=safety_filter, torch_threads=int(threads))
    else:
        from driveirl.planning.scoring import limit_blas_threads
        from driveirl.registry import make_planner

        limit_blas_threads(int(threads))
        built = make_planner(planner)
    built.reset(map_, route)
    t_built = time.perf_counter()
    first_ms, a, stages, res = _timed(built, inp, iters, warmup)
    out = {"planner": planner} if planner != "driveirl" else {}
    n_props = 0 if res.proposals_xy is None else int(len(res.proposals_xy))
    out.update({
        "p50_ms": round(float(np.percentile(a, 50)), 3),
        "p99_ms": round(float(np.percentile(a, 99)), 3),
        "mean_ms": round(float(a.mean()), 3),
        "first_call_ms": round(first_ms, 3),
        "import_and_build_s": round(t_built - t_import, 3),
        "n_proposals": int(res.info.get("n_proposals", n_props)),
        "n_safe": int(res.info["n_safe"]) if "n_safe" in res.info
        else int(np.sum(res.safe_mask)) if res.safe_mask is not None else n_props,
        "n_agents": int(n_agents),
        "iters": int(iters),
        "threads": int(threads),
    })
    if planner == "driveirl":
        out.update(safety_filter=bool(safety_filter), untrained=bool(res.info["untrained"]))
    out["stages_p50_ms"] = {k: round(float(np.percentile(v, 50)), 3) for k, v in stages.items()}
    return out


def _timed(planner, inp, iters: int, warmup: int):
    """(first call [ms], plan() times (iters,) [ms], per-stage times, last result)."""
    t_first = time.perf_counter()
    planner.plan(inp)
    first_ms = (time.perf_counter() - t_first) * 1e3
    for _ in range(warmup):
        planner.plan(inp)
    totals, stages, res = [], {}, None
    for _ in range(iters):
        t0 = time.perf_counter()
        res = planner.plan(inp)
        totals.append((time.perf_counter() - t0) * 1e3)
        for k, val in res.timing_ms.items():
            stages.setdefault(k, []).append(val)
    return first_ms, np.asarray(totals), stages, res


def main(args) -> int:
    from driveirl.registry import PlannerLoadError

    try:
        out = run_bench(args.proposals, args.agents, args.iters, args.warmup, args.threads,
                        args.seed, not args.no_safety_filter, getattr(args, "planner", "driveirl"))
    except PlannerLoadError as err:
        print(f"driveirl bench: {err}", file=sys.stderr)
        return 2
    print(json.dumps(out, indent=2))
    return 0
