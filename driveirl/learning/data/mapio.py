"""Save / load a ``MapContext`` without SUMO (one compressed ``.npz``).

The static map of a network (lanes with centerlines, widths, limits, neighbours, successors,
junction flags; crosswalk polygons) is written once by the harness (``cosim record`` writes
``map_strip.npz`` beside the recorded logs) so that training can rebuild scenes from the logs
with numpy only. Signals are per-step state and are not stored (they live in the RunLog).
Lane order is kept exactly: ``RunLog.agents_lane`` indexes ``MapContext.lanes``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from driveirl.api import Lane, MapContext

MAP_FORMAT = 1


def save_map(ctx: MapContext, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    n = len(ctx.lanes)
    counts = np.array([len(ln.centerline) for ln in ctx.lanes], np.int64)
    pts = (np.concatenate([np.asarray(ln.centerline, float) for ln in ctx.lanes])
           if n else np.zeros((0, 2)))
    succ_counts = np.array([len(ln.successors) for ln in ctx.lanes], np.int64)
    succ = [s for ln in ctx.lanes for s in ln.successors]
    cw_counts = np.array([len(c) for c in ctx.crosswalks], np.int64)
    cw = (np.concatenate([np.asarray(c, float) for c in ctx.crosswalks])
          if ctx.crosswalks else np.zeros((0, 2)))
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(
        tmp,
        format=np.array(MAP_FORMAT),
        lane_id=np.array([ln.id for ln in ctx.lanes], dtype=str),
        lane_counts=counts, lane_points=pts,
        lane_width=np.array([ln.width for ln in ctx.lanes], float),
        lane_speed=np.array([ln.speed_limit for ln in ctx.lanes], float),
        lane_left=np.array([ln.left or "" for ln in ctx.lanes], dtype=str),
        lane_right=np.array([ln.right or "" for ln in ctx.lanes], dtype=str),
        lane_junction=np.array([ln.is_junction for ln in ctx.lanes], bool),
        succ_counts=succ_counts, succ=np.array(succ, dtype=str),
        cw_counts=cw_counts, cw_points=cw,
    )
    tmp.replace(path)
    return path


def load_map(path: str | Path) -> MapContext:
    with np.load(Path(path), allow_pickle=False) as z:
        ids = [str(s) for s in z["lane_id"]]
        counts, pts = z["lane_counts"], z["lane_points"]
        width, speed = z["lane_width"], z["lane_speed"]
        left, right = z["lane_left"], z["lane_right"]
        junc = z["lane_junction"]
        sc, succ = z["succ_counts"], [str(s) for s in z["succ"]]
        cwc, cwp = z["cw_counts"], z["cw_points"]
    lanes = []
    o = so = 0
    for i, lid in enumerate(ids):
        c = int(counts[i])
        k = int(sc[i])
        lanes.append(Lane(id=lid, centerline=np.array(pts[o:o + c]), width=float(width[i]),
                          speed_limit=float(speed[i]), left=str(left[i]) or None,
                          right=str(right[i]) or None, successors=tuple(succ[so:so + k]),
                          is_junction=bool(junc[i])))
        o += c
        so += k
    cws = []
    o = 0
    for c in cwc:
        cws.append(np.array(cwp[o:o + int(c)]))
        o += int(c)
    return MapContext(lanes=tuple(lanes), crosswalks=tuple(cws),
                      lane_index={ln.id: i for i, ln in enumerate(lanes)})
