"""Drivable-area compliance: how far [m] a box lies outside the road surface of the network.

The drivable area is the road as SUMO draws it, in network coordinates [m]: every vehicle lane
(normal and junction-internal; sidewalks, crossings and walking areas are not vehicle lanes) is its
centreline shape buffered by width/2 with flat caps and mitred joins (SUMO's lane borders), united
with every junction's ``shape`` polygon less the walking areas in it (the sidewalk corners), which
covers what the lanes leave open inside junctions. Built once per network with shapely 2 (union,
prepared); per step the outside distance is the worst of the 4 box corners' distances to it (0
inside), as in nuPlan's drivable-area compliance.
"""
from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache

import numpy as np
import shapely

from cosim.sumo.mapping import load_net_map


def _polygon(ring: np.ndarray) -> shapely.Geometry:
    """A valid polygonal geometry from a SUMO shape (empty when degenerate, e.g. a dead end's line)."""
    ring = np.asarray(ring, float)
    if len(np.unique(ring, axis=0)) < 3:
        return shapely.Polygon()
    return shapely.buffer(shapely.make_valid(shapely.Polygon(ring)), 0.0)  # drops lines and points


def build_drivable_area(lanes: Iterable[tuple[np.ndarray, float]], junctions: Iterable[np.ndarray] = (),
                        walkingareas: Iterable[np.ndarray] = ()) -> shapely.Geometry:
    """The prepared drivable area: the union of ``lanes`` ((centreline (N, 2) [m], width [m]),
    vehicle lanes only) and of the ``junctions`` polygons less the ``walkingareas`` polygons."""
    strips = [shapely.buffer(shapely.LineString(np.asarray(c, float)), w / 2.0, cap_style="flat",
                             join_style="mitre", mitre_limit=2.0)  # bevelled beyond 120 deg turns
              for c, w in lanes if len(c) >= 2]
    if not strips:
        raise ValueError("no vehicle lane: the drivable area is empty")
    road = shapely.union_all(strips)
    junction = shapely.difference(shapely.union_all([_polygon(j) for j in junctions]),
                                  shapely.union_all([_polygon(w) for w in walkingareas]))
    area = shapely.buffer(shapely.union_all([road, junction]), 0.0)  # polygonal parts only
    shapely.prepare(area)
    return area


@lru_cache(maxsize=8)
def network_drivable_area(net_file: str) -> shapely.Geometry:
    """The drivable area of a SUMO network file, built once per process."""
    nm = load_net_map(net_file)
    return build_drivable_area(((ln.centerline, ln.width) for ln in nm.context.lanes), nm.junctions, nm.walkingareas)


def outside_distance(points: np.ndarray, area: shapely.Geometry) -> float:
    """Largest distance [m] by which any of ``points`` (K, 2) lies outside ``area`` (0 if all inside)."""
    p = np.asarray(points, float)
    inside = shapely.intersects_xy(area, p[:, 0], p[:, 1])  # prepared: fast; the boundary counts as inside
    if inside.all():
        return 0.0
    return float(shapely.distance(area, shapely.points(p[~inside])).max())
