"""Expert demonstrations shared by every source (SUMO expert drives, NGSIM human followers).

A :class:`Demonstration` is one training window: the scene the planner would have seen at
``t0`` (a ``PlannerInput`` with 1 s of history at 10 Hz, or a feature config's ``history_needed_s``), the expert's actual future from t0
(10 s at 0.1 s, index 0 = t0) and the paper's scenario tags (appendix "Scenario tags").

Both sources go through the same code: a ``RunLog`` (written by ``cosim/closed_loop/runner.py`` for SUMO;
built by :func:`ngsim_log` from an NGSIM pair) -> :func:`windows` -> Demonstrations.
:func:`scene_at` rebuilds a planner input from a log step: agents (lanes, accelerations),
the signals ahead (``api.Signal`` with ``route_s``) and the ``Route`` from the log's arrays.
Nothing here imports SUMO or cosim.

Windows. A window at step k needs 1 s of past (k - 10 sub-steps) and 10 s of future inside the
log, and every step of [k - 1 s, k + 10 s] must be driven by the expert (``MODE_EXPERT``);
window starts are every ``stride_s`` [s] from the first admissible step.

Tags (computed over the whole 11 s window, 1 s past + 10 s future, the paper's 11-second
scenario; not mutually exclusive):

* ``straight``: |heading change initial -> final| < 0.1 rad;
* ``left`` / ``right``: heading change > pi/3 (left, counter-clockwise) or < -pi/3 (right);
* ``stopped``: the ego did not move: its maximum speed over the window < 0.3 m/s;
* ``slow``: the MEAN ego speed over the window < 2.64 m/s (so stopped windows are also slow);
* ``intersection``: at some step the ego centre lies on a junction-internal lane
  (``Lane.is_junction``, within half the lane width of its centreline). ``junctions`` may
  restrict this to the internal lanes of named junctions (SUMO ids ``:<junction>_<i>_<j>``):
  on ``strip`` the recorder passes the four signalised intersections, since lane splits
  (pocket starts, hotel driveways) are SUMO junctions too but not intersections. NGSIM: never;
* ``close``: at some step with ego speed > 0.5 m/s the time gap = bumper gap to the vehicle
  ahead / ego speed < 1.7 s;
* ``asv`` (approaching stopped vehicle): at some step the vehicle ahead is stopped
  (< 0.5 m/s), the ego moves (> 0.5 m/s) towards it and the bumper gap is < 10 m.

"The vehicle ahead" (tags only): the nearest valid *vehicle* whose centre is ahead of the ego
centre in the ego frame and whose box overlaps the ego's lane corridor (|lateral| < ego width / 2
+ its width / 2 + 0.3 m ... at most 1.6 m beside the centre line: half a 3.2 m lane), within
100 m; gap = longitudinal distance - half lengths.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from driveirl.api import (DEFAULT_HISTORY_S, AgentKind, Agents, EgoState, Lane, MapContext,
                          PlannerInput, Route, Signal, Trajectory)
from driveirl.geometry import interpolate_polyline, wrap_angle
from driveirl.runlog import MODE_EXPERT, RunLog

TAGS = ("straight", "right", "left", "stopped", "slow", "intersection", "close", "asv")

HISTORY_S = DEFAULT_HISTORY_S  # [s] past given to the planner (a config's history_needed_s: more)
HISTORY_DT = 0.1  # [s] 10 Hz
FUTURE_S = 10.0  # [s] expert future
# tag thresholds (paper appendix)
STRAIGHT_RAD = 0.1
TURN_RAD = math.pi / 3.0
SLOW_MPS = 2.64
STOPPED_MPS = 0.3
CLOSE_TIME_GAP_S = 1.7
ASV_GAP_M = 10.0
MOVING_MPS = 0.5
LEAD_RANGE_M = 100.0


@dataclass(frozen=True)
class Demonstration:
    """One training window."""

    source: str  # 'sumo_expert' | 'ngsim'
    scenario_id: str  # split key: recorded scenario (run) id, or NGSIM pair id
    t0: float  # [s] log time of the window start
    scene: PlannerInput  # what the planner sees at t0 (1 s history at 10 Hz)
    expert: Trajectory  # the expert's future, 10 s at 0.1 s, index 0 = t0
    tags: tuple[str, ...]  # subset of TAGS, in TAGS order
    k0: int = 0  # log step of t0
    run_id: str = ""  # log the window comes from


# ------------------------------------------------------------------------------ scenes

def route_of(log: RunLog) -> Route:
    return Route(lane_ids=tuple(str(s) for s in log.route_lane_ids),
                 centerline=np.asarray(log.route_xy, float), s=np.asarray(log.route_s, float),
                 speed_limit=np.asarray(log.route_speed_limit, float))


def ego_at(log: RunLog, k: int) -> EgoState:
    return EgoState(t=float(log.t[k]), x=float(log.ego_xy[k, 0]), y=float(log.ego_xy[k, 1]),
                    yaw=float(log.ego_yaw[k]), v=max(float(log.ego_v[k]), 0.0),
                    a=float(log.ego_a[k]), steering=float(log.ego_steer[k]),
                    length=float(log.ego_length), width=float(log.ego_width))


def agents_at(log: RunLog, k: int) -> Agents:
    uid = np.asarray(log.agents_uid[k])
    valid = np.asarray(log.agents_valid[k], bool) & (uid >= 0)
    names = log.agent_names
    ids = tuple(str(names[u]) if ok else "" for u, ok in zip(uid, valid))
    return Agents(ids=ids, kind=np.asarray(log.agents_kind[k], np.int8),
                  xy=np.asarray(log.agents_xy[k], float), yaw=np.asarray(log.agents_yaw[k], float),
                  v=np.asarray(log.agents_v[k], float), a=np.asarray(log.agents_a[k], float),
                  length=np.asarray(log.agents_length[k], float),
                  width=np.asarray(log.agents_width[k], float),
                  lane=np.asarray(log.agents_lane[k], np.int32),
                  lane_s=np.asarray(log.agents_lane_s[k], float), valid=valid)


def signals_at(log: RunLog, k: int, route: Route) -> tuple[Signal, ...]:
    out = []
    for s, st, tls in zip(log.signal_route_s[k], log.signal_state[k], log.signal_tls[k]):
        if not np.isfinite(s) or not str(st):
            continue
        # the route's heading at the line, as the harness gives it (cosim/closed_loop/runner.py): without
        # it the prediction drops the line, so red lights were no obstacle in training
        xy, yaw = interpolate_polyline(route.centerline, route.s, np.array(float(s)))
        out.append(Signal(tls_id=str(tls), stop_xy=np.asarray(xy, float), state=str(st), route_s=float(s),
                          yaw=float(yaw)))
    return tuple(out)


def _sub(log: RunLog) -> int:
    """Log steps per 0.1 s history / future sample."""
    return max(int(round(HISTORY_DT / float(log.dt))), 1)


def scene_at(log: RunLog, k: int, ctx: MapContext, route: Route | None = None,
             history_s: float = HISTORY_S) -> PlannerInput:
    """The planner input at log step k (history: the 1 s before k at 10 Hz, oldest first,
    the current step excluded, clipped at the start of the log)."""
    route = route if route is not None else route_of(log)
    sub = _sub(log)
    n_hist = int(round(history_s / HISTORY_DT))
    ks = [k - i * sub for i in range(n_hist, 0, -1) if k - i * sub >= 0]
    return PlannerInput(
        step=int(k), t=float(log.t[k]), ego=ego_at(log, k), agents=agents_at(log, k),
        map=replace(ctx, signals=signals_at(log, k, route)), route=route,
        ego_history=tuple(ego_at(log, j) for j in ks),
        agents_history=tuple(agents_at(log, j) for j in ks))


def expert_future(log: RunLog, k: int, future_s: float = FUTURE_S) -> Trajectory:
    sub = _sub(log)
    n = int(round(future_s / HISTORY_DT))
    idx = k + sub * np.arange(n + 1)
    return Trajectory(t=np.asarray(log.t[idx], float), x=np.asarray(log.ego_xy[idx, 0], float),
                      y=np.asarray(log.ego_xy[idx, 1], float),
                      yaw=np.asarray(log.ego_yaw[idx], float),
                      v=np.asarray(log.ego_v[idx], float), a=np.asarray(log.ego_a[idx], float))


# ------------------------------------------------------------------------------ tags

def lead_vehicle(log: RunLog) -> tuple[np.ndarray, np.ndarray]:
    """Bumper gap [m] (inf when none within 100 m) and speed [m/s] of the vehicle ahead at
    every log step (see the module docstring)."""
    exy = np.asarray(log.ego_xy, float)
    c, s = np.cos(log.ego_yaw)[:, None], np.sin(log.ego_yaw)[:, None]
    d = np.asarray(log.agents_xy, float) - exy[:, None, :]
    lon = c * d[..., 0] + s * d[..., 1]
    lat = -s * d[..., 0] + c * d[..., 1]
    ok = (np.asarray(log.agents_valid, bool) & (np.asarray(log.agents_uid) >= 0)
          & (np.asarray(log.agents_kind) == AgentKind.VEHICLE))
    half_corridor = np.minimum(0.5 * float(log.ego_width) + 0.5 * np.asarray(log.agents_width) + 0.3, 1.6)
    gap = lon - 0.5 * float(log.ego_length) - 0.5 * np.asarray(log.agents_length)
    ok &= (lon > 0.0) & (np.abs(lat) < half_corridor) & (gap < LEAD_RANGE_M)
    g = np.where(ok, gap, np.inf)
    if g.shape[1] == 0:
        return np.full(log.n_steps, np.inf), np.zeros(log.n_steps)
    j = np.argmin(g, axis=1)
    rows = np.arange(g.shape[0])
    return g[rows, j], np.where(np.isfinite(g[rows, j]), np.asarray(log.agents_v)[rows, j], 0.0)


def junction_of(lane_id: str) -> str:
    """SUMO internal lane ':<junction>_<edge index>_<lane index>' -> '<junction>'."""
    return lane_id[1:].rsplit("_", 2)[0] if lane_id.startswith(":") else ""


def in_junction(xy: np.ndarray, ctx: MapContext, junctions=None) -> np.ndarray:
    """(T,) bool: the point lies within half a lane width of a junction-internal lane."""
    lanes = [ln for ln in ctx.lanes if ln.is_junction
             and (junctions is None or junction_of(ln.id) in junctions)]
    xy = np.asarray(xy, float).reshape(-1, 2)
    out = np.zeros(len(xy), bool)
    if not lanes or not len(xy):
        return out
    a = np.concatenate([ln.centerline[:-1] for ln in lanes])
    b = np.concatenate([ln.centerline[1:] for ln in lanes])
    hw = np.concatenate([np.full(len(ln.centerline) - 1, 0.5 * ln.width) for ln in lanes])
    lo, hi = np.minimum(a, b).min(0) - 5.0, np.maximum(a, b).max(0) + 5.0
    near = np.all((xy >= lo) & (xy <= hi), axis=1)
    idx = np.flatnonzero(near)
    for i0 in range(0, idx.size, 256):
        p = xy[idx[i0:i0 + 256]][:, None, :]
        ab = b - a
        L2 = np.maximum((ab ** 2).sum(-1), 1e-12)
        u = np.clip(((p - a) * ab).sum(-1) / L2, 0.0, 1.0)
        dist = np.linalg.norm(p - (a + u[..., None] * ab), axis=-1)
        out[idx[i0:i0 + 256]] = np.any(dist <= hw, axis=1)
    return out


def compute_tags(yaw: np.ndarray, v: np.ndarray, gap: np.ndarray, v_lead: np.ndarray,
                 junction: np.ndarray | None = None) -> tuple[str, ...]:
    """The paper's tags of one window from per-step arrays (see the module docstring)."""
    yaw, v = np.asarray(yaw, float), np.maximum(np.asarray(v, float), 0.0)
    gap, v_lead = np.asarray(gap, float), np.asarray(v_lead, float)
    dh = float(wrap_angle(yaw[-1] - yaw[0]))
    tags = set()
    if abs(dh) < STRAIGHT_RAD:
        tags.add("straight")
    if dh > TURN_RAD:
        tags.add("left")
    if dh < -TURN_RAD:
        tags.add("right")
    if v.max() < STOPPED_MPS:
        tags.add("stopped")
    if v.mean() < SLOW_MPS:
        tags.add("slow")
    if junction is not None and np.any(junction):
        tags.add("intersection")
    moving = v > MOVING_MPS
    fin = np.isfinite(gap)
    with np.errstate(divide="ignore", invalid="ignore"):
        tgap = np.where(moving & fin, gap / np.maximum(v, 1e-9), np.inf)
    if np.any(tgap < CLOSE_TIME_GAP_S):
        tags.add("close")
    if np.any(fin & moving & (v_lead < MOVING_MPS) & (v > v_lead) & (gap < ASV_GAP_M)):
        tags.add("asv")
    return tuple(t for t in TAGS if t in tags)


