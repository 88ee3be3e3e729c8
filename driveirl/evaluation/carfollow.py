"""Closed-loop car-following replay on real human data (``driveirl eval-cf``); no SUMO.

For every NGSIM I-80 pair (``driveirl.learning.data.ngsim``) a straight single-lane scene is built along
+x: the ego starts as the real follower (position, speed and acceleration at the pair's first
sample) and the real leader is replayed from the data as the only road user. The planner
replans at 10 Hz over the whole pair, with the planner's history (``api.history_of``, 1 s by default) in its ``PlannerInput``, and the ego
**follows its plan exactly**: after each 0.1 s step the ego takes the plan's state at t + 0.1 s
(linear interpolation of x, y, yaw, v, a). This is a 1-D car-following replay without any
vehicle model or tracking controller (those live in the SUMO harness, cosim/closed_loop/ego.py), so the
figures grade the planner's longitudinal decisions only.

Frame and geometry: map x = data x - (x_follower[0] - 50 m), y = 0 on the lane centre; NGSIM x
is the front bumper, the boxes are centred at front - length / 2 (follower 4.5 m long unless
the pair says otherwise, both 1.8 m wide); spacing = x_leader - x_follower (front to front),
net gap = spacing - leader_length. The lane's speed limit is 65 mph (29.06 m/s, the freeway);
``idm`` takes it as its desired speed, ``idm_ngsim`` uses its own 35 m/s.

Per pair: spacing RMSE [m] and speed RMSE [m/s] of the simulated follower against the real one
over every sample (the first included, where both agree), collision-free (net gap > 0 at every
sample), the minimum net gap [m] and the mean lag [m] (real minus simulated follower position
= simulated minus real net gap; > 0 when the simulated follower hangs back). The run goes on after a collision (the ego drives through
the leader), so the RMSEs of a colliding pair are still defined but are large.
"""
from __future__ import annotations

import argparse
import collections
import dataclasses
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from driveirl.api import (AgentKind, Agents, EgoState, Lane, MapContext, PlannerInput, Route,
                          Trajectory, history_of)
from driveirl.argtypes import int_at_least, json_object
from driveirl.learning.data.ngsim import Pair, load_pairs, select_split

DT_S = 0.1  # [s] replanning and replay step (the data's 10 Hz)
SPEED_LIMIT_MPS = 65 * 0.44704  # [m/s] 65 mph, the freeway's limit
WIDTH_M = 1.8  # [m] both vehicles
LANE_WIDTH_M = 3.7  # [m] a US freeway lane
ROUTE_BEHIND_M = 50.0  # [m] route before the follower's start
ROUTE_AHEAD_M = 400.0  # [m] route beyond the leader's last position (plans reach ~8 s ahead)
LANE_ID = "ngsim_lane"
# [m/s] bands of the human follower's mean speed for the stratified figures: congestion, the
# Strip's 35 mph, arterials up to 50 mph, the freeway
SPEED_BANDS_MPS = (0.0, 10.0, 16.0, 22.0, math.inf)
REFERENCE_EXTEND_S = 10.0  # [s] the oracle's reference beyond the pair's end (past any plan horizon)


@dataclass(frozen=True)
class PairResult:
    pair_id: str
    n_steps: int
    duration_s: float
    spacing_rmse_m: float
    speed_rmse_mps: float
    collision_free: bool
    min_gap_m: float  # [m] minimum net gap of the simulated follower
    first_collision_t_s: float | None  # [s] since the pair's start, None when collision-free
    real_min_gap_m: float  # [m] the human follower's minimum net gap
    mean_plan_ms: float | None  # [ms] None on the vectorised IDM path (no plan() calls)
    statuses: dict = field(default_factory=dict)  # plan status -> count
    # [m] mean over samples of (real follower x - simulated follower x) = simulated net gap - real
    # net gap: > 0 when the simulated follower stays behind the human (lags), < 0 when it is ahead
    mean_lag_m: float = float("nan")
    real_mean_speed_mps: float = float("nan")  # [m/s] the human follower's mean speed (its speed band)
    # time series (not in the JSON): simulated follower front x [m, data frame] and speed [m/s]
    x_sim: np.ndarray | None = None
    v_sim: np.ndarray | None = None
    # the simulated ego's EgoState at every sample (map frame of :func:`scene`; not in the JSON)
    ego_states: tuple | None = None

    def to_json(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k not in ("x_sim", "v_sim", "ego_states")}


