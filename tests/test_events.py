"""Events as trigger x action, checked on the recorded log of real SUMO runs (libsumo): each
action does what it says, each trigger fires when its condition first holds and not before."""
from __future__ import annotations

import numpy as np
import pytest

from cosim.metrics import route_arc_length
from cosim.closed_loop.runner import simulate
from cosim.scenarios.schema import parse_scenario
from driveirl.api import AgentKind

DT = 0.1
STRAIGHT = dict(
    name="events_test", network="straight", duration_s=12.0, step_s=DT, seed=3, warmup_s=5.0,
    ego=dict(route="main", start_lane=1, start_pos_m=250.0, speed_mps=12.0),
    takeover=dict(enabled=False),
)
STRIP = dict(name="events_strip", network="strip", duration_s=12.0, step_s=DT, seed=3, warmup_s=5.0,
             takeover=dict(enabled=False))


def _run(base, events, planner="idm", **kw):
    out = simulate(parse_scenario(dict(base, events=events, **kw)), planner, {})
    return out, {e["id"]: e for e in out.events}


def _track(log, name: str, field: str = "agents_v") -> np.ndarray:
    """Per-step value of one agent's ``field`` (nan where it is not logged)."""
    names = list(log.agent_names)
    if name not in names:
        return np.full(log.n_steps, np.nan)
    hit = log.agents_uid == names.index(name)
    vals = getattr(log, field)
    out = np.full((log.n_steps,) + vals.shape[2:], np.nan)
    k, n = np.nonzero(hit)
    out[k] = vals[k, n]
    return out


def _lead(gap=20.0, speed=None, **kw):
    return dict(id="lead", action=dict(type="spawn_vehicle", gap_m=gap, speed_mps=speed, **kw))


# ---- actions ----------------------------------------------------------------------------------
def test_spawn_vehicle_holds_its_speed_at_the_requested_gap():
    out, ev = _run(STRAIGHT, [_lead(gap=20.0, speed=8.0)], planner="constant_speed", duration_s=3.0)
    v = _track(out.log, ev["lead"]["actor"])
    assert np.nanmax(np.abs(v[2:] - 8.0)) < 1e-6
    xy = _track(out.log, ev["lead"]["actor"], "agents_xy")
    gap0 = xy[1, 0] - 4.8 / 2 - (out.log.ego_xy[1, 0] + 4.8 / 2)  # rear of the lead - ego front
    assert gap0 == pytest.approx(20.0 - (12.0 - 8.0) * DT, abs=0.3)


def test_stop_brakes_at_the_requested_rate_and_stays_stopped():
    out, ev = _run(STRAIGHT, [_lead(speed=10.0),
                              dict(trigger=dict(type="time", at_s=2.0), action=dict(type="stop", target="lead", decel_mps2=3.0))])
    v = _track(out.log, ev["lead"]["actor"])
    assert np.nanmax(-np.diff(v) / DT) == pytest.approx(3.0, abs=0.05)
    k_stop = int(np.flatnonzero(v < 1e-6)[0])
    assert (v[k_stop:] < 1e-6).all()  # a double-parked vehicle: stopped for good
    assert ev["e1"]["phase"] == "holding" and ev["lead"]["handed_over"] is True


def test_stop_for_a_duration_then_drives_on():
    out, ev = _run(STRAIGHT, [_lead(speed=6.0),
                              dict(trigger=dict(type="time", at_s=1.0), action=dict(type="stop", target="lead", decel_mps2=6.0, duration_s=3.0))],
                   duration_s=10.0)
    assert ev["e1"]["phase"] == "done"
    v = _track(out.log, ev["lead"]["actor"])
    assert v[-1] > 2.0  # released to SUMO: it drives again


