"""The IDM baseline of the paper's Table 3: IDM along the route behind the nearest road user ahead
on it (or a red / yellow stop line), with nuPlan's IDM-planner parameters."""
from __future__ import annotations

import bisect
import math
import time
from dataclasses import dataclass

import numpy as np

from driveirl.api import PlannerInput, PlanResult
from driveirl.baselines.route_follower import RouteFollower


@dataclass(frozen=True)
class IDMParams:
    """nuPlan's IDM planner defaults (target speed: the route's speed limit unless given)."""

    target_speed_mps: float | None = None  # [m/s] None: the route's speed limit (see speed_envelope)
    min_gap_m: float = 1.0  # [m] s0
    headway_s: float = 1.5  # [s] T
    accel_mps2: float = 1.0  # [m/s^2] a
    decel_mps2: float = 3.0  # [m/s^2] b
    delta: float = 4.0
    horizon_s: float = 8.0  # [s] 16 x 0.5 s in nuPlan
    step_s: float = 0.1  # [s] output step
    corridor_m: float = 0.95  # [m] ego half width used to decide who is on the route ahead
    lookahead_m: float = 120.0  # [m] how far ahead a leader is searched


def idm_accel(v, v0, gap, dv, p: IDMParams):
    """IDM acceleration [m/s^2] for speed v, desired speed v0, bumper gap and closing speed dv."""
    s_star = p.min_gap_m + np.maximum(0.0, v * p.headway_s + v * dv / (2.0 * math.sqrt(p.accel_mps2 * p.decel_mps2)))
    free = 1.0 - (v / max(v0, 0.1)) ** p.delta
    inter = (s_star / np.maximum(gap, 0.1)) ** 2
    return p.accel_mps2 * (free - inter)


class IDMPlanner(RouteFollower):
    """IDM along the route behind the nearest road user or red stop line (constant-velocity
    leader), at nuPlan's parameters. A preview governor keeps the speed under the route's
    ``speed_envelope`` (braking at b into a slower stretch ahead, e.g. a turnaround), which IDM's
    own free-road term, seeing only the limit under the ego, would enter too fast."""

    name = "idm"

    def __init__(self, **options):
        self.p = IDMParams(**options)

    def reset(self, map, route) -> None:
        super().reset(map, route)
        self._s = np.asarray(route.s, float).tolist()  # plain floats: the horizon loop is scalar
        self._limit = np.asarray(route.speed_limit, float).tolist()
        self._env = np.asarray(self.v_env, float).tolist()

    def plan(self, inp: PlannerInput) -> PlanResult:
        t_start = time.perf_counter()
        p, ego = self.p, inp.ego
        s0 = self._ego_s(inp)
        gap0, v_lead = self._leader(inp, s0, p)
        n = int(round(p.horizon_s / p.step_s)) + 1
        s, v, a = [float(s0)], [float(ego.v)], []
        lead_s = s0 + gap0  # the leader's rear, relative position along the route
        dt, b = p.step_s, p.decel_mps2
        for k in range(n):
            sk, vk = s[k], v[k]
            v0 = p.target_speed_mps if p.target_speed_mps is not None else interp(sk, self._s, self._limit)
            gap = lead_s + v_lead * k * dt - sk if math.isfinite(gap0) else math.inf
            acc = idm_accel_scalar(vk, v0, gap, vk - v_lead, p) if math.isfinite(gap) else \
                p.accel_mps2 * (1.0 - (vk / max(v0, 0.1)) ** p.delta)
            acc = max(acc, -8.0)
            if vk <= 0.0 and acc < 0.0:
                acc = 0.0
            if k + 1 < n:
                v_next = max(0.0, vk + acc * dt)
                if p.target_speed_mps is None:  # preview governor: brake at b into a slower stretch
                    s_next = sk + 0.5 * (vk + v_next) * dt
                    v_next = min(v_next, max(interp(s_next, self._s, self._env), vk - b * dt))
                    acc = (v_next - vk) / dt
                v.append(v_next)
                s.append(sk + 0.5 * (vk + v_next) * dt)
            a.append(acc)
        traj = self._along(s0, np.array(s), np.array(v), np.array(a), inp.t, p.step_s)
        return PlanResult(trajectory=traj, timing_ms={"total": (time.perf_counter() - t_start) * 1e3},
                          info={"lead_gap_m": gap0, "lead_speed_mps": v_lead})


def idm_accel_scalar(v: float, v0: float, gap: float, dv: float, p: IDMParams) -> float:
    """:func:`idm_accel` for plain floats (the same operations, without numpy's per-call cost)."""
    s_star = p.min_gap_m + max(0.0, v * p.headway_s + v * dv / (2.0 * math.sqrt(p.accel_mps2 * p.decel_mps2)))
    free = 1.0 - (v / max(v0, 0.1)) ** p.delta
    inter = (s_star / max(gap, 0.1)) ** 2
    return p.accel_mps2 * (free - inter)


def interp(x: float, xp: list[float], fp: list[float]) -> float:
    """np.interp(x, xp, fp) for one float on increasing xp, with numpy's own formula
    (slope * (x - xp[j]) + fp[j]), so the result is the same double."""
    if x <= xp[0]:
        return fp[0]
    if x >= xp[-1]:
        return fp[-1]
    j = bisect.bisect_right(xp, x) - 1
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]