# ------------------------------------------------------------------------------ windows

def window_starts(log: RunLog, stride_s: float = 0.5, history_s: float = HISTORY_S,
                  future_s: float = FUTURE_S, expert_only: bool = True) -> list[int]:
    """Log steps k with 1 s of past and 10 s of future inside the log, all driven by the
    expert (when ``expert_only``), every ``stride_s`` from the first admissible step."""
    sub = _sub(log)
    past = int(round(history_s / HISTORY_DT)) * sub
    fut = int(round(future_s / HISTORY_DT)) * sub
    n = log.n_steps
    if n < past + fut + 1:
        return []
    expert = np.asarray(log.ego_mode) == MODE_EXPERT if expert_only else np.ones(n, bool)
    # bad[i] = number of non-expert steps in [0, i)
    bad = np.concatenate([[0], np.cumsum(~expert)])
    stride = max(int(round(stride_s / float(log.dt))), 1)
    ks = []
    next_ok = 0
    for k in range(past, n - fut):
        if k < next_ok:
            continue
        if bad[k + fut + 1] - bad[k - past] == 0:
            ks.append(k)
            next_ok = k + stride
    return ks


def windows(log: RunLog, ctx: MapContext, stride_s: float = 0.5, source: str = "sumo_expert",
            scenario_id: str = "", run_id: str = "", junctions=None,
            history_s: float = HISTORY_S, future_s: float = FUTURE_S,
            expert_only: bool = True, starts: list[int] | None = None) -> list[Demonstration]:
    """Every admissible window of the log as a Demonstration (see ``window_starts``), its scene
    with ``history_s`` of past; the tags always over the paper's 11 s (1 s past, 10 s future)."""
    if not isinstance(source, str) or not source:
        raise ValueError(f"source must be a non-empty name, got {source!r}")
    ks = starts if starts is not None else window_starts(log, stride_s, history_s, future_s,
                                                         expert_only)
    if not ks:
        return []
    route = route_of(log)
    tags_all = window_tags(log, ctx, ks, junctions, HISTORY_S, future_s)
    return [Demonstration(source=source, scenario_id=scenario_id or run_id, t0=float(log.t[k]),
                          scene=scene_at(log, k, ctx, route, history_s),
                          expert=expert_future(log, k, future_s), tags=tags, k0=int(k),
                          run_id=run_id or scenario_id)
            for k, tags in zip(ks, tags_all)]


