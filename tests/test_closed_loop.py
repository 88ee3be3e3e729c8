"""Integration tests with real SUMO (libsumo): the closed loop, reactions, determinism."""
from __future__ import annotations

import json

import numpy as np
import pytest

from cosim.metrics import compute_metrics
from cosim.run import run_scenario
from cosim.closed_loop.runner import simulate
from cosim.scenarios.schema import load_scenario, parse_scenario

STRAIGHT = dict(
    name="straight_test", network="straight", duration_s=14.0, step_s=0.1, seed=5, warmup_s=30.0,
    ego=dict(route="main", start_lane=1, start_pos_m=250.0, speed_mps=12.0),
    traffic=dict(flows=[dict(route="main", vehs_per_hour=1500, depart_lane="1")],
                 vehicle_types=[dict(id="calm", car_following=dict(sigma=0.0, speedDev=0.0),
                                     lane_change=dict(lcSpeedGain=0.0, lcKeepRight=0.0))]),
)


def _lead_brakes(gap_m: float, at_s: float, decel: float) -> list[dict]:
    return [dict(id="lead", action=dict(type="spawn_vehicle", gap_m=gap_m)),
            dict(trigger=dict(type="time", at_s=at_s), action=dict(type="brake", target="lead", decel_mps2=decel))]


def _follower_speed(log, lane_y_tol=1.0):
    """Speed (T,) of the nearest vehicle behind the ego in its lane (nan where none)."""
    rel = log.agents_xy - log.ego_xy[:, None, :]
    behind = log.agents_valid & (np.abs(rel[..., 1]) < lane_y_tol) & (rel[..., 0] < 0) & (rel[..., 0] > -50)
    dist = np.where(behind, -rel[..., 0], np.inf)
    k = np.argmin(dist, axis=1)
    v = log.agents_v[np.arange(log.n_steps), k]
    return np.where(np.isfinite(dist.min(axis=1)), v, np.nan)


def test_follower_brakes_when_the_ego_brakes():
    sc = parse_scenario(STRAIGHT)
    braking = simulate(sc, "tests.planners:BrakeAt", {"t_brake_s": 4.0, "decel_mps2": 3.0})
    cruising = simulate(sc, "constant_speed", {})
    t = braking.log.t
    assert braking.log.ego_v[t > 9.0].max() < 0.5  # the ego really stopped
    vb, vc = _follower_speed(braking.log), _follower_speed(cruising.log)
    before = (t > 2.0) & (t < 4.0)
    after = (t > 7.0) & (t < 9.0)
    assert np.nanmean(vb[before]) > 9.0
    assert np.nanmean(vb[after]) < np.nanmean(vb[before]) - 4.0  # the follower reacted to the ego
    assert np.nanmean(vc[after]) > 9.0  # and does not brake when the ego keeps going
    m = compute_metrics(braking.log, None)
    assert not m["any_collision"]
    assert braking.teleports == 0


def test_constant_speed_into_a_braking_lead_collides():
    d = dict(STRAIGHT, events=_lead_brakes(gap_m=15.0, at_s=2.0, decel=6.0))
    out = simulate(parse_scenario(dict(d, takeover=dict(enabled=False))), "constant_speed", {})
    m = compute_metrics(out.log, None)
    assert m["collision"] and not m["recovery_collision"] and m["safety"] < 1.0
    assert out.teleports == 0  # SUMO saw the overlap but never teleported anyone
    # with the safety driver: a TTC takeover at 3.5 s, and SUMO's expert cannot stop in time (4.9 s):
    # the recovery's collision, shown apart, not the planner's
    out = simulate(parse_scenario(d), "constant_speed", {})
    m = compute_metrics(out.log, None)
    assert [t["reason"] for t in out.takeovers] == ["ttc"] and "with actor_lead (vehicle" in out.takeovers[0]["detail"]
    assert m["recovery_collision"] and not m["collision"]


def test_hard_brake_reaches_the_requested_deceleration():
    d = dict(STRAIGHT, events=_lead_brakes(gap_m=25.0, at_s=3.0, decel=6.0))
    out = simulate(parse_scenario(d), "idm", {})
    rec = out.events[1]
    assert rec["phase"] in ("holding", "done")
    log = out.log
    uid = list(log.agent_names).index(rec["actor"])
    v = np.array([log.agents_v[k][log.agents_uid[k] == uid][0] if (log.agents_uid[k] == uid).any() else np.nan
                  for k in range(log.n_steps)])
    decel = -np.diff(v) / log.dt
    assert np.nanmax(decel) == pytest.approx(6.0, abs=0.05)


def test_cut_in_ends_in_the_ego_lane_at_the_requested_gap():
    sc = load_scenario("scenarios/cut_in.yaml", {"duration_s": 12.0})
    out = simulate(sc, "idm", {})
    rec = out.events[0]
    assert rec["phase"] in ("holding", "done"), rec
    assert rec["gap_in_lane_m"] == pytest.approx(sc.events[0].action.gap_m, abs=1.0)


def test_same_seed_gives_identical_metrics(tmp_path):
    sc = load_scenario("scenarios/cut_in.yaml", {"duration_s": 8.0})
    a = run_scenario(sc, "idm", {}, tmp_path / "a", expert_cache=None)
    b = run_scenario(sc, "idm", {}, tmp_path / "b", expert_cache=None)
    keep = lambda r: {k: v for k, v in r.items() if k != "versions"}
    assert json.dumps(keep(a), sort_keys=True) == json.dumps(keep(b), sort_keys=True)
    assert a["l2_yaw_m"] is not None


