"""The recursive safety filter (paper Sec. 3.3 and appendix "Safety filter details").

"For each candidate trajectory, we check that the distance to the track ahead never falls below
1.5 m, assuming that all non-ego vehicles perform a hard brake at 3.5 m/s^2. We perform the
check on modified ego trajectories, where each trajectory is followed for the first 1 s, after
which firm braking is applied along the trajectory at 2.5 m/s^2, subject to a 3.5 m/s^3 jerk
limitation."

As implemented:

Trajectory modifier. Each proposal is followed exactly for ``follow_time`` (1.0 s). From then
on its acceleration is ``min(a_proposal(t), a_ramp(t))`` where the ramp starts at the
proposal's acceleration at 1 s and falls at ``brake_jerk`` (3.5 m/s^3) until ``-brake_decel``
(-2.5 m/s^2), then stays there. So a proposal that already brakes harder than 2.5 m/s^2 keeps
its own (harder) braking, and every other one is brought to a firm 2.5 m/s^2 brake. Speed is
integrated on the time grid (exact for piecewise-linear acceleration within a step; the ramp's
end between two samples makes it up to ~1 cm conservative over the stop) and clamped at 0
(stop and stay); positions and headings are interpolated along the proposal's own samples
(its path) at the modified distance travelled.

World assumption. Every other *vehicle* brakes at ``agent_brake_decel`` (3.5 m/s^2) from its
current speed along its predicted path (stop and stay): its progress is the lesser of that
braking distance and the predicted progress. Pedestrians and cyclists keep their normal
prediction (constant velocity): they cannot be assumed to brake for the ego.

Check 1 (the paper's). Distance from the modified ego's front bumper to the road user ahead
(:func:`driveirl.planning.ahead.track_ahead`, corridor half width ego_width / 2 + ``lateral_margin``)
never below ``min_gap`` (1.5 m) at any time step of the horizon after t = 0.

Check 2 (ours, a collision backstop for what a track-ahead test does not see: crossing
pedestrians, side impacts). No oriented-box overlap between the modified ego and any road user
of that world at any time step.

A stopped ego is not at fault (ours, as nuPlan's at-fault rules): the time steps at which the
modified ego is at most ``stopped_speed`` (0.05 m/s) fast and braking or standing are left out
of both checks. A slow ego that holds or gains speed is creeping, and is checked: exempt, a
planner that followed its plans exactly crept at 0.04 m/s to 0.11 m behind a stopped car, and
with "standing" at 0.005 m/s instead, a hard brake's last sample before its stop (0.045 m/s
at -5 m/s^2) was judged and a merging car left nothing safe (paper_test start_from_stop/000). A
pedestrian walking past 1 m in front of a car waiting at a crosswalk, or a car merging into a
standing ego, is not something the ego can avoid by braking; counting it rejected every
proposal, stopping included, exactly while the ego waited (takeovers for "no safe proposal" at
crosswalks). Approaching too close is still caught: the gap shrinks while the ego moves.
The present state (t = 0) is not checked either (ours, ``check_now=False``): it is the same
for every proposal, so it cannot tell them apart. Judging it rejected every proposal, stopping
included, when the ego had crept to 1.497 m behind a car at 0.08 m/s (a "no safe proposal"
takeover in paper_test's start_from_stop/000); from t = 0.1 s on, the proposals that keep
closing in are still rejected and the ones that stop are not.

Followers are left out of both checks: a vehicle or cyclist that at t = 0 is behind the ego
(centre behind the ego's centre), laterally overlapping it and heading the same way (within
45 deg). In the braking world a close follower may run into (and through) the braking ego;
not running into the ego is its responsibility, and counting it would reject every braking
proposal exactly when braking is needed.

``min_gap`` is searched within ``gap_range`` (5 m) of the front bumper only (inf beyond): the
decision needs gaps below 1.5 m, and a short range keeps the check cheap.

Violation [m] = max(0, min_gap - max(smallest gap, 0)) + ``collision_weight`` [m/s] x seconds from the
first box overlap to the end of the horizon; 0 exactly when safe. Fallback when nothing passes: the proposal with the least
violation, ties broken by the hardest commanded braking, then by index.

Vectorised over P x T x N without Python loops: (t, n) pairs are pre-tested conservatively
against all proposals at once (bounding box of the ego positions at t in a reference frame,
widened for the yaw spread); the exact geometry runs densely over the surviving pairs x
proposals (:mod:`driveirl.planning.ahead`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from driveirl.planning.ahead import Frames, candidate_pairs, frames, track_ahead
from driveirl.api import AgentKind
from driveirl.planning.proposals import PredictedAgents, ProposalSet


CREEP_SPEED = 1e-3  # [m/s] slower than this an ego counts as standing whatever its acceleration


def can_be_at_fault(v: np.ndarray, a: np.ndarray, stopped_speed: float) -> np.ndarray:
    """Per step: the ego moves faster than ``stopped_speed`` [m/s], or slower but holds or gains
    speed (creeping). A standing or stopping ego is not at fault; a creeping one is (exempt, it
    crept into a stopped car replan after replan)."""
    return (v > stopped_speed) | ((v > CREEP_SPEED) & (a >= 0.0))


@dataclass(frozen=True)
class SafetyConfig:
    follow_time: float = 1.0  # [s] the proposal is followed unchanged this long
    brake_decel: float = 2.5  # [m/s^2] firm braking of the modified ego trajectory
    brake_jerk: float = 3.5  # [m/s^3] jerk limit on ramping the braking in
    agent_brake_decel: float = 3.5  # [m/s^2] hard braking assumed for every other vehicle
    min_gap: float = 1.5  # [m] smallest admissible distance to the track ahead
    lateral_margin: float = 0.3  # [m] corridor half width = ego_width / 2 + this
    gap_range: float = 5.0  # [m] track-ahead search range; min_gap is inf beyond it
    collision_weight: float = 1.5  # [m/s] violation per second of box overlap
    ignore_followers: bool = True  # do not count a follower running into the ego (check 2)
    follower_yaw: float = np.pi / 4  # [rad] heading difference for a follower
    stopped_speed: float = 0.05  # [m/s] steps this slow, braking or standing, are not checked
    check_now: bool = False  # check t = 0 too (the same state for every proposal)


@dataclass(frozen=True)
class SafetyResult:
    safe: np.ndarray  # (P,) bool, passed both checks
    min_gap: np.ndarray  # (P,) [m] smallest gap to the track ahead while the ego moves (inf: none within gap_range)
    violation: np.ndarray  # (P,) [m] how much the checks were violated, 0 when safe
    collision: np.ndarray  # (P,) bool, box overlap somewhere on the horizon (check 2)
    modified: ProposalSet | None = None  # the modified (follow 1 s, then brake) trajectories


# ------------------------------------------------------------------------------------------

def along_rows(sq: np.ndarray, sp: np.ndarray, xy: np.ndarray, yaw: np.ndarray):
    """Poses at distances sq (R, Q) along R sampled paths: sp (R, K) non-decreasing distance,
    xy (R, K, 2), yaw (R, K). Linear in position, shortest way in yaw; clamped to the ends.
    One searchsorted over all rows (offset so that the rows do not interleave)."""
    R, K = sp.shape
    span = float(sp[:, -1].max() - sp[:, 0].min()) + 10.0
    off = (np.arange(R) * span)[:, None]
    xp = (sp + off).ravel()
    q = np.minimum(np.maximum(sq, sp[:, :1]), sp[:, -1:]) + off
    j = np.searchsorted(xp, q.ravel(), side="right") - 1
    base = np.repeat(np.arange(R) * K, sq.shape[1])
    j = np.minimum(np.maximum(j, base), base + (K - 2))
    x0 = xp.take(j)
    den = xp.take(j + 1) - x0
    ok = den > 1e-12
    w = np.where(ok, (q.ravel() - x0) / np.where(ok, den, 1.0), 0.0)
    w = np.minimum(np.maximum(w, 0.0), 1.0)
    fx = np.ascontiguousarray(xy[..., 0]).ravel()
    fy = np.ascontiguousarray(xy[..., 1]).ravel()
    fyaw = np.ascontiguousarray(yaw).ravel()
    x_0, y_0, h_0 = fx.take(j), fy.take(j), fyaw.take(j)
    out = np.empty(sq.shape + (2,))
    out[..., 0] = (x_0 + w * (fx.take(j + 1) - x_0)).reshape(sq.shape)
    out[..., 1] = (y_0 + w * (fy.take(j + 1) - y_0)).reshape(sq.shape)
    dh = (fyaw.take(j + 1) - h_0 + np.pi) % (2 * np.pi) - np.pi
    out_yaw = ((h_0 + w * dh + np.pi) % (2 * np.pi) - np.pi).reshape(sq.shape)
    return out, out_yaw


def modify_proposals(proposals: ProposalSet, cfg: SafetyConfig = SafetyConfig()) -> ProposalSet:
    """Follow each proposal for cfg.follow_time, then brake firmly along its own path."""
    t = proposals.t
    k1 = int(min(np.searchsorted(t, cfg.follow_time - 1e-9), len(t) - 1))
    a_p = proposals.a
    a1 = a_p[:, k1:k1 + 1]  # (P, 1)
    tau = (t[k1:] - t[k1])[None, :]
    floor = np.minimum(-cfg.brake_decel, a1)
    a_ramp = np.maximum(a1 - cfg.brake_jerk * tau, floor)
    a_mod_tail = np.minimum(a_p[:, k1:], a_ramp)
    dt = np.diff(t[k1:])[None, :]
    a0, a_1 = a_mod_tail[:, :-1], a_mod_tail[:, 1:]
    v_unc = proposals.v[:, k1:k1 + 1] + np.concatenate(
        [np.zeros_like(a1), np.cumsum(0.5 * (a0 + a_1) * dt, axis=1)], axis=1)
    # After the ramp starts the modified acceleration never increases, so once the speed
    # reaches 0 it stays there: clamping the unclamped speed is exact stop-and-stay.
    v_tail = np.maximum(v_unc, 0.0)
    vk = v_tail[:, :-1]
    # distance per step, exact for a linear acceleration within the step; a step in which the
    # vehicle stops contributes v^2 / (2 |a|) with its mean deceleration
    ds = vk * dt + dt * dt * (2.0 * a0 + a_1) / 6.0
    a_mean = 0.5 * (a0 + a_1)
    stops = (v_unc[:, 1:] < 0.0) & (vk > 0.0)
    ds = np.where(stops, vk * vk / (2.0 * np.maximum(-a_mean, 1e-9)), ds)
    ds = np.where(vk <= 0.0, 0.0, np.maximum(ds, 0.0))
    s_tail = proposals.s[:, k1:k1 + 1] + np.concatenate(
        [np.zeros_like(a1), np.cumsum(ds, axis=1)], axis=1)
    # the realised acceleration is 0 once stopped
    a_mod_tail = np.where((v_tail <= 0.0) & (a_mod_tail < 0.0), 0.0, a_mod_tail)
    v = np.concatenate([proposals.v[:, :k1], v_tail], axis=1)
    s = np.concatenate([proposals.s[:, :k1], s_tail], axis=1)
    a = np.concatenate([a_p[:, :k1], a_mod_tail], axis=1)
    # positions along the proposal's own path (its samples are the path), exact up to k1
    s_q = np.minimum(s, proposals.s)  # never beyond the proposal itself (float residue)
    xy = proposals.xy.copy()
    yaw = proposals.yaw.copy()
    if k1 + 1 < len(t):
        xy[:, k1 + 1:], yaw[:, k1 + 1:] = along_rows(s_q[:, k1 + 1:], proposals.s,
                                                     proposals.xy, proposals.yaw)
    return ProposalSet(t=t, xy=xy, yaw=yaw, v=v, a=a, s=s_q, accel=proposals.accel,
                       radius=proposals.radius)


def braking_world(predicted: PredictedAgents, cfg: SafetyConfig = SafetyConfig()) -> PredictedAgents:
    """Vehicles brake at cfg.agent_brake_decel along their predicted paths; others unchanged."""
    t = predicted.t
    veh = np.asarray(predicted.kind) == AgentKind.VEHICLE
    if not np.any(veh) or predicted.xy.shape[1] < 2:
        return predicted
    idx = np.flatnonzero(veh)
    xy = predicted.xy[idx]
    seg = np.linalg.norm(np.diff(xy, axis=1), axis=-1)
    d = np.concatenate([np.zeros((idx.size, 1)), np.cumsum(seg, axis=1)], axis=1)  # (n, T)
    v0 = np.maximum(predicted.v[idx, 0], 0.0)[:, None]
    D = cfg.agent_brake_decel
    t_stop = v0 / D
    tt = np.minimum(t[None, :], t_stop)
    s_b = v0 * tt - 0.5 * D * tt * tt
    s_b = np.minimum(s_b, d)
    v_b = np.maximum(v0 - D * t[None, :], 0.0)
    v_b = np.minimum(v_b, np.maximum(predicted.v[idx], 0.0))
    new_xy = predicted.xy.copy()
    new_yaw = predicted.yaw.copy()
    new_v = predicted.v.copy()
    new_xy[idx], new_yaw[idx] = along_rows(s_b, d, xy, predicted.yaw[idx])
    new_v[idx] = v_b
    return PredictedAgents(t=t, xy=new_xy, yaw=new_yaw, v=new_v, length=predicted.length,
                           width=predicted.width, kind=predicted.kind, valid=predicted.valid)


def _followers(ego_xy0, ego_yaw0, ego_length, ego_width, agents: PredictedAgents, cfg):
    """(N,) bool: vehicles / cyclists behind the ego at t = 0, in its lane, same heading."""
    c, s = np.cos(ego_yaw0), np.sin(ego_yaw0)
    d = agents.xy[:, 0] - ego_xy0
    x = c * d[:, 0] + s * d[:, 1]
    y = -s * d[:, 0] + c * d[:, 1]
    dyaw = np.abs((agents.yaw[:, 0] - ego_yaw0 + np.pi) % (2 * np.pi) - np.pi)
    kind_ok = np.asarray(agents.kind) != AgentKind.PEDESTRIAN
    return kind_ok & (x < 0.0) & (np.abs(y) < 0.5 * (ego_width + agents.width)) & (dyaw < cfg.follower_yaw)


def box_overlaps(ego_xy, ego_yaw, ego_length, ego_width, agents: PredictedAgents,
                 *, pre: Frames | None = None) -> np.ndarray:
    """(P, T) bool: the ego box overlaps (or touches) some valid agent box.

    Separating-axis test on the 4 rectangle axes, dense over (pairs (t, n) that can overlap
    some proposal at t) x proposals, with cos / sin tables instead of per-pair trig.
    ``pre``: :func:`driveirl.planning.ahead.frames` of the same ego and agents.
    """
    P, T = ego_yaw.shape
    out = np.zeros((P, T), bool)
    if P == 0 or T == 0 or not np.any(agents.valid):
        return out
    if pre is None:
        pre = frames(ego_xy, ego_yaw, agents)
    vi = pre.idx_valid
    hle, hwe = 0.5 * float(ego_length), 0.5 * float(ego_width)
    hla_n = 0.5 * np.asarray(agents.length, float)[vi]
    hwa_n = 0.5 * np.asarray(agents.width, float)[vi]
    a_xy = agents.xy[vi]
    t_i, n_i = candidate_pairs(ego_xy, pre.ref, pre.dpsi, a_xy, -(hle + pre.ex_m),
                               hle + pre.ex_m, hwe + pre.ey_m)
    if t_i.size == 0:
        return out
    ce, se = pre.ceT[t_i], pre.seT[t_i]  # (K, P)
    dx = a_xy[n_i, t_i, 0][:, None] - pre.xT[t_i]
    dy = a_xy[n_i, t_i, 1][:, None] - pre.yT[t_i]
    ay = agents.yaw[vi][n_i, t_i]
    ca, sa = np.cos(ay)[:, None], np.sin(ay)[:, None]
    hla, hwa = hla_n[n_i][:, None], hwa_n[n_i][:, None]
    cd = np.abs(ca * ce + sa * se)  # |cos(agent yaw - ego yaw)|
    sd = np.abs(sa * ce - ca * se)
    # axes of the ego box
    sep = np.abs(dx * ce + dy * se) - hle - (hla * cd + hwa * sd)
    sep = np.maximum(sep, np.abs(dy * ce - dx * se) - hwe - (hla * sd + hwa * cd))
    # axes of the agent box
    sep = np.maximum(sep, np.abs(dx * ca + dy * sa) - hla - (hle * cd + hwe * sd))
    sep = np.maximum(sep, np.abs(dy * ca - dx * sa) - hwa - (hle * sd + hwe * cd))
    hit = sep <= 0.0  # (K, P)
    if not np.any(hit):
        return out
    kk, pp = np.nonzero(hit)
    out[pp, t_i[kk]] = True
    return out


def safety_filter(
    proposals: ProposalSet,
    predicted: PredictedAgents,
    ego_length: float,
    ego_width: float,
    cfg: SafetyConfig = SafetyConfig(),
) -> SafetyResult:
    """Run the modifier and both checks on every proposal."""
    P, T = proposals.v.shape
    mod = modify_proposals(proposals, cfg)
    world = braking_world(predicted, cfg)

    # Followers (behind the ego at t = 0, same lane and heading) are left out of both checks:
    # in the braking world they may run into or through the ego, which is on them.
    checked = world
    if cfg.ignore_followers and world.xy.shape[0]:
        fol = _followers(proposals.xy[0, 0], proposals.yaw[0, 0], ego_length, ego_width,
                         world, cfg)
        if np.any(fol):
            checked = replace(world, valid=np.asarray(world.valid, bool) & ~fol)

    pre = frames(mod.xy, mod.yaw, checked) if np.any(checked.valid) else None

    # Check 1: distance to the track ahead
    ah = track_ahead(mod.xy, mod.yaw, ego_length, ego_width, checked,
                     lateral_margin=cfg.lateral_margin, max_range=cfg.gap_range, pre=pre)
    moving = can_be_at_fault(mod.v, mod.a, cfg.stopped_speed)  # (P, T)
    if not cfg.check_now and T:
        moving[:, 0] = False  # the present is no choice
    min_gap = np.where(moving, ah.gap, np.inf).min(axis=1) if T else np.full(P, np.inf)
    # at most min_gap: how deep a proposal runs into the box ahead is the overlap term's business
    # (a negative gap rewarded driving through an obstacle over stopping in it)
    gap_violation = np.maximum(cfg.min_gap - np.maximum(min_gap, 0.0), 0.0)

    # Check 2: box overlap
    hit = box_overlaps(mod.xy, mod.yaw, ego_length, ego_width, checked, pre=pre) & moving
    dt = float(proposals.t[1] - proposals.t[0]) if T > 1 else 0.0
    collision = hit.any(axis=1)
    # overlap counts from the first contact to the end of the horizon: an earlier contact is
    # worse, and driving through an obstacle (a short overlap) is no better than stopping in it
    first = np.where(collision, hit.argmax(axis=1), T)
    violation = gap_violation + cfg.collision_weight * (T - first) * dt
    violation = np.where(collision & (violation <= 0.0), 1e-6, violation)
    safe = (gap_violation <= 0.0) & ~collision
    return SafetyResult(safe=safe, min_gap=min_gap, violation=np.where(safe, 0.0, violation),
                        collision=collision, modified=mod)


def select_fallback(result: SafetyResult, proposals: ProposalSet, tol: float = 1e-9) -> int:
    """The least-violating proposal; ties -> hardest commanded braking -> lowest index."""
    viol = np.asarray(result.violation, float)
    best = viol.min()
    cand = np.flatnonzero(viol <= best + tol)
    acc = np.asarray(proposals.accel, float)[cand]
    return int(cand[np.argmin(acc)])  # argmin returns the first (lowest index) on ties