def window_tags(log: RunLog, ctx: MapContext, ks, junctions=None, history_s: float = HISTORY_S,
                future_s: float = FUTURE_S) -> list[tuple[str, ...]]:
    """Tags of the windows starting at steps ks (over [k - 1 s, k + 10 s])."""
    sub = _sub(log)
    past = int(round(history_s / HISTORY_DT)) * sub
    fut = int(round(future_s / HISTORY_DT)) * sub
    gap, vl = lead_vehicle(log)
    junc = in_junction(log.ego_xy, ctx, junctions) if any(l.is_junction for l in ctx.lanes) else None
    out = []
    for k in ks:
        sl = slice(max(k - past, 0), k + fut + 1)
        out.append(compute_tags(log.ego_yaw[sl], log.ego_v[sl], gap[sl], vl[sl],
                                None if junc is None else junc[sl]))
    return out


def tag_counts(tag_lists) -> dict[str, int]:
    out = {t: 0 for t in TAGS}
    for tags in tag_lists:
        for t in tags:
            out[t] += 1
    return out


# ------------------------------------------------------------------------------ NGSIM

NGSIM_LANE_ID = "ngsim_i80"
NGSIM_X0, NGSIM_X1 = -300.0, 1500.0  # [m] extent of the straight lane (data: 10 .. 514 m)
NGSIM_SPEED_LIMIT = 29.06  # [m/s] I-80 (65 mph)
NGSIM_LANE_WIDTH = 3.7  # [m]
NGSIM_WIDTH = 1.9  # [m] vehicle widths (not in the pairs)


