"""The IDM baseline of the paper's Table 3: IDM along the route behind the nearest road user ahead
on it (or a red / yellow stop line), with nuPlan's IDM-planner parameters."""
from __future__ import annotations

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

    def plan(self, inp: PlannerInput) -> PlanResult:
        t_start = time.perf_counter()
        p, ego = self.p, inp.ego
        s0 = self._ego_s(inp)
        gap0, v_lead = self._leader(inp, s0, p)
        n = int(round(p.horizon_s / p.step_s)) + 1
        s = np.empty(n); v = np.empty(n); a = np.empty(n)
        s[0], v[0] = s0, ego.v
        lead_s = s0 + gap0  # the leader's rear, relative position along the route
        for k in range(n):
            v0 = p.target_speed_mps if p.target_speed_mps is not None else float(np.interp(s[k], self.route.s, self.route.speed_limit))
            gap = lead_s + v_lead * k * p.step_s - s[k] if math.isfinite(gap0) else math.inf
            acc = float(idm_accel(v[k], v0, gap, v[k] - v_lead, p)) if math.isfinite(gap) else \
                p.accel_mps2 * (1.0 - (v[k] / max(v0, 0.1)) ** p.delta)
            acc = max(acc, -8.0)
            if v[k] <= 0.0 and acc < 0.0:
                acc = 0.0
            if k + 1 < n:
                v_next = max(0.0, v[k] + acc * p.step_s)
                if p.target_speed_mps is None:  # preview governor: brake at b into a slower stretch
                    s_next = s[k] + 0.5 * (v[k] + v_next) * p.step_s
                    v_next = min(v_next, max(float(np.interp(s_next, self.route.s, self.v_env)), v[k] - p.decel_mps2 * p.step_s))
                    acc = (v_next - v[k]) / p.step_s
                v[k + 1] = v_next
                s[k + 1] = s[k] + 0.5 * (v[k] + v[k + 1]) * p.step_s
            a[k] = acc
        traj = self._along(s0, s, v, a, inp.t, p.step_s)
        return PlanResult(trajectory=traj, timing_ms={"total": (time.perf_counter() - t_start) * 1e3},
                          info={"lead_gap_m": gap0, "lead_speed_mps": v_lead})
