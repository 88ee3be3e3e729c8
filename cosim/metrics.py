"""Per-run metrics: pure, vectorised functions of a :class:`~driveirl.runlog.RunLog` (no SUMO).

Conventions: SI units, yaw [rad] counter-clockwise from +x, positions at box centres. "Ego
frame" = origin at the ego box centre, +x along the ego yaw, +y to its left. A collision counts
for the driver under test only at the steps it drove; the takeover recovery's are
``recovery_collision`` (cosim/attribution.py). Every other per-step check and score runs over
the same steps, the driver under test's (:func:`own_steps`): a takeover recovery is neither
credited nor blamed (the takeover rate counts it), and its route progress, distance and L2 are
not the planner's. A planner run with no step of its own scores 0 (``planner_drove`` false).
``planner_mode_fraction`` says how much of the run was the planner's.

Low-level signals
-----------------
collisions
    Separating-axis overlap (touching counts) of the ego box with every valid agent box at every
    step. A *front* collision is one where the agent's centre has an ego-frame longitudinal
    coordinate > 0 (the ego was not rear-ended). The paper counts front collisions only.
min_ttc
    At every step where the ego moves (v > 0.1 m/s), ego and every valid agent whose centre is
    ahead (ego-frame x > 0) are projected at constant speed along their current headings at
    t_k = k * 0.1 s, k = 0 .. 30 (horizon 3 s inclusive). TTC = the first t_k at which the
    projected boxes overlap (0 if they overlap now); inf when none. Returns the per-step array
    and its minimum [s].
lead_gap
    Per step, the bumper-to-bumper gap [m] to the nearest agent ahead (centre ego-frame x > 0)
    whose box overlaps the ego's lateral corridor (for an aligned agent:
    |y| < (w_ego + w_agent) / 2). Gap = (nearest agent corner x) - l_ego / 2, floored at 0;
    inf when no agent. Tailgating = any step with gap < 1.5 m.
comfort_signals
    Savitzky-Golay (scipy.signal.savgol_filter, polyorder 2, window round(1.5 s / dt) made
    odd = 15 samples at 0.1 s, shrunk to the log when shorter, mode "interp"), each signal a
    *single-stage* derivative of a logged quantity (v, unwrapped yaw), never a derivative of a
    derivative: a_lon = S'(v); jerk_lon = S''(v); yaw_rate = S'(yaw); yaw_accel = S''(yaw);
    a_lat = S(v) * yaw_rate (centripetal); jerk_lat = d(a_lat)/dt = a_lon * yaw_rate +
    S(v) * yaw_accel (product rule); jerk = hypot(jerk_lon, jerk_lat), the norm of the
    derivative of the body-frame acceleration vector (a_lon, a_lat). Mode "interp" fits the
    polynomial to the last full window at each end instead of padding, so no artificial steps
    enter the ends (the known end-noise pitfall of jerk). The logged ``ego_a`` is *not* used.
progress / route deviation
    s = arc length of the projection of the ego centre onto the route centerline;
    route_progress = s[-1] - s[0] [m]; route deviation = max Euclidean distance from the
    ego centre to the route polyline [m].
l2_with_yaw
    Mean over the steps both logs share (matched by time, equal dt) of
    ||xy - xy_expert|| + 2.5 * |wrap(yaw - yaw_expert)| [m + 2.5 rad].
distance_driven
    Sum of the step displacements of the ego centre [m].
autonomous_distance
    The same sum over the steps that start in planner mode (ego_mode == MODE_PLANNER): the
    distance the planner drove, the rest was the expert's takeover recovery.

Paper category scores (each the mean of its boolean checks)
-----------------------------------------------------------
Safety   = mean(no front collision, max offroad_m <= 0.3 m, min TTC > 0.95 s, no gap < 1.5 m)
Comfort  = mean(-4.05 < a_lon < 2.40, |a_lat| < 4.89, |yaw_rate| < 0.95, |yaw_accel| < 1.93,
                |jerk_lon| < 4.13, |jerk| < 8.37), each bound holding at every step
Progress = mean(route_progress > 1 m, max route deviation <= 4 m)

nuPlan closed-loop score (as nuplan-devkit, departures in docs/metrics.md)
-------------------------------------------------------------------------
score = no_at_fault_collision * drivable_area * driving_direction * making_progress
        * (5 * progress_ratio + 5 * ttc_within_bound + 4 * speed_limit + 2 * comfortable) / 16
- no_at_fault_collision: 0 on any front collision, else 1.
- drivable_area: 0 if offroad_m > 0.3 m at any step, else 1.
- driving_direction: over every 1 s window, the progress along the route s[i] - s[i - 1 s];
  with m = max(0, -min over windows): m < 2 m -> 1, 2 <= m < 6 m -> 0.5, m >= 6 m -> 0.
- progress_ratio: ego route progress p vs expert route progress q (both projected on this log's
  route): 0 if p < -2 m (with or without expert), else min(1, max(p, 2) / max(q, 2)), or 1
  without an expert log.
- making_progress: 0 if progress_ratio < 0.2, else 1.
- ttc_within_bound: 1 if min TTC > 0.95 s (or no TTC event), else 0.
- speed_limit: 1 - sum_i max(0, v_i - limit_i) * dt / (2.23 m/s * (t[-1] - t[0])), clipped to
  [0, 1]; 1 for a zero-length log; steps with an unknown limit (nan or <= 0) never violate.
- comfortable: 1 if all six comfort bounds hold, else 0.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from driveirl.planning.ahead import clipped_x_range
from driveirl.runlog import MODE_PLANNER, RunLog
from driveirl.geometry import box_corners, box_point_distance, boxes_overlap, projected_contact, wrap_angle
from cosim.comfort_metrics import (COMFORT_BOUNDS, SAVGOL_POLYORDER, SAVGOL_WINDOW_S, comfort_checks,  # noqa: F401
                                   comfort_signals, savgol_window)  # (public here too)
from cosim.route_metrics import progress, route_arc_length, route_distance  # noqa: F401 (public here too)

# ---- thresholds ---------------------------------------------------------------------------
OFFROAD_THRESHOLD_M = 0.3  # [m] nuPlan drivable_area_compliance max_violation_threshold
TTC_BOUND_S = 0.95  # [s] min TTC must stay strictly above this
TTC_HORIZON_S = 3.0  # [s]
TTC_STEP_S = 0.1  # [s]
TTC_MOVING_SPEED_MPS = 0.1  # [m/s] TTC only while the ego moves faster than this
TAILGATE_GAP_M = 1.5  # [m] tailgating when the lead gap drops below this
MIN_ROUTE_PROGRESS_M = 1.0  # [m] Progress: must make more than this along the route
MAX_ROUTE_DEVIATION_M = 4.0  # [m] Progress: max distance to the route must not exceed this


L2_YAW_WEIGHT = 2.5  # [m/rad]

# nuPlan closed-loop score
NUPLAN_WEIGHTS = {"progress": 5.0, "ttc": 5.0, "speed_limit": 4.0, "comfort": 2.0}
MAX_OVERSPEED_MPS = 2.23  # [m/s] speed_limit_compliance max_overspeed_value_threshold
PROGRESS_DISTANCE_THRESHOLD_M = 2.0  # [m] ego_progress_along_expert_route score_progress_threshold
MIN_PROGRESS_RATIO = 0.2  # ego_is_making_progress min_progress_threshold
DIRECTION_WINDOW_S = 1.0  # [s] driving_direction_compliance time_horizon
DIRECTION_COMPLIANCE_M = 2.0  # [m] backwards progress below this in a window is fine
DIRECTION_VIOLATION_M = 6.0  # [m] backwards progress at or above this scores 0

# the metrics that need the expert reference: None without it (nuPlan's progress ratio then 1,
# and its score with it)
EXPERT_METRICS = ("l2_yaw_m", "l2_m", "expert_route_progress_m", "nuplan_progress_ratio", "nuplan_score")
CONTACT_SLACK_M = 1e-6  # [m] slack of the exact pre-filters below (centre distance against half-diagonals)
_TTC_CHUNK_BOXES = 200_000  # projected box pairs per vectorised TTC chunk (bounds memory)


# ---- frames and boxes ---------------------------------------------------------------------
def _to_ego_frame(log: RunLog, points: np.ndarray) -> np.ndarray:
    """Points (T, ..., 2) [m] in the map frame -> ego frame of the same step (T, ..., 2)."""
    rel = points - log.ego_xy.reshape((log.n_steps,) + (1,) * (points.ndim - 2) + (2,))
    c = np.cos(log.ego_yaw).reshape((log.n_steps,) + (1,) * (points.ndim - 2))
    s = np.sin(log.ego_yaw).reshape(c.shape)
    return np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], axis=-1)


def agents_ahead(log: RunLog) -> np.ndarray:
    """(T, N) bool: valid agents whose centre lies ahead of the ego centre (ego-frame x > 0)."""
    local = _to_ego_frame(log, log.agents_xy)
    return log.agents_valid & (local[..., 0] > 0.0)


# ---- safety -------------------------------------------------------------------------------
def collision_matrix(log: RunLog) -> tuple[np.ndarray, np.ndarray]:
    """Per step and agent: (overlap (T, N) bool, front (T, N) bool).

    overlap: the ego's oriented box and the valid agent's oriented box overlap or touch
    (separating-axis test, driveirl.geometry.boxes_overlap). front: overlap and the agent's
    centre lies ahead of the ego's centre (ego-frame longitudinal coordinate > 0). Only pairs
    whose centres are within both half-diagonals (+ 1 um) are tested: the others cannot touch.
    """
    overlap = np.zeros(log.agents_valid.shape, bool)
    if log.agents_valid.size == 0:
        return overlap, overlap.copy()
    ti, ni = np.nonzero(log.agents_valid & (_centre_distance(log) <= _half_diagonals(log) + CONTACT_SLACK_M))
    if ti.size:
        ego = box_corners(log.ego_xy[ti], log.ego_yaw[ti], log.ego_length, log.ego_width)
        other = box_corners(log.agents_xy[ti, ni], log.agents_yaw[ti, ni], log.agents_length[ti, ni],
                            log.agents_width[ti, ni])
        overlap[ti, ni] = boxes_overlap(ego, other)
    return overlap, overlap & agents_ahead(log)


def _centre_distance(log: RunLog) -> np.ndarray:
    """(T, N) [m] from the ego's centre to each agent's."""
    return np.hypot(log.agents_xy[..., 0] - log.ego_xy[:, None, 0], log.agents_xy[..., 1] - log.ego_xy[:, None, 1])


def _half_diagonals(log: RunLog) -> np.ndarray:
    """(T, N) [m] the ego's half-diagonal plus each agent's: boxes whose centres are farther apart
    cannot touch."""
    return 0.5 * math.hypot(log.ego_length, log.ego_width) + 0.5 * np.hypot(log.agents_length, log.agents_width)


def _velocity(yaw: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(P, 2) [m/s] velocity vectors along the headings yaw (P,) [rad] at speeds v (P,)."""
    return np.stack([np.cos(yaw), np.sin(yaw)], -1) * np.asarray(v, float)[:, None]


