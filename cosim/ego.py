"""The ego's vehicle model and tracking controller: how a planned Trajectory becomes motion.

A kinematic bicycle model (reference point: the box centre, slip angle from the steering
angle) driven by a tracking controller: longitudinal feed-forward of the plan's acceleration
plus speed and along-track position feedback; lateral pure pursuit on the planned path.
Actuator limits bound acceleration, jerk, steering angle and steering rate, so the ego cannot
do what a real car could not (the paper's open-loop evaluation "teleported" the ego).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from driveirl.api import EgoState, Trajectory
from driveirl.geometry import wrap_angle


@dataclass(frozen=True)
class VehicleLimits:
    wheelbase_m: float = 2.9  # [m]
    max_accel_mps2: float = 3.0  # [m/s^2]
    max_decel_mps2: float = 8.0  # [m/s^2] (emergency braking)
    max_jerk_mps3: float = 12.0  # [m/s^3] actuator bound on |da/dt|
    max_steer_rad: float = 0.6  # [rad]
    max_steer_rate_radps: float = 0.8  # [rad/s]


@dataclass(frozen=True)
class TrackerGains:
    k_speed: float = 1.2  # [1/s] speed error -> acceleration
    k_pos: float = 0.4  # [1/s^2] along-track position error -> acceleration
    preview_s: float = 0.1  # [s] how far ahead on the plan the longitudinal reference is read
    lookahead_min_m: float = 4.0  # [m] pure-pursuit lookahead floor
    lookahead_time_s: float = 0.9  # [s] lookahead grows with speed


def _interp(traj: Trajectory, t: float) -> tuple[float, float, float, float, float]:
    tt = np.clip(t, traj.t[0], traj.t[-1])
    return tuple(float(np.interp(tt, traj.t, arr)) for arr in (traj.x, traj.y, traj.v, traj.a)) + (
        float(np.interp(tt, traj.t, np.unwrap(traj.yaw))),)


def track(state: EgoState, traj: Trajectory, gains: TrackerGains = TrackerGains(),
          limits: VehicleLimits = VehicleLimits()) -> tuple[float, float]:
    """Desired (acceleration [m/s^2], steering angle [rad]) to follow ``traj`` from ``state``."""
    _, _, v_r, a_r, _ = _interp(traj, state.t + gains.preview_s)
    x_r, y_r, _, _, _ = _interp(traj, state.t)  # where the plan says the ego should be now
    c, s = math.cos(state.yaw), math.sin(state.yaw)
    e_lon = (x_r - state.x) * c + (y_r - state.y) * s
    a_cmd = a_r + gains.k_speed * (v_r - state.v) + gains.k_pos * e_lon
    if v_r < 0.05 and a_r <= 0.0 and state.v < 0.3:  # plan says stand still: hold the brake
        a_cmd = min(a_cmd, -1.0)
    # pure pursuit on the planned path (points ahead of the ego only)
    ld = max(gains.lookahead_min_m, gains.lookahead_time_s * state.v)
    px, py = np.asarray(traj.x), np.asarray(traj.y)
    rel_x = (px - state.x) * c + (py - state.y) * s
    rel_y = -(px - state.x) * s + (py - state.y) * c
    dist = np.hypot(rel_x, rel_y)
    ahead = (rel_x > 0.5) & (dist >= ld)
    if ahead.any():
        k = int(np.argmax(ahead))
        tx, ty = rel_x[k], rel_y[k]
    else:  # the plan ends within the lookahead: extend along its final heading
        hd = traj.yaw[-1] - state.yaw
        ex, ey = rel_x[-1] + ld * math.cos(hd), rel_y[-1] + ld * math.sin(hd)
        tx, ty = ex, ey
    l2 = tx * tx + ty * ty
    curvature = 2.0 * ty / max(l2, 1e-6)
    steer = math.atan(curvature * limits.wheelbase_m)
    return a_cmd, steer


def step(state: EgoState, a_cmd: float, steer_cmd: float, dt: float,
         limits: VehicleLimits = VehicleLimits()) -> EgoState:
    """Advance the kinematic bicycle model by ``dt`` under actuator limits."""
    da = limits.max_jerk_mps3 * dt
    a = float(np.clip(a_cmd, state.a - da, state.a + da))
    a = float(np.clip(a, -limits.max_decel_mps2, limits.max_accel_mps2))
    ds = limits.max_steer_rate_radps * dt
    delta = float(np.clip(steer_cmd, state.steering - ds, state.steering + ds))
    delta = float(np.clip(delta, -limits.max_steer_rad, limits.max_steer_rad))
    v0 = state.v
    v1 = v0 + a * dt
    if v1 < 0.0:  # no reversing: stop exactly
        v1, a = 0.0, -v0 / dt
    v_mid = 0.5 * (v0 + v1)
    lr = limits.wheelbase_m / 2.0
    beta = math.atan(0.5 * math.tan(delta))
    yaw_mid = state.yaw + 0.5 * dt * v_mid / lr * math.sin(beta)
    x = state.x + v_mid * math.cos(yaw_mid + beta) * dt
    y = state.y + v_mid * math.sin(yaw_mid + beta) * dt
    yaw = float(wrap_angle(state.yaw + dt * v_mid / lr * math.sin(beta)))
    return replace(state, t=state.t + dt, x=x, y=y, yaw=yaw, v=v1, a=a, steering=delta)
