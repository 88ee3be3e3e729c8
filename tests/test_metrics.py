"""Unit tests of cosim.metrics on synthetic run logs with hand-computable answers (no SUMO)."""
import dataclasses
import json

import math

import numpy as np
import pytest

from cosim import metrics as M
from cosim.attribution import safety_events
from cosim import route_metrics as RM
from driveirl.runlog import MODE_EXPERT, MODE_PLANNER, RunLog
from driveirl.geometry import arc_length, interpolate_polyline, project_to_polyline, wrap_angle

DT = 0.1
EGO_L, EGO_W = 4.8, 1.9


def make_log(
    ego_xy,
    ego_yaw=None,
    ego_v=None,
    ego_a=None,
    dt=DT,
    agents_xy=None,  # (T, N, 2) or (N, 2) (held constant)
    agents_yaw=None,
    agents_v=None,
    agents_length=4.0,
    agents_width=2.0,
    agents_kind=0,
    agents_valid=None,
    offroad_m=None,
    speed_limit=15.0,
    route_xy=None,
    t0=0.0,
) -> RunLog:
    ego_xy = np.asarray(ego_xy, float)
    T = ego_xy.shape[0]
    ego_yaw = np.zeros(T) if ego_yaw is None else np.broadcast_to(np.asarray(ego_yaw, float), (T,)).copy()
    if ego_v is None:  # speed from the positions
        d = np.linalg.norm(np.gradient(ego_xy, dt, axis=0), axis=1) if T > 1 else np.zeros(T)
        ego_v = d
    ego_v = np.broadcast_to(np.asarray(ego_v, float), (T,)).copy()
    ego_a = np.zeros(T) if ego_a is None else np.broadcast_to(np.asarray(ego_a, float), (T,)).copy()
    if agents_xy is None:
        agents_xy = np.zeros((T, 0, 2))
    agents_xy = np.asarray(agents_xy, float)
    if agents_xy.ndim == 2:
        agents_xy = np.repeat(agents_xy[None], T, axis=0)
    N = agents_xy.shape[1]

    def per_agent(x, default=0.0):
        x = default if x is None else x
        return np.broadcast_to(np.asarray(x, float), (T, N)).copy()

    if route_xy is None:
        route_xy = np.array([[-100.0, 0.0], [1000.0, 0.0]])
    route_xy = np.asarray(route_xy, float)
    route_s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(route_xy, axis=0), axis=1))])
    H = 3
    return RunLog(
        dt=dt,
        t=t0 + np.arange(T) * dt,
        ego_xy=ego_xy,
        ego_yaw=ego_yaw,
        ego_v=ego_v,
        ego_a=ego_a,
        ego_steer=np.zeros(T),
        ego_mode=np.full(T, MODE_PLANNER, np.int8),
        ego_length=EGO_L,
        ego_width=EGO_W,
        offroad_m=np.zeros(T) if offroad_m is None else np.broadcast_to(np.asarray(offroad_m, float), (T,)).copy(),
        speed_limit=np.broadcast_to(np.asarray(speed_limit, float), (T,)).copy(),
        agents_uid=np.tile(np.arange(N, dtype=np.int32), (T, 1)),
        agents_kind=np.broadcast_to(np.asarray(agents_kind, np.int8), (T, N)).copy(),
        agents_xy=agents_xy,
        agents_yaw=per_agent(agents_yaw),
        agents_v=per_agent(agents_v),
        agents_length=per_agent(agents_length),
        agents_width=per_agent(agents_width),
        agents_valid=np.ones((T, N), bool) if agents_valid is None else np.broadcast_to(np.asarray(agents_valid, bool), (T, N)).copy(),
        agents_a=np.zeros((T, N)),
        agents_lane=np.full((T, N), -1, np.int32),
        agents_lane_s=np.zeros((T, N)),
        agent_names=np.array([f"veh{i}" for i in range(N)]),
        signal_route_s=np.full((T, 1), np.nan),
        signal_state=np.full((T, 1), ""),
        signal_tls=np.full((T, 1), ""),
        network="synthetic",
        route_xy=route_xy,
        route_s=route_s,
        route_speed_limit=np.full(len(route_s), 15.0),
        route_lane_ids=np.array(["lane0"]),
        plan_xy=np.full((T, H, 2), np.nan),
        plan_ms=np.full(T, np.nan),
        plan_status=np.array([""] * T),
    )


def straight(T=50, v=10.0, x0=0.0, y=0.0, yaw=0.0, dt=DT):
    t = np.arange(T) * dt
    return np.stack([x0 + v * t * np.cos(yaw), y + v * t * np.sin(yaw)], axis=1)


# ---- lead gap / tailgating ----------------------------------------------------------------
# ego front bumper at x = 2.4; agent length 4 -> centre at 2.4 + gap + 2
@pytest.mark.parametrize("gap, tailgate", [(1.4, True), (1.6, False)])
def test_lead_gap_tailgate(gap, tailgate):
    log = make_log(np.zeros((5, 2)), ego_v=0.0, agents_xy=[[2.4 + gap + 2.0, 0.0]])
    g = M.lead_gap(log)
    assert g == pytest.approx(np.full(5, gap))
    m = M.compute_metrics(log)
    assert m["tailgate"] is tailgate
    assert m["min_gap_m"] == pytest.approx(gap)
    assert m["safety"] == pytest.approx(0.75 if tailgate else 1.0)