def own_steps(log: RunLog, expert_run: bool) -> np.ndarray:
    """(T,) bool: the steps the driver under test drove into (every step of an expert run). A
    step's state is the result of the step before, so it is the planner's when the step before
    was in planner mode: the step a takeover fires at (logged in expert mode) is the planner's,
    the first one after a recovery the recovery's."""
    if expert_run:
        return np.ones(log.n_steps, bool)
    mode = np.asarray(log.ego_mode)
    return np.concatenate([mode[:1], mode[:-1]]) == MODE_PLANNER


class Collisions(NamedTuple):
    any_collision: bool  # any ego-agent box overlap at any step
    front_collision: bool  # any overlap with an agent whose centre is ahead of the ego
    first_step: int | None  # first step index with any overlap, None when none


def collisions(log: RunLog) -> Collisions:
    """(any_collision, front_collision, first_step) of a run; see :func:`collision_matrix`.

    first_step is the index of the first step with any overlap (None when there is none); the
    first *front* collision step is ``np.flatnonzero(collision_matrix(log)[1].any(1))[0]``.
    """
    overlap, front = collision_matrix(log)
    steps = np.flatnonzero(overlap.any(axis=1))
    return Collisions(bool(steps.size), bool(front.any()), int(steps[0]) if steps.size else None)


