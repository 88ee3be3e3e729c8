"""Segment L2 (cosim/segments.py): the world at a segment's start is the expert run's, the
expert scores 0, the averaging on known numbers, the CLI and the suite path (real libsumo)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from cosim.cli import main
from cosim.closed_loop.runner import simulate
from cosim.scenarios.schema import parse_scenario
from cosim.segments import (SegmentError, SegmentOptions, SegmentScore, score_segment, segment_l2, segment_starts,
                            summarise)
from cosim.suite import SuiteError, load_suite, run_suite
from driveirl.api import PlanResult
from driveirl.baselines.constant_speed import ConstantSpeedPlanner
from driveirl.evaluation.experiment import SEGMENT_L2, render_table
from driveirl.runlog import MODE_EXPERT, MODE_PLANNER
from tests.test_closed_loop import STRAIGHT
from tests.test_metrics import make_log, straight

FOLLOW = "tests/scenarios/straight_follow.yaml"


class HistoryProbe(ConstantSpeedPlanner):
    """Constant speed that keeps the times of the ego history of every input it plans from."""

    def __init__(self, **options):
        super().__init__(**options)
        self.histories: list[tuple[float, tuple[float, ...]]] = []

    def plan(self, inp) -> PlanResult:
        self.histories.append((inp.t, tuple(h.t for h in inp.ego_history)))
        return super().plan(inp)


def test_the_world_at_a_segments_start_is_the_expert_runs():
    sc = parse_scenario(dict(STRAIGHT, duration_s=10.0))
    expert = simulate(sc, "expert").log
    probe = HistoryProbe()
    seg = simulate(sc, "constant_speed", {}, reference=expert, built=probe, engage_s=4.0, stop_s=9.0).log
    k0 = 40
    assert seg.n_steps == 90 and seg.t[-1] == pytest.approx(8.9)
    for name in ("t", "ego_xy", "ego_yaw", "ego_v", "ego_a", "agents_uid", "agents_xy", "agents_yaw", "agents_v",
                 "agents_valid", "agents_lane", "signal_state", "offroad_m"):
        a, b = getattr(seg, name)[:k0 + 1], getattr(expert, name)[:k0 + 1]
        assert a.shape == b.shape and np.array_equal(a, b), name  # the expert's world, bit for bit, up to t0
    assert (seg.ego_mode[:k0] == MODE_EXPERT).all() and (seg.ego_mode[k0:] == MODE_PLANNER).all()
    assert not np.allclose(seg.ego_xy[k0 + 20:], expert.ego_xy[k0 + 20:seg.n_steps])  # the planner drove after
    t0, hist = probe.histories[0]  # engaged at t0 with 1 s of the expert's states, as if it had planned
    assert t0 == pytest.approx(4.0) and hist == pytest.approx(tuple(np.arange(3.0, 4.0 - 1e-9, 0.1)))


def test_the_expert_scores_zero_and_a_planner_does_not():
    sc = parse_scenario(dict(STRAIGHT, duration_s=10.0))
    opts = SegmentOptions(length_s=4.0, spacing_s=3.0)
    expert = simulate(sc, "expert").log
    ex = segment_l2(sc, "expert", {}, opts, expert=expert)
    assert [s["t0_s"] for s in ex["per_segment"]] == [0.0, 3.0, 6.0] and ex["scored_segments"] == 3
    assert all(s["scored_steps"] == 39 for s in ex["per_segment"])
    assert ex["segment_l2_yaw_m"] == 0.0 and ex["segment_l2_m"] == 0.0  # re-run, the expert is its own reference
    assert segment_l2(sc, "expert", {}, SegmentOptions(4.0, 3.0, simulate_expert=False), expert=expert)["segment_l2_m"] == 0.0
    cs = segment_l2(sc, "tests.planners:BrakeAt", {"t_brake_s": 1.0, "decel_mps2": 2.0}, opts, expert=expert)
    assert all(s["l2_m"] > 0.5 for s in cs["per_segment"])
    assert cs["segment_l2_m"] == pytest.approx(np.mean([s["l2_m"] for s in cs["per_segment"]]))


@pytest.mark.parametrize("duration, opts, starts", [
    (30.0, SegmentOptions(), [0.0, 15.0]), (29.9, SegmentOptions(), [0.0]), (15.0, SegmentOptions(), [0.0]),
    (30.0, SegmentOptions(15.0, 5.0), [0.0, 5.0, 10.0, 15.0]), (0.9, SegmentOptions(0.3, 0.3), [0.0, 0.3, 0.6]),
    (550.0, SegmentOptions(max_segments=4), [0.0, 180.0, 345.0, 525.0]),  # 36 starts, 4 evenly spread
    (30.0, SegmentOptions(max_segments=4), [0.0, 15.0]), (550.0, SegmentOptions(max_segments=1), [0.0]),
])
def test_segment_starts(duration, opts, starts):
    assert segment_starts(duration, opts) == pytest.approx(starts)


@pytest.mark.parametrize("duration, opts, needle", [
    (14.9, SegmentOptions(), "longer than the run"), (30.0, SegmentOptions(0.0, 15.0), "> 0"),
    (30.0, SegmentOptions(15.0, -1.0), "> 0"), (30.0, SegmentOptions(max_segments=0), "max_segments"),
])
def test_bad_segment_options(duration, opts, needle):
    with pytest.raises(SegmentError, match=needle):
        segment_starts(duration, opts)


def test_the_averaging_on_known_numbers():
    """Two 5 s segments of a 10 s log: 1 m off in the first, 3 m and 0.1 rad in the second,
    whose takeover recovery (100 m off) is not scored; each segment weighs the same."""
    T, dt = 100, 0.1
    expert = make_log(straight(T))
    xy = straight(T) + np.array([[0.0, 1.0]])
    xy[50:, 1] = 3.0
    xy[61:71, 1] = 100.0  # the states after steps 60..69, which the expert drove (a takeover's recovery)
    yaw = np.where(np.arange(T) >= 50, 0.1, 0.0)
    log = make_log(xy, ego_yaw=yaw)
    log.ego_mode[60:70] = MODE_EXPERT
    scores = []
    for t0 in segment_starts(10.0, SegmentOptions(5.0, 5.0)):
        n, y, m = score_segment(log, expert, t0, 5.0)
        scores.append(SegmentScore(t0_s=t0, scored_steps=n, l2_yaw_m=y, l2_m=m))
    assert [s.scored_steps for s in scores] == [49, 39]  # t0 < t < t0 + 5 s, less the recovery's 10
    assert [s.l2_m for s in scores] == pytest.approx([1.0, 3.0])
    assert [s.l2_yaw_m for s in scores] == pytest.approx([1.0, 3.0 + 2.5 * 0.1])
    out = summarise(scores + [SegmentScore(t0_s=10.0, scored_steps=0, l2_yaw_m=None, l2_m=None)], SegmentOptions(5.0, 5.0))
    assert out["segment_l2_m"] == pytest.approx(2.0)  # not the step mean (49 * 1 + 39 * 3) / 88
    assert out["segment_l2_yaw_m"] == pytest.approx((1.0 + 3.25) / 2)
    assert out["segments"] == 3 and out["scored_segments"] == 2


def test_cosim_run_segments_writes_its_figures(tmp_path, capsys):
    out = tmp_path / "run"
    args = ["run", FOLLOW, "--planner", "idm", "--duration", "8", "--no-replay", "--out", str(out)]
    assert main(args + ["--segment-length", "4", "--segment-spacing", "4"]) == 0
    printed = capsys.readouterr().out
    seg = json.loads((out / "segments.json").read_text())
    metrics = json.loads((out / "metrics.json").read_text())
    assert [s["t0_s"] for s in seg["per_segment"]] == [0.0, 4.0] and seg["segment_length_s"] == 4.0
    assert metrics["segment_l2_yaw_m"] == seg["segment_l2_yaw_m"] and metrics["segments"] == 2
    assert f"segment_l2_yaw_m       {seg['segment_l2_yaw_m']:.3f}" in printed
    assert len(json.loads((out / "timing.json").read_text())["segment_wall_s"]) == 2


@pytest.mark.parametrize("extra, needle", [
    (["--segments"], "segment length 15 s is longer than the run (8 s)"),
    (["--segment-length", "9"], "longer than the run"),
    (["--segment-spacing", "0"], "must be > 0"),
])
def test_cosim_run_bad_segments_is_a_one_line_error(tmp_path, capsys, extra, needle):
    out = tmp_path / "run"
    assert main(["run", FOLLOW, "--planner", "idm", "--duration", "8", "--out", str(out)] + extra) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err and FOLLOW in err
    assert not out.exists()  # nothing ran


def _suite(tmp_path, duration_s: float) -> str:
    p = tmp_path / "seg_suite.yaml"
    p.write_text(yaml.safe_dump({
        "name": "seg", "seed": 1, "workers": 1, "worst_reports": 0, "segments": True,
        "overrides": {"duration_s": duration_s, "outputs": {"replay": False}},
        "planners": [{"name": "idm"}, {"name": "expert"}],
        "families": [{"scenario": str(Path(FOLLOW).resolve()), "variants": 1}]}))
    return str(p)


def test_a_suite_with_segments_summarises_them(tmp_path):
    summary = run_suite(_suite(tmp_path, 16.0), out=tmp_path / "out")
    recs = [json.loads(line) for line in (tmp_path / "out" / "results.jsonl").read_text().splitlines()]
    by = {r["planner"]: r["metrics"] for r in recs}
    assert by["idm"]["segments"] == 1 and by["idm"]["segment_l2_yaw_m"] > 0.0
    assert by["expert"]["segment_l2_yaw_m"] == 0.0
    g = summary["planners"]["idm"]
    assert g["mean_segment_l2_yaw_m"] == pytest.approx(by["idm"]["segment_l2_yaw_m"]) and g["segment_l2_yaw_runs"] == 1


def test_a_suite_whose_runs_are_shorter_than_a_segment_is_refused(tmp_path):
    with pytest.raises(SuiteError, match=r"families\.0.*longer than the run \(10 s\)"):
        load_suite(_suite(tmp_path, 10.0))


def test_the_table_has_the_segment_column_where_the_suite_computes_it():
    m = {"Safety": 1.0, "Comfort": 1.0, "Progress": 1.0, "L2 (w/ yaw) [m]": 4.2, "Collision": 0.0, "Tailgate": 0.0,
         "takeovers_per_100km": {"value": 0.0, "lo": 0.0, "hi": 10.0}, "takeovers": 0, "nuplan": 0.9}
    t = {"title": "T", "kind": "closed_loop", "rows": [{"label": "IDM", "metrics": dict(m, **{SEGMENT_L2: 2.345})},
                                                      {"label": "old", "metrics": m}],
         "command": "c", "experiment": "e.yaml", "train_config": None, "suite": "s.yaml", "suite_spec": {"segments": True}}
    md = render_table(t)
    assert SEGMENT_L2 in md and "| 0.900 | 2.345 |" in md and "| 0.900 | - |" in md
    assert SEGMENT_L2 not in render_table(dict(t, rows=[t["rows"][1]], suite_spec={}))
