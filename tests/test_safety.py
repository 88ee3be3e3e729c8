import dataclasses

import numpy as np
import pytest

from driveirl.api import AgentKind, EgoState, Route
from driveirl.planning.generation import ProposalConfig, generate
from driveirl.geometry import arc_length, resample
from driveirl.planning.proposals import PredictedAgents
from driveirl.planning.safety import (
    SafetyConfig,
    along_rows,
    box_overlaps,
    braking_world,
    modify_proposals,
    safety_filter,
    select_fallback,
    speed_profiles,
)

EGO_L, EGO_W = 4.8, 1.9
D, J = SafetyConfig().brake_decel, SafetyConfig().brake_jerk  # the filter's braking and jerk


def route():
    c = resample(np.array([[0.0, 0.0], [400.0, 0.0]]), 1.0)
    return Route(("r",), c, arc_length(c), np.full(len(c), 15.6))


def proposals(v0, accels, x0=0.0):
    e = EgoState(t=0.0, x=x0, y=0.0, yaw=0.0, v=v0, a=0.0, steering=0.0)
    return generate(e, route(), ProposalConfig(accelerations=tuple(accels), accelerations_on_route=tuple(accels), hold_times_on_route=()))


def stop_distance(v0):
    """Analytic distance of the modified trajectory of a constant-speed proposal: 1 s at v0,
    a ramp 0 -> -D at jerk J, then -D to a stop (or the stop within the ramp)."""
    tr = D / J
    if v0 <= J * tr ** 2 / 2:  # stops before the ramp reaches -D
        ts = (2 * v0 / J) ** 0.5
        return v0 * 1.0 + v0 * ts - J * ts ** 3 / 6
    vr = v0 - J * tr ** 2 / 2
    return v0 * 1.0 + v0 * tr - J * tr ** 3 / 6 + vr ** 2 / (2 * D)


def agents_track(xy, yaw, v, length=4.0, width=2.0, kind=AgentKind.VEHICLE, t=None):
    """One road user on an explicit track xy (T, 2)."""
    xy = np.asarray(xy, float)[None]
    T = xy.shape[1]
    return PredictedAgents(t=t, xy=xy, yaw=np.broadcast_to(np.asarray(yaw, float), (1, T)).copy(),
                           v=np.broadcast_to(np.asarray(v, float), (1, T)).copy(),
                           length=np.array([length]), width=np.array([width]),
                           kind=np.array([kind], np.int8), valid=np.ones(1, bool))


def stationary(x, y, t, **kw):
    return agents_track(np.tile([x, y], (len(t), 1)), 0.0, 0.0, t=t, **kw)


# --------------------------------------------------------------------------- modifier

def test_modifier_follows_then_brakes_with_jerk_limit():
    p = proposals(10.0, [1.5, 0.0, -1.0, -D - 0.5, -5.0])
    m = modify_proposals(p)
    k1 = 10  # t = 1.0 s
    np.testing.assert_array_equal(m.xy[:, : k1 + 1], p.xy[:, : k1 + 1])
    np.testing.assert_array_equal(m.v[:, : k1 + 1], p.v[:, : k1 + 1])
    jerk = np.diff(m.a[:, k1:], axis=1) / 0.1
    assert np.all(jerk >= -J - 1e-9)  # braking ramped in at <= 3.5 m/s^3
    assert np.all(m.a[:, k1:] >= -5.0 - 1e-12) and np.all(m.v >= 0.0)
    assert np.all(m.v[:, -1] == 0.0)  # stop and stay
    assert np.all(np.diff(m.s, axis=1) >= -1e-12)
    # harder-than-firm braking proposals are their own modification
    np.testing.assert_allclose(m.xy[3:], p.xy[3:], atol=1e-9)
    # constant speed: the analytic stopping distance (exact up to ~1 cm, conservative)
    assert m.s[1, -1] == pytest.approx(stop_distance(10.0), abs=0.02)
    assert m.s[1, -1] >= stop_distance(10.0) - 1e-9


def test_braking_world():
    t = np.arange(81) * 0.1
    xy = np.stack([20.0 + 10.0 * t, np.zeros_like(t)], 1)
    car = agents_track(xy, 0.0, 10.0, t=t)
    ped = agents_track(xy, 0.0, 10.0, t=t, kind=AgentKind.PEDESTRIAN)
    w = braking_world(car)
    assert w.xy[0, -1, 0] == pytest.approx(20.0 + 100.0 / 7.0)
    assert w.v[0, -1] == 0.0
    np.testing.assert_array_equal(braking_world(ped).xy, ped.xy)  # pedestrians do not brake