def min_ttc(
    log: RunLog,
    horizon_s: float = TTC_HORIZON_S,
    step_s: float = TTC_STEP_S,
    moving_speed_mps: float = TTC_MOVING_SPEED_MPS,
) -> tuple[np.ndarray, float]:
    """Time to collision per step (T,) [s] and its minimum [s] (inf when there is no event).

    At each step where the ego moves (v > ``moving_speed_mps``), the ego and every valid agent
    whose centre lies ahead of the ego (ego-frame x > 0) are projected at constant speed along
    their current headings (yaw and size frozen) at t_k = k * step_s, k = 0 .. floor(horizon_s
    / step_s) (the horizon included). TTC = min over those agents of the first t_k at which the
    projected boxes overlap or touch: 0 when they overlap now, inf when never within the horizon.
    Steps where the ego does not move, or where no agent is ahead, are inf.
    """
    T = log.agents_valid.shape[0]
    ttc = np.full(T, np.inf)
    ti, ni, first = _ttc_pairs(log, horizon_s, step_s, moving_speed_mps)
    if ti.size == 0:
        return ttc, math.inf
    np.minimum.at(ttc, ti, first)
    return ttc, float(ttc.min())


def min_ttc_pair(log: RunLog) -> tuple[int, int, float] | None:
    """(step, agent slot, TTC [s]) of the run's minimum TTC (:func:`min_ttc`'s minimum; the first
    such pair), None when there is no TTC event."""
    ti, ni, first = _ttc_pairs(log)
    if ti.size == 0 or not np.isfinite(first).any():
        return None
    p = int(np.argmin(first))
    return int(ti[p]), int(ni[p]), float(first[p])