def test_lead_gap_rotated_and_corridor():
    # ego heading +y: ego frame (x_e, y_e) -> map (-y_e, x_e). Agent 0 straight ahead at gap
    # 1.4, agent 1 ahead but 3.5 m to the left (outside the corridor (1.9 + 2) / 2 = 1.95),
    # agent 2 behind.
    agents = np.array([[0.0, 2.4 + 1.4 + 2.0], [-3.5, 6.0], [0.0, -8.0]])
    log = make_log(np.zeros((3, 2)), ego_yaw=np.pi / 2, ego_v=0.0, agents_xy=agents, agents_yaw=np.pi / 2)
    assert M.lead_gap(log) == pytest.approx(np.full(3, 1.4))
    # the corridor edge: lateral 1.9 overlaps, 2.0 does not
    log2 = make_log(np.zeros((1, 2)), ego_v=0.0, agents_xy=[[10.0, 1.9]])
    assert M.lead_gap(log2)[0] == pytest.approx(10.0 - 2.0 - 2.4)
    log3 = make_log(np.zeros((1, 2)), ego_v=0.0, agents_xy=[[10.0, 2.0]])
    assert np.isinf(M.lead_gap(log3)[0])
    assert M.compute_metrics(log3)["min_gap_m"] is None


def test_lead_gap_counts_only_the_part_of_an_angled_box_inside_the_corridor():
    # a 4 x 2 m car at 45 deg, centre (10, 2): its nearest corner (7.879, 1.293) lies outside
    # the ego's corridor |y| <= 0.95; the part inside starts where its edge crosses y = 0.95,
    # at x = 7.879 + (1.293 - 0.95) = 8.222 (the edge runs at -45 deg)
    log = make_log(np.zeros((1, 2)), ego_v=0.0, agents_xy=[[10.0, 2.0]], agents_yaw=np.pi / 4)
    c = 0.5 * math.sqrt(2.0)
    x_in = (10.0 - 3.0 * c) + ((2.0 - c) - 0.95)  # corner x + (corner y - corridor edge)
    assert x_in == pytest.approx(8.222, abs=1e-3)
    assert M.lead_gap(log)[0] == pytest.approx(x_in - 2.4)


def test_invalid_agents_are_ignored():
    log = make_log(np.zeros((4, 2)), ego_v=1.0, agents_xy=[[3.0, 0.0]], agents_valid=False)
    assert np.isinf(M.lead_gap(log)).all()
    assert M.collisions(log) == (False, False, None)
    assert np.isinf(M.min_ttc(log)[1])


# ---- collisions ---------------------------------------------------------------------------
def test_front_collision():
    # agent centre 4 m ahead: boxes overlap (2.4 + 2 > 4)
    log = make_log(np.zeros((5, 2)), ego_v=1.0, agents_xy=[[4.0, 0.0]])
    any_c, front, first = M.collisions(log)
    assert any_c and front and first == 0
    m = M.compute_metrics(log)
    assert m["collision"] and m["any_collision"]
    assert m["nuplan_score"] == 0.0
    assert m["nuplan_no_at_fault_collision"] == 0.0
    assert m["min_ttc_s"] == 0.0  # overlapping while moving -> TTC 0


def test_a_collision_in_takeover_recovery_is_the_recovery_drivers_not_the_planners():
    # the agent 4 m ahead overlaps from step 3 on; the planner drives steps 0-1, SUMO's expert 2-5
    T = 6
    ax = np.array([20.0, 12.0, 8.0, 4.0, 4.0, 4.0])
    log = make_log(np.zeros((T, 2)), ego_v=1.0, agents_xy=np.stack([ax, np.zeros(T)], 1)[:, None, :],
                   agents_v=2.5, agents_kind=2)
    m = M.compute_metrics(log)  # the planner drove throughout: its collision
    planner_safety = m["safety"]
    assert m["collision"] and not m["recovery_collision"] and m["nuplan_no_at_fault_collision"] == 0.0
    assert safety_events(log)["collision_events"] == [{"t_s": pytest.approx(0.3), "driver": "planner", "ego_speed_mps": 1.0,
                                                       "agent": "veh0", "kind": "cyclist", "agent_speed_mps": 2.5, "front": True}]
    mode = np.full(T, MODE_PLANNER, np.int8)
    mode[2:] = MODE_EXPERT
    recovered = dataclasses.replace(log, ego_mode=mode)
    m = M.compute_metrics(recovered)
    assert not m["collision"] and m["recovery_collision"] and m["first_front_collision_t_s"] == pytest.approx(0.3)
    # every Safety check sees only the planner's steps 0-2 (the agent 20, 12, 8 m ahead, pulling away)
    assert planner_safety == 0.25 and m["safety"] == 1.0
    assert m["nuplan_no_at_fault_collision"] == 1.0 and safety_events(recovered)["collision_events"][0]["driver"] == "recovery"
    # an expert run: every step is the driver under test's
    expert = dataclasses.replace(log, ego_mode=np.full(T, MODE_EXPERT, np.int8))
    m = M.compute_metrics(expert, expert_run=True)
    assert m["collision"] and not m["recovery_collision"]
    assert safety_events(expert, expert_run=True)["collision_events"][0]["driver"] == "expert"
    assert safety_events(make_log(np.zeros((T, 2)), ego_v=1.0))["collision_events"] == []