# --------------------------------------------------------------------------- check 1

@pytest.mark.parametrize("v0", [0.5, 10.0, 15.6])
def test_gap_14_rejected_16_kept_stationary_lead(v0):
    p = proposals(v0, [0.0])
    stop = stop_distance(v0) if v0 > 0 else 0.0
    for g, ok in ((1.4, False), (1.6, True)):
        lead = stationary(stop + EGO_L / 2 + g + 2.0, 0.0, p.t)
        res = safety_filter(p, lead, EGO_L, EGO_W)
        assert bool(res.safe[0]) is ok
        assert res.min_gap[0] == pytest.approx(g, abs=0.02)
        assert bool(res.violation[0] > 0) is (not ok)
        if not ok:
            assert res.violation[0] == pytest.approx(1.5 - res.min_gap[0])


def test_gap_14_rejected_16_kept_both_braking():
    # lead at 12 m/s braking at 3.5 (the world assumption) from its predicted constant speed
    v_ego, v_lead = 10.0, 12.0
    p = proposals(v_ego, [0.0])
    t = p.t
    stop_lead = v_lead ** 2 / (2 * 3.5)
    for g, ok in ((1.4, False), (1.6, True)):
        # the minimum gap is at the end (both stopped): choose the lead's start accordingly
        x0 = stop_distance(v_ego) + EGO_L / 2 + g + 2.0 - stop_lead
        lead = agents_track(np.stack([x0 + v_lead * t, 0 * t], 1), 0.0, v_lead, t=t)
        res = safety_filter(p, lead, EGO_L, EGO_W)
        assert bool(res.safe[0]) is ok
        assert res.min_gap[0] == pytest.approx(g, abs=0.02)


def test_adjacent_lane_lead_does_not_matter():
    p = proposals(10.0, [0.0])
    res = safety_filter(p, stationary(20.0, 3.5, p.t), EGO_L, EGO_W)
    assert res.safe[0] and np.isinf(res.min_gap[0])


# --------------------------------------------------------------------------- check 2

def test_a_standing_ego_is_not_at_fault():
    t = proposals(0.0, [0.0]).t
    # standing 1.0 m behind a stopped car: standing still is safe, driving off is not
    p = proposals(0.0, [0.0, 1.0])
    lead = stationary(EGO_L / 2 + 1.0 + 2.0, 0.0, t)
    res = safety_filter(p, lead, EGO_L, EGO_W)
    assert res.safe[0] and not res.safe[1]
    assert res.min_gap[0] == np.inf and res.min_gap[1] < 1.0
    # a pedestrian walking across 1.0 m in front of the standing ego (and one walking into
    # its side): not the ego's doing; the old rule rejected every proposal, stopping included
    ped_xy = np.stack([np.full_like(t, EGO_L / 2 + 1.0 + 0.25), -1.5 + 1.5 * t], 1)  # y = 0 at 1 s
    ped = agents_track(ped_xy, np.pi / 2, 1.5, length=0.5, width=0.6, kind=AgentKind.PEDESTRIAN, t=t)
    res = safety_filter(p, ped, EGO_L, EGO_W)
    assert res.safe[0] and not res.safe[1]
    side = agents_track(np.stack([np.zeros_like(t), -6.0 + 1.5 * t], 1), np.pi / 2, 1.5, length=0.5,
                        width=0.6, kind=AgentKind.PEDESTRIAN, t=t)
    assert box_overlaps(p.xy, p.yaw, EGO_L, EGO_W, side)[0].any()
    assert safety_filter(p, side, EGO_L, EGO_W).safe[0]
    # the same standing check with stopped_speed < 0 (every step checked) rejects it
    strict = SafetyConfig(stopped_speed=-1.0)
    assert not safety_filter(p, ped, EGO_L, EGO_W, strict).safe[0]
    # but braking into the lead is still caught: the gap shrinks while moving
    moving = proposals(3.0, [-5.0])
    lead = stationary(0.9 + EGO_L / 2 + 1.0 + 2.0, 0.0, moving.t)  # stop distance 0.9 m, gap 1.0 m
    assert not safety_filter(moving, lead, EGO_L, EGO_W).safe[0]


