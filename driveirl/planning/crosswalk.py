"""Yielding at crosswalks (ours; the paper's filter only checks the track ahead).

The safety filter's braking world predicts pedestrians at constant velocity, so a proposal that
passes just behind a walker who is crossing the ego's path counts as safe, and the learned score
sometimes takes it: the ego then accelerates through a crosswalk in use (takeovers for TTC and
"no safe proposal" when the walker slows down in front of it). Drivers, and SUMO's own vehicles
(``jmCrossingGap``), instead wait until walkers have cleared their path.

Rule. A crosswalk is *blocked* for the ego when its route crosses the polygon and a walking
pedestrian (speed >= ``walking_speed``) is on the polygon (within ``on_crosswalk_m``) and,
measured across the route at the crossing point, either within ``near_m`` of the ego's half
width or heading toward the route within ``approach_m``. A proposal *yields* when its modified
(follow 1 s, then brake) trajectory keeps the ego's front corners and front bumper out of every
blocked polygon while it moves or creeps; a crosswalk the ego's front is already
``committed_m`` deep in at t = 0 is cleared, not yielded to. Standing pedestrians are left to
the filter's box checks (one waiting on a median island is not in the way). Pure numpy over
proposals x time x polygon edges.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.api import AgentKind, Agents, Route
from driveirl.geometry import box_corners, point_segment_distance
from driveirl.planning.safety import can_be_at_fault


@dataclass(frozen=True)
class CrosswalkConfig:
    walking_speed: float = 0.2  # [m/s] slower pedestrians are standing (the box checks see them)
    on_crosswalk_m: float = 0.5  # [m] a pedestrian this close to a polygon is on it
    near_m: float = 1.0  # [m] clearance beyond the ego's half width, across the route
    approach_m: float = 10.0  # [m] a walker heading toward the route this close blocks it (SUMO's jmCrossingGap)
    approach_speed: float = 0.2  # [m/s] cross-route speed component that counts as heading toward
    committed_m: float = 1.0  # [m] an ego front bumper this deep in a crosswalk at t = 0 clears it


def points_in_polygon(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(...,) bool: points (..., 2) inside the simple polygon (K, 2) (even-odd ray casting)."""
    x, y = pts[..., 0][..., None], pts[..., 1][..., None]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    dy = np.where(y1 != y0, y1 - y0, 1.0)
    x_at = x0 + (y - y0) * (x1 - x0) / dy
    return (np.count_nonzero(crosses & (x < x_at), axis=-1) % 2) == 1


def _boundary_distance(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(M,) [m] distance from points (M, 2) to the polygon's boundary."""
    return point_segment_distance(pts, poly, np.roll(poly, -1, axis=0)).min(axis=1)


def _distance_to_polygon(pts: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(M,) [m] distance from points (M, 2) to the polygon, 0 inside."""
    return np.where(points_in_polygon(pts, poly), 0.0, _boundary_distance(pts, poly))


@dataclass(frozen=True)
class Crossing:
    """A crosswalk the route crosses, where and in which direction (depends on the route only)."""

    polygon: np.ndarray  # (K, 2) [m]
    point: np.ndarray  # (2,) [m] the route centreline point in the middle of the crossing
    heading: float  # [rad] the route's heading there


def route_crossings(crosswalks, route: Route | None) -> tuple[Crossing, ...]:
    """The crosswalks ``route`` crosses (compute once per route: it tests every centreline
    vertex against every polygon)."""
    if not len(crosswalks) or route is None or len(route.s) < 2:
        return ()
    cl = np.asarray(route.centerline, float)
    out = []
    for poly in crosswalks:
        poly = np.asarray(poly, float)
        inside = np.flatnonzero(points_in_polygon(cl, poly))
        if inside.size == 0:
            continue  # the route does not cross it
        j = int(inside[inside.size // 2])
        j0, j1 = max(j - 1, 0), min(j + 1, len(cl) - 1)
        out.append(Crossing(poly, cl[j], float(np.arctan2(cl[j1, 1] - cl[j0, 1], cl[j1, 0] - cl[j0, 0]))))
    return tuple(out)


def blocked_crosswalks(crosswalks, route: Route, agents: Agents, ego_width: float,
                       cfg: CrosswalkConfig = CrosswalkConfig(),
                       crossings: tuple[Crossing, ...] | None = None) -> list[np.ndarray]:
    """The crosswalk polygons the ego must not enter now (see the module docstring).
    ``crossings``: :func:`route_crossings` of the same crosswalks and route, when cached."""
    ped = np.flatnonzero(np.asarray(agents.valid, bool) & (np.asarray(agents.kind) == AgentKind.PEDESTRIAN)
                         & (np.asarray(agents.v, float) >= cfg.walking_speed))
    if ped.size == 0:
        return []
    if crossings is None:
        crossings = route_crossings(crosswalks, route)
    p_xy = np.asarray(agents.xy, float)[ped]
    p_yaw, p_v = np.asarray(agents.yaw, float)[ped], np.asarray(agents.v, float)[ped]
    out = []
    for c in crossings:
        on = _distance_to_polygon(p_xy, c.polygon) <= cfg.on_crosswalk_m
        if not on.any():
            continue
        rel = p_xy[on] - c.point
        e = -rel[:, 0] * np.sin(c.heading) + rel[:, 1] * np.cos(c.heading)  # across the route, left > 0
        e_dot = p_v[on] * np.sin(p_yaw[on] - c.heading)
        near = np.abs(e) < 0.5 * ego_width + cfg.near_m
        toward = (e * e_dot < 0.0) & (np.abs(e_dot) >= cfg.approach_speed) & (np.abs(e) < cfg.approach_m)
        if np.any(near | toward):
            out.append(c.polygon)
    return out


def enters_blocked(polys, xy: np.ndarray, yaw: np.ndarray, v: np.ndarray, a: np.ndarray, ego_length: float,
                   ego_width: float, stopped_speed: float = 0.05,
                   committed_m: float = CrosswalkConfig.committed_m) -> np.ndarray:
    """(P,) bool: the trajectories (xy (P, T, 2), yaw, v, a (P, T)) put the ego's front corners or
    front bumper centre into one of ``polys`` at a time step where it moves or creeps
    (:func:`driveirl.planning.safety.can_be_at_fault`). A polygon the
    front bumper centre is already ``committed_m`` deep in at t = 0 is left out (the ego clears
    it); a nose just over the edge after a stop still yields."""
    P = xy.shape[0]
    out = np.zeros(P, bool)
    if not polys or P == 0:
        return out
    fl, fr = np.moveaxis(box_corners(xy, yaw, ego_length, ego_width)[..., :2, :], -2, 0)  # (P, T, 2)
    front = np.stack([fr, 0.5 * (fl + fr), fl], axis=2)  # (P, T, 3, 2): right, bumper centre, left
    moving = can_be_at_fault(v, a, stopped_speed)
    for poly in polys:
        f0 = front[:1, 0, 1]  # (1, 2): the front bumper centre now
        if points_in_polygon(f0, poly)[0] and _boundary_distance(f0, poly)[0] >= committed_m:
            continue
        inside = points_in_polygon(front, poly).any(axis=-1)  # (P, T)
        inside[:, 0] = False  # now: where the ego stands is no choice
        out |= (inside & moving).any(axis=1)
    return out
