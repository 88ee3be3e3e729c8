"""Yielding to pedestrians at crosswalks: the one definition the takeover monitor's
``crosswalk_yield`` rule and the run's ``crosswalk_yield_violations`` use (pure numpy, no SUMO;
independent of the planner's own yield logic in driveirl/planning/crosswalk.py).

Convention: SUMO's ``jmCrossingGap`` (default 10 m), the rule the expert itself drives by: a
pedestrian within that distance of the vehicle's conflict point on the crossing who walks
toward it has priority; one that has passed the conflict point is ignored. Per step:

- the ego's front is *on* a crosswalk when a point of its front bumper (both corners, centre)
  lies inside the polygon;
- positions along that crossing: s [m] along its walking direction (the polygon edge closest to
  square with the ego's heading, so a turning ego is measured right), from the conflict point
  (the front bumper centre's projection); v_s [m/s] a pedestrian's velocity along it;
- a pedestrian has *priority* there when it is inside the polygon in the conflict zone (s within
  the front bumper's extent along the crossing, +- W/2 when square to it, widened by
  ``margin_m`` = 1 m), whatever it does; or when it is on the crosswalk (within ``on_m`` = 0.5 m
  of the polygon: stepping off the kerb) and walks toward the conflict point, s * v_s < 0 with
  |v_s| >= ``approach_mps`` (0.2 m/s), from |s| < ``gap_m`` (10 m). One walking away outside the
  zone (past the ego's path), standing outside it, or walking along the kerb has none;
- the ego *enters* a crosswalk at the first step its front is on it at more than
  ``creep_mps`` (1 m/s); it *fails to yield* when a pedestrian has priority there at that step.
  Each entry is judged once (a walker who steps on while the ego is already crossing is not a
  failure); a crosswalk is forgotten when the front leaves it. Standing or creeping at up to
  1 m/s, nose on the stripes, is yielding, and a stop before the polygon never enters it. A
  crosswalk the front is already on, above the creep speed, when checking starts (run start,
  planner re-engaged after a takeover) counts as entered by whoever drove before.

Clearance: the distance [m] from the ego box to a pedestrian's centre (0 inside the box).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.api import AgentKind
from driveirl.geometry import box_point_distance


@dataclass(frozen=True)
class YieldRule:
    gap_m: float = 10.0  # [m] approaching pedestrians this close to the conflict point have priority (jmCrossingGap)
    margin_m: float = 1.0  # [m] conflict zone beyond the front bumper's extent along the crossing
    creep_mps: float = 1.0  # [m/s] entering this slowly or slower is yielding
    on_m: float = 0.5  # [m] a pedestrian this close to a crosswalk polygon is on it
    approach_mps: float = 0.2  # [m/s] speed toward the conflict point that counts as walking toward it


@dataclass(frozen=True)
class Violation:
    crosswalk: int  # index into the crosswalks given (MapContext.crosswalks)
    pedestrians: int  # how many have priority there
    clearance_m: float  # [m] ego box to the nearest of them
    along_m: float  # [m] that one's position along the crosswalk from the conflict point
    speed_mps: float  # [m/s] the ego's


def pad_polygons(crosswalks) -> np.ndarray:
    """(C, K, 2) [m]: the polygons, each padded to K vertices by repeating its last one."""
    if not len(crosswalks):
        return np.zeros((0, 1, 2))
    k = max(len(p) for p in crosswalks)
    return np.stack([np.concatenate([p, np.repeat(np.asarray(p, float)[-1:], k - len(p), 0)])
                     for p in (np.asarray(q, float) for q in crosswalks)])


def inside(pts: np.ndarray, polys: np.ndarray) -> np.ndarray:
    """(..., C) bool: points (..., 2) inside each polygon (C, K, 2) (even-odd ray casting)."""
    x, y = pts[..., 0][..., None, None], pts[..., 1][..., None, None]
    x0, y0 = polys[..., 0], polys[..., 1]
    x1, y1 = np.roll(x0, -1, axis=-1), np.roll(y0, -1, axis=-1)
    dy = np.where(y1 != y0, y1 - y0, 1.0)
    hit = ((y0 > y) != (y1 > y)) & (x < x0 + (y - y0) * (x1 - x0) / dy)
    return np.count_nonzero(hit, axis=-1) % 2 == 1


def polygon_distance(pts: np.ndarray, polys: np.ndarray) -> np.ndarray:
    """(N, C) [m]: distance of points (N, 2) to each polygon (C, K, 2), 0 inside."""
    a = polys[None]
    d = np.roll(polys, -1, axis=1)[None] - a
    rel = pts[:, None, None, :] - a
    u = np.clip(np.sum(rel * d, -1) / np.maximum(np.sum(d * d, -1), 1e-12), 0.0, 1.0)
    edge = np.linalg.norm(rel - u[..., None] * d, axis=-1).min(axis=-1)
    return np.where(inside(pts, polys), 0.0, edge)


def crossing_axes(polys: np.ndarray, ego_yaw: float) -> np.ndarray:
    """(C, 2): each crosswalk's walking direction, the direction of its polygon edge closest to
    square with the ego's heading (the ego drives across a crossing, never along it)."""
    e = np.roll(polys, -1, axis=1) - polys
    n = np.linalg.norm(e, axis=-1)
    u = e / np.maximum(n, 1e-9)[..., None]
    score = np.where(n > 1e-6, np.abs(u[..., 0] * np.cos(ego_yaw) + u[..., 1] * np.sin(ego_yaw)), np.inf)
    return u[np.arange(len(polys)), np.argmin(score, axis=1)]