def scene(pair: Pair, speed_limit_mps: float = SPEED_LIMIT_MPS):
    """(origin [m], MapContext, Route) of the straight single-lane road of ``pair``."""
    origin = float(pair.x_follower[0]) - ROUTE_BEHIND_M
    length = float(pair.x_leader.max()) - origin + ROUTE_AHEAD_M
    xs = np.arange(0.0, math.ceil(length) + 1.0, 1.0)
    centre = np.stack([xs, np.zeros_like(xs)], axis=1)
    lane = Lane(id=LANE_ID, centerline=centre, width=LANE_WIDTH_M, speed_limit=speed_limit_mps)
    ctx = MapContext(lanes=(lane,), lane_index={LANE_ID: 0})
    route = Route(lane_ids=(LANE_ID,), centerline=centre, s=xs.copy(),
                  speed_limit=np.full(xs.shape, speed_limit_mps))
    return origin, ctx, route


def _leader_agents(pair: Pair, k: int, origin: float) -> Agents:
    length = float(pair.leader_length[k])
    cx = float(pair.x_leader[k]) - origin - length / 2.0
    return Agents(ids=("leader",), kind=np.array([AgentKind.VEHICLE], np.int8), xy=np.array([[cx, 0.0]]),
                  yaw=np.zeros(1), v=np.array([max(float(pair.v_leader[k]), 0.0)]),
                  a=np.array([float(pair.a_leader[k])]), length=np.array([length]), width=np.array([WIDTH_M]),
                  lane=np.zeros(1, np.int32), lane_s=np.array([cx]), valid=np.ones(1, bool))


def follow_plan(ego: EgoState, traj: Trajectory, t_next: float) -> EgoState:
    """The ego state at ``t_next`` on the plan (interpolated; beyond its end: constant speed)."""
    t = np.asarray(traj.t, float)
    if len(t) >= 2 and t[0] - 1e-9 <= t_next <= t[-1] + 1e-9:
        x = float(np.interp(t_next, t, traj.x))
        y = float(np.interp(t_next, t, traj.y))
        yaw = float(np.interp(t_next, t, np.unwrap(traj.yaw)))
        v = float(np.interp(t_next, t, traj.v))
        a = float(np.interp(t_next, t, traj.a))
    else:  # a one-sample or too short plan: hold its last state's speed and heading
        k = len(t) - 1
        tau = t_next - float(t[k])
        yaw, v, a = float(traj.yaw[k]), float(traj.v[k]), 0.0
        x = float(traj.x[k]) + math.cos(yaw) * v * tau
        y = float(traj.y[k]) + math.sin(yaw) * v * tau
    yaw = (yaw + math.pi) % (2.0 * math.pi) - math.pi
    return EgoState(t=t_next, x=x, y=y, yaw=yaw, v=max(v, 0.0), a=a, steering=0.0,
                    length=ego.length, width=ego.width)


