"""Read a SUMO network (sumolib) into the planner's MapContext and build the ego's Route.

Only vehicle lanes count (sidewalks, crossings and walking areas are left out of ``lanes`` and
of the drivable area); crossings become ``MapContext.crosswalks`` polygons. The junction and
walking-area shapes are kept for the drivable area (cosim/closed_loop/drivable.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from driveirl.api import Lane, MapContext, Route
from driveirl.geometry import arc_length, resample


class RouteError(ValueError):
    """The ego route cannot be followed as a chain of connected lanes."""


def _is_vehicle_lane(lane) -> bool:
    return lane.allows("passenger")


def _xy(shape) -> np.ndarray:
    """(N, 2) [m] x, y of a sumolib shape (z dropped)."""
    return np.array([p[:2] for p in shape], float).reshape(-1, 2)


@dataclass(frozen=True)
class NetMap:
    """A loaded network: the sumolib object, the static MapContext and the junction shapes."""

    net: object  # sumolib.net.Net
    context: MapContext
    junctions: tuple[np.ndarray, ...]  # (N, 2) [m] every junction's ``shape`` polygon
    walkingareas: tuple[np.ndarray, ...]  # (N, 2) [m] walking-area polygons (sidewalk corners in junctions)


@lru_cache(maxsize=8)
def load_net_map(net_file: str) -> NetMap:
    net = sumolib.net.readNet(str(net_file), withInternal=True, withPedestrianConnections=True)
    lanes: list[Lane] = []
    crosswalks: list[np.ndarray] = []
    walkingareas: list[np.ndarray] = []
    for edge in net.getEdges(withInternal=True):
        func = edge.getFunction()
        if func == "crossing":
            for ln in edge.getLanes():
                crosswalks.append(lane_polygon(np.asarray(ln.getShape(), float), ln.getWidth()))
            continue
        if func == "walkingarea":
            walkingareas.extend(_xy(ln.getShape()) for ln in edge.getLanes())
            continue
        veh_lanes = [ln for ln in edge.getLanes() if _is_vehicle_lane(ln)]
        for ln in veh_lanes:
            idx = ln.getIndex()
            left = [o for o in veh_lanes if o.getIndex() == idx + 1]
            right = [o for o in veh_lanes if o.getIndex() == idx - 1]
            succ = []
            for c in ln.getOutgoing():
                via = c.getViaLaneID()
                to = c.getToLane()
                if not _is_vehicle_lane(to):
                    continue
                succ.append(via if via else to.getID())
            shape = np.asarray(ln.getShape(), float)
            if len(shape) < 2:
                continue
            lanes.append(Lane(
                id=ln.getID(), centerline=shape, width=float(ln.getWidth()),
                speed_limit=float(ln.getSpeed()),
                left=left[0].getID() if left else None,
                right=right[0].getID() if right else None,
                successors=tuple(dict.fromkeys(succ)), is_junction=(func == "internal"),
            ))
    ctx = MapContext(lanes=tuple(lanes), crosswalks=tuple(crosswalks),
                     lane_index={ln.id: i for i, ln in enumerate(lanes)})
    junctions = tuple(_xy(node.getShape()) for node in net.getNodes())
    return NetMap(net=net, context=ctx, junctions=junctions, walkingareas=tuple(walkingareas))


def lane_polygon(shape: np.ndarray, width: float) -> np.ndarray:
    d = np.diff(shape, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], 1) / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    n = np.concatenate([n, n[-1:]])
    return np.concatenate([shape + n * width / 2, (shape - n * width / 2)[::-1]])


def lane_chain(net, edges: list[str], start_lane: int) -> list[str]:
    """Lane ids (normal and junction-internal) followed from ``start_lane`` of the first edge
    through ``edges`` without lane changes. Raises RouteError naming the first break."""
    try:
        lane = net.getEdge(edges[0]).getLane(start_lane)
    except (KeyError, IndexError):
        raise RouteError(f"field 'ego.start_lane': edge '{edges[0]}' has no lane {start_lane}") from None
    chain = [lane.getID()]
    for nxt in edges[1:]:
        conns = [c for c in lane.getOutgoing() if c.getToLane().getEdge().getID() == nxt]
        if not conns:
            raise RouteError(
                f"lane '{lane.getID()}' does not connect to edge '{nxt}' (the ego route must be "
                "drivable without a lane change: pick another start_lane)")
        c = min(conns, key=lambda c: abs(c.getToLane().getIndex() - lane.getIndex()))
        via = c.getViaLaneID()
        while via:  # internal lanes may be split at internal junctions
            chain.append(via)
            vl = net.getLane(via)
            outs = [o for o in vl.getOutgoing() if o.getToLane().getEdge().getID() == nxt
                    or o.getToLane().getEdge().getFunction() == "internal"]
            via = None
            if outs and outs[0].getToLane().getEdge().getFunction() == "internal":
                via = outs[0].getToLane().getID()
        lane = c.getToLane()
        chain.append(lane.getID())
    return chain


def build_route(net_map: NetMap, edges: list[str], start_lane: int, step_m: float = 0.5) -> Route:
    """The ego's Route: the lane chain's centerlines joined and resampled every ``step_m``."""
    chain = lane_chain(net_map.net, edges, start_lane)
    pts, limits = [], []
    for lid in chain:
        shape = np.asarray(net_map.net.getLane(lid).getShape(), float)
        if pts and np.linalg.norm(pts[-1][-1] - shape[0]) < 1e-3:
            shape = shape[1:]
        if len(shape) == 0:
            continue
        pts.append(shape)
        limits.append(np.full(len(shape), net_map.net.getLane(lid).getSpeed()))
    poly = np.concatenate(pts)
    lim = np.concatenate(limits)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(poly, axis=0), axis=1) > 1e-6])
    poly, lim = poly[keep], lim[keep]
    s_raw = arc_length(poly)
    dense = resample(poly, step_m)
    s = arc_length(dense)
    # speed limit of the lane a dense vertex lies on: the lane of the raw vertex that ends its
    # segment (a lane's first vertex is dropped where it repeats the previous lane's last, so
    # "at or before" gave a straight two-vertex lane the previous lane's limit over its whole length)
    k = np.clip(np.searchsorted(s_raw, s, side="left"), 0, len(lim) - 1)
    return Route(lane_ids=tuple(chain), centerline=dense, s=s, speed_limit=lim[k])


def route_edges(spec, meta: dict, source: str | Path) -> list[str]:
    """Resolve a route spec (a named route of the network or a list of edges)."""
    if isinstance(spec, str):
        routes = meta.get("routes", {})
        if spec not in routes:
            raise RouteError(f"{source}: unknown route '{spec}' (known: {', '.join(sorted(routes))})")
        r = routes[spec]
        return list(r["edges"] if isinstance(r, dict) else r)
    return list(spec)
