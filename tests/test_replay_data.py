"""cosim.reports.replay_data: the interactive replay's compact data, on synthetic logs with known
answers (quantization round trip, the valid mask, step counts, ragged offsets)."""
import dataclasses
import json

import numpy as np
import pytest

from cosim.reports import replay_data as D
from driveirl.runlog import MODE_EXPERT
from tests.test_metrics import make_log, straight
from tests.test_report import PROPOSAL_STEPS, TAKEOVER, T, record_of, synthetic


def back(ints, unit):
    return np.array([np.nan if v is None else v * unit for v in ints])


@pytest.fixture(scope="module")
def built():
    log = synthetic()
    valid = np.ones((T, 2), bool)
    valid[5:15, 0] = False  # the car is out of sight for a second
    log = dataclasses.replace(log, agents_valid=valid)
    expert = dataclasses.replace(log, t=log.t[:30], ego_xy=log.ego_xy[:30] - [3.0, 0.0], ego_yaw=log.ego_yaw[:30],
                                 ego_v=log.ego_v[:30])
    record = record_of(log, expert, [TAKEOVER])
    return log, D.build(record, log, expert)


def test_quantize():
    assert D.quantize([0.004, 0.006, -0.015, np.nan, np.inf], 0.01) == [0, 1, -2, None, None]
    assert D.quantize(np.zeros((2, 2)), 1.0) == [0, 0, 0, 0]


def test_step_counts_and_round_trip(built):
    log, d = built
    assert d["n"] == T and len(d["t"]) == T and d["dt"] == log.dt
    for key in ("x", "y", "yaw", "v", "mode"):
        assert len(d["ego"][key]) == T
    for key in ("limit", "lon_accel", "lat_accel", "jerk_lon", "jerk", "ttc", "gap", "status"):
        assert len(d["series"][key]) == T
    assert np.abs(back(d["ego"]["x"], D.POS_M) - log.ego_xy[:, 0]).max() <= D.POS_M / 2
    assert np.abs(back(d["ego"]["yaw"], D.YAW_RAD) - log.ego_yaw).max() <= D.YAW_RAD / 2
    assert np.abs(back(d["t"], D.TIME_S) - log.t).max() <= D.TIME_S / 2
    assert d["ego"]["mode"][20] == MODE_EXPERT and d["ego"]["mode"][19] == 0
    assert json.loads(D.to_json(d)) == d  # plain JSON: ints, strings, null


def test_agents_respect_the_valid_mask(built):
    log, d = built
    a = d["agents"]
    counts = np.diff(a["start"])
    assert list(counts) == list(log.agents_valid.sum(1))  # 1 agent at steps 5-14, else 2
    assert len(a["x"]) == len(a["user"]) == a["start"][-1] == int(log.agents_valid.sum())
    i = 10  # only the pedestrian (user 1) is in view
    rows = slice(a["start"][i], a["start"][i + 1])
    assert a["user"][rows] == [1]
    assert back(a["x"][rows], D.POS_M) == pytest.approx([log.agents_xy[i, 1, 0]], abs=D.POS_M / 2)
    u = d["users"]
    assert u["name"] == ["veh0", "veh1", "?"] and u["kind"][:2] == [0, 1]
    assert back(u["length"][:2], D.POS_M) == pytest.approx(log.agents_length[0])


def test_expert_is_matched_by_time(built):
    _, d = built
    e = d["expert"]
    assert len(e["x"]) == T and e["x"][30:] == [None] * (T - 30)  # the expert's log is shorter
    assert back(e["x"][:30], D.POS_M) == pytest.approx(back(d["ego"]["x"][:30], D.POS_M) - 3.0, abs=0.011)
    assert D.build({}, make_log(straight(5, 1.0)), None)["expert"] is None


def test_plans_and_proposals(built):
    log, d = built
    p = d["plan"]
    assert p["step"] == list(range(T))  # a plan every step
    assert np.diff(p["start"]).tolist() == [17] * T  # every 5th of 81 points, the last included
    pr = d["proposals"]
    assert pr["step"] == PROPOSAL_STEPS.tolist()
    assert np.diff(pr["start"]).tolist() == [4] * 4  # row 4 is padding
    assert pr["safe"] == [1, 1, 0, 1] * 4 and pr["chosen"] == [0] * 4
    assert np.diff(pr["pstart"]).tolist() == [9] * 16
    k, j = 1, 2  # step 10, proposal 2: ego-relative points in PROPOSAL_POS_M
    pts = slice(pr["pstart"][pr["start"][k] + j], pr["pstart"][pr["start"][k] + j + 1])
    rel = log.proposals_xy[k, j] - log.ego_xy[PROPOSAL_STEPS[k]]
    assert back(pr["y"][pts], D.PROPOSAL_POS_M) == pytest.approx(rel[:, 1], abs=D.PROPOSAL_POS_M / 2 + 1e-9)
    assert d["series"]["safe_count"] == {"step": PROPOSAL_STEPS.tolist(), "safe": [3] * 4, "logged": [4] * 4}


def test_long_runs_keep_every_kth_proposal_step(monkeypatch):
    log = synthetic()
    monkeypatch.setattr(D, "MAX_PROPOSAL_POINTS", 80)  # 4 steps x 4 proposals x 9 points = 144
    assert D.proposal_rows(log).tolist() == [0, 2]
    assert D.build({}, log, None)["proposals"]["step"] == [0, 20]


def test_signals_markers_and_bounds(built):
    log, d = built
    s = d["signals"]
    assert len(s["state"]) == 1 and s["state"][0] == "r" * 25 + "g" * (T - 25)
    assert back(s["x"], D.POS_M) == pytest.approx([60.0])  # route from x = -100, stop line at s = 160
    m = {mk["kind"]: mk for mk in d["markers"]}
    assert m["takeover"]["t"] == 2.0 and m["takeover"]["step"] == 20 and (m["takeover"]["x"], m["takeover"]["y"]) == (20.0, 0.0)
    assert m["event"]["t"] == 0.5 and m["event"]["label"] == "cutter: cut_in (done)"
    assert m["event"]["x"] == pytest.approx(log.ego_xy[5, 0])  # its actor veh0 is out of sight then: at the ego
    seen = D.markers(record_of(synthetic(), None, []), synthetic())[0]
    assert seen["x"] == pytest.approx(synthetic().agents_xy[5, 0, 0])  # in sight: at its actor
    assert [mk["t"] for mk in d["markers"]] == sorted(mk["t"] for mk in d["markers"])
    assert d["bounds"]["ttc_top"] == D.TTC_PLOT_TOP_S and d["bounds"]["ttc"] == 0.95


def test_net_shapes_and_map_near_the_run():
    strip = D.net_shapes("strip")
    assert len(strip.lanes) == len(strip.lane_widths) > 100 and strip.crosswalks and strip.junctions
    assert len(strip.bays) == 4 and all(48.0 < np.linalg.norm(np.diff(b, axis=0), axis=1).sum() < 52.0 for b in strip.bays)
    assert D.net_shapes("no_such_network") is D.NO_SHAPES
    log = make_log(straight(10, 1.0, x0=7.8, y=150.0, yaw=np.pi / 2))
    near = D.build({}, log, None, strip)["map"]
    assert 0 < len(near["lanes"]["width"]) < len(strip.lanes)  # only the shapes around the run


def test_cut_polyline():
    poly = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    assert D.cut_polyline(poly, 5.0, 15.0).tolist() == [[5.0, 0.0], [10.0, 0.0], [10.0, 5.0]]
    assert D.cut_polyline(poly, 5.0, 99.0)[-1].tolist() == [10.0, 10.0]
