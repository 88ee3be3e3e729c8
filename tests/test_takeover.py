"""The takeover monitor: every rule fires on a constructed case and not on a benign one (pure
logic), and in closed loop a takeover hands the ego to the expert and back (real SUMO)."""
from __future__ import annotations

import numpy as np
import pytest

from cosim.closed_loop.runner import simulate
from cosim.scenarios.schema import Takeover, parse_scenario
from cosim.closed_loop.takeover import StepSnapshot, TakeoverMonitor
from driveirl.api import AgentKind, Agents, EgoState, Signal
from driveirl.runlog import MODE_EXPERT, MODE_PLANNER

DT = 0.1
L, W = 4.8, 1.9


def ego(v=10.0, a=0.0, x=0.0) -> EgoState:
    return EgoState(t=0.0, x=x, y=0.0, yaw=0.0, v=v, a=a, steering=0.0, length=L, width=W)


def agents(*boxes) -> Agents:
    """Vehicles heading +x: (gap ahead of the ego front [m], speed [m/s]) each."""
    out = Agents.empty(4)
    n = len(boxes)
    xy, v, valid = out.xy.copy(), out.v.copy(), out.valid.copy()
    for i, (gap, speed) in enumerate(boxes):
        xy[i] = (L / 2 + gap + L / 2, 0.0)
        v[i] = speed
    valid[:n] = True
    return Agents(ids=tuple(f"veh{i}" for i in range(n)) + ("",) * (4 - n), kind=np.full(4, AgentKind.VEHICLE, np.int8),
                  xy=xy, yaw=np.zeros(4), v=v, a=np.zeros(4), length=np.full(4, L), width=np.full(4, W),
                  lane=np.zeros(4, np.int32), lane_s=np.zeros(4), valid=valid)


def snap(e=None, ag=None, t=0.0, route_s=100.0, **kw) -> StepSnapshot:
    return StepSnapshot(t=t, ego=e or ego(), agents=ag if ag is not None else agents(),
                        route_s=route_s, route_deviation_m=kw.pop("dev", 0.2), offroad_m=kw.pop("offroad", 0.0), **kw)


def check(s: StepSnapshot, **cfg):
    return TakeoverMonitor(Takeover(**cfg), DT).check(s)


def reason(s, **cfg):
    r = check(s, **cfg)
    return r and r[0]


def test_a_benign_step_fires_nothing():
    assert check(snap(ag=agents((30.0, 10.0)))) is None


@pytest.mark.parametrize("case, expected", [
    (dict(ag=agents((-0.5, 10.0))), "collision"),  # boxes overlap by 0.5 m
    (dict(e=ego(v=10.0), ag=agents((5.0, 0.0))), "ttc"),  # 5 m to a standing car at 10 m/s: TTC 0.5 s
    (dict(e=ego(v=5.0), ag=agents((0.8, 5.0))), "gap"),  # 0.8 m at equal speeds: no TTC, too close
    (dict(offroad=0.5), "offroad"),
    (dict(dev=5.0), "off_route"),
    (dict(plan_status="safety_fallback"), "no_safe_proposal"),
    (dict(plan_ms=1500.0, plan_status="nominal"), "planner_timeout"),
    (dict(planner_error="RuntimeError: boom"), "planner_error"),
])
def test_each_rule_fires_on_its_case(case, expected):
    assert reason(snap(**case)) == expected


@pytest.mark.parametrize("case", [
    dict(ag=agents((0.5, 10.0))),  # 0.5 m apart, same speed: no overlap ...
    dict(e=ego(v=10.0), ag=agents((20.0, 0.0))),  # TTC 2 s
    dict(e=ego(v=0.0), ag=agents((0.8, 0.0))),  # 0.8 m while standing in a queue
    dict(offroad=0.2),
    dict(dev=3.0),
    dict(plan_status="nominal", plan_ms=50.0),
])
def test_benign_cases_do_not_fire(case):
    cfg = {"min_gap_m": 0.4} if case.get("ag") is not None and case["ag"].xy[0, 0] == L + 0.5 else {}
    assert check(snap(**case), **cfg) is None


def test_a_zero_threshold_or_disabled_monitor_fires_nothing():
    assert reason(snap(e=ego(v=10.0), ag=agents((5.0, 0.0))), ttc_s=0.0) is None
    assert check(snap(ag=agents((-0.5, 10.0))), enabled=False) is None


def _drive(mon, steps):
    """Feed (snapshot kwargs) per step; the first firing (step, reason) or None."""
    for k, kw in enumerate(steps):
        r = mon.check(snap(t=k * DT, **kw))
        if r:
            return k, r[0]
    return None


