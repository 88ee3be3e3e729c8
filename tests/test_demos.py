"""Demonstration records: tags on constructed logs, windows, scene_at, NGSIM demos, map io."""
from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from driveirl.api import Lane, MapContext
from driveirl.learning.data.demos import (Demonstration, compute_tags, ngsim_demonstrations, ngsim_log,
                                 ngsim_map, scene_at, window_starts, window_tags, windows)
from driveirl.learning.data.mapio import load_map, save_map
from driveirl.runlog import MODE_EXPERT, MODE_PLANNER


def make_log(n=200, v=10.0, yaw=None, lead_gap=None, lead_v=None, x0=0.0, mode=None):
    """A straight drive along +x at speed v (scalar or (n,)), optional lead vehicle at bumper
    gap lead_gap (scalar or (n,)) with speed lead_v, built through ngsim_log's RunLog layout."""
    from types import SimpleNamespace

    t = np.arange(n) * 0.1
    v = np.broadcast_to(np.asarray(v, float), (n,)).copy()
    x = x0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * 0.1)])
    fl = 4.5
    gap = np.broadcast_to(np.asarray(lead_gap if lead_gap is not None else 1e4, float), (n,))
    ll = np.full(n, 4.0)
    pair = SimpleNamespace(pair_id="synthetic", n=n, t=t, x_follower=x + fl / 2,
                           v_follower=v, a_follower=np.gradient(v, 0.1),
                           x_leader=x + fl / 2 + gap + ll,
                           v_leader=np.broadcast_to(np.asarray(lead_v if lead_v is not None else v, float), (n,)),
                           a_leader=np.zeros(n), leader_length=ll, follower_length=fl)
    log = ngsim_log(pair)
    if yaw is not None:
        log = replace(log, ego_yaw=np.asarray(yaw, float))
    if lead_gap is None:
        log = replace(log, agents_valid=np.zeros_like(log.agents_valid))
    if mode is not None:
        log = replace(log, ego_mode=np.asarray(mode, np.int8))
    return log


def tags_of(log, ctx=None, k=10, junctions=None):
    return window_tags(log, ctx or ngsim_map(), [k], junctions)[0]


def test_straight_and_turn_tags():
    n = 111
    assert "straight" in tags_of(make_log(n))
    yaw_left = np.linspace(0.0, math.pi / 2, n)
    t = tags_of(make_log(n, yaw=yaw_left))
    assert "left" in t and "right" not in t and "straight" not in t
    t = tags_of(make_log(n, yaw=-yaw_left))
    assert "right" in t and "left" not in t
    # a 0.5 rad bend: neither straight nor a turn
    t = tags_of(make_log(n, yaw=np.linspace(0, 0.5, n)))
    assert not {"straight", "left", "right"} & set(t)
    # heading change is the principal value: +170 deg -> -170 deg is a 20 deg change
    t = tags_of(make_log(n, yaw=np.linspace(math.radians(175), math.radians(185), n)))
    assert "left" not in t and "right" not in t


def test_stopped_slow_tags():
    n = 111
    t = tags_of(make_log(n, v=0.0))
    assert "stopped" in t and "slow" in t
    t = tags_of(make_log(n, v=2.0))
    assert "slow" in t and "stopped" not in t
    t = tags_of(make_log(n, v=10.0))
    assert not {"slow", "stopped"} & set(t)
    # slow is on the MEAN speed: 1 s of 10 m/s in an otherwise stopped window is still slow
    v = np.zeros(n)
    v[:10] = 10.0
    t = tags_of(make_log(n, v=v))
    assert "slow" in t and "stopped" not in t


def test_close_and_asv_tags():
    n = 111
    # 10 m/s, 12 m gap: time gap 1.2 s < 1.7
    assert "close" in tags_of(make_log(n, v=10.0, lead_gap=12.0))
    # 10 m/s, 30 m gap: 3 s
    assert "close" not in tags_of(make_log(n, v=10.0, lead_gap=30.0))
    # stationary behind a car: not close (no speed), not asv
    t = tags_of(make_log(n, v=0.0, lead_gap=3.0, lead_v=0.0))
    assert "close" not in t and "asv" not in t
    # approaching a stopped car: gap 30 m -> 5 m at 2.5 m/s
    v = np.full(n, 2.5)
    gap = 30.0 - 2.5 * np.arange(n) * 0.1 * 0.9
    t = tags_of(make_log(n, v=v, lead_gap=gap, lead_v=0.0))
    assert "asv" in t
    # the same gaps but the lead never gets closer than 10 m -> not asv
    t = tags_of(make_log(n, v=v, lead_gap=np.maximum(gap, 11.0), lead_v=0.0))
    assert "asv" not in t


