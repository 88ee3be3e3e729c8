"""`cosim export`: a real short run folder's log as CSV and Parquet tables, read back without
this project's code (the csv module, pyarrow) and checked row by row against the RunLog."""
from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.cli import main
from driveirl.runlog import RunLog

pq = pytest.importorskip("pyarrow.parquet")  # the test extra has it

SCENARIO = "name: t\nnetwork: straight\nduration_s: 1.5\nwarmup_s: 15\nego: {route: main, start_lane: 1}\n" \
           "traffic: {flows: [{route: main, vehs_per_hour: 1800}]}\n" \
           "outputs: {report: false, expert_reference: false}\n"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A real DriveIRL run (it logs its proposals) on the straight road with traffic."""
    tmp = tmp_path_factory.mktemp("export")
    (tmp / "s.yaml").write_text(SCENARIO)
    assert main(["run", str(tmp / "s.yaml"), "--planner", "driveirl", "--out", str(tmp / "run")]) == 0
    return tmp / "run"


def _csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _num(cell: str) -> float:
    return float(cell) if cell else float("nan")


def test_csv_and_parquet_hold_the_log(run_dir, tmp_path, capsys):
    log = RunLog.load(run_dir / "log.npz")
    assert main(["export", str(run_dir), "--out", str(tmp_path / "c")]) == 0
    assert main(["export", str(run_dir), "--format", "parquet", "--out", str(tmp_path / "p")]) == 0
    assert "wrote ego.csv, agents.csv, plan.csv, proposals.csv, route.csv" in capsys.readouterr().out
    k, i = np.nonzero(log.agents_valid)
    plan_k, plan_j = np.nonzero(np.isfinite(log.plan_xy).all(-1))
    rows = {"ego": log.n_steps, "agents": len(k), "plan": len(plan_k), "route": len(log.route_s),
            "proposals": int(np.isfinite(log.proposals_xy).all(-1).sum())}
    assert rows["agents"] > log.n_steps and rows["proposals"] > 0  # traffic around, proposals logged
    for name, n in rows.items():
        c, p = _csv(tmp_path / "c" / f"{name}.csv"), pq.read_table(tmp_path / "p" / f"{name}.parquet")
        assert len(c) == p.num_rows == n, name
        assert list(c[0]) == p.column_names, name
    ego = _csv(tmp_path / "c" / "ego.csv")
    # CSV floats read back exactly; NaN is an empty cell
    np.testing.assert_array_equal([_num(r["x_m"]) for r in ego], log.ego_xy[:, 0])
    np.testing.assert_array_equal([_num(r["plan_ms"]) for r in ego], log.plan_ms)
    assert [r["mode"] for r in ego] == ["planner"] * log.n_steps
    ego_p = pq.read_table(tmp_path / "p" / "ego.parquet").to_pydict()
    np.testing.assert_array_equal(ego_p["v_mps"], log.ego_v)
    np.testing.assert_array_equal(ego_p["t_s"], log.t)
    agents, agents_p = _csv(tmp_path / "c" / "agents.csv"), pq.read_table(tmp_path / "p" / "agents.parquet").to_pydict()
    assert [r["agent_id"] for r in agents] == agents_p["agent_id"] == list(log.agent_names[log.agents_uid[k, i]])
    assert {r["kind"] for r in agents} == {"vehicle"}
    np.testing.assert_array_equal([float(r["y_m"]) for r in agents], log.agents_xy[k, i, 1])
    np.testing.assert_array_equal(agents_p["length_m"], log.agents_length[k, i])
    plan = _csv(tmp_path / "c" / "plan.csv")
    assert [int(r["point"]) for r in plan[:3]] == [0, 1, 2] and float(plan[1]["dt_s"]) == pytest.approx(0.1)
    np.testing.assert_array_equal([float(r["x_m"]) for r in plan], log.plan_xy[plan_k, plan_j, 0])
    props, props_p = _csv(tmp_path / "c" / "proposals.csv"), pq.read_table(tmp_path / "p" / "proposals.parquet")
    assert str(props_p.schema.field("x_m").type) == "float"  # float32, as logged
    # float32 in CSV: the shortest text of the float32, read back to the same float32
    xs = np.float32([float(r["x_m"]) for r in props])
    np.testing.assert_array_equal(xs, props_p.column("x_m").to_numpy())
    chosen = [r for r in props if r["chosen"] == "true"]
    for r in chosen:
        step = int(r["step"])
        assert int(r["proposal"]) == log.proposals_chosen[list(log.proposal_step).index(step)]
    assert {r["safe"] for r in props} <= {"true", "false"} and chosen


def test_bad_run_folders_are_one_line_exit_2(run_dir, tmp_path, capsys):
    empty, junk, cut = tmp_path / "empty", tmp_path / "junk", tmp_path / "cut"
    for d in (empty, junk, cut):
        d.mkdir()
    (junk / "log.npz").write_text("not a log\n")
    (cut / "log.npz").write_bytes((run_dir / "log.npz").read_bytes()[:4000])
    cases = [(tmp_path / "nope", f"{tmp_path / 'nope'}: not a folder"),
             (empty, f"{empty / 'log.npz'}: not found"),
             (junk, f"{junk / 'log.npz'}: not a run log (expected an .npz archive"),
             (cut, f"{cut / 'log.npz'}: not a ")]
    for folder, needle in cases:
        assert main(["export", str(folder)]) == 2
        err = capsys.readouterr().err.strip()
        assert needle in err and "\n" not in err and "Traceback" not in err, err
    assert not (empty / "export").exists()


def test_parquet_without_pyarrow_is_one_line_exit_2(run_dir, tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # import pyarrow raises ImportError
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    assert main(["export", str(run_dir), "--format", "parquet", "--out", str(tmp_path / "p")]) == 2
    err = capsys.readouterr().err.strip()
    assert "--format parquet: needs pyarrow (pip install -e '.[export]')" in err and "\n" not in err
    assert not (tmp_path / "p").exists()