def test_user_planner_errors_surface_without_the_takeover_rule():
    with pytest.raises(RuntimeError, match="planner exploded"):
        simulate(parse_scenario(dict(STRAIGHT, takeover=dict(planner_error=False))), "tests.planners:Broken", {})


def test_a_raising_planner_is_taken_over_and_the_expert_drives():
    out = simulate(parse_scenario(dict(STRAIGHT, duration_s=8.0, takeover=dict(recovery_s=3.0))), "tests.planners:Broken", {})
    reasons = [t["reason"] for t in out.takeovers]
    assert reasons and set(reasons) == {"planner_error"} and "planner exploded" in out.takeovers[0]["detail"]
    assert [t["t_s"] for t in out.takeovers] == [0.0, 3.0, 6.0]  # re-engaged after each recovery, fails again
    assert (out.log.ego_mode == 1).all() and out.log.ego_v[-1] > 5.0  # the expert kept driving


def test_a_planner_returning_nan_is_taken_over_as_no_usable_trajectory():
    """Not an exception: the takeover says what happened, and the expert's driving is not the planner's."""
    out = simulate(parse_scenario(dict(STRAIGHT, duration_s=5.0, takeover=dict(recovery_s=3.0))), "tests.planners:NaNPath", {})
    assert [t["reason"] for t in out.takeovers] == ["planner_error", "planner_error"]
    assert out.takeovers[0]["detail"] == "the planner returned no usable trajectory"
    from cosim.metrics import compute_metrics

    m = compute_metrics(out.log)
    assert m["autonomous_distance_m"] == 0.0 and not m["planner_drove"] and m["nuplan_score"] == 0.0


def test_socket_traci_matches_libsumo():
    """The --gui path (socket TraCI) drives the same closed loop as embedded libsumo."""
    sc = parse_scenario(dict(STRAIGHT, duration_s=6.0))
    a = simulate(sc, "idm", {})
    b = simulate(sc, "idm", {}, socket=True)
    np.testing.assert_allclose(a.log.ego_xy, b.log.ego_xy, atol=1e-9)
    np.testing.assert_allclose(a.log.agents_xy, b.log.agents_xy, atol=1e-6)


def test_cut_in_runs_the_shipped_driveirl_deterministically(tmp_path, recwarn):
    sc = load_scenario("scenarios/cut_in.yaml", {"duration_s": 6.0})
    assert sc.planner.name == "driveirl"
    a = run_scenario(sc, sc.planner.name, {}, tmp_path / "a")
    b = run_scenario(sc, sc.planner.name, {}, tmp_path / "b")
    assert not [w for w in recwarn if "UNTRAINED" in str(w.message)]
    assert a["planner_info"]["untrained"] is False and a.get("checkpoint_sha256")
    keep = lambda r: {k: v for k, v in r.items() if k != "versions"}
    assert json.dumps(keep(a), sort_keys=True) == json.dumps(keep(b), sort_keys=True)


def test_ego_is_never_inserted_into_another_car(tmp_path):
    # this variant once put the ego 2.3 m into a car waiting on a driveway lane (a collision at
    # t = 0 for every planner, the expert included): the ego's footprint is now cleared on all lanes
    from cosim.metrics import collisions

    sc = load_scenario("scenarios/start_from_stop.yaml", {"duration_s": 1.0, "outputs": {"replay": False}},
                       variant=0, suite_seed=4242)
    out = simulate(sc, "expert", run_dir=tmp_path)
    assert collisions(out.log).first_step is None


def test_a_takeover_off_every_lane_puts_the_expert_back_on_the_route():
    # the planner drives off the road (the offroad rule switched off), then raises: the expert
    # must take over from a place that is on no lane (it used to crash the run)
    sc = parse_scenario(dict(STRAIGHT, duration_s=8.0, takeover=dict(max_offroad_m=0.0, max_route_deviation_m=0.0,
                                                                     recovery_s=3.0)))
    out = simulate(sc, "tests.planners:Swerve", {})
    first = out.takeovers[0]
    assert first["reason"] == "planner_error" and first["t_s"] == pytest.approx(4.0)
    k = int(round(first["t_s"] / sc.step_s))
    assert out.log.offroad_m[k] > 3.0  # far off the road when handed over
    assert out.log.ego_mode[k + 5] == 1 and out.log.offroad_m[k + 5] == 0.0  # back on the route, expert driving


def test_expert_references_run_in_their_own_folders(tmp_path):
    """A suite's workers compute expert references side by side: each scenario variant needs
    its own demand file (a shared folder let one run load the demand another had written)."""
    from cosim.closed_loop.runner import expert_cache_key, expert_reference

    scs = [load_scenario("scenarios/cut_in.yaml", {"duration_s": 1.0}),
           load_scenario("scenarios/hard_brake.yaml", {"duration_s": 1.0})]
    logs = [expert_reference(sc, tmp_path) for sc in scs]
    demands = [(tmp_path / "expert_run" / f"{sc.name}_{expert_cache_key(sc)}" / "demand.rou.xml")
               for sc in scs]
    assert all(d.is_file() for d in demands) and demands[0].read_text() != demands[1].read_text()
    # the cached reference is the one computed
    again = expert_reference(scs[0], tmp_path)
    np.testing.assert_array_equal(again.ego_xy, logs[0].ego_xy)
