"""PDM-Closed's simulation of its proposals: a kinematic bicycle model driven by an LQR tracker,
batched over proposals (tuplan_garage ``BatchLQRTracker`` and ``BatchKinematicBicycleModel``,
both following nuplan-devkit's ``LQRTracker`` / ``KinematicBicycleModel``).

Tracker (per 0.1 s step, every proposal at once):

* longitudinal: a one-step LQR on the speed error ``tracking_horizon`` steps ahead, the
  acceleration held over that horizon: a = q B (v_ref - v) / (q B^2 + r), B = N dt, with v_ref
  the reference speed N steps ahead; below ``stopping_speed_mps`` (both the reference and the
  ego) a P controller, a = -k (v - v_ref), and no steering;
* lateral: state (lateral error e_y, heading error e_psi, steering angle delta) at the rear axle
  against the reference pose of the current step; the linearised dynamics
  e_y' = v e_psi, e_psi' = v (delta / L - kappa), delta' = u (steering rate), Euler-discretised
  along the speed profile the longitudinal command gives and the reference curvature, are
  composed over the N steps into x_N = A x_0 + B u + g (closed form: the step matrices are
  unipotent upper triangular), and u minimises x_N' Q x_N + u' R u (angles wrapped).

Bicycle model (rear-axle reference): first-order lags on the commanded acceleration (0.2 s) and
steering angle (0.05 s), then integration of x, y, yaw, speed and steering.

Where ours differs: the wheelbase is the harness ego's (2.9 m, ``cosim/closed_loop/ego.py``
``VehicleLimits``; nuPlan's Pacifica: 3.089 m) and the harness's actuator limits bound the
simulation as they bound the real ego (acceleration -8 .. +3 m/s^2, jerk 12 m/s^3, steering
0.6 rad, steering rate 0.8 rad/s; PDM: steering pi / 3 only); the speed never goes negative
(the harness's ego does not reverse); the box centre sits half a wheelbase ahead of the rear
axle (the harness's bicycle has l_r = L / 2); position and yaw advance with the step's mean
speed and heading, as the harness's ``ego.step`` (PDM's explicit Euler drifts 0.008 m per
0.1 s step outward on a 40 m curve at 8 m/s, which the LQR then fights: 0.12 m off).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_PI, _TWO_PI = np.pi, 2.0 * np.pi


def _wrap(a):
    """Angle in [-pi, pi) (the plain modulo: cheaper than geometry.wrap_angle on 15 values)."""
    return (a + _PI) % _TWO_PI - _PI


@dataclass(frozen=True)
class TrackerConfig:
    wheelbase_m: float = 2.9  # [m] the harness ego's (cosim VehicleLimits); nuPlan's Pacifica 3.089
    q_lon: float = 10.0  # [-] LQR weight on the speed error (nuPlan / tuplan_garage)
    r_lon: float = 1.0  # [-] LQR weight on the acceleration
    q_lat: tuple[float, float, float] = (1.0, 10.0, 0.0)  # [-] on e_y, e_psi, steering angle
    r_lat: float = 1.0  # [-] on the steering rate
    tracking_horizon: int = 10  # [steps] LQR lookahead (1 s at 0.1 s)
    stopping_gain: float = 0.5  # [1/s] P gain of the stopping controller
    stopping_speed_mps: float = 0.2  # [m/s] below this (reference and ego) the stopping controller
    accel_time_constant_s: float = 0.2  # [s] first-order lag of the acceleration
    steer_time_constant_s: float = 0.05  # [s] first-order lag of the steering angle
    max_accel_mps2: float = 3.0  # [m/s^2] harness actuator limit
    max_decel_mps2: float = 8.0  # [m/s^2] harness actuator limit
    max_jerk_mps3: float = 12.0  # [m/s^3] harness actuator limit
    max_steer_rad: float = 0.6  # [rad] harness (PDM: pi / 3)
    max_steer_rate_radps: float = 0.8  # [rad/s] harness (PDM: none)


@dataclass(frozen=True)
class SimulatedStates:
    """Simulated ego states (P, T + 1) at the box centre; index 0 is the ego now."""

    xy: np.ndarray  # (P, T + 1, 2) [m] box centre
    yaw: np.ndarray  # (P, T + 1) [rad]
    v: np.ndarray  # (P, T + 1) [m/s]
    a: np.ndarray  # (P, T + 1) [m/s^2] longitudinal acceleration
    steer: np.ndarray  # (P, T + 1) [rad]
    yaw_rate: np.ndarray  # (P, T + 1) [rad/s]


def lateral_lqr(ey: np.ndarray, epsi: np.ndarray, delta: np.ndarray, v_prof: np.ndarray, kappa: np.ndarray,
                dt: float, cfg: TrackerConfig) -> np.ndarray:
    """Steering-rate command (P,) [rad/s] of the one-step lateral LQR from the state (e_y [m],
    e_psi [rad], steering [rad]), each (P,), along speeds v_prof and curvatures kappa (P, N)."""
    a = v_prof * dt  # e_y += a e_psi
    b = a / cfg.wheelbase_m  # e_psi += b delta
    n = a.shape[1]
    j = np.arange(n, dtype=float)
    a_sum = a.sum(1)
    sa = a_sum[:, None] - np.cumsum(a, axis=1)  # sum_{i > j} a_i
    bsa = b * sa
    ca = a * kappa  # minus the affine term of e_psi
    # x_N = A x_0 + B u + g; the step matrices are I + a_j E12 + b_j E23, so A12 = sum a,
    # A23 = sum b, A13 = sum_{i > m} a_i b_m; B = dt (sum_m m (b sa)_m, sum_m m b_m, N);
    # g = -(sum_j (a kappa)_j sa_j, sum_j (a kappa)_j, 0)
    z1 = ey + a_sum * epsi + bsa.sum(1) * delta - (ca * sa).sum(1)
    z2 = _wrap(epsi + b.sum(1) * delta - ca.sum(1))
    q1, q2, q3 = cfg.q_lat
    B1, B2, B3 = dt * (bsa @ j), dt * (b @ j), dt * n
    num = q1 * B1 * z1 + q2 * B2 * z2 + q3 * B3 * _wrap(delta)
    den = q1 * B1 * B1 + q2 * B2 * B2 + (q3 * B3 * B3 + cfg.r_lat)
    return -num / den


def _lqr_weights(N: int) -> tuple[np.ndarray, np.ndarray]:
    """Weights over the horizon steps j = 0 .. N - 1 that make :func:`lateral_lqr`'s sums
    polynomials in (v, beta) when the speeds are v_j = v + beta j (a held acceleration):
    sum_{i > j} v_i = v (N - 1 - j) + beta R_j with R_j = sum_{i > j} i. Returns (curvature
    weights (N, 5): 1, j, N - 1 - j, j (N - 1 - j) + R_j, j R_j; and their sums without curvature
    and times j, (2, 5))."""
    j = np.arange(N, dtype=float)
    wa = N - 1 - j
    R = j.sum() - np.cumsum(j)
    W = np.stack([np.ones(N), j, wa, j * wa + R, j * R], 1)
    return W, np.stack([W.sum(0), j @ W])


def simulate(ref_xy: np.ndarray, ref_yaw: np.ndarray, ref_v: np.ndarray, ref_kappa: np.ndarray,
             x0: tuple[float, float, float, float, float, float], n_steps: int, dt: float,
             cfg: TrackerConfig = TrackerConfig()) -> SimulatedStates:
    """Track the reference trajectories of the *rear axle* (ref_xy (P, K, 2), path heading
    ref_yaw, speed ref_v, path curvature ref_kappa (P, K), K > n_steps, step dt) from the ego
    state x0 = (x, y, yaw, v, a, steering) of the box centre, for n_steps steps. The lateral LQR
    is :func:`lateral_lqr` in closed form (the same numbers to rounding; a test compares them)."""
    P, K = ref_v.shape
    L, N, half = cfg.wheelbase_m, cfg.tracking_horizon, 0.5 * cfg.wheelbase_m
    sh, ch = np.sin(ref_yaw), np.cos(ref_yaw)
    rx, ry = ref_xy[..., 0], ref_xy[..., 1]
    steps = np.arange(n_steps)
    v_refs = ref_v[:, np.minimum(steps + N, K - 1)]  # (P, n) reference speed N steps ahead
    W, (s0, s1) = _lqr_weights(N)
    kw = ref_kappa[:, np.minimum(steps[:, None] + np.arange(N), K - 1)] @ W  # (P, n, 5) curvature sums
    S1, S2 = s0[1], s1[1]  # sum j, sum j^2
    cx, cy, yaw0, v0, a0, d0 = (float(q) for q in x0)
    X = np.empty((6, P, n_steps + 1))  # x, y, yaw (rear axle), v, a, steering
    X[:, :, 0] = np.array([cx - half * np.cos(yaw0), cy - half * np.sin(yaw0), yaw0, max(v0, 0.0), a0, d0])[:, None]
    x, y, th, v, acc, delta = X[:, :, 0].copy()
    B_lon = N * dt
    g_lon = cfg.q_lon * B_lon / (cfg.q_lon * B_lon * B_lon + cfg.r_lon)
    k_lag_a = dt / (dt + cfg.accel_time_constant_s)
    k_lag_d = dt / (dt + cfg.steer_time_constant_s)
    da_max, v_stop = cfg.max_jerk_mps3 * dt, cfg.stopping_speed_mps
    lo_a, hi_a = -cfg.max_decel_mps2, cfg.max_accel_mps2
    r_max, d_max = cfg.max_steer_rate_radps, cfg.max_steer_rad
    q1, q2, q3 = cfg.q_lat
    B3 = dt * N
    c2, c3 = dt * dt / L, dt ** 3 / L
    for k in range(n_steps):
        ey = (y - ry[:, k]) * ch[:, k] - (x - rx[:, k]) * sh[:, k]
        epsi = _wrap(th - ref_yaw[:, k])
        v_ref = v_refs[:, k]
        stop = (v_ref <= v_stop) & (v <= v_stop)
        a_cmd = np.where(stop, cfg.stopping_gain, g_lon) * (v_ref - v)
        # lateral LQR along v_j = v + beta j (see lateral_lqr and _lqr_weights)
        beta = a_cmd * dt
        vv, vb, bb = v * v, v * beta, beta * beta
        a_sum = dt * (N * v + beta * S1)
        bsa_sum = c2 * (vv * s0[2] + vb * s0[3] + bb * s0[4])
        B1 = c3 * (vv * s1[2] + vb * s1[3] + bb * s1[4])
        B2 = c2 * (v * S1 + beta * S2)
        kk = kw[:, k]
        ca_sum = dt * (v * kk[:, 0] + beta * kk[:, 1])
        casa_sum = dt * dt * (vv * kk[:, 2] + vb * kk[:, 3] + bb * kk[:, 4])
        z1 = ey + a_sum * epsi + bsa_sum * delta - casa_sum
        z2 = _wrap(epsi + a_sum / L * delta - ca_sum)
        u = -(q1 * B1 * z1 + q2 * B2 * z2 + q3 * B3 * delta) / (q1 * B1 * B1 + q2 * B2 * B2 + (q3 * B3 * B3 + cfg.r_lat))
        # actuator lags and limits, then Euler integration (rear axle)
        a_new = acc + k_lag_a * (a_cmd - acc)
        a_new = np.minimum(np.maximum(a_new, np.maximum(acc - da_max, lo_a)), np.minimum(acc + da_max, hi_a))
        rate = np.where(stop, 0.0, np.minimum(np.maximum(k_lag_d * u, -r_max), r_max))
        v_new = v + a_new * dt
        a_new = np.where(v_new < 0.0, -v / dt, a_new)  # no reversing: stop exactly
        v_new = np.maximum(v_new, 0.0)
        vdt = 0.5 * (v + v_new) * dt  # midpoint rule, as the harness's ego (PDM: Euler)
        dth = vdt * np.tan(delta) / L
        x = x + vdt * np.cos(th + 0.5 * dth)
        y = y + vdt * np.sin(th + 0.5 * dth)
        th = _wrap(th + dth)
        v = v_new
        acc = a_new
        delta = np.minimum(np.maximum(delta + rate * dt, -d_max), d_max)
        X[:, :, k + 1] = (x, y, th, v, acc, delta)
    xr, yr, th_all, v_all, a_all, d_all = X
    xy = np.stack([xr + half * np.cos(th_all), yr + half * np.sin(th_all)], axis=-1)
    return SimulatedStates(xy=xy, yaw=th_all, v=v_all, a=a_all, steer=d_all, yaw_rate=v_all * np.tan(d_all) / L)