def test_intersection_tag_uses_junction_lanes():
    n = 111
    log = make_log(n, v=10.0)  # drives x 0 .. 110 m along y = 0
    xs = np.arange(-300.0, 1500.0, 50.0)
    base = Lane(id="road", centerline=np.stack([xs, 0 * xs], 1), width=3.7, speed_limit=29.0)
    junc = Lane(id=":j1_0_0", centerline=np.array([[60.0, 0.0], [80.0, 0.0]]), width=3.2,
                speed_limit=10.0, is_junction=True)
    far = Lane(id=":j2_0_0", centerline=np.array([[60.0, 50.0], [80.0, 50.0]]), width=3.2,
               speed_limit=10.0, is_junction=True)
    ctx = MapContext(lanes=(base, junc), lane_index={"road": 0, ":j1_0_0": 1})
    assert "intersection" in tags_of(log, ctx)
    ctx_far = MapContext(lanes=(base, far), lane_index={"road": 0, ":j2_0_0": 1})
    assert "intersection" not in tags_of(log, ctx_far)
    # restricted to named junctions (lane splits are SUMO junctions too)
    assert "intersection" not in tags_of(log, ctx, junctions={"other"})
    assert "intersection" in tags_of(log, ctx, junctions={"j1"})


def test_compute_tags_direct():
    yaw = np.zeros(20)
    assert compute_tags(yaw, np.full(20, 5.0), np.full(20, np.inf), np.zeros(20)) == ("straight",)


def test_windows_need_past_future_and_expert_mode():
    n = 200  # 20 s
    log = make_log(n)
    ks = window_starts(log, stride_s=0.5)
    assert ks[0] == 10 and ks[-1] <= n - 1 - 100
    assert np.all(np.diff(ks) == 5)
    assert len(ks) == len(range(10, n - 100, 5))
    assert window_starts(make_log(110)) == []  # 11 s exactly needs 111 samples
    assert window_starts(make_log(111)) == [10]
    # planner-driven steps in the middle: no window may contain them
    mode = np.full(n, MODE_EXPERT)
    mode[120:125] = MODE_PLANNER
    ks = window_starts(make_log(n, mode=mode), 0.5)
    for k in ks:
        assert not (k - 10 <= 124 and k + 100 >= 120)
    assert ks  # windows before 120 - 100 remain
    demos = windows(make_log(n, lead_gap=20.0), ngsim_map(), 1.0, source="sumo_expert",
                    scenario_id="run_a")
    assert all(isinstance(d, Demonstration) for d in demos)
    d = demos[0]
    assert d.scenario_id == "run_a" and d.source == "sumo_expert"
    assert len(d.expert.t) == 101 and d.expert.t[0] == pytest.approx(d.t0)
    assert d.expert.t[-1] - d.expert.t[0] == pytest.approx(10.0)
    assert d.expert.x[0] == pytest.approx(d.scene.ego.x)
    with pytest.raises(ValueError):
        windows(log, ngsim_map(), source="")


