"""PDM-Closed's scoring of simulated proposals: nuPlan's closed-loop metrics re-implemented over
proposals x time x agents in numpy (tuplan_garage ``PDMScorer``).

score = NC x DAC x DDC x (5 progress + 5 TTC + 4 speed limit + 2 comfort) / 16

* **NC**, no at-fault collision (multiplier, 0 or 1): the simulated ego box overlaps a forecast
  box. Road users the ego overlaps now are ignored (PDM's ``collided_track_ids``), and each road
  user is judged at its *first* overlap (PDM remembers a not-at-fault one and ignores it after),
  with nuPlan's collision types: the ego stopped (<= 0.05 m/s): not at fault; the other one
  stopped: at fault; the ego's front bumper in it: at fault; its rear bumper in it: not at fault;
  otherwise lateral: at fault only while the ego is in multiple lanes (a corner outside the route
  lane) or off the drivable area. Every road user here is a vehicle, pedestrian
  or cyclist (nuPlan's AGENT_TYPES: score 0; static objects' 0.5 does not occur).
* **DAC**, drivable-area compliance (multiplier, 0 or 1): a corner of the simulated box leaves the
  drivable area by more than ``drivable_margin_m`` (or by more than it already does now: the
  present is no choice) at some step after now. The drivable area is the planner's corridor (see
  pdm_route.py), not nuPlan's map polygons; the margin, 0.3 m, is the harness's offroad takeover
  tolerance (nuPlan: 0 on its wider road polygons; with 0 the strip's 9 m-radius turnaround, a
  3.2 m lane, failed every proposal: a perfectly tracked box's outer front corner overhangs it by
  7 cm).
* **DDC**, driving-direction compliance (multiplier, 1 / 0.5 / 0): the longest distance the centre
  travels outside the route's same-direction lanes, < 2 m: 1, < 6 m: 0.5, else 0. With our
  corridor the same-direction lanes are the drivable area, so DAC fails first (kept for fidelity).
* **progress** (weight 5): the centre's progress along the route centreline, over the best
  proposal's among those with a nonzero multiplier (all 1 when the best makes <= 0.1 m).
* **TTC** (weight 5, 0 or 1): nuPlan's constant-velocity projection, 0.3 s steps up to 0.9 s (the
  0.95 s bound), of the ego box along its heading meets a forecast box, at a step where the ego
  moves (>= 5e-3 m/s), with the other one ahead (bearing within 30 deg of the heading) or, while
  the ego is in multiple lanes / a junction / off the area, anywhere but behind (beyond 150 deg);
  judged at each road user's first such contact, like NC.
* Ours, for both NC and TTC: a road user right *behind* the ego now (bearing beyond 150 deg from
  its rear axle, laterally within the two half widths: in its lane) heading within 45 deg of its
  heading is not judged. Its constant-velocity forecast drives straight through an ego that
  slows or turns (the forecast follower meets a turning ego's side or its projected box: a
  "lateral" collision or a TTC "ahead" while the ego overhangs its lane); nuPlan would call the
  real event a rear collision, not the ego's fault. Followers in other lanes are judged.
* **speed limit** (weight 4; ours: tuplan_garage leaves it out, nuPlan weighs it 4):
  max(0, 1 - integral of the overspeed / (2.23 m/s x horizon)), nuPlan's
  ``speed_limit_violation`` with its ``max_overspeed_value_threshold``.
* **comfort** (weight 2, 0 or 1): the six nuPlan comfort bounds on Savitzky-Golay smoothed
  signals with PDM's windows (the whole horizon, 8 samples for the acceleration before a jerk, 5
  for yaw rate and yaw acceleration). Ours: the lateral acceleration is v x yaw rate (PDM's
  bicycle state has none, so its lateral bound never binds).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
import math

import numpy as np

from driveirl.geometry import box_separation, wrap_angle
from driveirl.baselines.pdm_tracker import SimulatedStates

# nuPlan's comfort bounds (nuplan-devkit ego_is_comfortable metrics: ego_lon_acceleration,
# ego_lat_acceleration, ego_yaw_rate, ego_yaw_acceleration, ego_lon_jerk, ego_jerk; the values
# tuplan_garage's pdm_comfort_metrics.py uses): name -> (lower, upper), strict inequalities
COMFORT_BOUNDS = {
    "lon_accel": (-4.05, 2.40),  # [m/s^2]
    "lat_accel": (-4.89, 4.89),  # [m/s^2]
    "yaw_rate": (-0.95, 0.95),  # [rad/s]
    "yaw_accel": (-1.93, 1.93),  # [rad/s^2]
    "jerk_lon": (-4.13, 4.13),  # [m/s^3]
    "jerk": (-8.37, 8.37),  # [m/s^3] (of the acceleration's magnitude)
}


@dataclass(frozen=True)
class ScorerConfig:
    w_progress: float = 5.0  # [-] nuPlan / PDM weights
    w_ttc: float = 5.0
    w_speed_limit: float = 4.0  # nuPlan's; tuplan_garage: 0
    w_comfort: float = 2.0
    ttc_steps: tuple[int, ...] = (0, 3, 6, 9)  # [steps of 0.1 s] TTC projections (PDM: arange(0, 10, 3))
    ttc_stopped_mps: float = 5e-3  # [m/s] an ego this slow is not judged for TTC (PDM)
    stopped_mps: float = 0.05  # [m/s] nuPlan's stopped threshold of the collision types
    ahead_deg: float = 30.0  # [deg] nuPlan is_agent_ahead tolerance
    behind_deg: float = 150.0  # [deg] nuPlan is_agent_behind
    ignore_followers: bool = True  # (ours) road users behind the ego now, heading its way, are not judged
    follower_heading_deg: float = 45.0  # [deg] ... within this of the ego's heading
    progress_min_m: float = 0.1  # [m] PDM PROGRESS_DISTANCE_THRESHOLD
    ddc_compliant_m: float = 2.0  # [m] PDM DRIVING_DIRECTION_COMPLIANCE_THRESHOLD
    ddc_violation_m: float = 6.0  # [m] PDM DRIVING_DIRECTION_VIOLATION_THRESHOLD
    drivable_margin_m: float = 0.3  # [m] a corner may leave the corridor by this much (the harness's max_offroad_m)
    max_overspeed_mps: float = 2.23  # [m/s] nuPlan speed_limit_violation threshold
    comfort_bounds: dict = field(default_factory=lambda: dict(COMFORT_BOUNDS))


@dataclass(frozen=True)
class EgoFrenet:
    """Where the simulated ego is relative to the route, per proposal and step (P, T + 1)."""

    s: np.ndarray  # [m] arc position of the box centre on the route centreline
    outside_m: np.ndarray  # [m] worst corner's distance outside the corridor (0 inside)
    centre_out: np.ndarray  # bool: the centre outside the same-direction lanes
    multi: np.ndarray  # bool: in multiple lanes (a corner outside the route lane)
    junction: np.ndarray  # bool: the centre on a junction-internal lane of the route (nuPlan's intersection)
    limit: np.ndarray  # [m/s] speed limit at s


@dataclass(frozen=True)
class Forecast:
    """Road users at constant velocity on the 0.1 s grid, from now (N, H, ...), H >= T + 1 + 9."""

    xy: np.ndarray  # (N, H, 2) [m] box centre
    yaw: np.ndarray  # (N,) [rad]
    v: np.ndarray  # (N,) [m/s]
    half_length: np.ndarray  # (N,) [m]
    half_width: np.ndarray  # (N,) [m]


@dataclass(frozen=True)
class Scores:
    score: np.ndarray  # (P,) in [0, 1]
    no_collision: np.ndarray  # (P,) NC
    drivable: np.ndarray  # (P,) DAC
    direction: np.ndarray  # (P,) DDC
    progress: np.ndarray  # (P,) normalised progress
    ttc: np.ndarray  # (P,) 0 / 1
    speed_limit: np.ndarray  # (P,)
    comfort: np.ndarray  # (P,) 0 / 1
    progress_m: np.ndarray  # (P,) [m] raw progress
    collision_time_s: np.ndarray  # (P,) [s] first at-fault collision, inf when none
    ttc_time_s: np.ndarray  # (P,) [s] first TTC infraction, inf when none

    @property
    def multiplier(self) -> np.ndarray:
        return self.no_collision * self.drivable * self.direction


# ------------------------------------------------------------------ Savitzky-Golay (numpy)
@lru_cache(maxsize=32)
def savgol_operator(n: int, window: int, order: int, deriv: int) -> np.ndarray:
    """(n, n) matrix M with y @ M.T = scipy.signal.savgol_filter(y, window, order, deriv,
    delta=1, mode='interp') for odd windows (for an even one: the same least-squares fits,
    evaluated at the samples). The window is clipped to n, the order to window - 1."""
    w = max(min(window, n), 1)
    order = min(order, w - 1)
    M = np.zeros((n, n))
    if deriv > order:
        return M
    x = np.arange(w) - (w - 1) / 2.0
    fit = np.linalg.pinv(np.vander(x, order + 1, increasing=True))  # (order + 1, w)
    k = np.arange(deriv, order + 1)
    falling = np.array([math.perm(int(j), deriv) for j in k], float)
    for i in range(n):
        st = min(max(i - w // 2, 0), n - w)
        xi = i - st - (w - 1) / 2.0
        M[i, st:st + w] = (falling * xi ** (k - deriv)) @ fit[k]
    return M


def savgol(y: np.ndarray, window: int, order: int, deriv: int = 0, dt: float = 1.0) -> np.ndarray:
    """Savitzky-Golay filter along the last axis of y (..., n) (see :func:`savgol_operator`)."""
    return y @ savgol_operator(y.shape[-1], window, order, deriv).T / dt ** deriv


def comfortable(sim: SimulatedStates, dt: float, bounds: dict = COMFORT_BOUNDS) -> np.ndarray:
    """(P,) bool: all six comfort bounds hold over the horizon (PDM's ego_is_comfortable)."""
    n = sim.v.shape[1]
    lat = sim.v * sim.yaw_rate
    yaw = np.unwrap(sim.yaw, axis=1)
    sig = {
        "lon_accel": savgol(sim.a, n, 2),
        "lat_accel": savgol(lat, n, 2),
        "jerk": savgol(savgol(np.hypot(sim.a, lat), 8, 2), n, 2, 1, dt),
        "jerk_lon": savgol(savgol(sim.a, 8, 2), n, 2, 1, dt),
        "yaw_rate": savgol(yaw, 5, 2, 1, dt),
        "yaw_accel": savgol(yaw, 5, 3, 2, dt),
    }
    ok = np.ones(sim.v.shape[0], bool)
    for name, (lo, hi) in bounds.items():
        ok &= (sig[name] > lo).all(1) & (sig[name] < hi).all(1)
    return ok


# ------------------------------------------------------------------ contacts
def _first_contacts(e_xy, e_yaw, hl_e, hw_e, a_xy, fc: Forecast, extra: np.ndarray | None = None):
    """Overlaps (..., N) bool of ego boxes (centres e_xy (..., 2), yaw (...)) with the road users
    at a_xy (..., N, 2); only pairs whose bounding circles meet are tested exactly."""
    d = e_xy[..., None, :] - a_xy
    r = math.hypot(hl_e, hw_e) + np.hypot(fc.half_length, fc.half_width)
    cand = (d[..., 0] ** 2 + d[..., 1] ** 2) <= r * r
    if extra is not None:
        cand &= extra
    out = np.zeros(cand.shape, bool)
    idx = np.nonzero(cand)
    if idx[0].size:
        n = idx[-1]
        yaw = np.broadcast_to(e_yaw[..., None], cand.shape)[idx]
        sep = box_separation(-d[idx][:, 0], -d[idx][:, 1], yaw, hl_e, hw_e, fc.yaw[n], fc.half_length[n],
                             fc.half_width[n])
        out[idx] = sep <= 0.0
    return out


def _bumper_hits(xy, yaw, sign: float, hl_e, hw_e, a_xy, fc: Forecast, n) -> np.ndarray:
    """(M,) bool: the ego's front (sign +1) or rear (-1) bumper segment meets road user n."""
    c, s = np.cos(yaw), np.sin(yaw)
    bx, by = xy[:, 0] + sign * hl_e * c, xy[:, 1] + sign * hl_e * s
    return box_separation(a_xy[:, 0] - bx, a_xy[:, 1] - by, yaw, 0.0, hw_e, fc.yaw[n], fc.half_length[n],
                          fc.half_width[n]) <= 0.0


def _first(mask: np.ndarray, axis: int):
    """(index of the first True along axis, whether any)."""
    return np.argmax(mask, axis=axis), mask.any(axis=axis)


def score_proposals(sim: SimulatedStates, fr: EgoFrenet, fc: Forecast, ego_length: float, ego_width: float,
                    dt: float, cfg: ScorerConfig = ScorerConfig(), rear_axle_m: float = 1.45) -> Scores:
    """PDM's score of every simulated proposal (see the module docstring); ``rear_axle_m``
    [m]: how far behind the box centre the rear axle is (TTC bearings are taken from it)."""
    P, T1 = sim.v.shape
    hl_e, hw_e = ego_length / 2.0, ego_width / 2.0
    N = fc.yaw.shape[0]
    off_now = max(cfg.drivable_margin_m, float(fr.outside_m[0, 0]))
    offroad = fr.outside_m > off_now + 1e-6
    offroad[:, 0] = False
    loose = fr.multi | offroad  # lateral collisions are at fault (nuPlan: multiple lanes or non-drivable)
    inf = np.full(P, np.inf)
    nc, coll_t = np.ones(P), inf.copy()
    ttc, ttc_t = np.ones(P), inf.copy()
    if N:
        a_now = fc.xy[:, :T1].transpose(1, 0, 2)  # (T1, N, 2)
        over = _first_contacts(sim.xy, sim.yaw, hl_e, hw_e, a_now[None], fc)  # (P, T1, N)
        collided = over[0, 0]  # overlapping now: ignored (PDM collided_track_ids)
        # followers: behind the ego now (from its rear axle) and heading its way; their
        # constant-velocity forecast drives through a slowing or turning ego (ours, see above)
        y0 = float(sim.yaw[0, 0])
        rel = fc.xy[:, 0] - (sim.xy[0, 0] - rear_axle_m * np.array([math.cos(y0), math.sin(y0)]))
        bearing0 = np.abs(wrap_angle(np.arctan2(rel[:, 1], rel[:, 0]) - y0))
        lat0 = np.abs(rel[:, 1] * math.cos(y0) - rel[:, 0] * math.sin(y0))
        follower = (bearing0 > math.radians(cfg.behind_deg)) & (lat0 < hw_e + fc.half_width) & \
            (np.abs(wrap_angle(fc.yaw - y0)) < math.radians(cfg.follower_heading_deg))
        if cfg.ignore_followers:
            collided = collided | follower
        over &= ~collided
        t1, has = _first(over, axis=1)  # (P, N)
        p_i, n_i = np.nonzero(has)
        if p_i.size:
            t_i = t1[p_i, n_i]
            xy, yaw = sim.xy[p_i, t_i], sim.yaw[p_i, t_i]
            a_xy = fc.xy[n_i, t_i]
            front = _bumper_hits(xy, yaw, 1.0, hl_e, hw_e, a_xy, fc, n_i)
            rear = _bumper_hits(xy, yaw, -1.0, hl_e, hw_e, a_xy, fc, n_i)
            ego_stopped = sim.v[p_i, t_i] <= cfg.stopped_mps
            track_stopped = fc.v[n_i] <= cfg.stopped_mps
            lateral_fault = ~front & ~rear & loose[p_i, t_i]
            fault = ~ego_stopped & (track_stopped | front | (~rear & lateral_fault))
            nc[p_i[fault]] = 0.0
            np.minimum.at(coll_t, p_i[fault], t_i[fault] * dt)
        # TTC: the ego box projected along its heading, against the road users then
        taus = np.asarray(cfg.ttc_steps, int)
        H = fc.xy.shape[1]
        t_idx = np.minimum(np.arange(T1)[:, None] + taus[None], H - 1)  # (T1, U)
        u = np.stack([np.cos(sim.yaw), np.sin(sim.yaw)], -1)  # (P, T1, 2)
        e_proj = sim.xy[:, :, None] + (sim.v[..., None, None] * taus[:, None] * dt) * u[:, :, None]  # (P, T1, U, 2)
        a_fut = fc.xy[:, t_idx].transpose(1, 2, 0, 3)  # (T1, U, N, 2)
        moving = sim.v >= cfg.ttc_stopped_mps
        extra = moving[:, :, None, None] & ~collided
        hit = _first_contacts(e_proj, np.broadcast_to(sim.yaw[..., None], e_proj.shape[:-1]), hl_e, hw_e,
                              a_fut[None], fc, extra)  # (P, T1, U, N)
        U = taus.size
        f, has = _first(hit.reshape(P, T1 * U, N), axis=1)
        p_i, n_i = np.nonzero(has)
        if p_i.size:
            f_i = f[p_i, n_i]
            t_i, u_i = f_i // U, f_i % U
            c, s = np.cos(sim.yaw[p_i, t_i]), np.sin(sim.yaw[p_i, t_i])
            rear_xy = sim.xy[p_i, t_i] - rear_axle_m * np.stack([c, s], -1)  # bearings from the rear axle
            a_xy = fc.xy[n_i, t_idx[t_i, u_i]]
            bearing = np.abs(wrap_angle(np.arctan2(a_xy[:, 1] - rear_xy[:, 1], a_xy[:, 0] - rear_xy[:, 0])
                                        - sim.yaw[p_i, t_i]))
            ahead = bearing < math.radians(cfg.ahead_deg)
            behind = bearing > math.radians(cfg.behind_deg)
            bad = ahead | ((loose | fr.junction)[p_i, t_i] & ~behind)
            ttc[p_i[bad]] = 0.0
            np.minimum.at(ttc_t, p_i[bad], t_i[bad] * dt)
    dac = np.where(offroad.any(1), 0.0, 1.0)
    # driving direction: the longest stretch travelled with the centre outside
    step = np.concatenate([np.zeros((P, 1)), np.hypot(*np.moveaxis(np.diff(sim.xy, axis=1), -1, 0))], axis=1)
    out = fr.centre_out.copy()
    out[:, 0] = False
    cum = np.cumsum(np.where(out, step, 0.0), axis=1)
    base = np.maximum.accumulate(np.where(out, -np.inf, cum), axis=1)
    run = np.max(cum - np.maximum(base, 0.0), axis=1)
    ddc = np.where(run < cfg.ddc_compliant_m, 1.0, np.where(run < cfg.ddc_violation_m, 0.5, 0.0))
    multiplier = nc * dac * ddc
    # progress along the centreline, normalised by the best admissible proposal's
    prog_m = fr.s[:, -1] - fr.s[:, 0]
    raw = prog_m * multiplier
    best = raw.max(initial=0.0)
    progress = raw / best if best > cfg.progress_min_m else np.where(multiplier > 0.0, 1.0, 0.0)
    over = np.maximum(sim.v[:, 1:] - fr.limit[:, 1:], 0.0).sum(1) * dt
    horizon = max((T1 - 1) * dt, dt)
    speed = np.maximum(0.0, 1.0 - over / (cfg.max_overspeed_mps * horizon))
    comfort = comfortable(sim, dt, cfg.comfort_bounds).astype(float)
    w = np.array([cfg.w_progress, cfg.w_ttc, cfg.w_speed_limit, cfg.w_comfort])
    weighted = (w[:, None] * np.stack([progress, ttc, speed, comfort])).sum(0) / w.sum()
    return Scores(score=multiplier * weighted, no_collision=nc, drivable=dac, direction=ddc, progress=progress,
                  ttc=ttc, speed_limit=speed, comfort=comfort, progress_m=prog_m, collision_time_s=coll_t,
                  ttc_time_s=ttc_t)
