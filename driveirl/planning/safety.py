"""The recursive safety filter (paper Sec. 3.3 and appendix "Safety filter details").

"For each candidate trajectory, we check that the distance to the track ahead never falls below
1.5 m, assuming that all non-ego vehicles perform a hard brake at 3.5 m/s^2. We perform the
check on modified ego trajectories, where each trajectory is followed for the first 1 s, after
which firm braking is applied along the trajectory at 2.5 m/s^2, subject to a 3.5 m/s^3 jerk
limitation."

As implemented, with one departure from the paper's numbers (issue 23, session 16): the ego's
firm braking defaults to 3.5 m/s^2, as hard as the braking it assumes for every other vehicle,
not the paper's 2.5 m/s^2 (``SafetyConfig(brake_decel=2.5)`` gives the paper's filter). With
2.5 against 3.5 the admissible gap grows with v^2 (about 1 s x v + v^2 (1/5 - 1/7): 49 m, a 2.4 s
time gap, at 20 m/s, where the NGSIM-calibrated human keeps about 1.6 s): measured, the
expert-projection oracle could not follow held-out highway drivers closer than 10.9 m spacing
RMSE. With 3.5: the shipped model 11.84 -> 3.50 m on 12 held-out highway pairs (idm_ngsim 4.89),
NGSIM irl-test 4.926 -> 4.637 m; on paper_test's 37 paired variants 5 -> 4 takeovers (the same
failing variants, one offroad fewer), no collision either way, Safety 0.953 both, nuPlan
+0.005 [+0.000, +0.014] (docs/training.md, "Session 16").

Trajectory modifier. Each proposal is followed exactly for ``follow_time`` (1.0 s). From then
on its acceleration is ``min(a_proposal(t), a_ramp(t))`` where the ramp starts at the
proposal's acceleration at 1 s and falls at ``brake_jerk`` (3.5 m/s^3) until ``-brake_decel``
(-3.5 m/s^2), then stays there. So a proposal that already brakes harder than that keeps
its own (harder) braking, and every other one is brought to a firm ``brake_decel`` brake. Speed is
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

Vectorised over P x T x N without Python loops. The longitudinal part of the modifier runs
once per distinct speed profile (the generator's proposals are paths x accelerations); both
checks share one geometry pass (:func:`driveirl.planning.near.near`): the sparse (proposal,
time, road user) triples whose boxes can meet the ego box or the corridor ahead within
``gap_range``, exactly pruned, with the road-user box in each ego frame.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from driveirl.planning.ahead import ahead_gaps
from driveirl.planning.jit import kernel
from driveirl.planning.near import Near, near
from driveirl.api import AgentKind
from driveirl.planning.proposals import PredictedAgents, ProposalSet


_TWO_PI = 2.0 * np.pi
CREEP_SPEED = 1e-3  # [m/s] slower than this an ego counts as standing whatever its acceleration


def can_be_at_fault(v: np.ndarray, a: np.ndarray, stopped_speed: float) -> np.ndarray:
    """Per step: the ego moves faster than ``stopped_speed`` [m/s], or slower but holds or gains
    speed (creeping). A standing or stopping ego is not at fault; a creeping one is (exempt, it
    crept into a stopped car replan after replan)."""
    return (v > stopped_speed) | ((v > CREEP_SPEED) & (a >= 0.0))


@dataclass(frozen=True)
class SafetyConfig:
    follow_time: float = 1.0  # [s] the proposal is followed unchanged this long
    brake_decel: float = 3.5  # [m/s^2] firm braking of the modified ego trajectory (the paper: 2.5)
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

def along_rows(sq: np.ndarray, sp: np.ndarray, xy: np.ndarray, yaw: np.ndarray,
               rows: np.ndarray | None = None):
    """Poses at distances sq (U, Q) along sampled paths: sp (U, K) non-decreasing distance, xy
    (R, K, 2), yaw (R, K); path r is sampled at sp[rows[r]] and queried at sq[rows[r]] (rows
    (R,) int, default: r). Linear in position, shortest way in yaw; clamped to the ends.
    Returns xy (R, Q, 2), yaw (R, Q). Compiled (``_along``): a binary search per query."""
    R, Q = len(xy), sq.shape[1]
    rows = np.arange(R) if rows is None else np.asarray(rows, np.int64)
    out_xy, out_yaw = np.empty((R, Q, 2)), np.empty((R, Q))
    _along(np.asarray(sq, float), np.asarray(sp, float), np.asarray(xy, float),
           np.asarray(yaw, float), rows, out_xy, out_yaw)
    return out_xy, out_yaw


@kernel("float64(float64)")
def _wrap(a):
    """``geometry.wrap_angle`` of one value, bit for bit."""
    y = a + np.pi
    if not (-_TWO_PI <= y < 2.0 * _TWO_PI):
        return y % _TWO_PI - np.pi
    if y >= _TWO_PI:
        y -= _TWO_PI
    if y < 0.0:
        y += _TWO_PI
    return y - np.pi


@kernel("void(float64[:, :], float64[:, :], float64[:, :, :], float64[:, :], int64[:], float64[:, :, ::1], "
        "float64[:, ::1])")
def _along(sq, sp, xy, yaw, rows, out_xy, out_yaw):
    R, Q = out_yaw.shape
    K = sp.shape[1]
    for r in range(R):
        u = rows[r]
        for i in range(Q):
            q = min(max(sq[u, i], sp[u, 0]), sp[u, K - 1])
            lo, hi = 0, K  # searchsorted(side="right"): the first sample beyond q
            while lo < hi:
                mid = (lo + hi) // 2
                if sp[u, mid] <= q:
                    lo = mid + 1
                else:
                    hi = mid
            j = min(max(lo - 1, 0), max(K - 2, 0))
            k = min(j + 1, K - 1)
            den = sp[u, k] - sp[u, j]
            w = (q - sp[u, j]) / den if den > 1e-12 else 0.0
            w = min(max(w, 0.0), 1.0)
            for c in range(2):
                out_xy[r, i, c] = xy[r, j, c] + w * (xy[r, k, c] - xy[r, j, c])
            h_0 = yaw[r, j]
            out_yaw[r, i] = _wrap(h_0 + w * _wrap(yaw[r, k] - h_0))


def speed_profiles(proposals: ProposalSet) -> tuple[np.ndarray, np.ndarray]:
    """The distinct speed profiles (rows of v, a, s) of the proposals: representatives (U,) (the
    first row of each) and the profile of every row (P,). Rows sharing a speed profile (the
    generator's paths x accelerations) share the longitudinal work. Exact: rows are hashed, then
    checked equal to their representative (a row that is not gets a profile of its own)."""
    x = np.concatenate([proposals.v, proposals.a, proposals.s], axis=1)  # (P, 3T)
    P = x.shape[0]
    h = (x * np.linspace(1.0, 2.0, x.shape[1])).sum(axis=1)  # not BLAS: the same bits for equal rows
    order = np.argsort(h, kind="stable")
    first = np.r_[True, h[order][1:] != h[order][:-1]]
    inv = np.empty(P, np.int64)
    inv[order] = np.cumsum(first) - 1
    rep = order[first]
    odd = np.flatnonzero(np.any(x != x[rep[inv]], axis=1))  # hash collisions: rows of their own
    inv[odd] = rep.size + np.arange(odd.size)
    return np.concatenate([rep, odd]), inv


def modify_proposals(proposals: ProposalSet, cfg: SafetyConfig = SafetyConfig()) -> ProposalSet:
    """Follow each proposal for cfg.follow_time, then brake firmly along its own path.
    The longitudinal part runs once per distinct speed profile (:func:`speed_profiles`)."""
    t = proposals.t
    k1 = int(min(np.searchsorted(t, cfg.follow_time - 1e-9), len(t) - 1))
    rep, inv = speed_profiles(proposals)
    v_p, a_p, s_p = proposals.v[rep], proposals.a[rep], proposals.s[rep]  # (U, T)
    a1 = a_p[:, k1:k1 + 1]  # (U, 1)
    tau = (t[k1:] - t[k1])[None, :]
    floor = np.minimum(-cfg.brake_decel, a1)
    a_ramp = np.maximum(a1 - cfg.brake_jerk * tau, floor)
    a_mod_tail = np.minimum(a_p[:, k1:], a_ramp)
    dt = np.diff(t[k1:])[None, :]
    a0, a_1 = a_mod_tail[:, :-1], a_mod_tail[:, 1:]
    v_unc = v_p[:, k1:k1 + 1] + np.concatenate(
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
    s_tail = s_p[:, k1:k1 + 1] + np.concatenate(
        [np.zeros_like(a1), np.cumsum(ds, axis=1)], axis=1)
    # the realised acceleration is 0 once stopped
    a_mod_tail = np.where((v_tail <= 0.0) & (a_mod_tail < 0.0), 0.0, a_mod_tail)
    v = np.concatenate([v_p[:, :k1], v_tail], axis=1)
    s = np.concatenate([s_p[:, :k1], s_tail], axis=1)
    a = np.concatenate([a_p[:, :k1], a_mod_tail], axis=1)
    # positions along the proposal's own path (its samples are the path), exact up to k1
    s_q = np.minimum(s, s_p)  # never beyond the proposal itself (float residue)
    xy = proposals.xy.copy()
    yaw = proposals.yaw.copy()
    if k1 + 1 < len(t):
        xy[:, k1 + 1:], yaw[:, k1 + 1:] = along_rows(s_q[:, k1 + 1:], s_p, proposals.xy,
                                                     proposals.yaw, inv)
    return ProposalSet(t=t, xy=xy, yaw=yaw, v=v[inv], a=a[inv], s=s_q[inv], accel=proposals.accel,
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


def overlapping(nr: Near, ego_length: float, ego_width: float) -> np.ndarray:
    """(M,) bool: the ego box overlaps (or touches) the road-user box of each triple of ``nr``.
    Separating-axis test on the 4 rectangle axes (the road user's two only where the ego's do
    not separate the boxes)."""
    hle, hwe = 0.5 * float(ego_length), 0.5 * float(ego_width)
    hit = np.zeros(nr.p.size, bool)
    cand = np.flatnonzero(np.maximum(np.abs(nr.cx) - hle - nr.ex, np.abs(nr.cy) - hwe - nr.ey) <= 0.0)
    if cand.size:
        dx, dy, ca, sa = nr.dx[cand], nr.dy[cand], nr.ca[cand], nr.sa[cand]
        cd, sd = np.abs(nr.cr[cand]), np.abs(nr.sr[cand])
        sep = np.maximum(np.abs(dx * ca + dy * sa) - nr.hla[cand] - (hle * cd + hwe * sd),
                         np.abs(dy * ca - dx * sa) - nr.hwa[cand] - (hle * sd + hwe * cd))
        hit[cand] = sep <= 0.0
    return hit


def box_overlaps(ego_xy, ego_yaw, ego_length, ego_width, agents: PredictedAgents) -> np.ndarray:
    """(P, T) bool: the ego box overlaps (or touches) some valid agent box."""
    P, T = np.shape(ego_yaw)
    hle, hwe = 0.5 * float(ego_length), 0.5 * float(ego_width)
    nr = near(ego_xy, ego_yaw, agents, -hle, hle, hwe)
    out = np.zeros(P * T, bool)
    hit = overlapping(nr, ego_length, ego_width)
    out[nr.p[hit] * T + nr.t[hit]] = True
    return out.reshape(P, T)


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

    moving = can_be_at_fault(mod.v, mod.a, cfg.stopped_speed)  # (P, T)
    if not cfg.check_now and T:
        moving[:, 0] = False  # the present is no choice
    # one geometry pass for both checks: the triples whose boxes can meet the ego box or the
    # corridor ahead of it within gap_range, while the ego moves
    hl, c = 0.5 * float(ego_length), 0.5 * float(ego_width) + cfg.lateral_margin
    nr = near(mod.xy, mod.yaw, checked, -hl, hl + cfg.gap_range, max(c, 0.5 * float(ego_width)))
    m = moving.ravel()[nr.p * T + nr.t]
    p, t = nr.p[m], nr.t[m]

    # Check 1: distance to the track ahead
    min_gap = np.full(P, np.inf)
    np.minimum.at(min_gap, p, ahead_gaps(nr, ego_length, c, cfg.gap_range)[m])
    # at most min_gap: how deep a proposal runs into the box ahead is the overlap term's business
    # (a negative gap rewarded driving through an obstacle over stopping in it)
    gap_violation = np.maximum(cfg.min_gap - np.maximum(min_gap, 0.0), 0.0)

    # Check 2: box overlap
    hit = overlapping(nr, ego_length, ego_width)[m]
    dt = float(proposals.t[1] - proposals.t[0]) if T > 1 else 0.0
    # overlap counts from the first contact to the end of the horizon: an earlier contact is
    # worse, and driving through an obstacle (a short overlap) is no better than stopping in it
    first = np.full(P, T)
    np.minimum.at(first, p[hit], t[hit])
    collision = first < T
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