def test_a_run_the_planner_never_drove_scores_zero_and_is_flagged():
    """SUMO's expert drove every step (a planner that only timed out or returned nothing): none
    of the driving is the planner's, whatever it looked like."""
    log = make_log(straight(40, v=10.0), ego_v=10.0)
    assert M.compute_metrics(log)["planner_drove"] and M.compute_metrics(log)["nuplan_score"] > 0.9
    expert_only = dataclasses.replace(log, ego_mode=np.full(40, MODE_EXPERT, np.int8))
    m = M.compute_metrics(expert_only)
    assert not m["planner_drove"] and (m["safety"], m["comfort"], m["progress"], m["nuplan_score"]) == (0, 0, 0, 0)
    assert M.compute_metrics(expert_only, expert_run=True)["nuplan_score"] > 0.9  # the expert's own run


def test_a_takeover_recovery_is_neither_credited_nor_blamed():
    """Steps 20-39 are a recovery (SUMO's expert drives): it speeds, leaves the road, brakes hard,
    backs up, tailgates and closes in on a car; the planner's steps 0-20 are clean. Every score
    is the planner's alone, and the recovery's progress and L2 are not credited to it."""
    T, k = 40, 20
    xy = straight(T, v=10.0)
    v = np.full(T, 10.0)
    v[k + 1:] = 25.0  # recovery: 10 m/s over the 15 m/s limit
    xy[k + 1:, 0] = xy[k, 0] - 3.0 * np.arange(1, T - k)  # ... and 3 m a step backwards
    offroad = np.zeros(T)
    offroad[k + 5:] = 2.0
    agent = np.zeros((T, 1, 2))
    agent[:, 0, 0] = 500.0  # far ahead on the planner's steps
    agent[k + 1:, 0, 0] = xy[k + 1:, 0] + 4.8 / 2 + 1.0 + 2.0  # 1.0 m ahead bumper to bumper, stopped
    log = make_log(xy, ego_v=v, offroad_m=offroad, agents_xy=agent)
    mode = np.full(T, MODE_PLANNER, np.int8)
    mode[k:] = MODE_EXPERT  # the takeover fires at step k, so step k is still the planner's
    recovered = dataclasses.replace(log, ego_mode=mode)
    assert M.own_steps(recovered, expert_run=False).tolist() == [True] * (k + 1) + [False] * (T - k - 1)
    whole = M.compute_metrics(log)  # as if the planner had driven the recovery too
    assert whole["tailgate"] and whole["offroad"] and not whole["ttc_within_bound"] and whole["safety"] == 0.25
    assert whole["nuplan_score"] == 0.0 and whole["max_overspeed_mps"] == pytest.approx(10.0)
    expert = make_log(straight(T, v=10.0), ego_v=10.0)
    m = M.compute_metrics(recovered, expert=expert)
    clean = make_log(xy[: k + 1], ego_v=v[: k + 1], agents_xy=agent[: k + 1])  # the planner's own steps alone
    c = M.compute_metrics(clean, expert=make_log(straight(k + 1, v=10.0), ego_v=10.0))
    for key in ("safety", "comfort", "tailgate", "offroad", "offroad_max_m", "min_gap_m", "min_ttc_s",
                "max_overspeed_mps", "nuplan_speed_limit_compliance", "nuplan_backward_progress_m",
                "comfort_max_abs_jerk", "route_progress_m", "max_route_deviation_m", "l2_yaw_m"):
        assert m[key] == pytest.approx(c[key]), key
    assert m["safety"] == 1.0 and m["tailgate"] is False and m["offroad_max_m"] == 0.0
    assert m["route_progress_m"] == pytest.approx(20.0)  # 20 moves at 1 m, none of the recovery's
    assert m["nuplan_progress_ratio"] == pytest.approx(20.0 / 39.0)  # against the expert's whole run
    assert m["l2_yaw_m"] == pytest.approx(0.0)  # the planner's steps were where the expert's were
    assert m["distance_m"] > m["autonomous_distance_m"] == pytest.approx(20.0)  # facts of the whole run


def test_collision_events_one_per_contact_and_the_closest_ttc_named():
    # veh0 touches at steps 1-2, leaves, touches again at step 4; veh1 (a walker) never touches
    T = 6
    ax = np.array([20.0, 4.0, 4.0, 20.0, 4.0, 4.0])
    a0 = np.stack([ax, np.zeros(T)], 1)
    a1 = np.tile([[30.0, 0.0]], (T, 1))
    log = make_log(np.zeros((T, 2)), ego_v=1.0, agents_xy=np.stack([a0, a1], 1), agents_kind=[0, 1])
    m = safety_events(log)
    assert [(e["t_s"], e["agent"]) for e in m["collision_events"]] == [(pytest.approx(0.1), "veh0"),
                                                                      (pytest.approx(0.4), "veh0")]
    assert m["collision_count"] == 2
    ev = m["min_ttc_event"]
    assert ev["ttc_s"] == 0.0 and ev["agent"] == "veh0" and ev["kind"] == "vehicle" and ev["t_s"] == pytest.approx(0.1)
    assert safety_events(make_log(np.zeros((T, 2)), ego_v=1.0))["min_ttc_event"] is None


def test_rear_collision_is_not_front():
    # an agent drives into the ego from behind at step 3
    T = 6
    ax = np.array([-12.0, -10.0, -8.0, -4.0, -4.0, -4.0])
    log = make_log(np.zeros((T, 2)), ego_v=0.0, agents_xy=np.stack([ax, np.zeros(T)], 1)[:, None, :])
    any_c, front, first = M.collisions(log)
    assert any_c and not front and first == 3
    m = M.compute_metrics(log)
    assert m["any_collision"] and not m["collision"]
    assert m["first_collision_t_s"] == pytest.approx(0.3)
    assert m["first_front_collision_t_s"] is None
    assert m["nuplan_no_at_fault_collision"] == 1.0