def test_hard_braking_must_last():
    mon = lambda: TakeoverMonitor(Takeover(), DT)
    hard = dict(e=ego(a=-6.0))
    assert _drive(mon(), [hard] * 3) == (2, "hard_brake")  # 0.3 s at 6 m/s^2 > 5
    assert _drive(mon(), [hard, hard, dict(e=ego(a=-2.0))] * 3) is None  # two steps at a time
    assert _drive(mon(), [dict(e=ego(a=-4.5))] * 20) is None  # below the threshold


def test_red_light_is_running_it_not_stopping_at_it():
    mon = lambda: TakeoverMonitor(Takeover(), DT)
    red = lambda s: (Signal(tls_id="harmon", stop_xy=np.zeros(2), state="r", route_s=s),)
    green = lambda s: (Signal(tls_id="harmon", stop_xy=np.zeros(2), state="g", route_s=s),)
    front = 100.0 + L / 2
    # approaching at 12 m/s, the line 1 m ahead: the next step the front is 0.2 m past it (SUMO no
    # longer lists it), the one after 1.4 m past -> a red-light run
    run = [dict(route_s=100.0, signals=red(front + 1.0)), dict(route_s=101.2), dict(route_s=102.4)]
    assert _drive(mon(), run) == (2, "red_light")
    assert _drive(mon(), [dict(route_s=100.0, signals=green(front + 1.0)), dict(route_s=101.2), dict(route_s=102.4)]) is None
    # stopping 0.5 m over the line, waiting for green well after the memory lapsed, then going
    creep = [dict(route_s=100.0, signals=red(front)), dict(e=ego(v=0.0), route_s=100.5)]
    assert _drive(mon(), creep + [dict(e=ego(v=0.0), route_s=100.5)] * 30 + [dict(route_s=102.0)]) is None


def test_stall_only_when_the_way_is_clear():
    mon = lambda: TakeoverMonitor(Takeover(stall_s=10.0), DT)
    stopped = ego(v=0.0)
    assert _drive(mon(), [dict(e=stopped)] * 101) == (99, "stall")  # 10 s standing, nothing ahead
    assert _drive(mon(), [dict(e=stopped, ag=agents((8.0, 0.0)))] * 150) is None  # queued behind a car
    red = (Signal(tls_id="x", stop_xy=np.zeros(2), state="r", route_s=100.0 + L / 2 + 3.0),)
    assert _drive(mon(), [dict(e=stopped, signals=red)] * 150) is None  # waiting at a red light
    assert _drive(mon(), [dict(e=stopped, at_route_end=True)] * 150) is None  # arrived


def test_reset_forgets_timers():
    mon = TakeoverMonitor(Takeover(), DT)
    assert _drive(mon, [dict(e=ego(a=-6.0))] * 2) is None
    mon.reset()
    assert _drive(mon, [dict(e=ego(a=-6.0))] * 2) is None


# a crosswalk across the road 4 m deep (x 10 .. 14) and a walker on it 3 m right of the ego's path,
# walking toward it at 1.3 m/s (SUMO's jmCrossingGap convention: priority within 10 m)
CROSSWALKS = (np.array([[10.0, -10.0], [14.0, -10.0], [14.0, 10.0], [10.0, 10.0]]),)


def walker(y=-3.0, yaw=np.pi / 2, v=1.3) -> Agents:
    out = Agents.empty(4)
    xy, valid, kind = out.xy.copy(), out.valid.copy(), out.kind.copy()
    xy[0], valid[0], kind[0] = (12.0, y), True, AgentKind.PEDESTRIAN
    return Agents(ids=("ped0", "", "", ""), kind=kind, xy=xy, yaw=np.full(4, yaw), v=np.full(4, v), a=np.zeros(4),
                  length=np.full(4, 0.215), width=np.full(4, 0.478), lane=np.full(4, -1, np.int32), lane_s=np.zeros(4),
                  valid=valid)


def _crossing(front_xs, v=12.0, ag=None):
    return [dict(e=ego(v=v, x=fx - L / 2), ag=ag if ag is not None else walker(), crosswalks=CROSSWALKS) for fx in front_xs]