def replay_pair(pair: Pair, planner, speed_limit_mps: float = SPEED_LIMIT_MPS,
                keep_series: bool = False, keep_states: bool = False) -> PairResult:
    """Drive ``planner`` as the follower of ``pair`` in closed loop; see the module doc.
    ``keep_series``: keep the front-x / speed series; ``keep_states``: keep every EgoState
    (the rollouts of the trainer's ``rollout_aug``)."""
    origin, ctx, route = scene(pair, speed_limit_mps)
    n = pair.n
    lf = float(pair.follower_length)
    ego = EgoState(t=0.0, x=float(pair.x_follower[0]) - origin - lf / 2.0, y=0.0, yaw=0.0,
                   v=max(float(pair.v_follower[0]), 0.0), a=float(pair.a_follower[0]), steering=0.0,
                   length=lf, width=WIDTH_M)
    planner.reset(ctx, route)
    if hasattr(planner, "set_reference"):  # the expert-projection oracle: the real follower's path,
        # continued at its last speed past the pair's end (held there, it would read as a stop)
        ext = np.arange(1, int(round(REFERENCE_EXTEND_S / DT_S)) + 1) * DT_S
        t_ref = np.r_[np.arange(n) * DT_S, (n - 1) * DT_S + ext]
        x_ref = np.r_[pair.x_follower, pair.x_follower[-1] + max(float(pair.v_follower[-1]), 0.0) * ext]
        planner.set_reference(t_ref, np.stack([x_ref - origin - lf / 2.0, np.zeros(len(t_ref))], -1))
    hist: collections.deque = collections.deque(maxlen=int(round(history_of(planner) / DT_S)))
    x_front = np.empty(n)
    v_sim = np.empty(n)
    plan_ms = []
    statuses: dict[str, int] = {}
    states = []
    for k in range(n):
        states.append(ego)
        # the ego's progress along +x (the road is straight; lateral drift does not count)
        x_front[k] = ego.x + math.cos(ego.yaw) * lf / 2.0 + origin
        v_sim[k] = ego.v
        if k == n - 1:
            break
        agents = _leader_agents(pair, k, origin)
        inp = PlannerInput(step=k, t=k * DT_S, ego=ego, agents=agents, map=ctx, route=route,
                           ego_history=tuple(h[0] for h in hist), agents_history=tuple(h[1] for h in hist))
        t0 = time.perf_counter()
        res = planner.plan(inp)
        plan_ms.append((time.perf_counter() - t0) * 1e3)
        st = res.status.value if hasattr(res.status, "value") else str(res.status)
        statuses[st] = statuses.get(st, 0) + 1
        hist.append((ego, agents))
        ego = follow_plan(ego, res.trajectory, (k + 1) * DT_S)
    gap = pair.x_leader - x_front - pair.leader_length
    hit = np.flatnonzero(gap <= 0.0)
    return PairResult(
        pair_id=pair.pair_id, n_steps=n, duration_s=pair.duration_s,
        spacing_rmse_m=float(np.sqrt(np.mean((x_front - pair.x_follower) ** 2))),
        speed_rmse_mps=float(np.sqrt(np.mean((v_sim - pair.v_follower) ** 2))),
        collision_free=bool(hit.size == 0), min_gap_m=float(gap.min()),
        first_collision_t_s=float(hit[0] * DT_S) if hit.size else None,
        real_min_gap_m=float(pair.net_gap.min()), mean_plan_ms=float(np.mean(plan_ms)) if plan_ms else 0.0,
        statuses=statuses, mean_lag_m=float(np.mean(pair.x_follower - x_front)),
        real_mean_speed_mps=float(np.mean(pair.v_follower)),
        x_sim=x_front if keep_series else None, v_sim=v_sim if keep_series else None,
        ego_states=tuple(states) if keep_states else None)


def _idm_fast_ok(planner) -> bool:
    """The vectorised path reproduces IDMPlanner exactly (tests/test_carfollow.py checks it)."""
    from driveirl.baselines.idm import IDMPlanner

    return type(planner) is IDMPlanner and abs(planner.p.step_s - DT_S) < 1e-12 and planner.p.horizon_s >= DT_S


