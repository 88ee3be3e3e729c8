"""The cosim command line: bad input is one line on stderr and exit code 2."""
from __future__ import annotations

import subprocess
import sys

import pytest

from cosim.cli import main


def _write(tmp_path, text: str):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    return str(p)


BASE = """name: t
network: straight
duration_s: 2
warmup_s: 1
ego: {route: main, start_lane: 1}
"""


@pytest.mark.parametrize("text, needle", [
    (BASE + "bogus: 1\n", "field 'bogus': unknown key"),
    (BASE.replace("duration_s: 2", "duration_s: -1"), "field 'duration_s'"),
    (BASE + "events: [{action: {type: cut_in, gap_m: 'far'}}]\n", "field 'events.0.action.gap_m'"),
    (BASE + "events: [{action: {type: teleport}}]\n", "field 'events.0.action'"),
    (BASE + "events: [{action: {type: brake, target: nobody}}]\n", "field 'events.0.action.target'"),
    (BASE + "events: [{trigger: {type: after, event: x}, action: {type: stop}}]\n", "field 'events.0.trigger.event'"),
    (BASE + "events: [{action: {type: cut_in, gap_m: {uniform: [9, 3]}}}]\n", "field 'events.0.action.gap_m.uniform'"),
    (BASE.replace("route: main", "route: nowhere"), "unknown route 'nowhere'"),
    (BASE.replace("network: straight", "network: nosuch"), "field 'network': unknown network 'nosuch' (expected one of freeway, straight, strip"),
    (BASE.replace("network: straight", "network: ../networks/straight"), "field 'network': unknown network '../networks/straight'"),
    (BASE.replace("start_lane: 1", "start_lane: 7"), "has no lane 7"),
    ("name: [unclosed\n", "not valid YAML"),
    (BASE + "traffic: {flows: [{route: main, vehs_per_hour: 100, stop_at: nowhere}]}\n",
     "field 'traffic.flows.0.stop_at': unknown bay 'nowhere'"),
])
def test_bad_scenario_is_one_line_exit_2(tmp_path, capsys, text, needle):
    path = _write(tmp_path, text)
    assert main(["run", path, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and path in err
    assert "\n" not in err and "Traceback" not in err


@pytest.mark.parametrize("prog", ["cosim run", "cosim suite", "cosim record", "driveirl train", "driveirl experiment"])
def test_a_folder_or_binary_file_as_yaml_is_one_line(tmp_path, capsys, prog):
    from driveirl.cli import main as driveirl_main

    (tmp_path / "dir.yaml").mkdir()
    (tmp_path / "bin.yaml").write_bytes(bytes(range(128, 256)))
    tool, command = prog.split()
    for name, needle in (("dir.yaml", "is a folder, expected a YAML file"), ("bin.yaml", "not a text file")):
        argv = [command, str(tmp_path / name)] + (["--out", str(tmp_path / "o")] if tool == "cosim" else [])
        assert (main if tool == "cosim" else driveirl_main)(argv) == 2
        err = capsys.readouterr().err.strip()
        assert needle in err and name in err and "\n" not in err, err


def test_missing_file_and_bad_planner(tmp_path, capsys):
    assert main(["run", str(tmp_path / "nope.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err
    path = _write(tmp_path, BASE)
    assert main(["run", path, "--planner", "nosuch", "--out", str(tmp_path / "o")]) == 2
    assert "unknown planner 'nosuch'" in capsys.readouterr().err
    assert main(["run", path, "--planner", "idm", "--no-safety-filter", "--out", str(tmp_path / "o")]) == 2


def test_console_script_runs_a_scenario(tmp_path):
    path = _write(tmp_path, BASE)
    out = tmp_path / "run"
    res = subprocess.run([sys.executable, "-m", "cosim.cli", "run", path, "--planner", "idm", "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "nuplan_score" in res.stdout
    for name in ("metrics.json", "timing.json", "log.npz", "expert_log.npz", "report.md"):
        assert (out / name).exists(), name
    assert not (out / "INCOMPLETE").exists()  # the marker goes once the folder is complete


class Boom:
    """A planner whose constructor raises (``tests.test_cli:Boom``)."""

    def __init__(self):
        raise RuntimeError("no config here")


def test_bad_planners_and_out_fail_before_any_simulation(tmp_path, capsys):
    """A misspelt planner, a constructor that raises, a broken checkpoint or an --out that cannot
    be a folder: one line, exit 2, no run folder left behind (the expert reference not run)."""
    path = _write(tmp_path, BASE)
    rand, trunc = tmp_path / "rand.pt", tmp_path / "trunc.pt"
    rand.write_bytes(bytes(range(256)) * 8)
    from driveirl.planning.checkpoint import default_checkpoint_path

    trunc.write_bytes(default_checkpoint_path().read_bytes()[:5000])
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    cases = [
        (["--planner", "nosuch"], "unknown planner 'nosuch'"),
        (["--planner", "tests.test_cli:Boom"], "its constructor raised RuntimeError: no config here"),
        (["--planner", "driveirl", "--no-replay"], "not a readable DriveIRL checkpoint"),
    ]
    for i, (argv, needle) in enumerate(cases):
        out = tmp_path / f"o{i}"
        if i == 2:
            for ck in (rand, trunc):
                d = tmp_path / "sc.yaml"
                d.write_text(BASE + f"planner: {{name: driveirl, options: {{checkpoint: {ck}}}}}\n")
                assert main(["run", str(d), "--out", str(out)]) == 2
                err = capsys.readouterr().err.strip()
                assert needle in err and str(ck) in err and "\n" not in err, err
                assert not out.exists()
            continue
        assert main(["run", path, *argv, "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert needle in err and "\n" not in err, err
        assert not out.exists()
    for out, needle in ((a_file, "is a file, expected a folder"), (a_file / "sub", "is a file, expected a folder")):
        assert main(["run", path, "--planner", "idm", "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert needle in err and "\n" not in err, err


@pytest.mark.parametrize("text, needle", [
    ("bogus: 1\n", "field 'bogus': unknown key"),
    ("epochs: many\n", "field 'epochs': expected a number"),
    ("[1, 2\n", "not valid YAML"),
    ("lr: 1e-3\n", "field 'lr': expected a number, got '1e-3' (YAML reads it as text: write 0.001)"),
    ("batch_size: 0\n", "field 'batch_size': expected a number >= 1, got 0"),
    ("lr: 0\n", "field 'lr': expected a number > 0.0, got 0"),
    ("epochs: 2.5\n", "field 'epochs': expected an integer, got 2.5"),
    ("t0_epochs: 0\n", "field 't0_epochs': expected a number >= 1"),
])
def test_bad_training_config_is_one_line_exit_2(tmp_path, capsys, text, needle):
    from driveirl.cli import main as driveirl_main

    path = _write(tmp_path, text)
    assert driveirl_main(["train", path]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and path in err and "\n" not in err


@pytest.mark.parametrize("prog, argv, needle", [
    ("cosim", ["run", "S", "--variant", "-3"], "argument --variant: expected an integer >= 0, got '-3'"),
    ("cosim", ["run", "S", "--variant", "x"], "argument --variant: expected an integer >= 0, got 'x'"),
    ("cosim", ["suite", "S", "--workers", "0"], "argument --workers: expected an integer >= 1, got '0'"),
    ("cosim", ["bench-suite", "S", "--workers", "1", "0"], "argument --workers: expected an integer >= 1"),
    ("cosim", ["record", "S", "--workers", "-2"], "argument --workers: expected an integer >= 1"),
    ("cosim", ["calibrate-expert", "--budget", "0"], "argument --budget: expected an integer >= 1"),
    ("cosim", ["run"], "the following arguments are required: scenario"),
    ("cosim", ["run", "S", "--planner-options", "{bad"], "argument --planner-options: expected a JSON object, got '{bad'"),
    ("cosim", ["run", "S", "--planner-options", "[1]"], "argument --planner-options: expected a JSON object, got '[1]'"),
    ("cosim", ["export", "R", "--format", "xls"], "argument --format: invalid choice: 'xls'"),
    ("driveirl", ["eval-cf", "--limit", "-1"], "argument --limit: expected an integer >= 1, got '-1'"),
    ("driveirl", ["eval-cf", "--workers", "0"], "argument --workers: expected an integer >= 1"),
    ("driveirl", ["eval-cf", "--planner-options", "[1]"], "argument --planner-options: expected a JSON object, got '[1]'"),
    ("driveirl", ["eval-cf", "--planner-options", "{bad"], "argument --planner-options: expected a JSON object"),
    ("driveirl", ["train", "C", "--epochs", "-1"], "argument --epochs: expected an integer >= 0"),
    ("driveirl", ["bench", "--iters", "0"], "argument --iters: expected an integer >= 1"),
])
def test_bad_options_are_one_line_exit_2(capsys, prog, argv, needle):
    """Usage errors name the option and what was expected, on one line, before any work."""
    from driveirl.cli import main as driveirl_main

    with pytest.raises(SystemExit) as exc:
        (main if prog == "cosim" else driveirl_main)(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and err.endswith("--help)")
    assert "\n" not in err and "usage:" not in err


def test_a_variant_past_sumo_seed_range_is_a_scenario_error(tmp_path, capsys):
    """SUMO's --seed is a C int: seed + variant beyond 2**31 - 1 is refused before SUMO starts."""
    path = _write(tmp_path, BASE)
    assert main(["run", path, "--variant", str(2**31), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert path in err and "field 'seed'" in err and "2147483647" in err and "\n" not in err


def test_a_long_run_prints_its_progress_a_short_one_nothing():
    import io

    from cosim.run import ProgressLine

    out = io.StringIO()
    line = ProgressLine(every_s=0.0, stream=out)
    line(12.0, 720.0, 2)
    assert out.getvalue().startswith("  t 12 / 720 s simulated, ") and out.getvalue().endswith("x real time, 2 takeover(s)\n")
    quiet = io.StringIO()
    ProgressLine(every_s=1e9, stream=quiet)(12.0, 720.0, 2)
    assert quiet.getvalue() == ""


def test_run_help_lists_every_planner_of_the_registry(capsys):
    from driveirl.registry import BUILTIN

    with pytest.raises(SystemExit) as exc:
        main(["run", "--help"])
    assert exc.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    assert all(name in text for name in (*BUILTIN, "expert", "module:Class")) and "idm_ngsim" in text
    assert "--planner-options JSON" in text


def test_planner_options_reach_the_planner(tmp_path, capsys):
    """--planner-options goes to the planner factory: an unknown option is its one-line error
    before any simulation, a known one drives the run and is recorded in metrics.json."""
    import json

    path = _write(tmp_path, BASE + "outputs: {report: false, expert_reference: false}\n")
    assert main(["run", path, "--planner", "idm", "--planner-options", '{"nosuch": 1}', "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err.strip()
    assert "planner 'idm': bad options ['nosuch']" in err and "\n" not in err and not (tmp_path / "bad").exists()
    out = tmp_path / "ok"
    assert main(["run", path, "--planner", "idm", "--planner-options", '{"target_speed_mps": 4.0}', "--out", str(out)]) == 0
    assert json.loads((out / "metrics.json").read_text())["planner_options"] == {"target_speed_mps": 4.0}


def test_gui_without_a_display_fails_at_once(tmp_path, capsys, monkeypatch):
    """No DISPLAY / WAYLAND_DISPLAY on Linux: one line, exit 2, before SUMO or any file."""
    import time

    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    path, out = _write(tmp_path, BASE), tmp_path / "o"
    t0 = time.monotonic()
    assert main(["run", path, "--gui", "--planner", "idm", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert "--gui: no display (DISPLAY and WAYLAND_DISPLAY are unset)" in err and "xvfb-run -a" in err
    assert "\n" not in err and not out.exists() and time.monotonic() - t0 < 2.0
    from cosim.cli import check_display

    monkeypatch.setenv("WAYLAND_DISPLAY", "wayland-0")
    check_display()  # a display: no error