def test_collision_boundary():
    # bumper gap -1 cm (overlap) vs +1 cm
    assert M.collisions(make_log(np.zeros((1, 2)), ego_v=0.0, agents_xy=[[4.39, 0.0]])).front_collision
    assert not M.collisions(make_log(np.zeros((1, 2)), ego_v=0.0, agents_xy=[[4.41, 0.0]])).any_collision


# ---- time to collision --------------------------------------------------------------------
def test_ttc_constant_closing_speed():
    # ego 10 m/s, lead 5 m/s, bumper gap 10 m -> TTC 2.0 s; the gap shrinks 0.5 m per 0.1 s
    # step, so the TTC drops by 0.1 s per step
    T = 5
    ego = straight(T, v=10.0)
    lead0 = 2.4 + 10.0 + 2.0
    lead = np.stack([lead0 + 5.0 * np.arange(T) * DT, np.zeros(T)], 1)[:, None, :]
    log = make_log(ego, ego_v=10.0, agents_xy=lead, agents_v=5.0)
    ttc, tmin = M.min_ttc(log)
    expected = 2.0 - np.arange(T) * DT
    assert np.all(np.abs(ttc - expected) <= DT + 1e-9)
    assert tmin == pytest.approx(expected[-1], abs=DT + 1e-9)
    m = M.compute_metrics(log)
    assert m["ttc_within_bound"] and m["nuplan_ttc_within_bound"] == 1.0


def test_ttc_below_bound_and_exclusions():
    # gap 4 m, closing 5 m/s -> TTC 0.8 s < 0.95 s
    log = make_log(straight(1, v=5.0), ego_v=5.0, agents_xy=[[2.4 + 4.0 + 2.0, 0.0]], agents_v=0.0)
    assert M.min_ttc(log)[1] == pytest.approx(0.8, abs=DT + 1e-9)
    m = M.compute_metrics(log)
    assert not m["ttc_within_bound"] and m["safety"] == pytest.approx(0.75)
    # the same with a stopped ego: no TTC
    log = make_log(straight(1, v=0.0), ego_v=0.0, agents_xy=[[2.4 + 4.0 + 2.0, 0.0]], agents_v=-5.0, agents_yaw=0.0)
    assert np.isinf(M.min_ttc(log)[1])
    # an agent behind closing in is ignored
    log = make_log(straight(1, v=1.0), ego_v=1.0, agents_xy=[[-8.0, 0.0]], agents_v=10.0)
    assert np.isinf(M.min_ttc(log)[1])
    assert M.compute_metrics(log)["min_ttc_s"] is None
    # beyond the 3 s horizon: gap 20 m closing 5 m/s -> 4 s
    log = make_log(straight(1, v=5.0), ego_v=5.0, agents_xy=[[2.4 + 20.0 + 2.0, 0.0]])
    assert np.isinf(M.min_ttc(log)[1])


def test_ttc_crossing_agent():
    # agent crossing from the right, heading +y; ego 10 m/s along +x.
    # ego front at 2.4 + 10 t; agent (length 4, width 2) centre at x = 22, y = -20 + 10 t.
    # x-overlap needs 2.4 + 10 t >= 21 -> t >= 1.86; y-overlap needs -20 + 10 t + 2 >= -0.95
    # -> t >= 1.705; the agent clears y when -20 + 10 t - 2 > 0.95 -> t > 2.295 -> TTC = 1.9
    log = make_log(straight(1, v=10.0), ego_v=10.0, agents_xy=[[22.0, -20.0]], agents_yaw=np.pi / 2, agents_v=10.0)
    assert M.min_ttc(log)[1] == pytest.approx(1.9, abs=1e-9)


# ---- comfort ------------------------------------------------------------------------------
def _accel_log(jerk, T=60, v0=5.0):
    # a = jerk * t, v = v0 + jerk t^2 / 2, x = v0 t + jerk t^3 / 6
    t = np.arange(T) * DT
    x = v0 * t + jerk * t**3 / 6.0
    v = v0 + jerk * t**2 / 2.0
    return make_log(np.stack([x, np.zeros(T)], 1), ego_v=v, ego_a=jerk * t, speed_limit=100.0)


