"""Vehicle model and tracker: limits hold, straight and circular motion match hand values."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.closed_loop.ego import VehicleLimits, step, track
from driveirl.api import EgoState, Trajectory


def _ego(**kw):
    d = dict(t=0.0, x=0.0, y=0.0, yaw=0.0, v=10.0, a=0.0, steering=0.0)
    d.update(kw)
    return EgoState(**d)


def test_straight_constant_accel_matches_kinematics():
    s = _ego(v=10.0, a=1.0)
    for _ in range(10):
        s = step(s, 1.0, 0.0, 0.1)
    assert s.v == pytest.approx(11.0)
    assert s.x == pytest.approx(10.0 * 1.0 + 0.5 * 1.0 * 1.0 ** 2)
    assert s.y == pytest.approx(0.0) and s.yaw == pytest.approx(0.0)


def test_jerk_accel_and_steering_rate_limits():
    lim = VehicleLimits()
    s = step(_ego(), -20.0, 1.0, 0.1)
    assert s.a == pytest.approx(-lim.max_jerk_mps3 * 0.1)  # jerk-limited first step
    assert s.steering == pytest.approx(lim.max_steer_rate_radps * 0.1)
    for _ in range(50):
        s = step(s, -20.0, 1.0, 0.1)
    assert s.steering == pytest.approx(lim.max_steer_rad)
    assert s.v == 0.0 and s.v >= 0.0  # no reversing


def test_constant_steering_drives_a_circle_of_the_bicycle_radius():
    delta, L = 0.1, VehicleLimits().wheelbase_m
    s = _ego(v=5.0, steering=delta)
    for _ in range(200):
        s = step(s, 0.0, delta, 0.01)
    # centre-referenced kinematic bicycle: R = (L/2) / sin(beta), beta = atan(tan(delta)/2)
    beta = math.atan(0.5 * math.tan(delta))
    omega = 5.0 / (L / 2.0) * math.sin(beta)
    assert s.yaw == pytest.approx(omega * 2.0, rel=1e-3)


def test_tracker_converges_onto_an_offset_straight_plan():
    t = np.arange(0, 8.01, 0.1)
    traj = lambda t0: Trajectory(t=t0 + t, x=10.0 * (t0 + t), y=np.full_like(t, 1.0), yaw=np.zeros_like(t),
                                 v=np.full_like(t, 10.0), a=np.zeros_like(t))
    s = _ego(x=0.0, y=0.0)
    for k in range(100):
        a, d = track(s, traj(s.t))
        s = step(s, a, d, 0.1)
    assert s.y == pytest.approx(1.0, abs=0.05)
    assert s.v == pytest.approx(10.0, abs=0.05)
    assert abs(s.yaw) < 0.01


@pytest.mark.parametrize("a_plan", [-5.0, -3.5, 0.25, 2.0])
def test_tracker_commands_the_plans_own_acceleration(a_plan):
    """A constant-acceleration plan from the ego's state (the planner replans every step) is
    commanded exactly; after the jerk-limited ramp the ego accelerates as planned."""
    t = np.arange(0, 8.01, 0.1)

    def plan(s):
        v = np.maximum(s.v + a_plan * t, 0.0)
        return Trajectory(t=s.t + t, x=s.x + s.v * t + 0.5 * a_plan * t ** 2, y=np.zeros_like(t),
                          yaw=np.zeros_like(t), v=v, a=np.full_like(t, a_plan))

    s = _ego(v=14.0, a=a_plan)
    assert track(s, plan(s))[0] == pytest.approx(a_plan, abs=1e-9)
    s = _ego(v=14.0, a=0.0)
    for _ in range(10):
        s = step(s, track(s, plan(s))[0], 0.0, 0.1)
    assert s.a == pytest.approx(a_plan, abs=1e-6)


def _circle_plan(s, R: float, v: float) -> Trajectory:
    """8 s at speed v along the circle of radius R centred at (0, R) (a left turn), from the
    point of the circle nearest the ego."""
    t = np.arange(0, 8.01, 0.1)
    th = math.atan2(s.x, R - s.y) + v * t / R
    return Trajectory(t=s.t + t, x=R * np.sin(th), y=R - R * np.cos(th), yaw=th,
                      v=np.full_like(t, v), a=np.zeros_like(t))


@pytest.mark.parametrize("R, v", [(8.0, 4.0), (12.0, 6.0), (30.0, 12.0)])
def test_tracker_follows_a_circle_without_cutting_the_corner(R, v):
    """Curvature feed-forward: on a steady turn the ego stays on the planned circle (pure
    pursuit with a 4-11 m lookahead settled 0.57-0.77 m inside these circles)."""
    s = _ego(v=v)
    err = []
    for _ in range(150):
        a, d = track(s, _circle_plan(s, R, v))
        s = step(s, a, d, 0.1)
        err.append(math.hypot(s.x, s.y - R) - R)
    assert max(abs(e) for e in err) < 0.25  # the entry transient (steering-rate limit)
    assert abs(err[-1]) < 0.02