def priority(front: np.ndarray, ego_yaw: float, ped_xy, ped_yaw, ped_v, polys: np.ndarray,
             rule: YieldRule = YieldRule()) -> np.ndarray:
    """(C, N) bool: pedestrian n has priority on crosswalk c (module docstring); ``front``: the
    ego's :func:`front_points` (3, 2)."""
    a = crossing_axes(polys, ego_yaw)  # (C, 2)
    s = np.einsum("nj,cj->cn", ped_xy - front[1], a)  # from the conflict point, along the crossing
    v_s = np.einsum("nj,cj->cn", np.stack([np.cos(ped_yaw), np.sin(ped_yaw)], -1) * np.asarray(ped_v)[:, None], a)
    ends = np.einsum("pj,cj->cp", front - front[1], a)  # the front bumper along the crossing
    d = polygon_distance(ped_xy, polys).T
    zone = (d <= 0.0) & (s > ends.min(1, keepdims=True) - rule.margin_m) & (s < ends.max(1, keepdims=True) + rule.margin_m)
    toward = (d <= rule.on_m) & (s * v_s < 0.0) & (np.abs(v_s) >= rule.approach_mps) & (np.abs(s) < rule.gap_m)
    return zone | toward


def front_points(ego_xy, ego_yaw, length: float, width: float) -> np.ndarray:
    """(..., 3, 2) [m]: the front bumper's right corner, centre and left corner (ego (..., 2), (...))."""
    yaw = np.asarray(ego_yaw, float)[..., None]
    h = np.concatenate([np.cos(yaw), np.sin(yaw)], axis=-1)  # heading
    n = np.concatenate([-np.sin(yaw), np.cos(yaw)], axis=-1)  # to the left
    centre = np.asarray(ego_xy, float) + 0.5 * length * h
    return np.stack([centre - 0.5 * width * n, centre, centre + 0.5 * width * n], axis=-2)


