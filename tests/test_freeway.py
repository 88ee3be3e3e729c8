"""The freeway network (networks/freeway) and what runs on it: its sources and geometry, the
highway scenario families in closed loop (real libsumo), and the freeway demonstrations."""
from __future__ import annotations

import json

import numpy as np
import pytest
import sumolib

from cosim.closed_loop.runner import simulate
from cosim.record import load_config, record, run_specs
from cosim.scenarios.schema import load_scenario
from cosim.sumo.mapping import build_route, lane_chain, load_net_map, route_edges
from cosim.sumo.networks import network_files
from driveirl.learning.data.demos import windows
from driveirl.learning.data.mapio import load_map
from driveirl.runlog import MODE_EXPERT, RunLog

FREEWAY_MPS = 29.06  # [m/s] 65 mph
RAMP_MPS = ARTERIAL_MPS = 20.12  # [m/s] 45 mph
LANE_W = 3.6  # [m]
FAMILIES = ("highway_cut_in", "highway_merge", "highway_queue_tail")
TINY = "scenarios/record/record_freeway_tiny.yaml"


@pytest.fixture(scope="module")
def files():
    return network_files("freeway")


@pytest.fixture(scope="module")
def net(files):
    return sumolib.net.readNet(str(files.net), withInternal=True)


def test_freeway_lanes_speeds_and_geometry(net, files):
    meta = files.meta
    assert meta["name"] == "freeway" and files.additional_files == []
    lanes = {"main_in": 3, "main_merge": 4, "main_out": 3, "art_eb": 2, "art_wb": 2, "ramp": 1, "exit": 1}
    speed = {"main_in": FREEWAY_MPS, "main_merge": FREEWAY_MPS, "main_out": FREEWAY_MPS, "art_eb": ARTERIAL_MPS,
             "art_wb": ARTERIAL_MPS, "ramp": RAMP_MPS, "exit": RAMP_MPS}
    for eid, n in lanes.items():
        e = net.getEdge(eid)
        assert e.getLaneNumber() == n, eid
        for ln in e.getLanes():
            assert ln.getSpeed() == pytest.approx(speed[eid]) and ln.getWidth() == pytest.approx(LANE_W)
            assert ln.allows("passenger") and ln.allows("truck") and not ln.allows("pedestrian")
    main = [net.getEdge(e) for e in meta["freeway"]["edges"]]
    assert sum(e.getLength() for e in main) == pytest.approx(2500.0, abs=15.0)  # junctions take the rest
    # lane centres: right -3.6, middle 0, left +3.6 on the 3-lane edges; the acceleration lane at -7.2
    for eid, ys in (("main_in", (-3.6, 0.0, 3.6)), ("main_out", (-3.6, 0.0, 3.6)), ("main_merge", (-7.2, -3.6, 0.0, 3.6))):
        for ln, y in zip(net.getEdge(eid).getLanes(), ys):
            shape = np.asarray(ln.getShape())
            assert np.allclose(shape[:, 1], y, atol=0.05) and shape[-1, 0] > shape[0, 0], ln.getID()
    # the acceleration lane: fed by the ramp only, ends (no successor), about 345 m long
    acc = net.getLane("main_merge_0")
    assert acc.getOutgoing() == [] and 300.0 < acc.getLength() < 400.0
    assert [c.getToLane().getID() for c in net.getEdge("ramp").getLanes()[0].getOutgoing()] == ["main_merge_0"]
    assert {ln.getID() for ln in acc.getIncoming()} == {"ramp_0", ":gore_0_0"}
    ramp_end = np.asarray(net.getLane("ramp_0").getShape())[-1]
    assert 990.0 < ramp_end[0] < 1010.0 and ramp_end[1] == pytest.approx(-7.2, abs=0.1)
    # the exit leaves from the right lane; the arterial continues lanes 1 and 2
    outs = {to.getID(): sorted((c.getFromLane().getID(), c.getToLane().getID()) for c in conns)
            for to, conns in net.getEdge("main_out").getOutgoing().items()}
    assert outs == {"exit": [("main_out_0", "exit_0")], "art_eb": [("main_out_1", "art_eb_0"), ("main_out_2", "art_eb_1")]}


def test_freeway_ego_routes_and_speed_limits(files):
    nm = load_net_map(str(files.net))
    for ego in files.meta["ego_routes"]:
        edges = route_edges(ego["route"], files.meta, "network.yaml")
        chain = [lid for lid in lane_chain(nm.net, edges, ego["start_lane_index"]) if not lid.startswith(":")]
        assert chain == ego["lanes"], ego["name"]
    route = build_route(nm, route_edges("main", files.meta, "test"), 1)
    assert np.allclose(route.centerline[:, 1], 0.0, atol=0.05)  # the middle lane runs along y = 0
    assert route.s[-1] == pytest.approx(3700.0, abs=1.0)
    lim = np.interp([500.0, 2400.0, 3000.0], route.s, route.speed_limit)
    assert lim == pytest.approx([FREEWAY_MPS, FREEWAY_MPS, ARTERIAL_MPS])