def test_constant_jerk_passes():
    log = _accel_log(0.5, T=40)  # a up to 1.95 m/s^2 < 2.40
    sig = M.comfort_signals(log)
    w = M.savgol_window(log.n_steps, DT)
    assert w == 15
    interior = slice(w // 2, -(w // 2))
    assert np.max(np.abs(sig["jerk_lon"][interior])) == pytest.approx(0.5, abs=1e-6)
    # a polynomial of degree 2 in v is fitted exactly, ends included
    assert sig["jerk_lon"] == pytest.approx(np.full(40, 0.5), abs=1e-6)
    assert sig["lon_accel"] == pytest.approx(0.5 * log.t, abs=1e-6)
    assert sig["jerk"] == pytest.approx(np.full(40, 0.5), abs=1e-6)
    m = M.compute_metrics(log)
    assert m["comfortable"] and m["comfort"] == 1.0
    assert m["comfort_max_abs_jerk_lon"] == pytest.approx(0.5, abs=1e-6)


def test_constant_jerk_fails():
    log = _accel_log(5.0, T=8)  # a up to 3.5 m/s^2 (> 2.40) and jerk 5 > 4.13
    m = M.compute_metrics(log)
    assert m["comfort_max_abs_jerk_lon"] == pytest.approx(5.0, abs=1e-6)
    assert not m["comfort_jerk_lon_ok"]
    assert not m["comfort_lon_accel_ok"]
    assert m["comfort_jerk_ok"]  # 5 < 8.37
    assert m["comfort_lat_accel_ok"] and m["comfort_yaw_rate_ok"]
    assert m["comfort"] == pytest.approx(4 / 6)
    assert not m["comfortable"]


def test_ends_do_not_blow_up_with_noise():
    # constant speed with small speed noise: jerk must stay small everywhere, ends included
    rng = np.random.default_rng(0)
    T = 100
    v = 10.0 + rng.normal(0.0, 0.01, T)
    log = make_log(straight(T, v=10.0), ego_v=v)
    sig = M.comfort_signals(log)
    assert np.max(np.abs(sig["jerk_lon"])) < 1.0
    assert M.comfort_checks(sig)["jerk_lon"]


def test_circle_lateral_accel_and_yaw_rate():
    R, v, T = 20.0, 8.0, 80
    w = v / R
    t = np.arange(T) * DT
    th = w * t
    xy = np.stack([R * np.sin(th), R * (1 - np.cos(th))], 1)  # CCW from the origin heading +x
    log = make_log(xy, ego_yaw=th, ego_v=v, route_xy=xy)
    sig = M.comfort_signals(log)
    assert sig["lat_accel"] == pytest.approx(np.full(T, v**2 / R), rel=1e-9)  # 3.2 m/s^2
    assert sig["yaw_rate"] == pytest.approx(np.full(T, v / R), rel=1e-9)  # 0.4 rad/s
    assert np.abs(sig["yaw_accel"]).max() < 1e-9
    assert np.abs(sig["jerk"]).max() < 1e-9
    m = M.compute_metrics(log)
    assert m["comfortable"]
    # tighter circle: 12 m/s on R = 20 -> 7.2 m/s^2 lateral, 0.6 rad/s
    log = make_log(xy, ego_yaw=th * 1.5, ego_v=12.0)
    m = M.compute_metrics(log)
    assert m["comfort_max_abs_lat_accel"] == pytest.approx(7.2)
    assert not m["comfort_lat_accel_ok"] and m["comfort_yaw_rate_ok"]


def test_yaw_wraps_around_pi():
    # yaw crossing +-pi must not create a spike
    R, v, T = 20.0, 8.0, 200
    t = np.arange(T) * DT
    th = (v / R) * t + 2.5
    log = make_log(np.zeros((T, 2)), ego_yaw=wrap_angle(th), ego_v=v)
    sig = M.comfort_signals(log)
    assert sig["yaw_rate"] == pytest.approx(np.full(T, v / R), rel=1e-9)


def test_short_log_shrinks_window():
    log = _accel_log(0.5, T=6)
    assert M.savgol_window(6, DT) == 5
    sig = M.comfort_signals(log)
    assert sig["jerk_lon"] == pytest.approx(np.full(6, 0.5), abs=1e-6)
    # two steps or one: no derivative, no crash
    for T in (1, 2):
        m = M.compute_metrics(make_log(straight(T), ego_v=10.0))
        assert m["comfort_max_abs_jerk"] == 0.0 and m["comfortable"]


# ---- progress -----------------------------------------------------------------------------
def test_progress_straight_route():
    T = 51  # 5 s at 10 m/s -> 50 m
    log = make_log(straight(T, v=10.0), ego_v=10.0)
    prog, dev = M.progress(log)
    assert prog == pytest.approx(50.0)
    assert dev == pytest.approx(0.0)
    m = M.compute_metrics(log)
    assert m["progress"] == 1.0 and m["distance_m"] == pytest.approx(50.0)
    assert m["route_progress_m"] == pytest.approx(50.0)


def test_parallel_offset_fails_progress():
    log = make_log(straight(51, v=10.0, y=5.0), ego_v=10.0)
    prog, dev = M.progress(log)
    assert prog == pytest.approx(50.0) and dev == pytest.approx(5.0)
    m = M.compute_metrics(log)
    assert m["progress"] == 0.5 and not m["on_route"] and m["progress_made"]


def test_standing_still_fails_progress():
    m = M.compute_metrics(make_log(np.zeros((30, 2)), ego_v=0.0))
    assert m["progress"] == 0.5 and m["route_progress_m"] == 0.0


def test_progress_bent_route():
    route = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 50.0]])
    xy = np.array([[5.0, 0.5], [20.0, 0.0], [19.5, 10.0]])
    log = make_log(xy, ego_v=10.0, route_xy=route)
    prog, dev = M.progress(log)
    assert prog == pytest.approx(30.0 - 5.0)
    assert dev == pytest.approx(0.5)


