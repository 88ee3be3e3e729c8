"""Tests of cosim.reports.run_report and run_figures on small synthetic run logs (no SUMO run)."""
import base64
import dataclasses
import json
import re
import subprocess
import sys

import numpy as np
import pytest
from matplotlib.figure import Figure

from cosim.reports import replay_data, run_figures as F, run_report as R
from cosim.metrics import compute_metrics
from driveirl.api import AgentKind
from driveirl.runlog import MODE_EXPERT, RunLog
from tests.test_metrics import make_log, straight

T = 40  # 4 s at 0.1 s
V = 10.0
PLAN_T = np.arange(81) * 0.1  # the chosen plan: 8 s at 0.1 s
PROPOSAL_STEPS = np.array([0, 10, 20, 30], np.int32)
SAFE = np.array([True, True, False, True, False])  # proposal 0 is chosen; row 4 is nan padding
TAKEOVER = {"t_s": 2.0, "x_m": 20.0, "y_m": 0.0, "route_s_m": 120.0, "reason": "ttc_below_bound",
            "detail": "ttc 0.4 s | veh0", "distance_since_last_m": 20.0}


def synthetic(proposals: bool = True) -> RunLog:
    """Ego along +x at 10 m/s; a car ahead and a pedestrian; the expert drives steps 20-29; a
    plan every step; five proposals (one unsafe lateral, one padding row) every 10 steps."""
    ego = straight(T, V)
    agents = np.stack([ego + [25.0, 0.0], np.tile([30.0, 6.0], (T, 1))], axis=1)  # (T, 2, 2)
    log = make_log(ego, ego_v=V, agents_xy=agents, agents_v=[[8.0, 0.0]],
                   agents_kind=[[AgentKind.VEHICLE, AgentKind.PEDESTRIAN]])
    mode = np.zeros(T, np.int8)
    mode[20:30] = MODE_EXPERT
    plan = ego[:, None, :] + np.stack([V * PLAN_T, np.zeros_like(PLAN_T)], -1)[None]
    stop_s = np.full((T, 1), 160.0)  # route starts at x = -100: stop line at x = 60
    fields = dict(ego_mode=mode, plan_xy=plan, signal_route_s=stop_s,
                  signal_state=np.where(np.arange(T)[:, None] < 25, "r", "g"))
    if proposals:
        tt = np.arange(9.0)
        lat = np.array([0.0, 1.0, 3.5, -1.0, np.nan])  # lateral end offsets
        xy = np.stack([np.broadcast_to(V * tt, (5, 9)), lat[:, None] * tt / 8], -1)  # (P, 9, 2)
        fields.update(proposal_step=PROPOSAL_STEPS,
                      proposals_xy=(ego[PROPOSAL_STEPS, None, None, :] + xy[None]).astype(np.float32),
                      proposals_safe=np.tile(SAFE, (len(PROPOSAL_STEPS), 1)),
                      proposals_chosen=np.zeros(len(PROPOSAL_STEPS), np.int32))
    return dataclasses.replace(log, **fields)


def record_of(log: RunLog, expert: RunLog | None, takeovers: list[dict]) -> dict:
    return {"scenario": "synthetic", "planner": "test", "seed": 3, **compute_metrics(log, expert),
            "takeovers": takeovers, "takeover_count": len(takeovers), "autonomous_distance_m": 20.0,
            "events": [{"action": "cut_in", "actor": "veh0", "phase": "done", "id": "cutter", "trigger": "time",
                        "t_approach_s": 0.5, "t_done_s": 3.0, "from_lane": 1}]}


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    log = synthetic()
    expert = dataclasses.replace(log, ego_xy=log.ego_xy - [3.0, 0.0])
    record = record_of(log, expert, [TAKEOVER])
    out = tmp_path_factory.mktemp("full")
    return out, record, log, R.write_report(out, record, log, expert)


