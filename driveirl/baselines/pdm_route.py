"""What PDM-Closed knows of its route, computed once per route: the centreline's heading,
curvature and speed envelope, the drivable corridor around it and where it crosses crosswalks.

The **corridor** (our drivable area; nuPlan uses its map's drivable polygons) at each centreline
vertex: from the route lane's centre, ``left`` [m] to the outer edge of its same-direction
neighbours on the left (SUMO's ``Lane.left`` chain: the lane's half width plus their widths)
and ``right`` [m] likewise on the right, so offsets into a neighbouring lane stay drivable and
the road edge and the median do not. Inside junctions, whose internal lanes have no
neighbours, the wider of the bounds of the lanes before and after is used, widened by
``junction_margin_m`` on both sides (a junction's own area is drivable: SUMO's junction shapes,
which the harness's drivable area includes, and nuPlan's intersections; without it a tight turn's
inside corner left the corridor). Lanes of the route missing from the map get
``default_lane_width_m``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.api import MapContext, Route
from driveirl.baselines.route_follower import speed_envelope
from driveirl.geometry import arc_length, polyline_headings
from driveirl.planning.crosswalk import points_in_polygon, route_crossings


@dataclass(frozen=True)
class RouteTables:
    s: np.ndarray  # (M,) [m]
    xy: np.ndarray  # (M, 2) [m]
    heading: np.ndarray  # (M,) [rad] unwrapped
    kappa: np.ndarray  # (M,) [1/m] curvature, + left
    limit: np.ndarray  # (M,) [m/s]
    envelope: np.ndarray  # (M,) [m/s] the limit, braked into slower stretches ahead
    left: np.ndarray  # (M,) [m] corridor to the left of the centreline
    right: np.ndarray  # (M,) [m] corridor to the right
    lane_half: np.ndarray  # (M,) [m] half width of the route lane itself
    junction: np.ndarray  # (M,) bool, on a junction-internal lane


@dataclass(frozen=True)
class CrossingRuns:
    """Where the route runs through one crosswalk: [entry, exit] arc positions [m] per pass."""

    polygon: np.ndarray
    runs: tuple[tuple[float, float], ...]


def _side_width(map_: MapContext, lane, side: str) -> float:
    """Summed widths [m] of the same-direction lanes on ``side`` of ``lane``."""
    total, seen, cur = 0.0, {lane.id}, lane
    while getattr(cur, side) and getattr(cur, side) in map_.lane_index and getattr(cur, side) not in seen:
        cur = map_.lane(getattr(cur, side))
        seen.add(cur.id)
        total += float(cur.width)
    return total


def _fill(x: np.ndarray) -> np.ndarray:
    """NaNs replaced by the larger of the nearest finite values before and after."""
    ok = np.isfinite(x)
    if ok.all() or not ok.any():
        return x
    idx = np.arange(x.size)
    prev = np.maximum.accumulate(np.where(ok, idx, -1))
    nxt = np.minimum.accumulate(np.where(ok, idx, x.size)[::-1])[::-1]
    a = np.where(prev >= 0, x[np.maximum(prev, 0)], -np.inf)
    b = np.where(nxt < x.size, x[np.minimum(nxt, x.size - 1)], -np.inf)
    return np.where(ok, x, np.maximum(a, b))


def corridor(map_: MapContext, route: Route, default_lane_width_m: float = 3.2, junction_margin_m: float = 2.0):
    """(left, right, lane_half, junction), each (M,), of the route (see the module docstring)."""
    s = np.asarray(route.s, float)
    M = s.size
    left, right, half = (np.full(M, np.nan) for _ in range(3))
    junction = np.zeros(M, bool)
    known = all(lid in map_.lane_index for lid in route.lane_ids) and route.lane_ids
    if known:
        pos, prev_end, spans = 0.0, None, []
        for lid in route.lane_ids:  # the route centreline is the lanes' centrelines joined
            lane = map_.lane(lid)
            c = np.asarray(lane.centerline, float)
            if prev_end is not None:
                pos += float(np.linalg.norm(c[0] - prev_end))
            length = float(arc_length(c)[-1])
            spans.append((lane, pos, pos + length))
            pos, prev_end = pos + length, c[-1]
        scale = s[-1] / pos if pos > 0 else 1.0
        for lane, a, b in spans:
            m = (s >= a * scale - 1e-6) & (s <= b * scale + 1e-6)
            w2 = 0.5 * float(lane.width)
            half[m] = w2
            if lane.is_junction:
                junction[m] = True
                continue
            left[m] = w2 + _side_width(map_, lane, "left")
            right[m] = w2 + _side_width(map_, lane, "right")
    d = 0.5 * default_lane_width_m
    half, left, right = (np.where(np.isfinite(f), f, d) for f in map(_fill, (half, left, right)))
    left, right = np.maximum(left, half), np.maximum(right, half)
    left, right = left + junction * junction_margin_m, right + junction * junction_margin_m
    return left, right, half, junction


def route_tables(map_: MapContext, route: Route, decel_mps2: float, default_lane_width_m: float = 3.2,
                 junction_margin_m: float = 2.0) -> RouteTables:
    s = np.asarray(route.s, float)
    xy = np.asarray(route.centerline, float)
    h = np.unwrap(polyline_headings(xy))
    k = np.gradient(h, s) if s.size > 1 else np.zeros_like(s)
    if s.size >= 5:  # ~2 m moving average at 0.5 m spacing (heading kinks at lane joins)
        k = np.convolve(np.pad(k, 2, mode="edge"), np.full(5, 0.2), mode="valid")
    limit = np.asarray(route.speed_limit, float)
    env = speed_envelope(s, limit, decel_mps2)
    left, right, half, junction = corridor(map_, route, default_lane_width_m, junction_margin_m)
    return RouteTables(s=s, xy=xy, heading=h, kappa=k, limit=limit, envelope=env, left=left, right=right,
                       lane_half=half, junction=junction)


def crossing_runs(crosswalks, route: Route):
    """(route_crossings of the crosswalks, {id(polygon): CrossingRuns}) for the route."""
    crossings = route_crossings(crosswalks, route)
    s = np.asarray(route.s, float)
    out = {}
    for c in crossings:
        inside = points_in_polygon(np.asarray(route.centerline, float), c.polygon).astype(np.int8)
        edges = np.flatnonzero(np.diff(np.concatenate([[0], inside, [0]])))
        runs = tuple((float(s[a]), float(s[b - 1])) for a, b in zip(edges[::2], edges[1::2]))
        out[id(c.polygon)] = CrossingRuns(c.polygon, runs)
    return crossings, out