def test_a_creeping_ego_is_not_standing():
    # 1.2 m behind a stopped car at 0.04 m/s: holding that speed creeps into it (0.04 m per
    # second, replan after replan) and is rejected; braking to a stop at once is safe. When every
    # step under 0.05 m/s counted as standing the creep went unchecked: a planner that followed
    # its plans exactly crept to 0.11 m behind a stopped car
    p = proposals(0.04, [0.0, -1.0])
    lead = stationary(EGO_L / 2 + 1.2 + 2.0, 0.0, p.t)
    res = safety_filter(p, lead, EGO_L, EGO_W)
    assert not res.safe[0] and res.safe[1]
    # judged up to t = 1 s, the last step it holds 0.04 m/s (the modifier's ramp after it stops)
    assert res.min_gap[0] == pytest.approx(1.2 - 0.04 * 1.0, abs=1e-6)
    # a hard brake's last sample before its stop (0.045 m/s at -5 m/s^2) is stopping, not creeping
    hard = proposals(0.545, [-5.0])
    assert hard.v[0, 1] == pytest.approx(0.045) and hard.a[0, 1] < 0.0
    close = stationary(EGO_L / 2 + 0.03 + 1.2 + 2.0, 0.0, hard.t)  # 1.2 m once it has stopped
    assert safety_filter(hard, close, EGO_L, EGO_W).safe[0]


def test_the_present_state_is_not_judged():
    """Creeping at 0.3 m/s, 1.4 m behind a stopped car: braking at 5 m/s^2 stops within
    0.06 s (0.009 m), before the next step, so it is safe; keeping the speed closes in and is
    not. Judging t = 0 as well (the same 1.4 m for every proposal) rejects both."""
    p = proposals(0.3, [-5.0, 0.0])
    lead = stationary(EGO_L / 2 + 1.4 + 2.0, 0.0, p.t)
    assert safety_filter(p, lead, EGO_L, EGO_W).safe.tolist() == [True, False]
    now = SafetyConfig(check_now=True)
    assert safety_filter(p, lead, EGO_L, EGO_W, now).safe.tolist() == [False, False]


def test_box_check_catches_crossing_pedestrian():
    p = proposals(10.0, [0.0, -5.0])
    t = p.t
    # pedestrian crossing from the right at 1.5 m/s, at y = 0 when t = 2 s at x = 20
    ped_xy = np.stack([np.full_like(t, 20.0), -3.0 + 1.5 * t], 1)
    ped = agents_track(ped_xy, np.pi / 2, 1.5, length=0.5, width=0.6,
                       kind=AgentKind.PEDESTRIAN, t=t)
    hit = box_overlaps(p.xy, p.yaw, EGO_L, EGO_W, ped)
    assert hit[0].any() and not hit[1].any()
    res = safety_filter(p, ped, EGO_L, EGO_W)
    assert res.collision[0] and not res.safe[0] and res.violation[0] > 0
    assert res.safe[1] and not res.collision[1]


def test_side_impact_is_caught():
    p = proposals(8.0, [0.0])
    t = p.t
    # a car coming from the left across the ego's path, not "ahead" until too late
    car_xy = np.stack([np.full_like(t, 12.0), 12.0 - 8.0 * t], 1)
    car = agents_track(car_xy, -np.pi / 2, 8.0, t=t, kind=AgentKind.CYCLIST)
    res = safety_filter(p, car, EGO_L, EGO_W)
    assert res.collision[0] and not res.safe[0]


def test_follower_running_into_ego_is_ignored():
    p = proposals(10.0, [-4.0])
    t = p.t
    # a car 0.5 m behind at 14 m/s: even braking at 3.5 m/s^2 it runs into the braking ego
    x0 = -(EGO_L / 2 + 0.5 + 2.0)
    xy = np.stack([x0 + 14.0 * t, 0 * t], 1)
    car = agents_track(xy, 0.0, 14.0, t=t)
    assert safety_filter(p, car, EGO_L, EGO_W).safe[0]
    res = safety_filter(p, car, EGO_L, EGO_W, SafetyConfig(ignore_followers=False))
    assert res.collision[0] and not res.safe[0]


def test_invalid_agents_ignored():
    p = proposals(10.0, [0.0])
    lead = stationary(8.0, 0.0, p.t)
    lead = PredictedAgents(**{**lead.__dict__, "valid": np.zeros(1, bool)})
    assert safety_filter(p, lead, EGO_L, EGO_W).safe[0]


# --------------------------------------------------------------------------- fallback

def test_fallback_least_violation_then_hardest_braking():
    p = proposals(0.0, [-5.0, -4.0, -2.0, 0.0, 1.0])
    # a stopped car 1.0 m ahead of the stopped ego's front bumper, every step checked (a
    # standing ego is normally not at fault): every proposal violates by 0.5 m at t = 0; those
    # that stay put violate no more, the accelerating one drives into it
    lead = stationary(EGO_L / 2 + 1.0 + 2.0, 0.0, p.t)
    res = safety_filter(p, lead, EGO_L, EGO_W, SafetyConfig(stopped_speed=-1.0))
    assert not res.safe.any()
    np.testing.assert_allclose(res.violation[:4], 0.5)
    assert res.violation[4] > 0.5 and res.collision[4]
    best = select_fallback(res, p)
    assert p.accel[best] == -5.0  # ties (same least violation) -> hardest braking
    # least violation wins over harder braking
    res2 = type(res)(safe=res.safe, min_gap=res.min_gap,
                     violation=np.array([0.9, 0.2, 0.5, 3.0, 4.0]), collision=res.collision)
    assert select_fallback(res2, p) == 1


