"""The data of report.html's interactive replay: one compact, JSON-ready dict built from a run's
metrics.json record, its RunLog and the expert's (:func:`build`), read by viewer/replay.js.

Compact because a 720 s run (7,200 steps) must stay a page of a few MB: per-step arrays, never
per-object dicts; positions as integers in POS_M units, yaw in YAW_RAD, speeds and plotted
signals in VALUE units (``units`` says which, the viewer multiplies back); non-finite values are
null. Ragged per-step lists (agents, plans, proposals) are flat arrays cut by offsets:
``start[i]:start[i + 1]`` are step i's rows. Proposals are ego-relative in PROPOSAL_POS_M units,
and a long run keeps every k-th logged planning step so at most MAX_PROPOSAL_POINTS points go in.

:func:`build` is pure (numpy over its inputs); :func:`net_shapes` reads a network's lanes,
junctions, crosswalks and bays once per process, for the map under the replay.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cosim.metrics import COMFORT_BOUNDS, TAILGATE_GAP_M, TTC_BOUND_S, TTC_HORIZON_S, _shared_steps, comfort_signals, lead_gap, min_ttc
from driveirl.api import AgentKind
from driveirl.geometry import arc_length, interpolate_polyline
from driveirl.runlog import RunLog

# ---- colours (the paper's; the PNG figures and the viewer use the same) -------------------
COLOURS = {"ego": "red", "ego_edge": "darkred", "expert": "blue", "agents": "gold", "agents_edge": "darkgoldenrod",
           "route": "orange", "plan": "purple", "proposals": "purple", "proposals_unsafe": "grey",
           "lanes": "#e8e8e8", "lane_lines": "#c8c8c8", "junctions": "#eeeeee", "crosswalks": "#ffffff",
           "crosswalk_edge": "#9a9a9a", "bays": "#d5e3ee", "recovery": "#9ecae1",
           "signal_r": "#d62728", "signal_y": "#e6a800", "signal_g": "#2ca02c"}
PROPOSALS_ALPHA = 0.25  # the other proposals are drawn this faint

# ---- quantization -------------------------------------------------------------------------
POS_M = 0.01  # [m] positions and sizes
YAW_RAD = 0.001  # [rad]
VALUE = 0.01  # speeds [m/s], accelerations, jerks, TTC [s], gaps [m]
TIME_S = 0.001  # [s]
PROPOSAL_POS_M = 0.1  # [m] proposal points, relative to the ego at their planning step
PLAN_STRIDE = 5  # every 5th point of the chosen plan (0.5 s at 0.1 s) and its last
MAX_PROPOSAL_POINTS = 600_000  # proposal points embedded at most (about 5 MB of JSON)
TTC_PLOT_TOP_S = TTC_HORIZON_S + 0.5  # [s] where "no TTC event within the horizon" is drawn
MAP_MARGIN_M = 120.0  # [m] map shapes kept around the ego's path
VERSION = 1


@dataclass(frozen=True)
class NetShapes:
    """A network's static shapes in map coordinates [m]."""

    lanes: tuple[np.ndarray, ...]  # centrelines (K, 2)
    lane_widths: np.ndarray  # (L,) [m]
    junctions: tuple[np.ndarray, ...]  # polygons (K, 2)
    crosswalks: tuple[np.ndarray, ...]  # polygons (K, 2)
    bays: tuple[np.ndarray, ...]  # centrelines (K, 2) of the bay stretch of its lane
    bay_widths: np.ndarray  # (B,) [m]
    bay_names: tuple[str, ...]


NO_SHAPES = NetShapes((), np.zeros(0), (), (), (), np.zeros(0), ())