def ngsim_map() -> MapContext:
    """A single straight lane along +x (y = 0), the scene of every NGSIM pair."""
    xs = np.arange(NGSIM_X0, NGSIM_X1 + 1e-9, 50.0)
    lane = Lane(id=NGSIM_LANE_ID, centerline=np.stack([xs, np.zeros_like(xs)], 1),
                width=NGSIM_LANE_WIDTH, speed_limit=NGSIM_SPEED_LIMIT)
    return MapContext(lanes=(lane,), lane_index={NGSIM_LANE_ID: 0})


def ngsim_log(pair) -> RunLog:
    """An NGSIM pair as a RunLog: the real follower is the ego (expert mode at every step), the
    real leader the only agent, on the straight lane of :func:`ngsim_map`; positions are box
    centres (front bumper - half length), yaw 0, route = the lane."""
    n = pair.n
    t = np.asarray(pair.t, float) - float(pair.t[0])
    fl = float(getattr(pair, "follower_length", 4.5))
    ex = np.asarray(pair.x_follower, float) - 0.5 * fl
    ll = np.asarray(pair.leader_length, float)
    lx = np.asarray(pair.x_leader, float) - 0.5 * ll
    rs = np.arange(0.0, NGSIM_X1 - NGSIM_X0 + 1e-9, 0.5)
    route_xy = np.stack([NGSIM_X0 + rs, np.zeros_like(rs)], 1)
    S = 1
    return RunLog(
        dt=float(np.median(np.diff(t))) if n > 1 else 0.1, t=t,
        ego_xy=np.stack([ex, np.zeros(n)], 1), ego_yaw=np.zeros(n),
        ego_v=np.maximum(np.asarray(pair.v_follower, float), 0.0),
        ego_a=np.asarray(pair.a_follower, float), ego_steer=np.zeros(n),
        ego_mode=np.full(n, MODE_EXPERT, np.int8), ego_length=fl, ego_width=NGSIM_WIDTH,
        offroad_m=np.zeros(n), speed_limit=np.full(n, NGSIM_SPEED_LIMIT),
        agents_uid=np.zeros((n, 1), np.int32), agents_kind=np.zeros((n, 1), np.int8),
        agents_xy=np.stack([lx, np.zeros(n)], 1)[:, None, :], agents_yaw=np.zeros((n, 1)),
        agents_v=np.maximum(np.asarray(pair.v_leader, float), 0.0)[:, None],
        agents_length=ll[:, None], agents_width=np.full((n, 1), NGSIM_WIDTH),
        agents_valid=np.ones((n, 1), bool), agents_a=np.asarray(pair.a_leader, float)[:, None],
        agents_lane=np.zeros((n, 1), np.int32), agents_lane_s=(lx - NGSIM_X0)[:, None],
        agent_names=np.array([f"{pair.pair_id}_leader"]),
        signal_route_s=np.full((n, S), np.nan), signal_state=np.full((n, S), "", dtype="<U1"),
        signal_tls=np.full((n, S), "", dtype="<U1"), network="ngsim_i80",
        route_xy=route_xy, route_s=rs, route_speed_limit=np.full(len(rs), NGSIM_SPEED_LIMIT),
        route_lane_ids=np.array([NGSIM_LANE_ID]), plan_xy=np.full((n, 1, 2), np.nan),
        plan_ms=np.full(n, np.nan), plan_status=np.full(n, "", dtype="<U1"))


def ngsim_demonstrations(pairs, stride_s: float = 0.5, ctx: MapContext | None = None
                         ) -> list[Demonstration]:
    """Windows of every pair (scenario_id = pair id, so splits are by pair)."""
    ctx = ctx or ngsim_map()
    out = []
    for p in pairs:
        out.extend(windows(ngsim_log(p), ctx, stride_s, source="ngsim", scenario_id=p.pair_id,
                           run_id=p.pair_id))
    return out