def replay_idm_batch(pairs: list[Pair], planner, speed_limit_mps: float = SPEED_LIMIT_MPS) -> list[PairResult]:
    """``replay_pair`` for an ``IDMPlanner``, vectorised over pairs (all pairs in lock step).

    The ego follows the plan's state at t + 0.1 s, which for IDMPlanner (step 0.1 s) is its
    first integration step: acc = max(IDM(v, v0, gap, v - v_lead), -8) (0 when stopped and
    braking), v' = max(0, v + acc dt), s' = s + (v + v') dt / 2, with the same leader test
    (on the lane, centre ahead of the ego's centre and within ``lookahead_m``) and the free-road
    term when there is none. The reported acceleration is the plan's a at t + 0.1 s."""
    from driveirl.baselines.idm import idm_accel

    p = planner.p
    dt = DT_S
    m = len(pairs)
    n = np.array([q.n for q in pairs])
    nmax = int(n.max())
    lf = np.array([float(q.follower_length) for q in pairs])

    def pad(attr):
        out = np.full((m, nmax), np.nan)
        for i, q in enumerate(pairs):
            out[i, : q.n] = getattr(q, attr)
        return out

    xl, vl, ll = pad("x_leader"), np.maximum(pad("v_leader"), 0.0), pad("leader_length")
    v0 = p.target_speed_mps if p.target_speed_mps is not None else speed_limit_mps

    def accel(v, gap, v_lead):
        has = np.isfinite(gap)
        free = p.accel_mps2 * (1.0 - (v / max(v0, 0.1)) ** p.delta)
        acc = np.where(has, idm_accel(v, v0, np.where(has, gap, 1.0), v - v_lead, p), free)
        acc = np.maximum(acc, -8.0)
        return np.where((v <= 0.0) & (acc < 0.0), 0.0, acc)

    xf = np.array([float(q.x_follower[0]) for q in pairs])  # front bumper, data frame
    v = np.array([max(float(q.v_follower[0]), 0.0) for q in pairs])
    x_front = np.full((m, nmax), np.nan)
    v_sim = np.full((m, nmax), np.nan)
    for k in range(nmax):
        x_front[:, k], v_sim[:, k] = xf, v
        if k == nmax - 1:
            break
        cl = xl[:, k] - ll[:, k] / 2.0  # leader centre
        ce = xf - lf / 2.0  # ego centre
        ahead = (cl > ce) & (cl < ce + p.lookahead_m)
        gap = np.where(ahead, cl - ce - (lf + ll[:, k]) / 2.0, np.inf)
        vlk = np.where(ahead, vl[:, k], 0.0)
        acc = accel(v, gap, vlk)
        v1 = np.maximum(0.0, v + acc * dt)
        xf = xf + 0.5 * (v + v1) * dt
        v = v1
        v = np.where(np.isnan(xl[:, k + 1]), np.nan, v)  # finished pairs
    out = []
    for i, q in enumerate(pairs):
        xs, vs = x_front[i, : q.n], v_sim[i, : q.n]
        gapn = q.x_leader - xs - q.leader_length
        hit = np.flatnonzero(gapn <= 0.0)
        out.append(PairResult(
            pair_id=q.pair_id, n_steps=q.n, duration_s=q.duration_s,
            spacing_rmse_m=float(np.sqrt(np.mean((xs - q.x_follower) ** 2))),
            speed_rmse_mps=float(np.sqrt(np.mean((vs - q.v_follower) ** 2))),
            collision_free=bool(hit.size == 0), min_gap_m=float(gapn.min()),
            first_collision_t_s=float(hit[0] * DT_S) if hit.size else None,
            real_min_gap_m=float(q.net_gap.min()), mean_plan_ms=None,
            statuses={"nominal": q.n - 1}, mean_lag_m=float(np.mean(q.x_follower - xs)),
            real_mean_speed_mps=float(np.mean(q.v_follower)),
            x_sim=xs.copy(), v_sim=vs.copy()))
    return out


def _worker(args) -> list[PairResult]:
    planner_name, options, pairs, speed_limit = args
    from driveirl.registry import make_planner
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the parent already showed construction warnings once
        planner = make_planner(planner_name, options)
    return [replay_pair(p, planner, speed_limit) for p in pairs]