@lru_cache(maxsize=8)
def net_shapes(network: str) -> NetShapes:
    """The shapes of network ``network`` (cached per process); NO_SHAPES when it is unknown (a
    synthetic log). Bays (network.yaml ``bays``) are their lane's centreline from start_pos to
    end_pos."""
    from cosim.sumo.mapping import load_net_map  # sumolib: only when a map is drawn
    from cosim.sumo.networks import network_files

    try:
        files = network_files(network)
        net = load_net_map(str(files.net))
    except FileNotFoundError:
        return NO_SHAPES
    lanes = net.context.lanes
    bays, widths, names = [], [], []
    for bay in files.meta.get("bays") or []:
        i = net.context.lane_index.get(f"{bay.get('edge')}_{bay.get('lane', 0)}")
        if i is None:
            continue
        bays.append(cut_polyline(np.asarray(lanes[i].centerline, float), float(bay.get("start_pos", 0.0)),
                                 float(bay.get("end_pos", math.inf))))
        widths.append(lanes[i].width)
        names.append(str(bay.get("name", bay.get("id", "bay"))))
    return NetShapes(lanes=tuple(np.asarray(ln.centerline, float) for ln in lanes),
                     lane_widths=np.array([ln.width for ln in lanes], float),
                     junctions=tuple(j for j in net.junctions if len(j) >= 3),
                     crosswalks=tuple(np.asarray(c, float) for c in net.context.crosswalks),
                     bays=tuple(bays), bay_widths=np.array(widths, float), bay_names=tuple(names))