class CrosswalkYield:
    """The failure-to-yield judgement step by step (it remembers the crosswalks entered)."""

    def __init__(self, rule: YieldRule = YieldRule()):
        self.rule = rule
        self._src, self._polys = None, np.zeros((0, 1, 2))
        self.reset()

    def reset(self) -> None:
        """Start over: crosswalks the front is on at the next moving step count as entered."""
        self._entered: set[int] = set()
        self._fresh = True

    def step(self, ego_xy, ego_yaw: float, ego_v: float, length: float, width: float,
             kind, xy, yaw, v, valid, crosswalks, on: np.ndarray | None = None) -> Violation | None:
        """One step: ego centre/yaw/speed/size, agents (kind, xy, yaw, v, valid (N,)), the
        crosswalk polygons; ``on``: (C,) the front on each, when already computed."""
        if crosswalks is not self._src:
            self._src, self._polys = crosswalks, pad_polygons(crosswalks)
            self._lo, self._hi = self._polys.min(axis=1), self._polys.max(axis=1)
        if on is None:  # bounding boxes first: the front is near few of them
            front = front_points(ego_xy, ego_yaw, length, width)
            on = ((front[:, None] >= self._lo) & (front[:, None] <= self._hi)).all(-1).any(0)
            if on.any():
                on[on] = inside(front, self._polys[on]).any(axis=0)
        now = {int(c) for c in np.flatnonzero(on)}
        self._entered &= now
        moving = ego_v > self.rule.creep_mps
        if self._fresh:  # entered before checking started, if the ego is moving through it
            self._fresh = False
            self._entered |= now if moving else set()
            return None
        if not moving:
            return None
        new = sorted(now - self._entered)
        self._entered |= now
        if not new:
            return None
        ped = np.flatnonzero(np.asarray(valid, bool) & (np.asarray(kind) == AgentKind.PEDESTRIAN))
        if ped.size == 0:
            return None
        p_xy = np.asarray(xy, float)[ped]
        front = front_points(ego_xy, ego_yaw, length, width)
        polys = self._polys[new]
        prio = priority(front, ego_yaw, p_xy, np.asarray(yaw, float)[ped], np.asarray(v, float)[ped], polys, self.rule)
        for i, (c, row) in enumerate(zip(new, prio)):
            if row.any():
                d = box_point_distance(ego_xy, ego_yaw, length, width, p_xy[row])
                j = int(np.argmin(d))
                along = float((p_xy[row][j] - front[1]) @ crossing_axes(polys[i:i + 1], ego_yaw)[0])
                return Violation(c, int(row.sum()), float(d[j]), along, float(ego_v))
        return None


def crosswalk_yield_record(log, crosswalks, rule: YieldRule = YieldRule()) -> dict:
    """Failures to yield over a RunLog (every step, whoever drives): ``crosswalk_yield_violations``
    (count), ``crosswalk_yield_planner_violations`` (those the planner drove into: the step before
    was in planner mode; a takeover's own step is logged in expert mode),
    ``crosswalk_yield_first_t_s`` (from the log start, None if none)."""
    from driveirl.runlog import MODE_PLANNER

    polys = pad_polygons(crosswalks)
    T = log.n_steps
    on = np.zeros((T, len(polys)), bool)
    if len(polys) and T:
        fp = front_points(log.ego_xy, log.ego_yaw, log.ego_length, log.ego_width)  # (T, 3, 2)
        on = np.concatenate([inside(fp[i:i + 2048], polys).any(axis=1) for i in range(0, T, 2048)])  # bounded memory
    judge, hits = CrosswalkYield(rule), []
    for k in range(T):
        if not (on[k].any() or judge._entered or judge._fresh):
            continue  # nothing to judge or to forget
        if judge.step(log.ego_xy[k], float(log.ego_yaw[k]), float(log.ego_v[k]), log.ego_length, log.ego_width,
                      log.agents_kind[k], log.agents_xy[k], log.agents_yaw[k], log.agents_v[k],
                      log.agents_valid[k], crosswalks, on=on[k]) is not None:
            hits.append(k)
    t0 = float(log.t[0]) if T else 0.0
    return {"crosswalk_yield_violations": len(hits),
            "crosswalk_yield_planner_violations": int(sum(int(log.ego_mode[max(k - 1, 0)]) == MODE_PLANNER for k in hits)),
            "crosswalk_yield_first_t_s": round(float(log.t[hits[0]]) - t0, 3) if hits else None}
