"""The stress suite end to end (real SUMO in worker processes): faults become error records and
the other runs finish; a killed-then-resumed suite, 1 or 2 workers and the Ray backend all give
the same summary.json."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.suite import SuiteError, load_suite
from cosim.reports.suite_summary import load_records

TINY = "tests/suites/tiny.yaml"


def _summary(out: Path) -> str:
    return (out / "summary.json").read_text()


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("suite") / "a"
    assert main(["suite", TINY, "--out", str(out), "--workers", "2"]) == 0
    return out


def test_the_suite_writes_its_records_and_report(uninterrupted):
    recs = load_records(uninterrupted / "results.jsonl")
    assert len(recs) == 6 and all(r["status"] == "ok" for r in recs)
    assert {r["planner"] for r in recs} == {"idm", "constant_speed"}
    for name in ("summary.json", "report.md", "report.html"):
        assert (uninterrupted / name).is_file()
    s = json.loads(_summary(uninterrupted))
    assert s["totals"]["runs"] == 6 and s["totals"]["error_runs"] == 0
    # constant speed drives into the braking lead: taken over (and counted), IDM is not
    assert s["planners"]["constant_speed"]["takeovers"] >= 3 and s["planners"]["idm"]["takeovers"] == 0


def test_killed_then_resumed_on_one_worker_gives_the_same_summary(uninterrupted, tmp_path, capsys):
    out = tmp_path / "b"
    proc = subprocess.Popen([sys.executable, "-m", "cosim.cli", "suite", TINY, "--out", str(out), "--workers", "2"],
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    results = out / "results.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (results.exists() and results.read_text().count("\n") >= 2):
        time.sleep(0.1)
    # the folder is locked while its suite runs: a second one, resumed or fresh, is one line
    for argv in (["--resume"], []):
        assert main(["suite", TINY, "--out", str(out), *argv]) == 2
        err = capsys.readouterr().err.strip()
        assert f"a suite is running in this folder (pid {proc.pid})" in err and "\n" not in err, err
    os.killpg(proc.pid, signal.SIGKILL)  # the suite and its workers, mid-way
    proc.wait()
    n_before = len(load_records(results))
    assert 2 <= n_before < 6 and not (out / "summary.json").exists()
    assert main(["suite", TINY, "--out", str(out)]) == 2  # refuses to overwrite without --resume
    assert main(["suite", TINY, "--out", str(out), "--resume", "--workers", "1"]) == 0
    assert len(load_records(results)) == 6
    assert _summary(out) == _summary(uninterrupted)


def test_a_bad_compare_file_fails_before_any_run(tmp_path, capsys):
    """--compare is read first: a missing or broken file must not cost a finished suite its report."""
    bad = tmp_path / "prev.json"
    bad.write_text('{"planners": 3}')
    for prev in (bad, tmp_path / "missing.json"):
        out = tmp_path / f"out_{prev.stem}"
        assert main(["suite", TINY, "--out", str(out), "--compare", str(prev)]) == 2
        err = capsys.readouterr().err.strip()
        assert f"--compare {prev}" in err and "\n" not in err
        assert not (out / "results.jsonl").exists()


def test_the_ray_backend_gives_the_same_summary(uninterrupted, tmp_path):
    pytest.importorskip("ray")
    out = tmp_path / "ray"
    assert main(["suite", TINY, "--out", str(out), "--backend", "ray", "--workers", "2"]) == 0
    assert _summary(out) == _summary(uninterrupted)


def test_faults_are_error_records_and_the_other_runs_finish(tmp_path):
    out = tmp_path / "faults"
    assert main(["suite", "tests/suites/faults.yaml", "--out", str(out)]) == 0
    recs = {r["planner"]: r for r in load_records(out / "results.jsonl")}
    assert recs["idm"]["status"] == "ok" and recs["idm"]["metrics"]["distance_m"] > 10.0
    assert recs["raises"]["status"] == "error" and "planner exploded" in recs["raises"]["error"]
    assert recs["dies"]["status"] == "error" and "worker process died (killed by SIGKILL (signal 9))" in recs["dies"]["error"]
    assert recs["hangs"]["status"] == "error" and "timed out after 15 s" in recs["hangs"]["error"]
    assert {p: recs[p].get("error_kind") for p in recs} == {"idm": None, "raises": "planner", "dies": "infrastructure",
                                                           "hangs": "infrastructure"}
    s = json.loads(_summary(out))
    assert {e["planner"] for e in s["errors"]} == {"raises", "dies", "hangs"}
    # --resume redoes the infrastructure errors (worker died, timed out), keeps the planner's error
    assert main(["suite", "tests/suites/faults.yaml", "--out", str(out), "--fail-on-error", "--resume"]) == 1
    lines = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert sorted(r["planner"] for r in lines) == ["dies", "dies", "hangs", "hangs", "idm", "raises"]


def test_error_kinds_and_worker_deaths():
    from cosim.suite import death_message, is_retried

    assert death_message(-9) == "worker process died (killed by SIGKILL (signal 9)): SUMO or the planner crashed"
    assert "exit code 3" in death_message(3) and "killed by SIGSEGV (signal 11)" in death_message(-11)
    assert is_retried({"status": "error", "error_kind": "infrastructure"})
    assert not is_retried({"status": "error", "error_kind": "planner"}) and not is_retried({"status": "ok"})
    # records written before error kinds existed are told by their message
    assert is_retried({"status": "error", "error": "timed out after 15 s"})
    assert not is_retried({"status": "error", "error": "planner error 1 time(s), first at 5.0 s: x"})


@pytest.mark.parametrize("text, where", [
    ("name: x\nplanners: []\nfamilies: [{scenario: a.yaml, variants: 1}]\n", "field 'planners'"),
    ("name: x\nplanners: [{name: idm}]\nfamilies: [{scenario: nope.yaml, variants: 1}]\n", "field 'families.0.scenario'"),
    ("name: x\nplanners: [{name: idm}, {name: idm}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1}]\n", "labels must be unique"),
    ("name: x\nplanners: [{name: idm}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1, overrides: {duration_s: -1}}]\n", "field 'families.0'"),
    # the planners are built once before any run: a bad one is not an error record per run
    ("name: x\nplanners: [{name: idm}, {name: nosuch}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1}]\n",
     "field 'planners.1': unknown planner 'nosuch'"),
    ("name: x\nplanners: [{name: driveirl, options: {nosuch: 1}}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1}]\n",
     "field 'planners.0': planner 'driveirl': bad options"),
    ("name: x\nplanners: [{name: driveirl, options: {checkpoint: no.pt}}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1}]\n",
     "field 'planners.0': planner 'driveirl': checkpoint not found: no.pt"),
])
def test_bad_suites_are_one_line_errors(tmp_path, text, where, capsys):
    p = tmp_path / "bad.yaml"  # scenario paths fall back to the working directory
    p.write_text(text)
    with pytest.raises(SuiteError, match=where):
        load_suite(p)
    assert main(["suite", str(p), "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(p) in err


def test_bench_suite_measures_each_planner_on_its_own(tmp_path):
    from cosim.suite import bench_suite

    rows = bench_suite(TINY, [1], tmp_path)
    assert [(r["planner"], r["workers"], r["runs"], r["errors"]) for r in rows] == [("idm", 1, 3, 0), ("constant_speed", 1, 3, 0)]
    for r in rows:  # 3 runs of 10 s after the ego enters (the 5 s warmup not counted)
        assert r["sim_s"] == pytest.approx(30.0, abs=0.5) and r["speedup"] == 1.0
        assert r["per_worker"] == r["sim_s_per_wall_s"] == pytest.approx(r["sim_s"] / r["wall_s"], rel=0.02)
    assert list((tmp_path / "idm" / "w1" / "runs").glob("**/metrics.json"))  # the runs are there ...
    assert not list(tmp_path.glob("*/w1/runs/**/report.html"))  # ... without reports


def test_progress_says_the_runs_own_time_and_the_suites_elapsed_time():
    from cosim.suite import progress_line

    rec = {"run_id": "cut_in/000/idm", "status": "ok", "wall_s": 4.25}
    assert progress_line(rec, 3, 9, 61.7) == "[3/9] cut_in/000/idm ok in 4.2 s (62 s elapsed)"
    bad = dict(rec, status="error", error="timed out after 300 s")
    assert progress_line(bad, 4, 9, 70.0).endswith("error in 4.2 s (70 s elapsed) ERROR timed out after 300 s")


def test_the_console_table_has_the_reports_label_for_autonomous_km():
    from cosim.cli import suite_table
    from cosim.reports.suite_report import TAKEOVER_HEAD

    g = {"runs": 3, "error_runs": 0, "distance_km": 0.9, "autonomous_km": 0.25, "takeovers": 1,
         "takeovers_per_100km": {"value": 400.0}, "collision_rate": {"value": 0.0}, "mean_nuplan_score": 0.8}
    head, row = suite_table({"planners": {"idm": g}, "ranking": ["idm"]}).splitlines()
    cells = dict(zip([c.strip() for c in head.split("  ") if c.strip()], row.split()))
    assert "autonomous km" in TAKEOVER_HEAD and cells["autonomous km"] == "0.25"  # not distance_km (the report's "km")
    assert "km" not in cells


def test_sumo_warnings_come_out_prefixed_with_their_run(capfd):
    """libsumo writes SUMO's warnings to file descriptor 2: relayed after the run, one prefix per
    line, at most RELAYED_LINES lines and a count of the rest (real SUMO: a vehicle that must
    brake harder than it can warns of emergency braking)."""
    import libsumo as tc

    from cosim.suite import relayed_stderr
    from cosim.sumo.backend import sumo_binary

    with relayed_stderr("straight/000/idm", " in runs/straight/000/idm/sumo.log", limit=1):
        tc.start([sumo_binary(False), "-n", "networks/straight/straight.net.xml", "--no-step-log", "true"])
        try:
            tc.route.add("r", ["road_0", "road_1"])
            tc.vehicle.add("stopped", "r", departPos="80", departSpeed="0", departLane="1")
            tc.simulationStep()
            tc.vehicle.setSpeed("stopped", 0.0)
            tc.vehicle.add("late", "r", departPos="10", departSpeed="15", departLane="1")
            tc.simulationStep()
            tc.vehicle.setDecel("late", 0.5)
            tc.vehicle.setEmergencyDecel("late", 1.0)
            for _ in range(40):
                tc.simulationStep()
            os.write(2, b"a second line, written below Python as SUMO does\n")
        finally:
            tc.close()
    err = capfd.readouterr().err.splitlines()
    assert err[0].startswith("[straight/000/idm] Warning: Vehicle 'late' performs emergency braking"), err
    assert err[1:] == ["[straight/000/idm] ... and 1 more line(s) in runs/straight/000/idm/sumo.log"]


def test_a_worker_pool_outlives_a_batch_and_replaces_a_worker_that_died_between_batches():
    from cosim.suite import WorkerPool

    with WorkerPool(1) as pool:
        records = []
        pool.run([], 60.0, records.append)
        assert pool.pool == []  # no task: no worker started
        task = {"kind": "expert", "run_id": "x", "family": "f", "variant": 0, "scenario": "/nonexistent.yaml",
                "overrides": {}, "suite_seed": 0, "suite_dir": "/tmp", "cwd": "/tmp"}
        pool.run([task], 60.0, records.append)
        first = pool.pool[0]
        pool.run([task], 60.0, records.append)
        assert pool.pool[0] is first  # the same process ran the second batch
        first.proc.kill()
        first.proc.join(5)
        pool.run([task], 60.0, records.append)
        assert pool.pool[0] is not first and pool.pool[0].proc.is_alive()
    assert [r["status"] for r in records] == ["error"] * 3  # the missing file, a run error each time
    assert all(r["error_kind"] == "run" for r in records)