def evaluate(pairs: list[Pair], planner_name: str = "idm", options: dict | None = None,
             workers: int = 1, speed_limit_mps: float = SPEED_LIMIT_MPS, fast: bool = True) -> dict:
    """Replay every pair with ``planner_name`` (reset per pair); the summary dict (JSON-ready).
    The figures do not depend on ``workers`` (each pair is independent). ``fast``: an exact
    ``IDMPlanner`` (idm, idm_ngsim) runs vectorised over pairs (:func:`replay_idm_batch`)."""
    from driveirl.registry import make_planner

    wall0 = time.perf_counter()
    planner = make_planner(planner_name, options)  # fails fast on a bad name, warns once
    if fast and _idm_fast_ok(planner):
        results = [dataclasses.replace(r, x_sim=None, v_sim=None)
                   for r in replay_idm_batch(pairs, planner, speed_limit_mps)]
    elif workers <= 1 or len(pairs) <= 1:
        results = [replay_pair(p, planner, speed_limit_mps) for p in pairs]
    else:
        import concurrent.futures as cf
        import multiprocessing as mp

        chunks = [pairs[i::workers] for i in range(workers)]
        with cf.ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as ex:
            parts = list(ex.map(_worker, [(planner_name, options, c, speed_limit_mps) for c in chunks]))
        by_id = {r.pair_id: r for part in parts for r in part}
        results = [by_id[p.pair_id] for p in pairs]
    return summarize(results, planner_name, options, time.perf_counter() - wall0)


def speed_bands(results: list[PairResult]) -> list[dict]:
    """The headline figures per speed band of the human follower's mean speed
    (:data:`SPEED_BANDS_MPS`, lower bound inclusive); empty bands are left out."""
    out = []
    for lo, hi in zip(SPEED_BANDS_MPS[:-1], SPEED_BANDS_MPS[1:]):
        rs = [r for r in results if lo <= r.real_mean_speed_mps < hi]
        if rs:
            out.append({"band_mps": [lo, hi if math.isfinite(hi) else None], "n_pairs": len(rs),
                        "spacing_rmse_mean_m": float(np.mean([r.spacing_rmse_m for r in rs])),
                        "speed_rmse_mean_mps": float(np.mean([r.speed_rmse_mps for r in rs])),
                        "collision_free_frac": float(np.mean([r.collision_free for r in rs])),
                        "lag_mean_m": float(np.mean([r.mean_lag_m for r in rs]))})
    return out


def summarize(results: list[PairResult], planner_name: str, options: dict | None, wall_s: float) -> dict:
    n = len(results)
    mean = (lambda xs: float(np.mean(xs)) if n else float("nan"))
    return {
        "planner": planner_name,
        "planner_options": dict(options or {}),
        "n_pairs": n,
        "spacing_rmse_mean_m": mean([r.spacing_rmse_m for r in results]),
        "speed_rmse_mean_mps": mean([r.speed_rmse_mps for r in results]),
        "collision_free_frac": mean([float(r.collision_free) for r in results]),
        "min_gap_m": float(min(r.min_gap_m for r in results)) if n else float("nan"),
        "spacing_rmse_median_m": float(np.median([r.spacing_rmse_m for r in results])) if n else float("nan"),
        "lag_mean_m": mean([r.mean_lag_m for r in results]),
        "mean_plan_ms": (mean([r.mean_plan_ms for r in results])
                         if n and all(r.mean_plan_ms is not None for r in results) else None),
        "vectorised": bool(n) and all(r.mean_plan_ms is None for r in results),
        "speed_bands": speed_bands(results),
        "wall_s": round(wall_s, 2),
        "protocol": ("closed-loop replay at 10 Hz behind the recorded leader; the ego follows its "
                     "plan exactly (state at t+0.1 s), no vehicle model; RMSE over every sample"),
        "per_pair": [r.to_json() for r in results],
    }