def test_entering_an_occupied_crosswalk_is_taken_over_yielding_is_not():
    mon = lambda **cfg: TakeoverMonitor(Takeover(**cfg), DT)
    k, why = _drive(mon(), _crossing([8.8, 10.0]))
    assert (k, why) == (1, "crosswalk_yield")
    assert _drive(mon(crosswalk_yield=False), _crossing([8.8, 10.0])) is None  # the opt-out
    assert _drive(mon(), _crossing([8.8, 10.0], ag=walker(y=3.0))) is None  # the walker is past the path
    assert _drive(mon(), _crossing([9.0, 9.6, 9.8] + [9.8] * 30, v=0.0)) is None  # stopped before it
    assert _drive(mon(), _crossing([9.8, 10.3, 10.4], v=0.6)) is None  # creeping onto it
    assert _drive(mon(crosswalk_gap_m=2.5), _crossing([8.8, 10.0])) is None  # 3 m off: beyond a 2.5 m gap
    m = mon()
    m.check(snap(**_crossing([8.8])[0]))
    assert "entered crosswalk 0 at 12.0 m/s with 1 pedestrian(s)" in m.check(snap(**_crossing([10.0])[0]))[1]


def test_re_engaged_on_a_crosswalk_the_expert_entered_is_not_a_takeover():
    mon = TakeoverMonitor(Takeover(), DT)
    assert _drive(mon, _crossing([8.8])) is None
    mon.reset()  # the expert drove onto the crosswalk meanwhile
    assert _drive(mon, _crossing([11.0, 12.2])) is None


# ---- closed loop (real SUMO) ------------------------------------------------------------------
STRAIGHT = dict(
    name="takeover_test", network="straight", duration_s=16.0, step_s=0.1, seed=5, warmup_s=20.0,
    ego=dict(route="main", start_lane=1, start_pos_m=250.0, speed_mps=12.0),
    traffic=dict(flows=[dict(route="main", vehs_per_hour=600, depart_lane="0")]),
)


def test_constant_speed_into_a_braking_lead_is_taken_over_and_re_engaged():
    events = [dict(id="lead", action=dict(type="spawn_vehicle", gap_m=20.0)),
              dict(trigger=dict(type="time", at_s=2.0), action=dict(type="brake", target="lead", decel_mps2=6.0, hold_s=3.0))]
    sc = parse_scenario(dict(STRAIGHT, events=events, takeover=dict(recovery_s=4.0)))
    out = simulate(sc, "constant_speed", {})
    first = out.takeovers[0]
    assert first["reason"] == "ttc" and 2.0 < first["t_s"] < 5.0
    mode = out.log.ego_mode
    k0 = int(round(first["t_s"] / DT))
    assert (mode[:k0] == MODE_PLANNER).all() and (mode[k0:k0 + 40] == MODE_EXPERT).all()
    assert mode[k0 + 40] == MODE_PLANNER  # re-engaged after the 4 s recovery
    assert out.log.ego_v[k0 + 39] < out.log.ego_v[k0] - 3.0  # the expert braked
    assert first["distance_since_last_m"] == pytest.approx(float(np.sum(np.linalg.norm(np.diff(out.log.ego_xy[:k0 + 1], axis=0), axis=1))), abs=0.5)


def test_a_calm_drive_has_no_takeover():
    out = simulate(parse_scenario(STRAIGHT), "idm", {})
    assert out.takeovers == [] and (out.log.ego_mode == MODE_PLANNER).all()


def test_the_near_slots_view_decides_as_the_full_view():
    """On random crowded scenes, the collision, TTC and gap checks on the near slots alone give
    the full view's collision and TTC verdicts, and the same gap wherever it is under the limit."""
    from cosim.closed_loop.takeover import StepView, near_slots
    from cosim.metrics import collision_matrix, lead_gap, min_ttc

    rng = np.random.default_rng(3)
    limit = 30.0
    for _ in range(300):
        n = 24
        e = EgoState(t=0.0, x=0.0, y=0.0, yaw=float(rng.uniform(-np.pi, np.pi)), v=float(rng.uniform(0, 20)),
                     a=0.0, steering=0.0)
        ag = Agents(ids=tuple(f"a{i}" for i in range(n)), kind=np.zeros(n, np.int8),
                    xy=rng.uniform(-80, 80, (n, 2)), yaw=rng.uniform(-np.pi, np.pi, n), v=rng.uniform(0, 20, n),
                    a=np.zeros(n), length=rng.uniform(0.5, 12, n), width=rng.uniform(0.5, 2.6, n),
                    lane=np.full(n, -1, np.int32), lane_s=np.zeros(n), valid=rng.random(n) < 0.8)
        full, near = StepView.of(e, ag), StepView.of(e, ag, near_slots(e, ag, limit))
        assert collision_matrix(full)[1].any() == collision_matrix(near)[1].any()
        assert min_ttc(full)[1] == min_ttc(near)[1]
        g_full, g_near = lead_gap(full)[0], lead_gap(near)[0]
        assert g_full == g_near if g_full <= limit else g_near > limit