def test_chunked_route_projection_equals_unchunked():
    """Few steps per chunk give project_to_polyline's numbers bit for bit (points independent)."""
    xs = np.linspace(0.0, 200.0, 201)
    route = np.stack([xs, 5.0 * np.sin(xs / 15.0)], -1)  # 200 segments
    rs = arc_length(route)
    pts = np.random.default_rng(3).uniform([-20.0, -10.0], [220.0, 10.0], (97, 2))
    full = project_to_polyline(pts, route, rs)[0]
    for pairs in (1, 7 * 200 + 3, 10**9):  # 1 point, 7 points, all at once per chunk
        assert RM.project_chunked(pts, route, rs, pairs).tobytes() == full.tobytes()
    line = np.array([[-100.0, 0.0], [0.0, 0.0], [1000.0, 0.0]])  # straight: s = x + 100
    x = np.arange(50) * 3.0
    s = RM.project_chunked(np.stack([x, np.full(50, 0.7)], -1), line, arc_length(line), 16)
    assert np.allclose(s, x + 100.0, rtol=0, atol=1e-9)
    assert RM.project_chunked(np.zeros((0, 2)), line, arc_length(line)).shape == (0,)


def test_route_projection_stays_within_the_chunk_bound(monkeypatch):
    """route_arc_length / route_distance never project more than ROUTE_CHUNK_PAIRS point x segment
    pairs at once (flat memory in run length) and still give the direct computation's numbers."""
    route = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 50.0], [60.0, 50.0]])  # 3 segments
    t = np.linspace(0.0, 1.0, 41)[:, None]
    xy = np.concatenate([[0.0, 1.0] + t * [20.0, 0.0], [19.0, 0.0] + t * [0.0, 50.0]])  # 82 steps
    log = make_log(xy, ego_v=10.0, route_xy=route)
    s_ref = project_to_polyline(xy, route, log.route_s)[0]
    d_ref = np.linalg.norm(xy - interpolate_polyline(route, log.route_s, s_ref)[0], axis=-1)
    sizes = []

    def spy(points, poly, s=None):
        sizes.append(len(points) * (len(poly) - 1))
        return project_to_polyline(points, poly, s)

    monkeypatch.setattr(RM, "project_to_polyline", spy)
    monkeypatch.setattr(RM, "ROUTE_CHUNK_PAIRS", 10)  # 3 points (9 pairs) per chunk
    assert M.route_arc_length(log).tobytes() == s_ref.tobytes()
    assert M.route_distance(log).tobytes() == d_ref.tobytes()
    assert max(sizes) == 9 and len(sizes) == 2 * 28
    assert M.progress(log) == (float(s_ref[-1] - s_ref[0]), float(d_ref.max()))


# ---- L2 with yaw --------------------------------------------------------------------------
def test_l2_with_yaw():
    T = 30
    ego = make_log(straight(T, v=10.0, y=1.0), ego_yaw=0.2, ego_v=10.0)
    expert = make_log(straight(T, v=10.0), ego_yaw=0.0, ego_v=10.0)
    assert M.l2_with_yaw(ego, expert) == pytest.approx(1.0 + 2.5 * 0.2)
    m = M.compute_metrics(ego, expert)
    assert m["l2_yaw_m"] == pytest.approx(1.5) and m["l2_m"] == pytest.approx(1.0)
    assert M.compute_metrics(ego)["l2_yaw_m"] is None


def test_l2_aligns_by_time_and_wraps():
    T = 20
    ego = make_log(straight(T, v=10.0), ego_yaw=np.pi - 0.1, ego_v=10.0)
    # expert log starts 5 steps later and is longer; same positions at the same times
    exp_xy = straight(T + 10, v=10.0)[5:]
    expert = make_log(exp_xy, ego_yaw=-np.pi + 0.1, ego_v=10.0, t0=5 * DT)
    assert M.l2_with_yaw(ego, expert) == pytest.approx(2.5 * 0.2)
    with pytest.raises(ValueError):
        M.l2_with_yaw(ego, make_log(straight(T), dt=0.2))


# ---- speed limit --------------------------------------------------------------------------
def test_speed_limit_compliance():
    # 101 steps (10 s); 2 m/s over the limit during 21 steps:
    # loss = 21 * 2 * 0.1 / (2.23 * 10)
    T = 101
    v = np.full(T, 10.0)
    v[40:61] = 12.0
    log = make_log(straight(T, v=10.0), ego_v=v, speed_limit=10.0)
    expected = 1.0 - 21 * 2.0 * 0.1 / (2.23 * 10.0)
    assert M.speed_limit_compliance(log) == pytest.approx(expected)
    m = M.compute_metrics(log)
    assert m["nuplan_speed_limit_compliance"] == pytest.approx(expected)
    assert m["max_overspeed_mps"] == pytest.approx(2.0)
    # far over the limit all the time -> clipped at 0
    assert M.speed_limit_compliance(make_log(straight(T), ego_v=30.0, speed_limit=10.0)) == 0.0
    # at or under the limit -> 1; unknown limit -> 1
    assert M.speed_limit_compliance(make_log(straight(T), ego_v=10.0, speed_limit=10.0)) == 1.0
    assert M.speed_limit_compliance(make_log(straight(T), ego_v=30.0, speed_limit=np.nan)) == 1.0


# ---- driving direction --------------------------------------------------------------------
@pytest.mark.parametrize("v_back, score", [(1.0, 1.0), (3.0, 0.5), (8.0, 0.0)])
def test_driving_direction_reversing(v_back, score):
    # reverse along the route for 3 s: backward progress per 1 s window = v_back
    T = 31
    xy = straight(T, v=-v_back, x0=50.0)
    log = make_log(xy, ego_yaw=0.0, ego_v=v_back)
    assert M.backward_progress(log) == pytest.approx(v_back)
    assert M.driving_direction_compliance(log) == score
    m = M.compute_metrics(log)
    assert m["nuplan_driving_direction_compliance"] == score
    assert m["route_progress_m"] == pytest.approx(-3.0 * v_back)
    assert m["nuplan_score"] == 0.0  # never made progress either


