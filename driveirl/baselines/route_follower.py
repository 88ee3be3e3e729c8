"""What the rule-based baselines share: the route's speed envelope, the ego's position along the
route, the nearest road user (or red / yellow stop line) ahead on it, and trajectories along the
centerline (the box centre drives on it)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from driveirl.api import MapContext, PlannerInput, Route, Trajectory
from driveirl.geometry import RouteProjector, interpolate_polyline

if TYPE_CHECKING:
    from driveirl.baselines.idm import IDMParams


def speed_envelope(s: np.ndarray, limit: np.ndarray, decel: float) -> np.ndarray:
    """The fastest speed [m/s] at each route sample s (M,) [m] from which braking at ``decel``
    [m/s^2] reaches every later, lower speed limit in time: env_i = min(limit_i,
    sqrt(env_{i+1}^2 + 2 decel (s_{i+1} - s_i))), by one backward pass."""
    env = np.array(limit, float)
    for i in range(len(env) - 2, -1, -1):
        env[i] = min(env[i], math.sqrt(env[i + 1] ** 2 + 2.0 * decel * (s[i + 1] - s[i])))
    return env


class RouteFollower:
    """Shared plumbing: route windows, leader search, trajectories along the centerline."""

    name = "route_follower"

    def reset(self, map: MapContext, route: Route) -> None:
        self.route = route
        self.projector = RouteProjector(route)
        decel = getattr(getattr(self, "p", None), "decel_mps2", 3.0)
        self.v_env = speed_envelope(np.asarray(route.s, float), np.asarray(route.speed_limit, float), decel)

    def _ego_s(self, inp: PlannerInput) -> float:
        return self.projector.update(np.array([inp.ego.x, inp.ego.y]))[0]

    def _along(self, s0: float, s: np.ndarray, v: np.ndarray, a: np.ndarray, t0: float, dt: float) -> Trajectory:
        xy, yaw = interpolate_polyline(self.route.centerline, self.route.s, s)
        t = t0 + dt * np.arange(len(s))
        return Trajectory(t=t, x=xy[:, 0], y=xy[:, 1], yaw=yaw, v=v, a=a)

    def _leader(self, inp: PlannerInput, s_ego: float, p: IDMParams) -> tuple[float, float]:
        """(bumper gap [m], leader speed along the route [m/s]) of the nearest obstacle ahead."""
        r, ego = self.route, inp.ego
        best_gap, best_v = math.inf, 0.0
        ag = inp.agents
        if ag.valid.any():
            s_end = min(s_ego + p.lookahead_m, float(r.s[-1]))
            s_a, lat, hd = self.projector.project(ag.xy[ag.valid], s_ego - 10.0, s_end)
            w = ag.width[ag.valid]
            length = ag.length[ag.valid]
            v_al = ag.v[ag.valid] * np.cos(ag.yaw[ag.valid] - hd)
            on = (np.abs(lat) < p.corridor_m + w / 2.0) & (s_a > s_ego) & (s_a < s_end)
            if on.any():
                gaps = s_a[on] - s_ego - (ego.length + length[on]) / 2.0
                k = int(np.argmin(gaps))
                best_gap, best_v = float(gaps[k]), float(max(v_al[on][k], 0.0))
        for sig in inp.map.signals:
            if sig.state in ("r", "y") and np.isfinite(sig.route_s) and sig.route_s > s_ego:
                gap = sig.route_s - s_ego - ego.length / 2.0
                if sig.state == "y" and gap < ego.v ** 2 / (2.0 * p.decel_mps2):
                    continue  # too late to stop comfortably for yellow: go
                if gap < best_gap:
                    best_gap, best_v = gap, 0.0
        return best_gap, best_v