def _ttc_pairs(log: RunLog, horizon_s: float = TTC_HORIZON_S, step_s: float = TTC_STEP_S,
               moving_speed_mps: float = TTC_MOVING_SPEED_MPS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The candidate (step, agent) pairs of :func:`min_ttc` and each pair's first contact time [s]
    (inf: none within the horizon)."""
    T, N = log.agents_valid.shape
    none = (np.zeros(0, int), np.zeros(0, int), np.zeros(0))
    if T == 0 or N == 0:
        return none
    n_k = int(math.floor(horizon_s / step_s + 1e-9)) + 1
    tk = np.arange(n_k) * step_s  # (K,)
    cand = agents_ahead(log) & (log.ego_v > moving_speed_mps)[:, None]  # (T, N)
    # exact pre-filter (a necessary condition for any overlap within the horizon): the centres
    # are at most (v_ego + |v_agent|) * horizon + both half-diagonals apart
    half = _half_diagonals(log)  # (T, N) [m]
    reach = (log.ego_v[:, None] + np.abs(log.agents_v)) * tk[-1] + half
    cand &= np.where(cand, _centre_distance(log), np.inf) <= reach
    ti, ni = np.nonzero(cand)  # candidate (step, agent) pairs, P of them
    # exact too: the centres move in straight lines, so their closest approach within the horizon
    # is closed-form; farther than both half-diagonals, no projected sample can touch
    r = log.agents_xy[ti, ni] - log.ego_xy[ti]  # (P, 2) [m]
    w = _velocity(log.agents_yaw[ti, ni], log.agents_v[ti, ni]) - _velocity(log.ego_yaw[ti], log.ego_v[ti])  # (P, 2) [m/s]
    ww = np.einsum("pi,pi->p", w, w)
    tau = np.clip(-np.einsum("pi,pi->p", r, w) / np.where(ww > 0.0, ww, 1.0), 0.0, tk[-1])
    closest = np.hypot(r[:, 0] + w[:, 0] * tau, r[:, 1] + w[:, 1] * tau)
    near = closest <= half[ti, ni] + CONTACT_SLACK_M
    ti, ni = ti[near], ni[near]
    if ti.size == 0:
        return none

    first = np.full(ti.size, np.inf)
    chunk = max(1, _TTC_CHUNK_BOXES // n_k)
    for p0 in range(0, ti.size, chunk):
        t_, n_ = ti[p0 : p0 + chunk], ni[p0 : p0 + chunk]
        hit = projected_contact(log.ego_xy[t_], log.ego_yaw[t_], log.ego_v[t_], log.ego_length, log.ego_width,
                                log.agents_xy[t_, n_], log.agents_yaw[t_, n_], log.agents_v[t_, n_],
                                log.agents_length[t_, n_], log.agents_width[t_, n_], tk)  # (P, K)
        first[p0 : p0 + chunk] = np.where(hit.any(-1), tk[np.argmax(hit, axis=-1)], np.inf)
    return ti, ni, first


def lead_gap(log: RunLog, kinds: tuple[int, ...] | None = None) -> np.ndarray:
    """Per-step bumper-to-bumper gap (T,) [m] to the nearest agent ahead in the ego's corridor.

    Candidates: valid agents (of ``kinds``; all kinds when None) whose centre lies ahead of the
    ego centre (ego-frame x > 0) and whose box overlaps the ego's lateral corridor
    |y| < w_ego / 2 (for an agent aligned with the ego: |y| < (w_ego + w_agent) / 2).
    Gap = the smallest ego-frame x of the part of the agent's box inside the corridor (the
    exact clip of :func:`driveirl.planning.ahead.clipped_x_range`, as the safety filter measures it)
    - l_ego / 2, floored at 0 (overlap). A corner outside the corridor does not count: a car
    angled across the lane edge is as near as its part in the ego's way. inf when no candidate.
    """
    T, N = log.agents_valid.shape
    gap = np.full((T, N), np.inf)
    if N == 0:
        return gap.min(axis=1, initial=np.inf)
    centre = _to_ego_frame(log, log.agents_xy)  # (T, N, 2)
    # exact pre-filter: a box whose centre is farther from the corridor than its half-diagonal
    # has no part inside it
    cand = log.agents_valid & (centre[..., 0] > 0.0) & (
        np.abs(centre[..., 1]) <= log.ego_width / 2.0 + 0.5 * np.hypot(log.agents_length, log.agents_width)
        + CONTACT_SLACK_M)
    if kinds is not None:
        cand &= np.isin(log.agents_kind, np.asarray(kinds))
    ti, ni = np.nonzero(cand)
    if ti.size:
        corners = box_corners(log.agents_xy[ti, ni], log.agents_yaw[ti, ni], log.agents_length[ti, ni],
                              log.agents_width[ti, ni]) - log.ego_xy[ti, None, :]  # (P, 4, 2)
        c, s = np.cos(log.ego_yaw[ti])[:, None], np.sin(log.ego_yaw[ti])[:, None]
        lx = c * corners[..., 0] + s * corners[..., 1]
        ly = -s * corners[..., 0] + c * corners[..., 1]
        xmin, _ = clipped_x_range(lx, ly, log.ego_width / 2.0)
        gap[ti, ni] = np.where(np.isfinite(xmin), np.maximum(xmin - log.ego_length / 2.0, 0.0), np.inf)
    return gap.min(axis=1)


# ---- comfort: cosim/comfort_metrics.py (Savitzky-Golay signals and the six bounds) --------


# ---- progress and route -------------------------------------------------------------------
# progress, route_arc_length, route_distance: cosim/route_metrics.py (chunked projections, flat memory)
def _step_lengths(log: RunLog) -> np.ndarray:
    """(T - 1,) [m] displacement of the ego centre over each step."""
    return np.linalg.norm(np.diff(np.asarray(log.ego_xy, float), axis=0), axis=1)


def autonomous_distance(log: RunLog) -> float:
    """Distance [m] driven over the steps the planner drove (ego_mode MODE_PLANNER at the step's start)."""
    return float(_step_lengths(log)[np.asarray(log.ego_mode)[:-1] == MODE_PLANNER].sum())


def distance_driven(log: RunLog) -> float:
    """Path length [m]: sum of the ego centre's step displacements."""
    return float(_step_lengths(log).sum())


# ---- expert comparison --------------------------------------------------------------------
def _shared_steps(log: RunLog, expert: RunLog, steps: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Indices (into log, into expert) of the steps at the same time, of log's mask ``steps``."""
    if not math.isclose(float(log.dt), float(expert.dt), rel_tol=1e-6):
        raise ValueError(f"logs have different dt: {log.dt} vs {expert.dt}")
    ka = np.round(np.asarray(log.t, float) / log.dt).astype(np.int64)
    kb = np.round(np.asarray(expert.t, float) / expert.dt).astype(np.int64)
    _, ia, ib = np.intersect1d(ka, kb, assume_unique=True, return_indices=True)
    if steps is not None:
        keep = np.asarray(steps)[ia]
        ia, ib = ia[keep], ib[keep]
    return ia, ib


def l2_with_yaw(log: RunLog, expert: RunLog, yaw_weight: float = L2_YAW_WEIGHT,
                steps: np.ndarray | None = None) -> float | None:
    """Mean over shared steps of ||xy - xy_expert|| + yaw_weight * |wrap(yaw - yaw_expert)|.

    Steps are matched by time (round(t / dt), dt must be equal); [m] (yaw term 2.5 m per rad).
    Only the steps of this log's (T,) bool mask ``steps`` when given. None when no step is left.
    """
    ia, ib = _shared_steps(log, expert, steps)
    if ia.size == 0:
        return None
    d = np.linalg.norm(log.ego_xy[ia] - expert.ego_xy[ib], axis=1)
    dyaw = np.abs(wrap_angle(log.ego_yaw[ia] - expert.ego_yaw[ib]))
    return float(np.mean(d + yaw_weight * dyaw))


def l2(log: RunLog, expert: RunLog, steps: np.ndarray | None = None) -> float | None:
    """Mean over shared steps (of ``steps``, as :func:`l2_with_yaw`) of ||xy - xy_expert|| [m];
    None when no step is left."""
    ia, ib = _shared_steps(log, expert, steps)
    if ia.size == 0:
        return None
    return float(np.mean(np.linalg.norm(log.ego_xy[ia] - expert.ego_xy[ib], axis=1)))


# ---- nuPlan sub-scores --------------------------------------------------------------------
def _overspeed(log: RunLog, steps: np.ndarray | None) -> np.ndarray:
    """max(0, v - limit) per step [m/s], 0 where the limit is unknown (nan or <= 0) or, with the
    (T,) bool mask ``steps``, outside it."""
    lim = np.asarray(log.speed_limit, float)
    known = np.isfinite(lim) & (lim > 0)
    if steps is not None:
        known &= steps
    return np.where(known, np.maximum(np.asarray(log.ego_v, float) - np.where(known, lim, 0.0), 0.0), 0.0)


def speed_limit_compliance(log: RunLog, max_overspeed_mps: float = MAX_OVERSPEED_MPS,
                           steps: np.ndarray | None = None) -> float:
    """nuPlan speed_limit_compliance in [0, 1].

    1 - sum_i max(0, v_i - limit_i) * dt / (max_overspeed_mps * (t[-1] - t[0])), clipped to
    [0, 1]; 1 when the log spans no time. Steps with an unknown limit (nan or <= 0) count 0.
    With the (T,) bool mask ``steps``: the sum over those steps, the duration their share of
    the log's (mean(steps) * (t[-1] - t[0])); 1 when the mask is empty.
    """
    if log.n_steps < 2:
        return 1.0
    duration = float(log.t[-1] - log.t[0]) * (1.0 if steps is None else float(np.mean(steps)))
    if duration <= 0:
        return 1.0
    over = _overspeed(log, steps)
    loss = over.sum() * float(log.dt) / (max(max_overspeed_mps, 1e-3) * duration)
    return float(np.clip(1.0 - loss, 0.0, 1.0))


def max_overspeed(log: RunLog, steps: np.ndarray | None = None) -> float:
    """max over steps (of the (T,) bool mask ``steps`` when given) of max(0, v - speed_limit)
    [m/s] (steps with unknown limit ignored)."""
    return float(_overspeed(log, steps).max(initial=0.0))


def own_arc_length(s: np.ndarray, steps: np.ndarray | None) -> np.ndarray:
    """Arc length (T,) [m] accumulated over the moves into the (T,) bool mask ``steps`` only:
    s[0] plus the cumulative sum of the increments s[i] - s[i - 1] with steps[i] (the move from
    step i - 1 into step i belongs to whoever drove it); s itself without a mask or when every
    step is in it."""
    if steps is None or bool(np.all(steps)):
        return s
    ds = np.where(steps[1:], np.diff(s), 0.0)
    return s[0] + np.concatenate([[0.0], np.cumsum(ds)])


def backward_progress(log: RunLog, window_s: float = DIRECTION_WINDOW_S, steps: np.ndarray | None = None,
                      s: np.ndarray | None = None) -> float:
    """Worst progress against the route direction over any window of window_s [m] (>= 0).

    = max(0, -min_i (s[i] - s[max(0, i - n)])), n = round(window_s / dt), s as in
    :func:`route_arc_length` (``s``, when the caller has it), counting only the moves into the
    (T,) bool mask ``steps`` when given (:func:`own_arc_length`).
    """
    if log.n_steps < 2:
        return 0.0
    s = own_arc_length(route_arc_length(log) if s is None else s, steps)
    n = max(int(round(window_s / float(log.dt))), 1)
    idx = np.arange(s.size)
    d = s - s[np.maximum(idx - n, 0)]
    return float(max(0.0, -d.min()))


def direction_score(backward_m: float) -> float:
    """nuPlan driving_direction_compliance: 1 / 0.5 / 0 for backward progress [m] (see
    :func:`backward_progress`) < 2 m / < 6 m / >= 6 m."""
    m = backward_m
    if m < DIRECTION_COMPLIANCE_M:
        return 1.0
    if m < DIRECTION_VIOLATION_M:
        return 0.5
    return 0.0


def driving_direction_compliance(log: RunLog, window_s: float = DIRECTION_WINDOW_S,
                                 steps: np.ndarray | None = None) -> float:
    """:func:`direction_score` of :func:`backward_progress` (over the moves into ``steps``)."""
    return direction_score(backward_progress(log, window_s, steps))


def progress_ratio(ego_progress_m: float, expert_progress_m: float | None,
                   threshold_m: float = PROGRESS_DISTANCE_THRESHOLD_M) -> float:
    """nuPlan ego_progress_along_expert_route ratio in [0, 1].

    0 if the ego went backwards by more than thr (p < -thr), with or without an expert; else
    min(1, max(p, thr) / max(q, thr)) with p, q the ego and expert progress along the route [m]
    and thr = 2 m (so 1 when the expert made no progress); else 1 when there is no expert.
    """
    if ego_progress_m < -threshold_m:
        return 0.0
    if expert_progress_m is None:
        return 1.0
    return float(min(1.0, max(ego_progress_m, threshold_m) / max(expert_progress_m, threshold_m)))


# ---- everything ---------------------------------------------------------------------------
def _f(x) -> float | None:
    """Plain float, None for inf/nan (JSON has neither)."""
    x = float(x)
    return x if math.isfinite(x) else None


def _extreme(f, x: np.ndarray) -> float | None:
    """f(x) as a float, None for an empty x (a run with no step of its own)."""
    return float(f(x)) if x.size else None


def compute_metrics(log: RunLog, expert: RunLog | None = None, expert_run: bool = False) -> dict:
    """All per-run metrics as a flat JSON-serialisable dict of float / bool / None.

    See the module docstring and docs/metrics.md for every definition. ``expert`` is the same
    scenario and seed driven by SUMO's expert; without it the L2 metrics and expert progress
    are None and nuPlan's progress ratio is 1. ``expert_run``: the log is SUMO's expert driving
    as the driver under test (every step its own); otherwise a collision at a step in expert
    mode is the takeover recovery's, never the planner's (cosim/attribution.py).
    """
    if log.n_steps == 0:
        raise ValueError("empty run log")
    overlap, front = collision_matrix(log)
    hit_steps, front_steps = np.flatnonzero(overlap.any(axis=1)), np.flatnonzero(front.any(axis=1))
    own = own_steps(log, expert_run)  # every score below is over these steps (module docstring)
    at_fault = bool(front.any(axis=1)[own].any())  # the driver under test's front collision
    ttc_min = float(min_ttc(log)[0][own].min(initial=np.inf))
    gap_min = float(lead_gap(log)[own].min(initial=np.inf))
    # ego box to pedestrian (kind 1) centres while the ego moves > 1 m/s (docs/metrics.md, crosswalks)
    clear = box_point_distance(log.ego_xy[:, None], log.ego_yaw[:, None], log.ego_length, log.ego_width, log.agents_xy)
    near = log.agents_valid & (log.agents_kind == 1) & ((np.asarray(log.ego_v) > 1.0) & own)[:, None]
    ped_clear = float(np.where(near, clear, np.inf).min(initial=np.inf))
    tailgate = bool(gap_min < TAILGATE_GAP_M)
    offroad_max = float(np.asarray(log.offroad_m, float)[own].max(initial=0.0)) if np.size(log.offroad_m) else 0.0
    not_offroad = bool(offroad_max <= OFFROAD_THRESHOLD_M)
    ttc_ok = bool(ttc_min > TTC_BOUND_S)

    sig = {name: x[own] for name, x in comfort_signals(log, steps=own).items()}  # each stretch on its own
    checks = comfort_checks(sig)
    comfortable = all(checks.values())

    s_route = route_arc_length(log)
    s_own = own_arc_length(s_route, own)
    route_prog = float(s_own[-1] - s_own[0])
    route_dev = float(route_distance(log, s=s_route)[own].max(initial=0.0))
    prog_ok = route_prog > MIN_ROUTE_PROGRESS_M
    dev_ok = route_dev <= MAX_ROUTE_DEVIATION_M

    safety = float(np.mean([not at_fault, not_offroad, ttc_ok, not tailgate]))
    comfort = float(np.mean(list(checks.values())))
    progress_score = float(np.mean([prog_ok, dev_ok]))

    expert_prog = None
    l2y = l2m = None
    if expert is not None:
        s_exp = route_arc_length(log, np.asarray(expert.ego_xy, float))  # on this log's route
        expert_prog = float(s_exp[-1] - s_exp[0]) if s_exp.size else 0.0
        l2y = l2_with_yaw(log, expert, steps=own)
        l2m = l2(log, expert, steps=own)

    ratio = progress_ratio(route_prog, expert_prog)
    backward = backward_progress(log, steps=own, s=s_route)
    m_coll = 0.0 if at_fault else 1.0
    m_area = 1.0 if not_offroad else 0.0
    m_dir = direction_score(backward)
    m_prog = 1.0 if ratio >= MIN_PROGRESS_RATIO else 0.0
    speed = speed_limit_compliance(log, steps=own)
    w = NUPLAN_WEIGHTS
    weighted = (w["progress"] * ratio + w["ttc"] * float(ttc_ok) + w["speed_limit"] * speed
                + w["comfort"] * float(comfortable)) / sum(w.values())
    nuplan = m_coll * m_area * m_dir * m_prog * weighted
    drove = bool(own.any())
    if not drove:  # SUMO's expert drove every step: nothing here is the planner's (docs/metrics.md)
        safety = comfort = progress_score = nuplan = 0.0

    t0 = float(log.t[0])
    out = {
        # paper categories
        "safety": safety,
        "comfort": comfort,
        "progress": progress_score,
        "l2_yaw_m": l2y,
        "l2_m": l2m,
        # safety details
        "collision": at_fault,
        # a front collision while SUMO's expert drove a takeover recovery: kept apart from the planner's
        "recovery_collision": bool(front.any(axis=1)[~own].any()),
        "any_collision": bool(hit_steps.size),
        "first_collision_t_s": float(log.t[hit_steps[0]]) - t0 if hit_steps.size else None,
        "first_front_collision_t_s": float(log.t[front_steps[0]]) - t0 if front_steps.size else None,
        "offroad": not not_offroad,
        "offroad_max_m": offroad_max,
        "min_ttc_s": _f(ttc_min),
        "ttc_within_bound": ttc_ok,
        "tailgate": tailgate,
        "min_gap_m": _f(gap_min),
        "min_pedestrian_clearance_m": _f(ped_clear),
        # progress details
        "distance_m": distance_driven(log),
        "autonomous_distance_m": autonomous_distance(log),
        "planner_drove": drove,
        "route_progress_m": route_prog,
        "max_route_deviation_m": route_dev,
        "progress_made": bool(prog_ok),
        "on_route": bool(dev_ok),
        "expert_route_progress_m": expert_prog,
        # run facts
        "duration_s": float(log.t[-1] - log.t[0]),
        "mean_speed_mps": float(np.mean(log.ego_v)),
        "max_overspeed_mps": max_overspeed(log, steps=own),
        "planner_mode_fraction": float(np.mean(np.asarray(log.ego_mode) == MODE_PLANNER)),
        # comfort details
        "comfortable": bool(comfortable),
    }
    for name in COMFORT_BOUNDS:
        out[f"comfort_{name}_ok"] = checks[name]
    out["comfort_min_lon_accel"] = _extreme(np.min, sig["lon_accel"])
    out["comfort_max_lon_accel"] = _extreme(np.max, sig["lon_accel"])
    for name in ("lat_accel", "yaw_rate", "yaw_accel", "jerk_lon", "jerk"):
        out[f"comfort_max_abs_{name}"] = _extreme(np.max, np.abs(sig[name]))
    # nuPlan closed-loop score and its parts
    out.update({
        "nuplan_score": float(nuplan),
        "nuplan_no_at_fault_collision": m_coll,
        "nuplan_drivable_area_compliance": m_area,
        "nuplan_driving_direction_compliance": m_dir,
        "nuplan_backward_progress_m": backward,
        "nuplan_making_progress": m_prog,
        "nuplan_progress_ratio": float(ratio),
        "nuplan_ttc_within_bound": float(ttc_ok),
        "nuplan_speed_limit_compliance": float(speed),
        "nuplan_comfortable": float(comfortable),
    })
    return out