@pytest.mark.parametrize("family", FAMILIES)
def test_highway_family_runs_in_closed_loop(family):
    """Each highway family, defaults, 9 s with IDM: SUMO drives it without teleports, the ego
    sees the freeway's speed limit and drives near it, and the scripted event starts."""
    over = {"duration_s": 9.0}
    if family == "highway_merge":  # start close to the gore so the merger appears within 9 s
        over["ego"] = {"start_pos_m": 930.0}
    sc = load_scenario(f"scenarios/{family}.yaml", over)
    assert sc.network == "freeway" and 20.0 <= sc.ego.speed_mps <= 29.06
    out = simulate(sc, "idm", {})
    log = out.log
    assert out.end_reason == "duration" and out.teleports == 0 and log.n_steps == 90
    assert np.allclose(log.speed_limit, FREEWAY_MPS)
    assert log.ego_v[:20].min() > 18.0  # at freeway speed before the event bites
    scripted = [e for e in out.events if e["action"] in ("cut_in", "brake")]
    assert scripted and all(e["phase"] not in ("waiting", "failed") for e in scripted), out.events


def test_record_freeway_config_covers_0_to_30_mps():
    specs = run_specs(load_config("scenarios/record/record_freeway.yaml"))
    assert specs == run_specs(load_config("scenarios/record/record_freeway.yaml"))
    assert 40 <= len(specs) <= 60 and {s["scenario"]["network"] for s in specs} == {"freeway"}
    assert all(60.0 <= s["scenario"].get("duration_s", 90.0) <= 90.0 for s in specs)
    speeds = [s["scenario"]["ego"]["speed_mps"] for s in specs]
    assert min(speeds) < 15.0 and max(speeds) > 27.0
    kinds = {e["action"]["type"] for s in specs for e in s["scenario"]["events"]}
    assert kinds == {"cut_in", "spawn_vehicle", "brake"}
    stops = [e for s in specs for e in s["scenario"]["events"] if e["action"]["type"] == "brake"
             and e["action"]["target_speed_mps"] == 0.0]
    assert stops  # queue tails brake to a stop


def test_tiny_freeway_recording(tmp_path):
    out = tmp_path / "demos"
    index = record(TINY, out=out, workers=1, progress=False)
    assert index["networks"] == ["freeway"] and index["intersections"] == {"freeway": []}
    assert index["total_runs"] == 2 and index["total_windows"] > 0
    ctx = load_map(out / "map_freeway.npz")
    assert max(ln.speed_limit for ln in ctx.lanes) == pytest.approx(FREEWAY_MPS)
    saved = json.loads((out / "index.json").read_text())
    assert saved["total_windows"] == index["total_windows"]
    for run in index["runs"]:
        assert run["network"] == "freeway" and run["teleports"] == 0 and run["windows"] > 0
        log = RunLog.load(out / "logs" / f"{run['run_id']}.npz")
        assert log.network == "freeway" and np.all(log.ego_mode == MODE_EXPERT)
        assert log.ego_v.max() > 20.0  # demonstrations above the strip's 15.6 m/s
        assert len(windows(log, ctx, index["config"]["stride_s"], scenario_id=run["run_id"])) == run["windows"]


def test_a_cut_in_across_the_gore_ends_in_the_ego_lane():
    """The lane indices shift where the acceleration lane begins (the ego's middle lane is 1 on
    main_in, 2 on main_merge): a cut-in that starts before the gore and changes lanes after it
    still ends in the ego's lane, and lets go of its vehicle."""
    sc = load_scenario("scenarios/highway_cut_in.yaml", {
        "duration_s": 12.0, "ego": {"start_pos_m": 930.0, "speed_mps": 27.0},
        "events": [{"id": "cutter", "trigger": {"type": "time", "at_s": 0.5},
                    "action": {"type": "cut_in", "side": "left", "gap_m": 15.0, "rel_speed_mps": -2.0,
                               "lateral_duration_s": 2.5, "approach_s": 2.0, "hold_s": 1.0}}]})
    out = simulate(sc, "expert")
    ev = out.events[0]
    assert ev["phase"] == "done" and ev["from_lane"] == 2, ev  # main_in's left lane
    assert ev["gap_in_lane_m"] == pytest.approx(15.0, abs=2.0), ev
    assert out.log.ego_v.min() > 8.0  # the ego slowed for the cutter, not to a stop behind it
