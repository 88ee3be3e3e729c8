"""`cosim record` with real SUMO: a tiny recording gives expert-mode logs, windows and an index."""
from __future__ import annotations

import json

import numpy as np
import pytest

from cosim.cli import main
from cosim.record import load_config, record, run_specs
from driveirl.learning.data.demos import TAGS, windows
from driveirl.learning.data.mapio import load_map
from driveirl.runlog import MODE_EXPERT, RunLog

TINY = "scenarios/record/record_tiny.yaml"


def test_run_specs_deterministic_and_varied():
    cfg = load_config("scenarios/record/record_default.yaml")
    a, b = run_specs(cfg), run_specs(cfg)
    assert a == b
    assert len(a) >= 100
    assert len({s["scenario"]["seed"] for s in a}) == len(a)
    routes = {json.dumps(s["scenario"]["ego"]["route"]) for s in a}
    assert len(routes) >= 10
    kinds = {e["action"]["type"] for s in a for e in s["scenario"]["events"]}
    assert kinds == {"cut_in", "spawn_vehicle", "brake"}


def test_tiny_recording(tmp_path):
    out = tmp_path / "demos"
    assert main(["record", TINY, "--out", str(out), "--workers", "2"]) == 0
    index = json.loads((out / "index.json").read_text())
    assert index["total_runs"] == 2 and index["total_windows"] > 0
    assert set(index["tag_counts"]) == set(TAGS)
    ctx = load_map(out / "map_strip.npz")
    n_demos = 0
    for run in index["runs"]:
        log = RunLog.load(out / "logs" / f"{run['run_id']}.npz")
        assert np.all(log.ego_mode == MODE_EXPERT) and run["teleports"] == 0
        assert log.agents_lane.max() < len(ctx.lanes)
        demos = windows(log, ctx, index["config"]["stride_s"], scenario_id=run["run_id"])
        assert len(demos) == run["windows"] > 0
        n_demos += len(demos)
        assert demos[0].scene.route.lane_ids == tuple(log.route_lane_ids)
    assert n_demos == index["total_windows"]
    # deterministic per seed and independent of the number of workers
    out2 = tmp_path / "again"
    idx2 = record(TINY, out=out2, workers=1, progress=False)
    for r1, r2 in zip(index["runs"], idx2["runs"]):
        assert r1["log_sha256"] == r2["log_sha256"] or np.array_equal(
            RunLog.load(out / "logs" / f"{r1['run_id']}.npz").ego_xy,
            RunLog.load(out2 / "logs" / f"{r2['run_id']}.npz").ego_xy)
    # reused when the spec did not change
    idx3 = record(TINY, out=out, workers=1, progress=False)
    assert [r["wall_s"] for r in idx3["runs"]] == [r["wall_s"] for r in index["runs"]]


def test_bad_config_is_a_usage_error(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("families: []\n")
    assert main(["record", str(bad)]) == 2
    assert "base" in capsys.readouterr().err


@pytest.mark.parametrize("edit, needle", [
    (("seed: ", "sede: "), "field 'sede': unknown key"),
    (("stride_s: 0.5", "stride_s: -1"), "field 'stride_s': Input should be greater than 0"),
    (("workers: 2", "workers: 0"), "field 'workers': Input should be greater than or equal to 1"),
    (("density: 0.7", "density: 0.7\nbay_stop_s: [60, 20]"), "field 'bay_stop_s': expected [lo, hi] with 0 <= lo <= hi"),
    (("runs: 1", "runs: -1"), "field 'families.0.runs'"),
])
def test_bad_record_fields_are_one_line_errors(tmp_path, capsys, edit, needle):
    """The tiny config with one field broken: one line naming it, exit 2, nothing recorded."""
    text = open(TINY).read()
    assert edit[0] in text, edit
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace(edit[0], edit[1], 1))
    assert main(["record", str(bad), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and str(bad) in err and "\n" not in err
    assert not (tmp_path / "out").exists()
