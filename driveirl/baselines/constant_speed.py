"""Constant-speed lane follow, the paper's lower bound (Table 3): the current speed kept along the
route, everyone ignored."""
from __future__ import annotations

import time

import numpy as np

from driveirl.api import PlannerInput, PlanResult
from driveirl.baselines.route_follower import RouteFollower


class ConstantSpeedPlanner(RouteFollower):
    """Keeps the current speed along the route and ignores everyone (the paper's CS lane follow)."""

    name = "constant_speed"

    def __init__(self, horizon_s: float = 8.0, step_s: float = 0.1):
        self.horizon_s, self.step_s = horizon_s, step_s

    def plan(self, inp: PlannerInput) -> PlanResult:
        t_start = time.perf_counter()
        s0 = self._ego_s(inp)
        n = int(round(self.horizon_s / self.step_s)) + 1
        v = np.full(n, inp.ego.v)
        s = s0 + inp.ego.v * self.step_s * np.arange(n)
        traj = self._along(s0, s, v, np.zeros(n), inp.t, self.step_s)
        return PlanResult(trajectory=traj, timing_ms={"total": (time.perf_counter() - t_start) * 1e3})