def format_summary(s: dict) -> str:
    lines = [f"eval-cf  planner={s['planner']}  pairs={s['n_pairs']}  split={s.get('split', 'all')}",
             f"  spacing RMSE mean   {s['spacing_rmse_mean_m']:.3f} m  (median {s['spacing_rmse_median_m']:.3f} m)",
             f"  speed RMSE mean     {s['speed_rmse_mean_mps']:.3f} m/s",
             f"  collision-free      {s['collision_free_frac'] * 100:.1f} %",
             f"  min net gap         {s['min_gap_m']:.3f} m",
             f"  mean lag            {s['lag_mean_m']:+.3f} m  (simulated minus real net gap; > 0: behind the human)",
             ("  plan time mean      (vectorised IDM path)" if s["mean_plan_ms"] is None
              else f"  plan time mean      {s['mean_plan_ms']:.3f} ms") + f"   wall {s['wall_s']:.1f} s"]
    for b in s.get("speed_bands", []):
        hi = "+" if b["band_mps"][1] is None else f"-{b['band_mps'][1]:g}"
        lines.append(f"  human {b['band_mps'][0]:g}{hi} m/s  {b['n_pairs']:3d} pairs: spacing RMSE "
                     f"{b['spacing_rmse_mean_m']:.3f} m, speed RMSE {b['speed_rmse_mean_mps']:.3f} m/s, "
                     f"lag {b['lag_mean_m']:+.2f} m, collision-free {b['collision_free_frac'] * 100:.0f} %")
    return "\n".join(lines)


# --- command line (wired into `driveirl` by driveirl/cli.py) ---------------------------------
def add_eval_cf_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``eval-cf`` on an argparse sub-parsers object; sets ``func`` to :func:`main_eval_cf`."""
    p = subparsers.add_parser(
        "eval-cf", help="closed-loop car-following replay on the NGSIM I-80 pairs (spacing / speed RMSE)",
        description="Replay each NGSIM pair with the planner as the follower behind the recorded leader; "
                    "the ego follows its plan exactly (1-D replay, no vehicle model).")
    p.add_argument("--pairs", default=None,
                   help="the vendored folder (default: driveirl/learning/data/ngsim_i80), a pairs.npz, "
                        "or a folder in the original format (manifest.csv + CSVs in feet)")
    p.add_argument("--planner", default="idm",
                   help="idm | idm_ngsim | constant_speed | driveirl | module:Class (default idm)")
    p.add_argument("--planner-options", type=json_object, default=None, help="planner options as a JSON object")
    p.add_argument("--split", choices=("all", "train", "val", "irl-train", "irl-val", "irl-test"), default="all",
                   help="which pairs: train/val = split_pairs (80/20 by pair-id hash), irl-* = the DriveIRL trainer's 3:1:1 split (default all)")
    p.add_argument("--split-seed", type=int, default=0, help="seed of the split (default 0)")
    p.add_argument("--val-frac", type=float, default=0.2, help="validation fraction (default 0.2)")
    p.add_argument("--limit", type=int_at_least(1), default=None, help="only the first N pairs of the split")
    p.add_argument("--workers", type=int_at_least(1), default=1, help="processes (default 1; results do not depend on it)")
    p.add_argument("--no-fast", action="store_true",
                   help="call IDMPlanner.plan() step by step instead of the exact vectorised IDM path")
    p.add_argument("--out", default=None, help="write the JSON report here")
    p.set_defaults(func=main_eval_cf)
    return p


def main_eval_cf(args) -> int:
    """Run ``eval-cf``; 0 on success, 2 on bad input (one line on stderr)."""
    from driveirl.registry import PlannerLoadError

    try:
        options = args.planner_options or {}
        pairs = select_split(load_pairs(args.pairs), args.split, seed=args.split_seed, val_frac=args.val_frac)
        if args.limit is not None:
            pairs = pairs[: args.limit]
        if not pairs:
            raise ValueError("no pairs selected")
        from driveirl.registry import make_planner
        make_planner(args.planner, options)  # a bad name or options: exit 2 before any work
    except (PlannerLoadError, FileNotFoundError, ValueError) as err:
        print(f"driveirl eval-cf: error: {err}", file=sys.stderr)
        return 2
    summary = evaluate(pairs, args.planner, options, workers=args.workers, fast=not args.no_fast)
    summary = {**summary, "pairs_source": str(args.pairs or "vendored"), "split": args.split,
               "split_seed": args.split_seed, "val_frac": args.val_frac}
    print(format_summary(summary))
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(summary, indent=1) + "\n")
        print(f"wrote {out}")
    return 0
