"""The ego's vehicle model and tracking controller: how a planned Trajectory becomes motion.

A kinematic bicycle model (reference point: the box centre, slip angle from the steering
angle) driven by a tracking controller: longitudinal feed-forward of the plan's acceleration
plus speed and along-track position feedback; lateral: the planned path's curvature fed
forward plus cross-track and course feedback at the nearest point of the path.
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
    preview_s: float = 0.1  # [s] how far ahead on the plan the fed-forward acceleration is read
    lookahead_min_m: float = 4.0  # [m] lateral feedback distance d (errors decay over ~d) floor
    lookahead_time_s: float = 0.9  # [s] d grows with speed
    damping: float = 1.0  # [-] damping ratio of the lateral error dynamics (1 = critical)
    curvature_window_s: float = 0.25  # [s] feed-forward: mean path curvature over this far ahead
    curvature_window_min_m: float = 1.0  # [m] ... but at least this far


def _interp(traj: Trajectory, t: float, *fields: str) -> tuple[float, ...]:
    """The trajectory's ``fields`` (e.g. "x", "v") at time t [s], clamped to its ends."""
    tt = np.clip(t, traj.t[0], traj.t[-1])
    return tuple(float(np.interp(tt, traj.t, getattr(traj, f))) for f in fields)


def track(state: EgoState, traj: Trajectory, gains: TrackerGains = TrackerGains(),
          limits: VehicleLimits = VehicleLimits()) -> tuple[float, float]:
    """Desired (acceleration [m/s^2], steering angle [rad]) to follow ``traj`` from ``state``.

    The acceleration is fed forward from ``preview_s`` ahead (the actuator's jerk limit lags);
    the speed and position errors are taken now, so a plan that starts at the ego's state is
    commanded exactly its own acceleration. (Comparing the speed ``preview_s`` ahead with the
    current one counted the feed-forward twice: 1 + k_speed * preview_s = 1.12 times the
    plan's acceleration, a -5 m/s^2 plan braked at 5.6 m/s^2.)"""
    (a_r,) = _interp(traj, state.t + gains.preview_s, "a")
    x_r, y_r, v_r = _interp(traj, state.t, "x", "y", "v")  # where and how fast the plan says the ego is now
    c, s = math.cos(state.yaw), math.sin(state.yaw)
    e_lon = (x_r - state.x) * c + (y_r - state.y) * s
    a_cmd = a_r + gains.k_speed * (v_r - state.v) + gains.k_pos * e_lon
    if v_r < 0.05 and a_r <= 0.0 and state.v < 0.3:  # plan says stand still: hold the brake
        a_cmd = min(a_cmd, -1.0)
    steer = _lateral(state, traj, gains, limits)
    return a_cmd, steer


def _lateral(state: EgoState, traj: Trajectory, gains: TrackerGains, limits: VehicleLimits) -> float:
    """Steering angle [rad]: the path curvature ahead fed forward, plus feedback on the signed
    cross-track error e_y and course error e_psi (heading plus slip angle) at the nearest point
    of the planned path: kappa = kappa_path - e_y / d^2 - 2 zeta e_psi / d. In arc length this makes
    e_y'' + (2 zeta / d) e_y' + e_y / d^2 = 0: errors decay over about d metres whatever the
    speed. Unlike pure pursuit (which steers at a chord to a point a lookahead ahead) it does not
    cut the corner on a curve: the replaced pure pursuit put the ego ~0.5 m inside right turns,
    off the drivable area (takeovers "offroad" in the paper_test suite)."""
    px, py = np.asarray(traj.x, float), np.asarray(traj.y, float)
    yaw_p = np.unwrap(np.asarray(traj.yaw, float))
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(px), np.diff(py)))])
    # nearest point: on the segments of the polyline (foot of the perpendicular)
    if len(px) < 2:
        return 0.0
    ax, ay = px[:-1], py[:-1]
    dx, dy = np.diff(px), np.diff(py)
    seg2 = np.maximum(dx * dx + dy * dy, 1e-12)
    u = np.clip(((state.x - ax) * dx + (state.y - ay) * dy) / seg2, 0.0, 1.0)
    fx, fy = ax + u * dx, ay + u * dy
    j = int(np.argmin((state.x - fx) ** 2 + (state.y - fy) ** 2))
    s0 = float(s[j] + u[j] * np.sqrt(seg2[j]))
    psi0 = float(np.interp(s0, s, yaw_p)) if s[-1] > 1e-6 else float(yaw_p[0])
    e_y = -(state.x - fx[j]) * math.sin(psi0) + (state.y - fy[j]) * math.cos(psi0)  # left of path > 0
    beta = math.atan(0.5 * math.tan(state.steering))  # the centre moves along yaw + beta
    e_psi = float(wrap_angle(state.yaw + beta - psi0))
    w = max(gains.curvature_window_min_m, gains.curvature_window_s * state.v)
    s1 = min(s0 + w, float(s[-1]))
    kappa_ff = (float(np.interp(s1, s, yaw_p)) - psi0) / (s1 - s0) if s1 - s0 > 0.1 else 0.0
    d = max(gains.lookahead_min_m, gains.lookahead_time_s * state.v)
    kappa = kappa_ff - e_y / (d * d) - 2.0 * gains.damping * e_psi / d
    # centre-referenced bicycle: kappa = 2 sin(beta) / L, tan(beta) = tan(delta) / 2
    sin_beta = float(np.clip(0.5 * kappa * limits.wheelbase_m, -0.99, 0.99))
    return math.atan(2.0 * math.tan(math.asin(sin_beta)))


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
