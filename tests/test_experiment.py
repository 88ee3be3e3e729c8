"""``driveirl experiment``: experiment files, the train -> closed-loop suite -> table pipeline
(real training on the tiny NGSIM config, real SUMO runs of the tiny suite), caching."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from driveirl.cli import main as driveirl_main
from driveirl.evaluation.experiment import (ExperimentError, list_experiments, load_experiment, render_table,
                                 run_experiment)

TINY = "tests/experiments/tiny.yaml"


def test_shipped_experiments_load():
    names = list_experiments()
    for n in ("baselines", "features", "augmentation", "architecture", "loss", "balancing", "per_tag", "trajectory_set_open_loop",
              "trajectory_set"):
        assert n in names
        e = load_experiment(n)
        assert e.rows and e.title
        for label, nums in e.paper.items():  # the paper's numbers line up with the columns
            assert len(nums) == len(e.paper_columns), (n, label)
    feats = load_experiment("features")
    assert len(feats.rows) == 7 and sum(r.train == {} for r in feats.rows) == 1


@pytest.mark.parametrize("text, field", [
    ("name: x\nrows: []\n", "'rows'"),
    ("name: x\nsuite: s.yaml\nrows: [{label: a, planner: {name: idm}, checkpoint: default}]\n", "'rows.0'"),
    ("name: x\nsuite: s.yaml\nrows: [{label: a, train: {}}]\n", "'train_config'"),
    ("name: x\nsuite: s.yaml\nrows: [{label: a, planner: {name: idm}, colour: red}]\n", "'rows.0.colour'"),
    ("name: x\nrows: [{label: a, planner: {name: idm}}]\n", "'suite'"),
    ("name: x\nkind: bar_chart\nrows: [{label: a, planner: {name: idm}}]\n", "'kind'"),
])
def test_bad_experiment_files_give_one_line_errors(tmp_path, capsys, text, field):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(ExperimentError, match=field):
        load_experiment(str(p))
    assert driveirl_main(["experiment", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.yaml" in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()  # nothing ran


BASE = "name: x\ntrain_config: driveirl/learning/configs/train_tiny.yaml\nsuite: tests/suites/tiny.yaml\n"


@pytest.mark.parametrize("rows, needle", [
    ("[{label: a, planner: {name: idm}}, {label: b, planner: {name: nosuch}}]", "field 'rows.1': unknown planner 'nosuch'"),
    ("[{label: a, planner: {name: idm, options: {nosuch: 1}}}]", "field 'rows.0': planner 'idm': bad options"),
    ("[{label: a, train: {batch_size: 0}}]", "field 'rows.0': driveirl/learning/configs/train_tiny.yaml: field 'batch_size'"),
    ("[{label: a, train: {}, options: {nosuch: 1}}]", "field 'rows.0': planner 'driveirl': bad options"),
    ("[{label: a, checkpoint: no.pt}]", "field 'rows.0': planner 'driveirl': checkpoint not found: no.pt"),
])
def test_bad_rows_are_one_line_errors_before_any_work(tmp_path, capsys, rows, needle):
    """A row's overrides and planner are checked before the rows before it are trained and run."""
    p = tmp_path / "bad.yaml"
    p.write_text(BASE + f"rows: {rows}\n")
    assert driveirl_main(["experiment", str(p), "--out", str(tmp_path / "o"), "--tables", str(tmp_path / "t.md")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err and str(p) in err
    assert not (tmp_path / "o").exists()


def test_unknown_experiment_names_the_known_ones(capsys):
    assert driveirl_main(["experiment", "no_such_table"]) == 2
    assert "baselines" in capsys.readouterr().err


def test_tiny_experiment_end_to_end_and_cached(tmp_path):
    logs: list[str] = []
    root, tables = tmp_path / "exp", tmp_path / "paper_tables.md"
    t = run_experiment(TINY, root, tables, log=logs.append)
    assert [r["label"] for r in t["rows"]] == ["Tiny DriveIRL", "IDM"]
    trained, idm = t["rows"]
    assert Path(trained["train"]["checkpoint"]).exists()
    assert trained["options"]["checkpoint"] == trained["train"]["checkpoint"]
    for r in t["rows"]:
        m = r["metrics"]
        assert m["runs"] == 3 and m["error_runs"] == 0
        assert 0.0 <= m["Safety"] <= 1.0 and m["L2 (w/ yaw) [m]"] >= 0.0
        assert r["eval"]["cpu_s"] > 0
    # the IDM row is IDM's own suite summary: its L2 matches the runs' records
    recs = [json.loads(line) for line in
            (Path(idm["eval"]["command"].split("--out ")[1].split()[0]) / "results.jsonl").read_text().splitlines()]
    l2 = [r["metrics"]["l2_yaw_m"] for r in recs if r.get("status") == "ok"]
    assert len(l2) == 3 and idm["metrics"]["L2 (w/ yaw) [m]"] == pytest.approx(sum(l2) / 3, rel=1e-5)
    md = tables.read_text()
    assert "Tiny experiment (tests)" in md and "| IDM |" in md and "The paper's numbers" in md
    assert (root / "tiny" / "table.json").exists()
    # a second run trains and simulates nothing: same table
    logs.clear()
    t2 = run_experiment(TINY, root, tables, log=logs.append)
    assert not any("training" in s or "evaluating" in s for s in logs), logs
    assert render_table(t2) == render_table(t)
    # an interrupted evaluation resumes, and its cost says which runs it did not time
    out = Path(idm["eval"]["command"].split("--out ")[1].split()[0])
    (out / "summary.json").unlink()
    (out / "cost.json").unlink()
    (out / "results.jsonl").write_text((out / "results.jsonl").read_text().splitlines(keepends=True)[0])
    t3 = run_experiment(TINY, root, tables, log=logs.append)
    assert t3["rows"][1]["eval"]["resumed_runs"] == 1 and t3["rows"][1]["metrics"] == idm["metrics"]
    assert "1 run of an interrupted earlier pass not counted" in render_table(t3)


def test_per_tag_and_trajectory_set_tables_from_the_test_split(tmp_path):
    root = tmp_path / "exp"
    for kind in ("per_tag", "trajectory_set"):
        p = tmp_path / f"{kind}.yaml"
        p.write_text(f"name: t_{kind}\nkind: {kind}\ntitle: {kind}\ntrain_config: driveirl/learning/configs/train_tiny.yaml\n"
                     "rows: [{label: Tiny, train: {epochs: 1}}]\n")
        t = run_experiment(str(p), root, tmp_path / "tables.md", log=lambda *a: None)
        test = t["rows"][0]["train"]["test"]
        md = render_table(t)
        if kind == "per_tag":
            by = test["ol_l2_yaw_by_tag"]
            assert by["all"][0] == pytest.approx(test["ol_l2_yaw"])
            assert f"| (test samples) | {by['all'][1]} |" in md
        else:  # no choice beats the projection (the least average L2 of the safe set; float16 cache)
            assert test["ol_l2_m"] >= t["rows"][0]["train"]["test_proj_l2_m"] - 0.01
            assert f"| Tiny | {test['ol_l2_yaw']:.3f} |" in md
    assert len(list((root / "models").glob("*.pt"))) == 1  # both tables share the trained row