def test_forward_driving_direction_is_compliant():
    log = make_log(straight(31, v=10.0), ego_v=10.0)
    assert M.backward_progress(log) == 0.0 and M.driving_direction_compliance(log) == 1.0


# ---- progress ratio -----------------------------------------------------------------------
def test_progress_ratio():
    assert M.progress_ratio(10.0, None) == 1.0
    assert M.progress_ratio(25.0, 50.0) == pytest.approx(0.5)
    assert M.progress_ratio(80.0, 50.0) == 1.0
    assert M.progress_ratio(0.0, 0.5) == 1.0  # expert did not move
    assert M.progress_ratio(-3.0, 0.5) == 0.0  # ego drove backwards
    assert M.progress_ratio(-3.0, None) == 0.0  # ... with or without an expert
    assert M.progress_ratio(-1.0, None) == 1.0
    assert M.progress_ratio(5.0, 50.0) == pytest.approx(0.1)


def test_making_progress_multiplier():
    T = 51
    expert = make_log(straight(T, v=10.0), ego_v=10.0)  # 50 m
    slow = make_log(straight(T, v=1.5), ego_v=1.5)  # 7.5 m -> ratio 0.15 < 0.2
    m = M.compute_metrics(slow, expert)
    assert m["expert_route_progress_m"] == pytest.approx(50.0)
    assert m["nuplan_progress_ratio"] == pytest.approx(0.15)
    assert m["nuplan_making_progress"] == 0.0 and m["nuplan_score"] == 0.0
    half = make_log(straight(T, v=5.0), ego_v=5.0)  # ratio 0.5
    m = M.compute_metrics(half, expert)
    assert m["nuplan_score"] == pytest.approx((5 * 0.5 + 5 + 4 + 2) / 16)


# ---- nuPlan score -------------------------------------------------------------------------
def test_nuplan_score_perfect_run():
    T = 101
    lead = np.stack([40.0 + 10.0 * np.arange(T) * DT, np.zeros(T)], 1)[:, None, :]
    log = make_log(straight(T, v=10.0), ego_v=10.0, agents_xy=lead, agents_v=10.0, speed_limit=15.0)
    m = M.compute_metrics(log, log)
    assert m["nuplan_score"] == 1.0
    assert m["safety"] == 1.0 and m["comfort"] == 1.0 and m["progress"] == 1.0
    assert m["l2_yaw_m"] == 0.0
    assert m["min_ttc_s"] is None and m["min_gap_m"] == pytest.approx(40.0 - 4.4)


def test_nuplan_score_colliding_run():
    # ego 10 m/s into a stopped car 20 m ahead; hits it at t = (20 - 4.4) / 10 = 1.56 s
    T = 31
    log = make_log(straight(T, v=10.0), ego_v=10.0, agents_xy=[[20.0, 0.0]])
    m = M.compute_metrics(log)
    assert m["collision"] and m["nuplan_score"] == 0.0
    assert m["first_front_collision_t_s"] == pytest.approx(1.6)
    assert m["min_ttc_s"] == 0.0 and m["safety"] < 1.0


def test_offroad_threshold():
    log = make_log(straight(31, v=10.0), ego_v=10.0, offroad_m=0.3)
    m = M.compute_metrics(log)
    assert not m["offroad"] and m["nuplan_drivable_area_compliance"] == 1.0
    offr = np.zeros(31)
    offr[10] = 0.31
    m = M.compute_metrics(make_log(straight(31, v=10.0), ego_v=10.0, offroad_m=offr))
    assert m["offroad"] and m["nuplan_score"] == 0.0 and m["safety"] == 0.75
    assert m["offroad_max_m"] == pytest.approx(0.31)


# ---- output contract ----------------------------------------------------------------------
REQUIRED = [
    "safety", "comfort", "progress", "l2_yaw_m", "collision", "any_collision", "tailgate", "min_ttc_s",
    "min_gap_m", "distance_m", "route_progress_m", "max_route_deviation_m", "offroad_max_m", "nuplan_score",
    "comfort_max_abs_jerk_lon", "comfort_max_abs_jerk", "comfort_max_abs_lat_accel", "comfort_max_abs_yaw_rate",
    "comfort_max_abs_yaw_accel", "comfort_min_lon_accel", "comfort_max_lon_accel",
    "nuplan_no_at_fault_collision", "nuplan_drivable_area_compliance", "nuplan_driving_direction_compliance",
    "nuplan_making_progress", "nuplan_progress_ratio", "nuplan_ttc_within_bound",
    "nuplan_speed_limit_compliance", "nuplan_comfortable",
]


def _busy_log():
    rng = np.random.default_rng(1)
    T, N = 80, 6
    ego = straight(T, v=8.0)
    ax = rng.uniform(-30, 60, (1, N)) + 6.0 * np.arange(T)[:, None] * DT
    ay = rng.choice([-3.5, 0.0, 3.5], (1, N)) * np.ones((T, 1))
    valid = rng.random((T, N)) > 0.2
    return make_log(ego, ego_v=8.0 + rng.normal(0, 0.05, T), agents_xy=np.stack([ax, ay], -1),
                    agents_v=6.0, agents_valid=valid, agents_kind=[0, 1, 2, 0, 0, 1],
                    offroad_m=rng.uniform(0, 0.2, T), speed_limit=7.5)