def test_vectorised_shapes_many_agents():
    p = proposals(10.0, np.linspace(-5, 1.5, 30), x0=5.0)
    rng = np.random.default_rng(0)
    t = p.t
    n = 40
    xy0 = np.stack([rng.uniform(-50, 150, n), rng.choice([-3.5, 0.0, 3.5], n)], 1)
    v = rng.uniform(0, 15, n)
    xy = xy0[:, None, :] + v[:, None, None] * np.stack([t, 0 * t], 1)[None]
    pa = PredictedAgents(t=t, xy=xy, yaw=np.zeros((n, len(t))), v=np.repeat(v[:, None], len(t), 1),
                         length=np.full(n, 4.5), width=np.full(n, 1.9),
                         kind=np.zeros(n, np.int8), valid=np.ones(n, bool))
    res = safety_filter(p, pa, EGO_L, EGO_W)
    assert res.safe.shape == (30,) and res.min_gap.shape == (30,)
    assert np.all(res.violation[res.safe] == 0.0) and np.all(res.violation[~res.safe] > 0.0)


# --------------------------------------------------------------------------- shared profiles

def _as_own_profiles(p):
    """The same proposals, every row made a distinct speed profile (a bit past the horizon)."""
    s = p.s.copy()
    s[:, -1] += np.arange(p.n) * 1e-9
    return dataclasses.replace(p, s=s)


def test_speed_profiles_partition_rows_by_profile():
    e = EgoState(t=0.0, x=0.0, y=0.6, yaw=0.05, v=8.0, a=0.0, steering=0.0)  # off the route: 5 paths
    p = generate(e, route(), ProposalConfig(accelerations=(-3.0, -1.0, 0.0, 1.0)))
    rep, inv = speed_profiles(p)
    assert p.n == 20 and rep.size == 4
    x = np.concatenate([p.v, p.a, p.s], axis=1)
    np.testing.assert_array_equal(x, x[rep[inv]])
    same = (x[:, None] == x[None]).all(axis=-1)
    np.testing.assert_array_equal(same, inv[:, None] == inv[None])
    rep, inv = speed_profiles(_as_own_profiles(p))
    assert rep.size == p.n and np.unique(inv).size == p.n


def test_modifier_shares_the_longitudinal_work_exactly():
    e = EgoState(t=0.0, x=0.0, y=0.6, yaw=0.05, v=12.0, a=0.0, steering=0.0)
    p = generate(e, route(), ProposalConfig(accelerations=(-5.0, -2.0, 0.0, 1.5)))
    shared, own = modify_proposals(p), modify_proposals(_as_own_profiles(p))
    for f in ("v", "a"):
        np.testing.assert_array_equal(getattr(shared, f), getattr(own, f))
    np.testing.assert_array_equal(shared.s[:, :-1], own.s[:, :-1])
    np.testing.assert_allclose(shared.xy, own.xy, rtol=0, atol=1e-9)
    np.testing.assert_allclose(shared.yaw, own.yaw, rtol=0, atol=1e-9)


def test_along_rows_matches_interp_per_row():
    rng = np.random.default_rng(2)
    U, R, K, Q = 3, 7, 12, 9
    sp = np.cumsum(rng.uniform(0, 1, (U, K)) * (rng.uniform(size=(U, K)) < 0.8), axis=1)
    xy = rng.normal(0, 5, (R, K, 2))
    yaw = np.cumsum(rng.normal(0, 0.4, (R, K)), axis=1)
    rows = rng.integers(0, U, R)
    sq = rng.uniform(-1, sp[:, -1:] + 1, (U, Q))
    out, out_yaw = along_rows(sq, sp, xy, yaw, rows)
    for r in range(R):
        u = rows[r]
        for i in (0, 1):
            np.testing.assert_allclose(out[r, :, i], np.interp(sq[u], sp[u], xy[r, :, i]), atol=1e-9)
        np.testing.assert_allclose(np.cos(out_yaw[r]), np.cos(np.interp(sq[u], sp[u], np.unwrap(yaw[r]))), atol=1e-9)