def cut_polyline(poly: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The part of polyline ``poly`` (K, 2) between arc lengths s0 and s1 [m] (clamped)."""
    s = arc_length(poly)
    s0, s1 = np.clip([s0, min(s1, s[-1])], 0.0, s[-1])
    inner = poly[(s > s0) & (s < s1)]
    ends, _ = interpolate_polyline(poly, s, np.array([s0, s1]))
    return np.concatenate([ends[:1], inner, ends[1:]])


def title(record: dict) -> str:
    """The run's name: scenario - planner - seed."""
    return f"{record.get('scenario', '?')} - {record.get('planner', '?')} - seed {record.get('seed', '?')}"


# ---- encoding -----------------------------------------------------------------------------
def quantize(x, unit: float) -> list:
    """Values as ints in ``unit`` (round half to even), None where not finite."""
    a = np.asarray(x, float).ravel()
    ok = np.isfinite(a)
    out = np.where(ok, np.round(np.where(ok, a, 0.0) / unit), 0).astype(np.int64).tolist()
    for i in np.flatnonzero(~ok).tolist():
        out[i] = None
    return out


def _ragged(polys, unit: float = POS_M) -> dict:
    """Polylines as flat quantized x, y cut by offsets ``start``."""
    polys = [np.asarray(p, float).reshape(-1, 2) for p in polys]
    flat = np.concatenate(polys) if polys else np.zeros((0, 2))
    start = np.concatenate([[0], np.cumsum([len(p) for p in polys], dtype=np.int64)]).tolist()
    return {"start": start, "x": quantize(flat[:, 0], unit), "y": quantize(flat[:, 1], unit)}


def to_json(data: dict) -> str:
    """The dict as compact JSON, safe inside a <script> element."""
    return json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")


# ---- the data -----------------------------------------------------------------------------
def build(record: dict, log: RunLog, expert: RunLog | None, shapes: NetShapes = NO_SHAPES,
          ttc: np.ndarray | None = None, gap: np.ndarray | None = None,
          signals: dict[str, np.ndarray] | None = None) -> dict:
    """The replay's data (module docstring). ``ttc``, ``gap`` and ``signals``: the log's
    :func:`~cosim.metrics.min_ttc` array, :func:`~cosim.metrics.lead_gap` and
    :func:`~cosim.metrics.comfort_signals`, when the caller has them (else computed here)."""
    T = log.n_steps
    ttc = min_ttc(log)[0] if ttc is None else ttc
    gap = lead_gap(log) if gap is None else gap
    sig = comfort_signals(log) if signals is None else signals
    ego_xy = np.asarray(log.ego_xy, float)
    return {
        "version": VERSION, "n": T, "dt": float(log.dt),
        "title": title(record),
        "units": {"pos": POS_M, "yaw": YAW_RAD, "value": VALUE, "time": TIME_S, "proposal": PROPOSAL_POS_M},
        "colours": COLOURS, "proposals_alpha": PROPOSALS_ALPHA,
        "kinds": [k.name.lower() for k in sorted(AgentKind)],
        "t": quantize(log.t, TIME_S),
        "ego": {"x": quantize(ego_xy[:, 0], POS_M), "y": quantize(ego_xy[:, 1], POS_M),
                "yaw": quantize(log.ego_yaw, YAW_RAD), "v": quantize(log.ego_v, VALUE),
                "mode": np.asarray(log.ego_mode, int).tolist(),
                "length": float(log.ego_length), "width": float(log.ego_width)},
        "expert": _expert(log, expert),
        "route": _ragged([np.asarray(log.route_xy, float)]),
        "map": _map(shapes, ego_xy),
        "users": _users(log),
        "agents": _agents(log),
        "plan": _plans(log),
        "proposals": _proposals(log),
        "signals": _signals(log),
        "series": _series(log, ttc, gap, sig),
        "bounds": {**{k: list(v) for k, v in COMFORT_BOUNDS.items()}, "ttc": TTC_BOUND_S, "ttc_top": TTC_PLOT_TOP_S,
                   "ttc_horizon": TTC_HORIZON_S, "gap": TAILGATE_GAP_M},
        "markers": markers(record, log),
    }


def _expert(log: RunLog, expert: RunLog | None) -> dict | None:
    """The expert's box at the log's steps (matched by time, as the metrics do), null where it has none."""
    if expert is None or not math.isclose(float(log.dt), float(expert.dt), rel_tol=1e-6):
        return None
    ia, ib = _shared_steps(log, expert)
    out = np.full((log.n_steps, 4), np.nan)
    out[ia] = np.column_stack([expert.ego_xy[ib], expert.ego_yaw[ib], expert.ego_v[ib]])
    return {"x": quantize(out[:, 0], POS_M), "y": quantize(out[:, 1], POS_M), "yaw": quantize(out[:, 2], YAW_RAD),
            "v": quantize(out[:, 3], VALUE), "length": float(expert.ego_length), "width": float(expert.ego_width)}


def _bbox_near(polys, lo: np.ndarray, hi: np.ndarray) -> list[int]:
    """Indices of the polylines whose bounding box meets the box [lo, hi]."""
    return [i for i, p in enumerate(polys) if len(p) and (p.max(0) >= lo).all() and (p.min(0) <= hi).all()]


def _map(shapes: NetShapes, ego_xy: np.ndarray) -> dict:
    lo, hi = ego_xy.min(0) - MAP_MARGIN_M, ego_xy.max(0) + MAP_MARGIN_M
    lanes = _bbox_near(shapes.lanes, lo, hi)
    bays = _bbox_near(shapes.bays, lo, hi)
    return {"lanes": {**_ragged([shapes.lanes[i] for i in lanes]), "width": quantize(shapes.lane_widths[lanes], POS_M)},
            "junctions": _ragged([shapes.junctions[i] for i in _bbox_near(shapes.junctions, lo, hi)]),
            "crosswalks": _ragged([shapes.crosswalks[i] for i in _bbox_near(shapes.crosswalks, lo, hi)]),
            "bays": {**_ragged([shapes.bays[i] for i in bays]), "width": quantize(shapes.bay_widths[bays], POS_M),
                     "name": [shapes.bay_names[i] for i in bays]}}


def _users(log: RunLog) -> dict:
    """Every road user (index = agents_uid): SUMO id, kind and box size at its first valid step;
    one extra "?" user stands for a valid slot without an id."""
    valid = np.asarray(log.agents_valid, bool)
    uid = np.asarray(log.agents_uid)[valid]
    names = [str(n) for n in np.asarray(log.agent_names)] + ["?"]
    uid = np.where((uid >= 0) & (uid < len(names) - 1), uid, len(names) - 1)
    size = np.zeros((len(names), 3))
    seen, first = np.unique(uid, return_index=True)
    size[seen] = np.column_stack([np.asarray(log.agents_kind)[valid], np.asarray(log.agents_length)[valid],
                                  np.asarray(log.agents_width)[valid]])[first]
    return {"name": names, "kind": size[:, 0].astype(int).tolist(), "length": quantize(size[:, 1], POS_M),
            "width": quantize(size[:, 2], POS_M)}


def _agents(log: RunLog) -> dict:
    """Valid agents only, step by step: user index, position, yaw, speed."""
    valid = np.asarray(log.agents_valid, bool)
    n_users = len(log.agent_names)
    uid = np.asarray(log.agents_uid)[valid]
    uid = np.where((uid >= 0) & (uid < n_users), uid, n_users)
    xy = np.asarray(log.agents_xy, float)[valid]
    return {"start": np.concatenate([[0], np.cumsum(valid.sum(1), dtype=np.int64)]).tolist(), "user": uid.tolist(),
            "x": quantize(xy[:, 0], POS_M), "y": quantize(xy[:, 1], POS_M),
            "yaw": quantize(np.asarray(log.agents_yaw)[valid], YAW_RAD),
            "v": quantize(np.asarray(log.agents_v)[valid], VALUE)}


def _plans(log: RunLog) -> dict:
    """The plan made at each planning step (every PLAN_STRIDE-th point and the last)."""
    plan = np.asarray(log.plan_xy, float)
    ok = np.isfinite(plan).all(-1)
    steps = np.flatnonzero(ok.any(-1))
    H = plan.shape[1]
    keep = np.unique(np.r_[np.arange(0, H, PLAN_STRIDE), H - 1]) if H else np.zeros(0, int)
    pts, ok = plan[steps][:, keep], ok[steps][:, keep]
    return {"step": steps.tolist(), **_ragged([p[m] for p, m in zip(pts, ok)])}


def proposal_rows(log: RunLog) -> np.ndarray:
    """Indices into the logged proposal steps that the replay embeds: every k-th, the smallest k
    that keeps the points within MAX_PROPOSAL_POINTS."""
    K = len(log.proposal_step)
    if K == 0:
        return np.zeros(0, int)
    pts = int(np.isfinite(np.asarray(log.proposals_xy, float)).all(-1).sum())
    return np.arange(0, K, max(1, math.ceil(pts / MAX_PROPOSAL_POINTS)))


def _proposals(log: RunLog) -> dict:
    """Logged proposals of :func:`proposal_rows`: per planning step (``step``, offsets ``start``
    into the proposals, ``chosen`` among them, -1 none) and per proposal (``safe``, offsets
    ``pstart`` into the points, ego-relative in PROPOSAL_POS_M units)."""
    rows = proposal_rows(log)
    steps = np.asarray(log.proposal_step, int)[rows]
    xy = np.asarray(log.proposals_xy, float)[rows]  # (K, P, H, 2)
    ok = np.isfinite(xy).all(-1)  # (K, P, H)
    logged = ok.any(-1)  # (K, P)
    rel = xy - np.asarray(log.ego_xy, float)[steps][:, None, None, :]
    chosen = np.asarray(log.proposals_chosen, int)[rows]
    before = np.cumsum(logged, axis=1) - logged  # logged rows before each row
    k = np.arange(len(rows))
    hit = (chosen >= 0) & (chosen < logged.shape[1]) if logged.size else np.zeros(len(rows), bool)
    c = np.clip(chosen, 0, max(logged.shape[1] - 1, 0))
    local = np.where(hit & logged[k, c], before[k, c], -1) if logged.size else np.full(len(rows), -1)
    pts = rel[ok]
    return {"step": steps.tolist(), "start": np.concatenate([[0], np.cumsum(logged.sum(1), dtype=np.int64)]).tolist(),
            "chosen": np.asarray(local, int).tolist(),
            "safe": np.asarray(log.proposals_safe, bool)[rows][logged].astype(int).tolist(),
            "pstart": np.concatenate([[0], np.cumsum(ok[logged].sum(-1), dtype=np.int64)]).tolist(),
            "x": quantize(pts[:, 0], PROPOSAL_POS_M), "y": quantize(pts[:, 1], PROPOSAL_POS_M)}


def _signals(log: RunLog) -> dict:
    """The stop lines on the route (one per traffic light and place), where they are and their
    state at every step as one string ('r', 'y', 'g'; '-' not ahead of the ego)."""
    s = np.asarray(log.signal_route_s, float)
    ks, js = np.nonzero(np.isfinite(s))
    empty = {"x": [], "y": [], "heading": [], "tls": [], "state": []}
    if ks.size == 0:
        return empty
    tls = np.asarray(log.signal_tls).astype(str)[ks, js]
    keys = np.char.add(np.char.add(tls, "@"), np.round(s[ks, js]).astype(int).astype(str))
    names, inv = np.unique(keys, return_inverse=True)
    grid = np.full((len(names), log.n_steps), "-", dtype="<U1")
    grid[inv, ks] = np.asarray([str(c)[:1] or "-" for c in np.asarray(log.signal_state)[ks, js]])
    line_s = np.array([np.median(s[ks, js][inv == i]) for i in range(len(names))])
    xy, hd = interpolate_polyline(np.asarray(log.route_xy, float), np.asarray(log.route_s, float), line_s)
    return {"x": quantize(xy[:, 0], POS_M), "y": quantize(xy[:, 1], POS_M), "heading": quantize(hd, YAW_RAD),
            "tls": [str(n).rsplit("@", 1)[0] for n in names], "state": ["".join(row) for row in grid]}


def _series(log: RunLog, ttc: np.ndarray, gap: np.ndarray, sig: dict[str, np.ndarray]) -> dict:
    """Per-step signals of the linked plots; planner statuses by index into ``status_names``
    ("" on steps without a plan call); safe proposals counted at each logged planning step."""
    limit = np.asarray(log.speed_limit, float)
    status = np.asarray(log.plan_status).astype(str)
    names, idx = np.unique(np.r_[[""], status], return_inverse=True)
    logged = np.isfinite(np.asarray(log.proposals_xy, float)).all(-1).any(-1)  # (K, P)
    return {"limit": quantize(np.where(limit > 0, limit, np.nan), VALUE),
            **{name: quantize(sig[name], VALUE) for name in ("lon_accel", "lat_accel", "jerk_lon", "jerk")},
            "ttc": quantize(ttc, VALUE), "gap": quantize(gap, VALUE),
            "status_names": names.tolist(), "status": idx[1:].tolist(),
            "safe_count": {"step": np.asarray(log.proposal_step, int).tolist(),
                           "safe": (logged & np.asarray(log.proposals_safe, bool)).sum(1).tolist(),
                           "logged": logged.sum(1).tolist()}}


def step_at(log: RunLog, t_s: float) -> int:
    """The log step nearest time t_s [s]."""
    return int(np.argmin(np.abs(np.asarray(log.t, float) - t_s)))


def markers(record: dict, log: RunLog) -> list[dict]:
    """Takeovers, collisions, the min-TTC moment and scripted events, in time order: time [s],
    step, kind, a short label, the detail, and where on the map [m] (the takeover's place, the
    scripted actor when it is in view, else the ego)."""
    t0 = float(log.t[0])
    out = []

    def add(kind: str, t: float | None, label: str, detail: str, xy=None, actor: str | None = None) -> None:
        if t is None or log.n_steps == 0:
            return
        i = step_at(log, t)
        if xy is None and actor is not None:
            hit = np.flatnonzero(np.asarray(log.agent_names).astype(str) == actor)
            slots = np.flatnonzero(log.agents_valid[i] & np.isin(log.agents_uid[i], hit)) if hit.size else []
            xy = log.agents_xy[i, slots[0]] if len(slots) else None
        xy = log.ego_xy[i] if xy is None else xy
        out.append({"t": round(float(t), 3), "step": i, "kind": kind, "label": label, "detail": detail,
                    "x": round(float(xy[0]), 2), "y": round(float(xy[1]), 2)})

    for n, tk in enumerate(record.get("takeovers") or []):
        xy = (tk["x_m"], tk["y_m"]) if tk.get("x_m") is not None and tk.get("y_m") is not None else None
        add("takeover", tk.get("t_s"), f"takeover {n + 1}: {tk.get('reason', '?')}", str(tk.get("detail") or ""), xy)
    for e in record.get("collision_events") or []:
        t = None if e.get("t_s") is None else float(e["t_s"]) + t0
        who = f"{e.get('agent', '?')} ({e.get('kind', '?')}, {e.get('agent_speed_mps', '?')} m/s)"
        add("collision", t, f"collision{' (front)' if e.get('front') else ''} with {e.get('agent', '?')}",
            f"{who}; {e.get('driver', '?')} drove at {e.get('ego_speed_mps', '?')} m/s")
    ev = record.get("min_ttc_event")
    if ev and ev.get("t_s") is not None:
        add("ttc", float(ev["t_s"]) + t0, f"min TTC {ev.get('ttc_s')} s with {ev.get('agent', '?')}",
            f"{ev.get('agent', '?')} ({ev.get('kind', '?')}, {ev.get('agent_speed_mps', '?')} m/s); "
            f"{ev.get('driver', '?')} drove at {ev.get('ego_speed_mps', '?')} m/s")
    for e in record.get("events") or []:
        times = {k[2:-2]: v for k, v in e.items() if k.startswith("t_") and k.endswith("_s") and v is not None}
        t = times.get("fired", min(times.values()) if times else None)
        detail = ", ".join(f"{k} {v:g} s" for k, v in times.items() if isinstance(v, (int, float)))
        add("event", t, f"{e.get('id', 'event')}: {e.get('action', e.get('type', '?'))} ({e.get('phase', '?')})",
            detail, actor=e.get("actor"))
    return sorted(out, key=lambda m: m["t"])
