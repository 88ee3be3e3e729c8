"""Forecasts of the other road users on the proposals' time grid.

Paper, Sec. 3.4: "We use an Intelligent Driver Model (IDM) as our prediction model for other
cars, with a conservative acceleration value to avoid assuming that stationary vehicles will
speed up. We use a constant velocity model for pedestrians and for vehicles without a nearby
lane."

* Vehicles on a mapped lane (``lane >= 0``) follow a *lane path*: their lane's centreline
  chained with its first successor, up to ``max_successors`` times, and straight on along
  the last heading beyond that. Along it their speed follows IDM behind their *leader*: the
  nearest other lane vehicle whose lane appears on the same lane path ahead (optionally the ego
  too, as a constant-speed leader, when its centre lies on the path ahead). Leaders are fixed
  at t = 0 and move along their own predictions. IDM's maximum acceleration is the
  conservative ``accel_max`` (0.5 m/s^2) and a vehicle that is stopped now (v < ``stopped_v``)
  never speeds up (its acceleration is clipped to <= 0 over the whole horizon).
  A vehicle off its centreline keeps its lateral offset and heading error at t = 0, blended
  linearly to zero over ``offset_blend_s``, unless it is *changing lanes* (ours; the paper
  does not say): drifting away from its centreline (offset >= ``lane_change_offset_m`` on the
  side it moves to) at a lateral speed v sin(heading error) >= ``lane_change_vlat_mps``. Such a
  vehicle keeps that lateral speed and heading error until its offset reaches one lane width
  (the neighbouring centreline), then runs parallel to its path. SUMO keeps a changing vehicle
  on its old lane until its centre crosses the lane boundary, so the fade-out alone predicted
  a cutter going back to its old lane until it was half-way in (about 1 s late in cut_in).
* Pedestrians, cyclists and vehicles with ``lane == -1``: constant velocity along their yaw.
* Invalid (padding) slots get constant-velocity values and ``valid`` False (ignored downstream).

Vectorised: the IDM loop runs over time steps with vector operations over agents; lane paths
are built with a small loop over the distinct lanes only (and may be cached across calls).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.api import AgentKind, Agents, EgoState, MapContext
from driveirl.geometry import project_to_polylines
from driveirl.planning.jit import kernel
from driveirl.planning.proposals import PredictedAgents


@dataclass(frozen=True)
class PredictionConfig:
    accel_max: float = 0.5  # [m/s^2] IDM maximum acceleration (conservative)
    decel_comfort: float = 2.0  # [m/s^2] IDM comfortable deceleration b
    decel_max: float = 8.0  # [m/s^2] IDM deceleration clip
    time_headway: float = 1.5  # [s] IDM T
    min_gap: float = 2.0  # [m] IDM s0, bumper to bumper
    delta: float = 4.0  # [-] IDM acceleration exponent
    stopped_v: float = 0.5  # [m/s] below this a vehicle is never predicted to speed up
    max_successors: int = 3  # [-] lanes chained after the current one
    offset_blend_s: float = 2.0  # [s] lateral offset / heading error fade-out time
    lane_change_vlat_mps: float = 0.4  # [m/s] lateral speed away from the centreline of a lane changer (0: off)
    lane_change_offset_m: float = 0.2  # [m] offset already reached on that side
    idm_dt: float = 0.2  # [s] internal IDM integration step (results interpolated onto t)
    ego_as_leader: bool = True  # the ego (constant speed) leads vehicles behind it on their path
    ego_leader_lateral: float = 1.5  # [m] |lateral| of the ego from a path to count as on it
    stop_lines: bool = True  # red (and stoppable yellow) stop lines ahead become stopped boxes
    stop_line_decel: float = 3.0  # [m/s^2] a yellow is stopped for when this suffices
    stop_line_box: tuple[float, float] = (1.0, 3.2)  # [m] length, width of a stop-line box


@dataclass(frozen=True)
class LanePath:
    lanes: tuple[int, ...]  # lane indices in the chain
    offsets: np.ndarray  # (C,) [m] path arc length where each chained lane starts
    xy: np.ndarray  # (K, 2) [m]
    s: np.ndarray  # (K,) [m]
    heading: np.ndarray  # (K,) [rad] unwrapped, per vertex (leaving segment)


def _lane_path(map: MapContext, lane: int, max_successors: int) -> LanePath:
    lanes = [lane]
    pts = [np.asarray(map.lanes[lane].centerline, float)]
    offsets = [0.0]
    total = float(np.sum(np.linalg.norm(np.diff(pts[0], axis=0), axis=1)))
    cur = map.lanes[lane]
    for _ in range(max_successors):
        if not cur.successors or cur.successors[0] not in map.lane_index:
            break
        nxt = map.lane_index[cur.successors[0]]
        if nxt in lanes:
            break
        c = np.asarray(map.lanes[nxt].centerline, float)
        offsets.append(total)
        # bridge from the previous end to the successor's start (usually zero length)
        bridge = float(np.linalg.norm(c[0] - pts[-1][-1]))
        total += bridge + float(np.sum(np.linalg.norm(np.diff(c, axis=0), axis=1)))
        offsets[-1] += bridge
        pts.append(c if bridge > 1e-6 else c[1:])
        lanes.append(nxt)
        cur = map.lanes[nxt]
    xy = np.concatenate(pts, axis=0)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    xy = xy[keep]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    if len(xy) < 2:  # degenerate lane: make a 1 cm stub
        xy = np.stack([xy[0], xy[0] + [0.01, 0.0]])
        s = np.array([0.0, 0.01])
    d = np.diff(xy, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    h = np.unwrap(np.concatenate([h, h[-1:]]))
    return LanePath(tuple(lanes), np.asarray(offsets), xy, s, h)


class LanePathCache:
    """Lane paths per lane index, valid for one lane graph: the ``lanes`` and ``lane_index`` of
    a MapContext (by identity, so the per-step maps that only swap the signals share it)."""

    def __init__(self):
        self._graph: tuple | None = None  # (lanes, lane_index) the paths were built from
        self._paths: dict[int, LanePath] = {}

    def get(self, map: MapContext, lane: int, max_successors: int) -> LanePath:
        if self._graph is None or self._graph[0] is not map.lanes or self._graph[1] is not map.lane_index:
            self._graph = (map.lanes, map.lane_index)
            self._paths = {}
        p = self._paths.get(lane)
        if p is None:
            p = _lane_path(map, lane, max_successors)
            self._paths[lane] = p
        return p


def predict(
    agents: Agents,
    map: MapContext,
    t: np.ndarray,
    cfg: PredictionConfig = PredictionConfig(),
    ego: EgoState | None = None,
    cache: LanePathCache | None = None,
) -> PredictedAgents:
    """Forecast every agent slot on the relative time grid t (T,) [s], t[0] = 0.

    With ``cfg.stop_lines`` the stop lines of red signals ahead (and of yellow ones the ego
    can still stop for at ``cfg.stop_line_decel``) are appended as stationary boxes just past
    the line, so the safety filter and the TTC / ACCInfo features treat a red light like a
    stopped vehicle: the planner stops for it with the same 1.5 m margin.
    """
    t = np.asarray(t, dtype=float)
    if cfg.stop_lines and map.signals:
        agents = with_stop_lines(agents, map, ego, cfg)
    T = len(t)
    valid = np.asarray(agents.valid, bool)
    xy0 = np.asarray(agents.xy, float)
    yaw0 = np.asarray(agents.yaw, float)
    v0 = np.maximum(np.asarray(agents.v, float), 0.0)
    lane = np.asarray(agents.lane, np.int64)
    kind = np.asarray(agents.kind)

    # --- constant velocity for everyone first; lane vehicles are overwritten below --------
    dirs = np.stack([np.cos(yaw0), np.sin(yaw0)], axis=-1)  # (N, 2)
    xy = xy0[:, None, :] + (v0[:, None] * t[None, :])[..., None] * dirs[:, None, :]
    yaw = np.repeat(yaw0[:, None], T, axis=1)
    v = np.repeat(v0[:, None], T, axis=1)

    on_lane = valid & (kind == AgentKind.VEHICLE) & (lane >= 0) & (lane < len(map.lanes))
    idx = np.flatnonzero(on_lane)
    if idx.size:
        _predict_lane_vehicles(agents, map, t, cfg, ego, cache or LanePathCache(), idx,
                               xy, yaw, v)
    return PredictedAgents(
        t=t,
        xy=xy,
        yaw=yaw,
        v=v,
        length=np.asarray(agents.length, float),
        width=np.asarray(agents.width, float),
        kind=np.asarray(agents.kind, np.int8),
        valid=valid,
    )


def with_stop_lines(agents: Agents, map: MapContext, ego: EgoState | None,
                    cfg: PredictionConfig = PredictionConfig()) -> Agents:
    """``agents`` plus one stationary box per stop line the ego must stop at (see predict)."""
    rows = []
    length, width = cfg.stop_line_box
    for sig in map.signals:
        if sig.state not in ("r", "y") or not np.isfinite(sig.yaw):
            continue
        c = np.asarray(sig.stop_xy, float) + 0.5 * length * np.array([np.cos(sig.yaw), np.sin(sig.yaw)])
        if ego is not None:
            h = np.array([np.cos(ego.yaw), np.sin(ego.yaw)])
            gap = float((np.asarray(sig.stop_xy, float) - np.array([ego.x, ego.y])) @ h) - ego.length / 2.0
            if gap < -0.5:
                continue  # already past the line
            if sig.state == "y" and gap < ego.v ** 2 / (2.0 * cfg.stop_line_decel):
                continue  # too late to stop for yellow: go
        rows.append((c, sig.yaw))
    if not rows:
        return agents
    m = len(rows)
    cat = lambda a, b: np.concatenate([np.asarray(a), np.asarray(b, dtype=np.asarray(a).dtype)])
    return Agents(
        ids=tuple(agents.ids) + tuple(f"stop_line_{i}" for i in range(m)),
        kind=cat(agents.kind, [AgentKind.VEHICLE] * m),
        xy=np.concatenate([np.asarray(agents.xy, float).reshape(-1, 2), np.array([r[0] for r in rows])]),
        yaw=cat(agents.yaw, [r[1] for r in rows]), v=cat(agents.v, np.zeros(m)), a=cat(agents.a, np.zeros(m)),
        length=cat(agents.length, np.full(m, length)), width=cat(agents.width, np.full(m, width)),
        lane=cat(agents.lane, np.full(m, -1)), lane_s=cat(agents.lane_s, np.zeros(m)),
        valid=cat(agents.valid, np.ones(m, bool)))


def _predict_lane_vehicles(agents, map, t, cfg, ego, cache, idx, xy, yaw, v):
    lanes = np.asarray(agents.lane, np.int64)[idx]
    M = idx.size
    uniq, inv = np.unique(lanes, return_inverse=True)
    paths = [cache.get(map, int(l), cfg.max_successors) for l in uniq]

    # Concatenate the distinct paths onto one abscissa so one np.interp serves every agent.
    bases, lengths = [], []
    gx, gy, gs = [], [], []
    base = 0.0
    for p in paths:
        bases.append(base)
        lengths.append(p.s[-1])
        gs.append(base + p.s)
        gx.append(p.xy[:, 0])
        gy.append(p.xy[:, 1])
        base += p.s[-1] + 10.0
    gs, gx, gy = (np.concatenate(a) for a in (gs, gx, gy))
    bases = np.asarray(bases)[inv]  # (M,)
    plen_k = np.asarray(lengths)
    plen = plen_k[inv]
    end_h = np.array([p.heading[-1] for p in paths])[inv]
    start_h = np.array([p.heading[0] for p in paths])[inv]

    # on the agent's own path; < 0 when the box centre is still behind the lane's start (SUMO's
    # lane position is the front bumper: a 12 m bus is 6 m into its new lane before its centre
    # is): that part runs straight back along the path's first heading
    s0 = np.asarray(agents.lane_s, float)[idx]
    vv = np.maximum(np.asarray(agents.v, float)[idx], 0.0)
    length = np.asarray(agents.length, float)[idx]

    # --- leaders: position of every other lane vehicle on each agent's path ----------------
    C = cfg.max_successors + 1
    chain = np.full((len(paths), C), -1, np.int64)
    offs = np.zeros((len(paths), C))
    for k, p in enumerate(paths):
        chain[k, : len(p.lanes)] = p.lanes
        offs[k, : len(p.lanes)] = p.offsets
    ch, of = chain[inv], offs[inv]  # (M, C)
    match = ch[:, None, :] == lanes[None, :, None]  # (M_i, M_j, C)
    has = match.any(axis=-1)
    first = np.argmax(match, axis=-1)
    s_on = of[np.arange(M)[:, None], first] + s0[None, :]
    ahead = has & (s_on > s0[:, None]) & ~np.eye(M, dtype=bool)
    # (vehicles at identical arc positions do not lead each other)
    rel = np.where(ahead, s_on - s0[:, None], np.inf)
    leader = np.argmin(rel, axis=1)
    has_leader = np.isfinite(rel[np.arange(M), leader])
    lead_off = np.where(has_leader, rel[np.arange(M), leader], np.inf)  # centre distance at t0
    lead_half = 0.5 * (length + length[leader])

    # optional ego leader: the ego's centre near the path ahead
    ego_off = np.full(M, np.inf)
    ego_v = 0.0
    ego_half = np.zeros(M)
    if ego is not None and cfg.ego_as_leader:
        ego_v = max(float(ego.v), 0.0)
        sp, lat, _ = project_to_polylines(np.array([ego.x, ego.y]), [p.xy for p in paths],
                                          [p.s for p in paths])
        on = (np.abs(lat) < cfg.ego_leader_lateral) & (sp > 0.0) & (sp < plen_k - 1e-6)  # (paths,)
        d = sp[inv] - s0
        ego_off = np.where(on[inv] & (d > 0.0), d, np.inf)
        ego_half = 0.5 * (length + float(ego.length))

    # --- IDM integration, vectorised over agents, on an internal step of cfg.idm_dt --------
    # Each agent follows one leader fixed at t = 0: the nearer (bumper gap) of its lane leader
    # and the ego (leader index M, at constant speed); "no leader" = the ego at 1e6 m.
    t_end = float(t[-1])
    n_int = max(int(np.ceil(t_end / cfg.idm_dt - 1e-9)), 1)
    dt = t_end / n_int if t_end > 0 else 0.0
    v_des = np.maximum(np.array([map.lanes[int(l)].speed_limit for l in uniq], float)[inv], 1.0)
    a_hi = np.where(vv < cfg.stopped_v, 0.0, cfg.accel_max)
    FAR = 1e6
    g_l0 = np.where(has_leader, lead_off - lead_half, FAR)
    g_e0 = np.where(np.isfinite(ego_off), ego_off - ego_half, FAR)
    use_e = g_e0 < g_l0
    g0 = np.where(use_e, g_e0, g_l0)
    lead = np.where(use_e | ~has_leader, M, leader)
    D, V = _idm(g0, lead, vv, v_des, a_hi, ego_v, dt, n_int, cfg)  # (n_int + 1, M)
    # onto the requested grid (linear in time)
    u = t / dt if dt > 0 else np.zeros_like(t)
    i0 = np.minimum(np.maximum(np.floor(u + 1e-9).astype(int), 0), max(n_int - 1, 0))
    w = np.minimum(np.maximum(u - i0, 0.0), 1.0)[None, :]
    i1 = np.minimum(i0 + 1, n_int)
    S = s0[:, None] + D[i0].T * (1.0 - w) + D[i1].T * w
    V = V[i0].T * (1.0 - w) + V[i1].T * w

    # --- positions along the lane paths ------------------------------------------------------
    cos_s, sin_s, cos_e, sin_e = (f(h)[:, None] for h in (start_h, end_h) for f in (np.cos, np.sin))

    def on_path(sq):  # points at arc positions sq (M, T); straight on beyond either end
        sc = np.minimum(np.maximum(sq, 0.0), plen[:, None])
        over = sq - sc  # beyond the path's end (> 0) or before its start (< 0)
        back = over < 0.0
        g = bases[:, None] + sc
        return (np.interp(g, gs, gx) + over * np.where(back, cos_s, cos_e),
                np.interp(g, gs, gy) + over * np.where(back, sin_s, sin_e))

    # Both ends of the box on the path, the heading along the chord between them: a long
    # vehicle in a curve keeps its rear in its lane (the tangent at the centre swung a 12 m
    # bus's rear 2.4 m into the next lane as it entered a curved pocket lane)
    half = 0.5 * length[:, None]
    xr, yr = on_path(S - half)
    xf, yf = on_path(S + half)
    px, py = 0.5 * (xr + xf), 0.5 * (yr + yf)
    ph = np.arctan2(yf - yr, xf - xr)
    # offset of the actual pose from the path at t = 0, faded out linearly
    blend = np.clip(1.0 - t / max(cfg.offset_blend_s, 1e-6), 0.0, 1.0)[None, :]
    dx0 = np.asarray(agents.xy, float)[idx, 0] - px[:, 0]
    dy0 = np.asarray(agents.xy, float)[idx, 1] - py[:, 0]
    dh0 = (np.asarray(agents.yaw, float)[idx] - ph[:, 0] + np.pi) % (2 * np.pi) - np.pi
    ox, oy, oh = dx0[:, None] * blend, dy0[:, None] * blend, dh0[:, None] * blend
    if cfg.lane_change_vlat_mps > 0:
        d0 = -np.sin(ph[:, 0]) * dx0 + np.cos(ph[:, 0]) * dy0  # [m] signed offset, left > 0
        vlat = vv * np.sin(dh0)  # [m/s]
        side = np.sign(vlat)
        lc = (np.abs(vlat) >= cfg.lane_change_vlat_mps) & (d0 * side >= cfg.lane_change_offset_m)
        if lc.any():
            width = np.array([map.lanes[int(l)].width for l in uniq], float)[inv]
            reach = np.maximum(width, np.abs(d0))[:, None]  # [m] the neighbouring centreline
            d = np.minimum((d0 * side)[:, None] + np.abs(vlat)[:, None] * t[None, :], reach)
            moving = (d < reach)[lc]
            d = (d * side[:, None])[lc]
            ox[lc] = -np.sin(ph[lc]) * d
            oy[lc] = np.cos(ph[lc]) * d
            oh[lc] = np.where(moving, dh0[lc, None], 0.0)
    xy[idx, :, 0] = px + ox
    xy[idx, :, 1] = py + oy
    yaw[idx] = (ph + oh + np.pi) % (2 * np.pi) - np.pi
    v[idx] = V


def _idm(g0, lead, v0, v_des, a_hi, ego_v: float, dt: float, n: int, cfg: PredictionConfig):
    """IDM along the own paths for M vehicles: distance travelled D and speed V, each (n + 1, M)
    [m, m/s] at steps of dt [s] (semi-implicit: trapezoidal distance). Vehicle i starts at
    v0[i] [m/s] with bumper gap g0[i] [m] to its leader lead[i]: another vehicle, or M for the
    ego at constant speed ego_v [m/s]. v_des (M,) [m/s] desired speeds, a_hi (M,) [m/s^2]
    acceleration caps. Compiled (``_idm_steps``); the same operations in the same order as the
    numpy loop it replaced, bit for bit (a test)."""
    inv_sqrt_ab = float(1.0 / (2.0 * np.sqrt(cfg.accel_max * cfg.decel_comfort)))
    return _idm_steps(np.asarray(g0, float), np.asarray(lead, np.int64), np.asarray(v0, float),
                      1.0 / np.asarray(v_des, float), np.asarray(a_hi, float), float(ego_v),
                      float(dt), int(n), float(cfg.accel_max), float(cfg.min_gap),
                      float(cfg.time_headway), -float(cfg.decel_max), inv_sqrt_ab)


@kernel("UniTuple(float64[:, ::1], 2)(float64[:], int64[:], float64[:], float64[:], float64[:], "
        "float64, float64, int64, float64, float64, float64, float64, float64)")
def _idm_steps(g0, lead, v0, inv_vdes, a_hi, ego_v, dt, n, a_max, s0_min, hw, lo, inv_sqrt_ab):
    M = v0.size
    D, V = np.empty((n + 1, M)), np.empty((n + 1, M))
    D[0], V[0] = 0.0, v0
    ego_step, half_dt = ego_v * dt, 0.5 * dt
    for k in range(n):
        for i in range(M):
            vi, j = V[k, i], lead[i]
            d_lead = ego_step * k if j == M else D[k, j]
            v_lead = ego_v if j == M else V[k, j]
            gap = max(d_lead + g0[i] - D[k, i], 0.1)
            q = max(((vi - v_lead) * inv_sqrt_ab + hw) * vi, 0.0)
            q = (q + s0_min) / gap
            acc = vi * inv_vdes[i]
            acc *= acc
            acc *= acc
            acc = min(max((1.0 - acc - q * q) * a_max, lo), a_hi[i])
            vn = max(acc * dt + vi, 0.0)
            V[k + 1, i] = vn
            D[k + 1, i] = (vi + vn) * half_dt + D[k, i]
    return D, V