def _data_uris(page: str) -> list[bytes]:
    return [base64.b64decode(d) for d in re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', page)]


def _replay_json(page: str) -> dict:
    m = re.search(r'<script type="application/json" id="rv-data">(.*?)</script>', page, re.S)
    return json.loads(m.group(1))


def test_files_and_self_contained_html(full):
    out, record, log, paths = full
    assert set(paths) == set(R.FILES) == {"markdown", "html", "timeseries", "topdown"}
    assert all(p.is_file() and p.parent == out for p in paths.values())
    assert not (out / "replay.gif").exists()
    page = paths["html"].read_text()
    # one file: no network at view time (no links out, no external script, style or image)
    assert "http" not in page and "<link" not in page and "url(" not in page and " src=" not in page
    assert page.count("<script") == 2  # the replay's data and its script, both inline
    from cosim.reports.document import viewer_asset

    js, css = viewer_asset("replay.js"), viewer_asset("replay.css")
    assert js in page and css in page and "http" not in js + css and "</script" not in js.lower()
    data = _replay_json(page)
    assert data == json.loads(replay_data.to_json(replay_data.build(record, log, dataclasses.replace(
        log, ego_xy=log.ego_xy - [3.0, 0.0]))))
    assert not _data_uris(page)  # the replay stands in for the still figures on the page


def test_takeovers_events_and_metrics_in_both_documents(full):
    _, record, _, paths = full
    md, page = paths["markdown"].read_text(), paths["html"].read_text()
    for text in (md, page):
        assert "ttc_below_bound" in text
        assert "approach 0.500 s, done 3.000 s" in text and "from_lane=1" in text
    assert "| 2.000 |" in md and '<a href="#t=2.00">2.0</a>' in page  # the takeover's time jumps the replay
    assert "At t = 2.0 s (first takeover)" in md  # the top-down shows the takeover step
    assert "ttc 0.4 s \\| veh0" in md  # a pipe in a cell does not break the table
    assert "ttc 0.4 s | veh0" in page
    assert f"| safety | {record['safety']:.3f} |" in md and "| takeover_count | 1 |" in md
    assert "[HTML report](report.html)" in md and "![topdown](topdown.png)" in md and "replay.gif" not in md
    # the events table names the action (the runner's key), not "-"
    assert "| cutter | cut_in | time | veh0 | done |" in md
    # the paper's categories come first, in order
    lines = md[md.index("## Metrics"):].splitlines()
    rows = [line.split(" | ")[0][2:] for line in lines if line.startswith("| ")]
    assert rows[1:9] == list(R.METRIC_KEYS[:8])


def test_criteria_table_in_both_documents(full):
    _, record, log, paths = full
    md, page = paths["markdown"].read_text(), paths["html"].read_text()
    assert "## Verdicts and their criteria" in md and "<h2>Verdicts and their criteria</h2>" in page
    assert "| takeover rules | ttc_below_bound | 1 takeover(s); first: ttc 0.4 s \\| veh0 | - | FAIL | 2.000 |" in md
    assert "<td>ttc_below_bound</td>" in page and page.count('href="#t=') >= 2  # criteria and takeovers tables


def test_no_proposals_no_expert_no_replay(tmp_path):
    log = make_log(straight(30, V), ego_v=V)  # no agents, no plan, no proposals, no signal
    paths = R.write_report(tmp_path, {"scenario": "bare"}, log, None, replay=False)
    md, page = paths["markdown"].read_text(), paths["html"].read_text()
    assert "## Takeovers\n\nnone" in md and "replay" not in md.lower()
    assert "| safety | - |" in md and "(middle of the run)" in md
    assert "<script" not in page and "rv-data" not in page  # no replay, no replay data
    assert _data_uris(page) == [paths["timeseries"].read_bytes(), paths["topdown"].read_bytes()]


@pytest.mark.parametrize("replay", [False, True])
def test_without_figures_no_png_and_no_figure_code(tmp_path, monkeypatch, replay):
    """outputs.figures false (the suites' runs): the report is its tables (and the replay when
    on); the figure module (matplotlib) is never loaded: importing it would fail here."""
    monkeypatch.setitem(sys.modules, "cosim.reports.run_figures", None)
    log = synthetic()
    paths = R.write_report(tmp_path, record_of(log, None, [TAKEOVER]), log, None, replay=replay, figures=False)
    assert sorted(paths) == ["html", "markdown"] and not list(tmp_path.glob("*.png"))
    md, page = paths["markdown"].read_text(), paths["html"].read_text()
    assert "![" not in md and not _data_uris(page) and "Verdicts and their criteria" in md
    assert ("rv-data" in page) == replay


def test_focus_step_order():
    log = synthetic()
    ttc = np.full(T, np.inf)
    ttc[30] = 0.5
    tk, hit, ev = [TAKEOVER], [{"t_s": 1.5, "agent": "veh0"}], {"t_s": 3.2, "ttc_s": 0.5}
    assert R.focus_step({"takeovers": tk, "collision_events": hit, "min_ttc_event": ev}, log, ttc) == (20, "first takeover")
    assert R.focus_step({"collision_events": hit, "min_ttc_event": ev}, log, ttc) == (15, "first collision")
    assert R.focus_step({"min_ttc_event": ev}, log, ttc) == (32, "min TTC")
    assert R.focus_step({}, log, ttc) == (30, "min TTC")  # the log's own minimum
    assert R.focus_step({}, log, np.full(T, np.inf)) == (T // 2, "middle of the run")


def test_ttc_panel_label_matches_the_drawing():
    log = synthetic()
    ttc = np.full(T, np.inf)
    ttc[5] = 1.2
    ax = F.time_figure({}, log, None, ttc).axes[4]
    top = max(ax.get_lines()[0].get_ydata())
    assert top == F.TTC_PLOT_TOP_S  # "no event" is drawn here ...
    labels = {float(tk.get_position()[1]): tk.get_text() for tk in ax.get_yticklabels()}
    assert labels[top] == "none" and "none: no event in 3 s" in ax.get_ylabel()  # ... and labelled so


def test_scene_draws_the_plan_in_force_and_its_proposals():
    log = synthetic()
    fig = Figure()
    scene = F.Scene(fig.add_subplot(), log, None)
    scene.show(10, "")
    assert len(scene.safe.get_segments()) == 2  # proposals 1 and 3 (0 is the chosen plan, 4 padding)
    assert len(scene.unsafe.get_segments()) == 1
    assert np.allclose(scene.plan.get_xydata(), log.plan_xy[10])
    assert len(scene.agents.get_paths()) == 1 and scene.peds.get_offsets().shape == (1, 2)
    assert scene.signals.get_colors()[0][:3] == pytest.approx((0.839, 0.153, 0.157), abs=0.01)  # red
    scene.show(11, "")  # planned again at 11, no proposals logged there: step 10's stay on show
    assert np.allclose(scene.plan.get_xydata(), log.plan_xy[11])
    assert scene.proposals_from == 10 and len(scene.safe.get_segments()) == 2
    short = dataclasses.replace(log, proposal_step=np.array([0, 10, 20, 39], np.int32))
    scene = F.Scene(fig.add_subplot(), short, None)
    scene.show(30, "")  # 1 s after the last logged proposals: none
    assert scene.proposals_from is None and not scene.safe.get_segments()


def test_topdown_shows_the_moment_itself(tmp_path):
    """The top-down figure is drawn at the takeover step even when proposals were logged
    earlier; the caption names the proposals' time instead."""
    log = dataclasses.replace(synthetic(), proposal_step=np.array([0, 10, 15, 30], np.int32))
    record = record_of(log, None, [dict(TAKEOVER, t_s=1.9)])
    md = R.write_report(tmp_path, record, log, None, replay=False)["markdown"].read_text()
    assert "At t = 1.9 s (first takeover; proposals of t = 1.5 s)" in md


def test_regenerate_round_trips_a_run_folder(tmp_path, full):
    _, record, log, paths = full
    expert = dataclasses.replace(log, ego_xy=log.ego_xy - [3.0, 0.0])
    log.save(tmp_path / "log.npz")
    expert.save(tmp_path / "expert_log.npz")
    (tmp_path / "metrics.json").write_text(json.dumps(record))
    again = R.regenerate(tmp_path)
    for kind in ("markdown", "html", "topdown"):  # the reloaded run renders identically
        assert again[kind].read_bytes() == paths[kind].read_bytes()
    (tmp_path / "log.npz").unlink()
    with pytest.raises(FileNotFoundError, match="log.npz"):
        R.regenerate(tmp_path)


def test_lane_shapes():
    polys, lines, boxes = F.lane_shapes("strip")
    assert len(polys) == len(lines) == len(boxes) > 0
    polys, lines, boxes = F.lane_shapes("no_such_network")  # a synthetic log's network: no map
    assert polys == lines == () and boxes.shape == (0, 4)


@pytest.mark.parametrize("metrics, log, bad", [
    ('{"scenario": "s", "planner": "idm"}', b"not a zip", "log.npz"),
    ('{"scenario": "s", "planner": "idm"}', b"PK\x03\x04truncated", "log.npz"),
    ('{"planner": "idm"}', b"", "metrics.json"),
    ("[1, 2", b"", "metrics.json"),
])
def test_report_of_a_broken_run_folder_is_one_line_exit_2(tmp_path, capsys, metrics, log, bad):
    from cosim.cli import main

    (tmp_path / "metrics.json").write_text(metrics)
    (tmp_path / "log.npz").write_bytes(log)
    assert main(["report", str(tmp_path), "--no-replay"]) == 2
    err = capsys.readouterr().err.strip()
    assert str(tmp_path / bad) in err and "not what cosim run writes" in err and "\n" not in err
    assert not (tmp_path / "report.html").exists()


def test_matplotlib_is_imported_only_to_draw():
    code = "import sys, cosim.reports.run_report; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False", out.stderr