def test_brake_reaches_its_target_speed_and_releases():
    out, ev = _run(STRAIGHT, [_lead(speed=12.0), dict(trigger=dict(type="time", at_s=1.0), action=dict(
        type="brake", target="lead", decel_mps2=4.0, target_speed_mps=5.0, hold_s=2.0))])
    v = _track(out.log, ev["lead"]["actor"])
    t = out.log.t
    assert np.nanmin(v) == pytest.approx(5.0, abs=1e-6)
    assert np.nanmax(-np.diff(v) / DT) == pytest.approx(4.0, abs=0.05)
    assert ev["e1"]["phase"] == "done" and v[t > ev["e1"]["t_done_s"] + 3.0].max() > 7.0


def test_pull_out_leaves_the_bay_into_the_lane():
    base = dict(STRIP, ego=dict(route=["nb_hotelE", "nb_hotelE_harmon"], start_lane=2, start_pos_m=5.0, speed_mps=5.0))
    out, ev = _run(base, [dict(id="taxi", trigger=dict(type="time", at_s=4.0), action=dict(type="pull_out", bay="bay_hotelE_curb"))],
                   planner="constant_speed")
    rec = ev["taxi"]
    assert rec["phase"] == "done" and rec["lane"].startswith("nb_hotelE")
    x = _track(out.log, rec["actor"], "agents_xy")[:, 0]
    v = _track(out.log, rec["actor"])
    t = out.log.t
    parked = (t > 2.5) & (t < 4.0)
    assert np.all(v[parked] == 0.0) and np.all(x[parked] > 12.0)  # in the bay, beside the curb lane (x 11)
    out_of_bay = (t > rec["t_done_s"] + 0.5) & np.isfinite(x)
    assert out_of_bay.any() and np.all(x[out_of_bay] < 12.0) and np.all(v[out_of_bay] > 1.0)  # in the lane, driving


def test_spawn_pedestrian_walks_its_crosswalk():
    base = dict(STRIP, ego=dict(route=["nb_harmon_mid", "nb_mid_flamingo"], start_lane=2, start_pos_m=100.0, speed_mps=0.0))
    out, ev = _run(base, [dict(trigger=dict(type="time", at_s=1.0),
                               action=dict(type="spawn_pedestrian", route="ped_midblock_eastbound", speed_mps=1.5, count=2))],
                   planner="tests.planners:BrakeAt", duration_s=25.0)
    rec = ev["e0"]
    assert rec["phase"] == "done" and len(rec["persons"]) == 2
    for pid in rec["persons"]:
        xy = _track(out.log, pid, "agents_xy")
        kind = _track(out.log, pid, "agents_kind")
        seen = np.isfinite(xy[:, 0])
        assert seen.sum() > 50 and np.all(kind[seen] == AgentKind.PEDESTRIAN)
        assert xy[seen, 0].max() - xy[seen, 0].min() > 8.0  # across the boulevard at y = 1200
        assert np.abs(xy[seen, 1] - 1200.0).max() < 20.0


def test_switch_signal_forces_the_approach_then_resumes_the_program():
    base = dict(STRIP, duration_s=14.0, warmup_s=40.0,  # harmon (offset 35 s): northbound green from 35 to 80 s
                ego=dict(route=["nb_hotelE_harmon", "nb_harmon_pocket", "nb_harmon_mid"], start_lane=2, start_pos_m=5.0, speed_mps=0.0))
    switch = [dict(trigger=dict(type="time", at_s=1.0),
                   action=dict(type="switch_signal", tls="next", state="red", duration_s=8.0, yellow_s=3.0))]
    plain, _ = _run(base, [], planner="tests.planners:BrakeAt")
    out, ev = _run(base, switch, planner="tests.planners:BrakeAt")
    assert ev["e0"]["tls"] == "harmon" and ev["e0"]["phase"] == "done"
    t = out.log.t
    assert (out.log.signal_tls[:, 0] == "harmon").all() and (plain.log.signal_tls[:, 0] == "harmon").all()
    s, p = out.log.signal_state[:, 0], plain.log.signal_state[:, 0]
    yellow = (t >= 1.0) & (t < 4.0 - 1e-9)
    red = (t >= 4.0) & (t < 9.0 - 1e-9)
    after = t >= 9.2
    assert (p[t < 9.0] == "g").all()  # the program's state: green for the ego all along
    assert (s[yellow[: len(s)]] == "y").all() and (s[red] == "r").all()
    np.testing.assert_array_equal(s[after], p[after])  # back on the program's schedule