def test_scene_at_round_trip():
    n = 150
    log = make_log(n, v=8.0, lead_gap=15.0, lead_v=7.0)
    S = 2
    sig_s = np.full((n, S), np.nan)
    sig_s[:, 0] = 400.0
    st = np.full((n, S), "", dtype="<U1")
    st[:, 0] = "r"
    tls = np.full((n, S), "", dtype="<U4")
    tls[:, 0] = "tl_a"
    log = replace(log, signal_route_s=sig_s, signal_state=st, signal_tls=tls)
    k = 42
    inp = scene_at(log, k, ngsim_map())
    assert inp.step == k and inp.t == pytest.approx(log.t[k])
    e = inp.ego
    assert (e.x, e.y, e.yaw, e.v) == pytest.approx((log.ego_xy[k, 0], log.ego_xy[k, 1], 0.0, 8.0))
    assert e.length == log.ego_length and e.width == log.ego_width
    np.testing.assert_allclose(inp.agents.xy, log.agents_xy[k])
    np.testing.assert_allclose(inp.agents.a, log.agents_a[k])
    assert inp.agents.ids == ("synthetic_leader",) and inp.agents.lane[0] == 0
    # history: 1 s at 10 Hz, oldest first, current excluded
    assert len(inp.ego_history) == 10 and len(inp.agents_history) == 10
    assert inp.ego_history[0].t == pytest.approx(log.t[k - 10])
    assert inp.ego_history[-1].t == pytest.approx(log.t[k - 1])
    np.testing.assert_allclose(inp.agents_history[-1].xy, log.agents_xy[k - 1])
    # signals with their route position and stop line on the route
    assert len(inp.map.signals) == 1
    sg = inp.map.signals[0]
    assert sg.state == "r" and sg.tls_id == "tl_a" and sg.route_s == pytest.approx(400.0)
    np.testing.assert_allclose(sg.stop_xy, [log.route_xy[0, 0] + 400.0, 0.0], atol=1e-9)
    # with the route's heading, as the harness gives it: a red line is an obstacle in training too
    assert sg.yaw == pytest.approx(0.0)
    from driveirl.planning.prediction import with_stop_lines

    assert len(with_stop_lines(inp.agents, inp.map, inp.ego).ids) == len(inp.agents.ids) + 1
    np.testing.assert_array_equal(inp.route.centerline, log.route_xy)
    assert inp.route.lane_ids == tuple(log.route_lane_ids)
    # early steps: history clipped at the start of the log
    assert len(scene_at(log, 3, ngsim_map()).ego_history) == 3


def test_ngsim_demonstrations():
    from driveirl.learning.data.ngsim import load_pairs

    pair = load_pairs()[0]
    demos = ngsim_demonstrations([pair], stride_s=5.0)
    assert demos and all(d.source == "ngsim" and d.scenario_id == pair.pair_id for d in demos)
    d = demos[0]
    k = d.k0
    assert d.scene.agents.capacity == 1 and bool(d.scene.agents.valid[0])
    assert d.scene.agents.xy[0, 0] == pytest.approx(pair.x_leader[k] - pair.leader_length[k] / 2)
    assert d.scene.ego.x == pytest.approx(pair.x_follower[k] - pair.follower_length / 2)
    assert d.scene.ego.v == pytest.approx(max(pair.v_follower[k], 0.0))
    np.testing.assert_allclose(d.expert.x, pair.x_follower[k:k + 101] - pair.follower_length / 2)
    assert np.all(d.expert.y == 0.0) and "intersection" not in d.tags
    assert len(d.scene.map.lanes) == 1 and d.scene.route.centerline[0, 0] < pair.x_follower.min()
    lg = ngsim_log(pair)
    assert np.all(lg.ego_mode == MODE_EXPERT)
    # the one lane reaches past the data
    assert d.scene.route.centerline[-1, 0] > pair.x_leader.max() + 300.0


def test_mapio_round_trip(tmp_path):
    lanes = (Lane("a", np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 1.0]]), 3.2, 15.6, left="b",
                  successors=(":j_0_0", "c")),
             Lane("b", np.array([[0.0, 3.2], [20.0, 3.2]]), 3.2, 15.6, right="a"),
             Lane(":j_0_0", np.array([[20.0, 1.0], [30.0, 5.0]]), 3.0, 8.0, is_junction=True))
    ctx = MapContext(lanes=lanes, crosswalks=(np.array([[0, 0], [1, 0], [1, 1.0]]),),
                     lane_index={l.id: i for i, l in enumerate(lanes)})
    back = load_map(save_map(ctx, tmp_path / "m.npz"))
    assert back.lane_index == ctx.lane_index
    for a, b in zip(ctx.lanes, back.lanes):
        assert (a.id, a.width, a.speed_limit, a.left, a.right, a.successors, a.is_junction) == \
               (b.id, b.width, b.speed_limit, b.left, b.right, b.successors, b.is_junction)
        np.testing.assert_array_equal(a.centerline, b.centerline)
    np.testing.assert_array_equal(back.crosswalks[0], ctx.crosswalks[0])


def test_data_modules_never_import_sumo_or_cosim():
    code = ("import sys, driveirl.learning.data.demos, driveirl.learning.data.mapio, driveirl.learning.train\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in ('libsumo', 'traci', 'sumolib', 'cosim')]\n"
            "assert not bad, bad\n")
    subprocess.run([sys.executable, "-c", code], check=True)