def test_compute_metrics_json_and_deterministic():
    log = _busy_log()
    expert = make_log(straight(90, v=9.0), ego_v=9.0)
    for exp in (None, expert):
        a = M.compute_metrics(log, exp)
        b = M.compute_metrics(log, exp)
        assert a == b
        assert json.loads(json.dumps(a, allow_nan=False)) == a
        for k in REQUIRED:
            assert k in a, k
        for k, v in a.items():
            assert v is None or type(v) in (float, bool), (k, type(v))


def test_roundtrip_through_npz(tmp_path):
    log = _busy_log()
    log.save(tmp_path / "log.npz")
    assert M.compute_metrics(RunLog.load(tmp_path / "log.npz")) == M.compute_metrics(log)


def test_numpy_savgol_equals_scipys():
    """comfort_metrics._savgol is scipy.signal.savgol_filter(mode="interp") to rounding, on
    random walks of every length the windows shrink to, each derivative and order."""
    from scipy.signal import savgol_filter

    from cosim.comfort_metrics import _savgol

    rng = np.random.default_rng(0)
    for n in (3, 4, 6, 15, 16, 301):
        for w in (3, 5, 15):
            for order in (1, 2, 3):
                for d in (0, 1, 2):
                    if w > n:
                        continue
                    y = np.cumsum(rng.normal(size=n))
                    want = savgol_filter(y, w, min(order, w - 1), deriv=d, delta=DT, mode="interp") \
                        if d <= min(order, w - 1) else np.zeros(n)
                    assert np.allclose(_savgol(y, w, order, d, DT), want, rtol=1e-10, atol=1e-9), (n, w, order, d)


def _dense_scene(seed: int, T: int = 40, N: int = 30) -> RunLog:
    """Random boxes around a moving ego (some touching, some near misses, some invalid)."""
    rng = np.random.default_rng(seed)
    ego_xy = np.cumsum(rng.uniform(0.0, 1.5, (T, 2)), axis=0)
    agents_xy = ego_xy[:, None, :] + rng.uniform(-12.0, 12.0, (T, N, 2))
    return make_log(ego_xy, ego_yaw=rng.uniform(-np.pi, np.pi, T), ego_v=rng.uniform(0.0, 15.0, T),
                    agents_xy=agents_xy, agents_yaw=rng.uniform(-np.pi, np.pi, (T, N)),
                    agents_v=rng.uniform(-1.0, 15.0, (T, N)), agents_length=rng.uniform(0.5, 12.0, (T, N)),
                    agents_width=rng.uniform(0.5, 2.6, (T, N)), agents_valid=rng.uniform(size=(T, N)) > 0.1)


@pytest.mark.parametrize("seed", range(4))
def test_the_collision_ttc_and_gap_prefilters_are_exact(seed):
    """Every pair by brute force (no pre-filter) against the metrics' pruned computations."""
    from driveirl.geometry import box_corners, boxes_overlap, projected_contact
    from driveirl.planning.ahead import clipped_x_range

    log = _dense_scene(seed)
    T, N = log.agents_valid.shape
    ego = np.broadcast_to(box_corners(log.ego_xy, log.ego_yaw, log.ego_length, log.ego_width)[:, None], (T, N, 4, 2))
    other = box_corners(log.agents_xy, log.agents_yaw, log.agents_length, log.agents_width)
    overlap = boxes_overlap(ego, other) & log.agents_valid
    got_overlap, got_front = M.collision_matrix(log)
    assert overlap.any() and np.array_equal(got_overlap, overlap)
    assert np.array_equal(got_front, overlap & M.agents_ahead(log))

    tk = np.arange(31) * M.TTC_STEP_S
    cand = M.agents_ahead(log) & (log.ego_v > M.TTC_MOVING_SPEED_MPS)[:, None]
    ttc = np.full(T, np.inf)
    for t, n in zip(*np.nonzero(cand)):
        hit = projected_contact(log.ego_xy[t:t + 1], log.ego_yaw[t:t + 1], log.ego_v[t:t + 1], log.ego_length,
                                log.ego_width, log.agents_xy[t, n][None], log.agents_yaw[t, n][None],
                                log.agents_v[t, n][None], log.agents_length[t, n][None],
                                log.agents_width[t, n][None], tk)[0]
        if hit.any():
            ttc[t] = min(ttc[t], tk[np.argmax(hit)])
    got_ttc, _ = M.min_ttc(log)
    assert np.isfinite(ttc).sum() > 5 and np.array_equal(got_ttc, ttc)

    rel = other - log.ego_xy[:, None, None, :]
    c, s = np.cos(log.ego_yaw)[:, None, None], np.sin(log.ego_yaw)[:, None, None]
    xmin, _ = clipped_x_range((c * rel[..., 0] + s * rel[..., 1]).reshape(-1, 4),
                              (-s * rel[..., 0] + c * rel[..., 1]).reshape(-1, 4), log.ego_width / 2.0)
    xmin = xmin.reshape(T, N)
    ok = M.agents_ahead(log) & np.isfinite(xmin)
    gap = np.where(ok, np.maximum(xmin - log.ego_length / 2.0, 0.0), np.inf).min(axis=1)
    assert np.isfinite(gap).sum() > 5 and np.array_equal(M.lead_gap(log), gap)