# ---- triggers ---------------------------------------------------------------------------------
def _slow_lead_then(trigger: dict):
    """A lead 40 m ahead at 6 m/s; the IDM ego at 12 m/s closes in; ``trigger`` brakes it."""
    return [_lead(gap=40.0, speed=6.0), dict(trigger=trigger, action=dict(type="brake", target="lead", decel_mps2=3.0))]


def test_gap_trigger_fires_when_the_gap_first_drops_below():
    out, ev = _run(STRAIGHT, _slow_lead_then(dict(type="gap", gap_m=25.0, target="lead")))
    rec = ev["e1"]
    assert rec["phase"] in ("braking", "holding", "done")
    assert 25.0 - 12.0 * DT <= rec["gap_at_brake_m"] <= 25.0


def test_gap_trigger_does_not_fire_on_a_gap_never_reached():
    out, ev = _run(STRAIGHT, _slow_lead_then(dict(type="gap", gap_m=0.5, target="lead")))
    assert ev["e1"]["phase"] == "waiting" and "t_fired_s" not in ev["e1"]


def test_ttc_trigger_fires_at_the_requested_time_to_collision():
    out, ev = _run(STRAIGHT, _slow_lead_then(dict(type="ttc", ttc_s=4.0)), planner="constant_speed", duration_s=6.0)
    rec = ev["e1"]
    k = int(round(rec["t_fired_s"] / DT))
    ttc = rec["gap_at_brake_m"] / (out.log.ego_v[k] - rec["speed_at_brake_mps"])
    assert 3.5 < ttc <= 4.0


def test_ttc_trigger_does_not_fire_while_opening():
    out, ev = _run(STRAIGHT, [_lead(gap=10.0, speed=15.0),
                              dict(trigger=dict(type="ttc", ttc_s=4.0), action=dict(type="brake", target="lead"))],
                   planner="constant_speed", duration_s=5.0)
    assert ev["e1"]["phase"] == "waiting"


def test_position_trigger_fires_when_the_ego_reaches_the_route_position():
    out, ev = _run(STRAIGHT, [_lead(speed=12.0), dict(trigger=dict(type="position", route_s_m=300.0),
                                                        action=dict(type="brake", target="lead"))],
                   planner="constant_speed", duration_s=8.0)
    s = route_arc_length(out.log)
    k = int(round(ev["e1"]["t_fired_s"] / DT))
    assert s[k] >= 300.0 > s[k - 1]


def test_position_trigger_by_point():
    out, ev = _run(STRAIGHT, [_lead(speed=12.0), dict(trigger=dict(type="position", xy=[330.0, 0.0], radius_m=5.0),
                                                        action=dict(type="brake", target="lead"))],
                   planner="constant_speed", duration_s=10.0)
    k = int(round(ev["e1"]["t_fired_s"] / DT))
    d = np.hypot(*(out.log.ego_xy - [330.0, 0.0]).T)
    assert d[k] <= 5.0 < d[k - 1]


def test_after_trigger_chains_events():
    out, ev = _run(STRAIGHT, [_lead(speed=12.0),
                              dict(id="slow", trigger=dict(type="time", at_s=1.0), action=dict(type="brake", target="lead", decel_mps2=2.0, target_speed_mps=8.0, hold_s=1.0)),
                              dict(trigger=dict(type="after", event="slow", when="done", delay_s=1.5), action=dict(type="stop", target="lead"))])
    assert ev["e2"]["t_fired_s"] == pytest.approx(ev["slow"]["t_done_s"] + 1.5, abs=1e-6)
    assert ev["slow"].get("handed_over") is None and ev["e2"]["phase"] == "holding"
