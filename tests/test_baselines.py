"""IDM and constant-speed baselines on synthetic routes with known answers."""
from __future__ import annotations

import math

import numpy as np
import pytest

from driveirl.api import Agents, EgoState, MapContext, PlannerInput, Route
from driveirl.baselines.constant_speed import ConstantSpeedPlanner
from driveirl.baselines.idm import IDMPlanner
from driveirl.baselines.route_follower import speed_envelope


def _route(limit_of_s) -> Route:
    s = np.arange(0.0, 400.0, 0.5)
    return Route(lane_ids=("l",), centerline=np.stack([s, np.zeros_like(s)], 1), s=s,
                 speed_limit=np.array([limit_of_s(x) for x in s]))


def _plan(planner, route, v=15.0, x=10.0):
    ctx = MapContext(lanes=())
    planner.reset(ctx, route)
    ego = EgoState(t=0.0, x=x, y=0.0, yaw=0.0, v=v, a=0.0, steering=0.0)
    return planner.plan(PlannerInput(step=0, t=0.0, ego=ego, agents=Agents.empty(4), map=ctx, route=route)).trajectory


def test_speed_envelope_brakes_into_a_slow_stretch():
    s = np.arange(0.0, 201.0, 1.0)
    limit = np.where(s >= 100.0, 5.0, 15.0)
    env = speed_envelope(s, limit, decel=3.0)
    assert env[100] == 5.0 and env[150] == 5.0
    assert env[90] == pytest.approx(math.sqrt(25.0 + 2 * 3.0 * 10.0))  # 9.22 m/s ten metres before
    assert env[0] == 15.0  # far enough back, the limit itself
    assert np.all(env <= limit)


def test_idm_slows_before_a_turnaround_not_on_it():
    route = _route(lambda x: 5.6 if x >= 60.0 else 15.6)  # the ego at 10 m, 50 m before it
    tr = _plan(IDMPlanner(), route)
    at = float(np.interp(60.0, tr.x, tr.v))
    assert at <= 5.6 + 0.05  # it arrives at the limit, braking at b = 3 m/s^2 at most
    assert tr.a.min() >= -3.0 - 1e-9


def test_idm_free_road_accelerates_to_the_limit():
    tr = _plan(IDMPlanner(), _route(lambda x: 15.0), v=5.0)
    assert tr.v[-1] > 10.0 and np.all(np.diff(tr.v) >= -1e-9)


def test_constant_speed_keeps_its_speed():
    tr = _plan(ConstantSpeedPlanner(), _route(lambda x: 15.0), v=7.0)
    np.testing.assert_allclose(tr.v, 7.0)
    assert tr.x[-1] - tr.x[0] == pytest.approx(7.0 * 8.0, rel=1e-6)
