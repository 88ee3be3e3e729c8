"""Tiny scripted planners for integration tests (also exercise --planner module:Class)."""
from __future__ import annotations

import numpy as np

from driveirl.api import PlannerInput, PlanResult
from driveirl.baselines.constant_speed import ConstantSpeedPlanner


class BrakeAt(ConstantSpeedPlanner):
    """Cruise at the current speed, then from ``t_brake_s`` brake at ``decel_mps2`` to a stop."""

    name = "brake_at"

    def __init__(self, t_brake_s: float = 3.0, decel_mps2: float = 3.0):
        super().__init__()
        self.t_brake_s, self.decel = t_brake_s, decel_mps2

    def plan(self, inp: PlannerInput) -> PlanResult:
        s0 = self._ego_s(inp)
        n = int(round(self.horizon_s / self.step_s)) + 1
        t = inp.t + self.step_s * np.arange(n)
        a = np.where(t >= self.t_brake_s, -self.decel, 0.0)
        v = np.maximum(0.0, inp.ego.v + np.concatenate([[0.0], np.cumsum(a[:-1] * self.step_s)]))
        a = np.where(v > 0.0, a, 0.0)
        s = s0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * self.step_s)])
        return PlanResult(trajectory=self._along(s0, s, v, a, inp.t, self.step_s))


class Broken:
    """Raises on the first plan call (the harness must report, not hide, planner errors)."""

    name = "broken"

    def reset(self, map, route):
        pass

    def plan(self, inp):
        raise RuntimeError("planner exploded")


class NaNPath(ConstantSpeedPlanner):
    """Returns its constant-speed plan with NaN coordinates (not an exception: no usable trajectory)."""

    name = "nan_path"

    def plan(self, inp: PlannerInput) -> PlanResult:
        import dataclasses

        res = super().plan(inp)
        traj = res.trajectory
        return dataclasses.replace(res, trajectory=dataclasses.replace(traj, x=np.full_like(traj.x, np.nan)))


class Sleepy(ConstantSpeedPlanner):
    """Hangs on its first plan call (the suite's run timeout must end it)."""

    name = "sleepy"

    def plan(self, inp: PlannerInput) -> PlanResult:
        import time

        time.sleep(3600)


class Crash(ConstantSpeedPlanner):
    """Kills its own process (as SUMO crashing inside libsumo would) at its first plan call."""

    name = "crash"

    def plan(self, inp: PlannerInput) -> PlanResult:
        import os
        import signal

        os.kill(os.getpid(), signal.SIGKILL)


class Swerve(ConstantSpeedPlanner):
    """Drives straight off the road at ``angle_rad`` to the lane, then raises after ``t_error_s``
    (a takeover while the ego is off every lane)."""

    name = "swerve"

    def __init__(self, angle_rad: float = 0.6, t_error_s: float = 4.0):
        super().__init__()
        self.angle, self.t_error = angle_rad, t_error_s
        self._yaw = None

    def plan(self, inp: PlannerInput) -> PlanResult:
        from driveirl.api import Trajectory

        if inp.t >= self.t_error:
            raise RuntimeError("swerved")
        if self._yaw is None:
            self._yaw = inp.ego.yaw + self.angle
        n = int(round(self.horizon_s / self.step_s)) + 1
        tau = self.step_s * np.arange(n)
        v = max(inp.ego.v, 5.0)
        return PlanResult(trajectory=Trajectory(
            t=inp.t + tau, x=inp.ego.x + v * tau * np.cos(self._yaw), y=inp.ego.y + v * tau * np.sin(self._yaw),
            yaw=np.full(n, self._yaw), v=np.full(n, v), a=np.zeros(n)))
