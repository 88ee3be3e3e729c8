"""`cosim search`: the objective, the dedupe and the search space on synthetic input (pure logic),
then real searches (SUMO in worker processes) on a short test scenario: a fixed seed is
deterministic, a resumed search (after a kill mid-batch, or with a larger budget) gives the same
search.json, and a found scenario reproduces its failure under `cosim run`."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from cosim.cli import main
from cosim.metrics import EXPERT_METRICS
from cosim.search.dedupe import dedupe, distance
from cosim.search.objective import MARGINS, OBJECTIVES, evaluate
from cosim.search.search import SearchError, make_config, run_search, trial_records
from cosim.search.space import fixed_tree, space_of

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = str(ROOT / "tests/scenarios/search_cut_in.yaml")  # 9 s on the straight road, 3 parameters
PLAIN = str(ROOT / "tests/scenarios/straight_follow.yaml")  # no randomizable parameter
# constant speed fails the short cut-ins; startup 2 so that the second batch is TPE's model
SEARCH = dict(planner="constant_speed", budget=4, seed=1, workers=2, startup_trials=2, progress=False)


# ---- pure logic ---------------------------------------------------------------------------
def _rec(takeovers=(), **metrics) -> dict:
    return {"metrics": metrics, "takeovers": [{"reason": r} for r in takeovers]}


def test_the_objective_is_a_margin_and_failures_are_below_every_pass():
    ok = evaluate("min_ttc", _rec(min_ttc_s=1.5))
    assert (ok.value, ok.failed, ok.reason) == (1.5, False, None)
    assert evaluate("min_ttc", _rec(min_ttc_s=None)).value == 3.0  # no TTC event: the horizon
    bad = evaluate("min_ttc", _rec(["ttc", "gap"], min_ttc_s=0.9))
    assert (bad.failed, bad.reason, bad.margin) == (True, "ttc", 0.9) and bad.value == pytest.approx(0.9 - 4.0)
    assert evaluate("min_gap", _rec(min_gap_m=None)).value == 100.0
    assert evaluate("max_decel", _rec(comfort_min_lon_accel=-6.0)).value == -6.0
    assert evaluate("max_decel", _rec(comfort_min_lon_accel=0.4)).value == 0.0  # never braked
    assert evaluate("nuplan", _rec(nuplan_score=0.8)).value == 0.8
    coll = evaluate("takeover", _rec(collision=True, min_ttc_s=0.0))  # monitor off: the collision alone fails
    assert (coll.failed, coll.reason, coll.value) == (True, "collision", -4.0)
    assert evaluate("takeover", _rec(min_ttc_s=2.0)).value == 2.0
    nothing = evaluate("takeover", {"status": "error", "error": "worker process died"})
    assert nothing.value is None and not nothing.failed
    # the mildest failure is below the worst pass, for every objective
    extremes = dict(min_ttc_s=3.0, min_gap_m=100.0, comfort_min_lon_accel=0.0, nuplan_score=1.0)
    worst = dict(min_ttc_s=0.0, min_gap_m=0.0, comfort_min_lon_accel=-20.0, nuplan_score=0.0)
    for obj in OBJECTIVES:
        assert evaluate(obj, _rec(["stall"], **extremes)).value < evaluate(obj, _rec(**worst)).value, obj
        assert MARGINS[obj][0] <= evaluate(obj, _rec(**worst)).value


TREE = {"name": "t", "a": {"uniform": [0.0, 10.0], "default": 5.0},
        "events": [{"action": {"side": {"choice": ["left", {"lane": 2}]}, "d": {"normal": {"mean": 5, "std": 1, "low": 3, "high": 8}}}}]}


def test_the_space_reads_every_distribution_and_fixes_the_values():
    space = space_of(TREE)
    assert space.names == ["a", "events.0.action.side", "events.0.action.d"]
    assert [(p.kind, p.low, p.high) for p in space.params if not p.categorical] == [("uniform", 0, 10), ("normal", 3, 8)]
    dists = space.optuna_distributions()
    assert dists["events.0.action.side"].choices == (0, 1) and (dists["events.0.action.d"].low, dists["events.0.action.d"].high) == (3, 8)
    values = space.decode({"a": 1.23456, "events.0.action.side": 1, "events.0.action.d": 7.0})
    assert values == {"a": 1.235, "events.0.action.side": {"lane": 2}, "events.0.action.d": 7.0}
    fixed = fixed_tree(TREE, space, values)
    assert fixed["a"] == 1.235 and fixed["events"][0]["action"] == {"side": {"lane": 2}, "d": 7.0} and fixed["name"] == "t"
    assert TREE["a"]["uniform"] == [0.0, 10.0]  # the original is untouched
    with pytest.raises(ValueError, match="no randomizable parameter"):
        space_of({"name": "plain", "x": 1}, "plain.yaml")


def test_dedupe_groups_by_reason_and_normalised_distance():
    space = space_of({"x": {"uniform": [0.0, 10.0]}, "c": {"choice": ["a", "b"]}})
    p = lambda x, c="a": {"x": x, "c": c}  # noqa: E731
    assert distance(space, p(1.0), p(1.5)) == pytest.approx(0.05)
    assert distance(space, p(1.0), p(1.0, "b")) == 1.0
    groups = dedupe(space, [(4, "ttc", p(2.2)), (0, "ttc", p(1.0)), (1, "ttc", p(1.5)), (2, "ttc", p(1.5, "b")),
                            (3, "collision", p(1.0)), (5, "ttc", p(1.9))])
    # 1 and 5 are within 0.1 of the representative 0; 4 is 0.07 from 1 but 0.12 from 0: no chaining
    assert [(g.id, g.reason, g.members) for g in groups] == [
        ("t0000", "ttc", (0, 1, 5)), ("t0002", "ttc", (2,)), ("t0003", "collision", (3,)), ("t0004", "ttc", (4,))]
    assert len(dedupe(space, [(0, "ttc", p(1.0)), (1, "ttc", p(1.5))], threshold=0.01)) == 2


# ---- bad input ------------------------------------------------------------------------------
@pytest.mark.parametrize("argv, needle", [
    (["--objective", "nope"], "--objective"), (["--sampler", "nope"], "--sampler"), (["--budget", "0"], "--budget"),
])
def test_bad_options_are_one_line_exit_2(tmp_path, capsys, argv, needle):
    args = ["search", SCENARIO, "--planner", "constant_speed", "--budget", "2", *argv, "--out", str(tmp_path / "o")]
    with pytest.raises(SystemExit) as exc:
        main(args)
    err = capsys.readouterr().err.strip()
    assert exc.value.code == 2 and needle in err and "\n" not in err and "Traceback" not in err, err
    assert not (tmp_path / "o").exists()


def test_bad_search_input_is_one_line_exit_2(tmp_path, capsys):
    cases = [
        ([PLAIN], f"{PLAIN}: no randomizable parameter"),
        ([SCENARIO, "--planner", "nosuch"], "unknown planner 'nosuch'"),
        ([SCENARIO, "--planner", "expert"], "--planner expert"),
        ([SCENARIO, "--against", str(tmp_path)], f"--against {tmp_path}: no search.json"),
    ]
    for argv, needle in cases:
        assert main(["search", *argv, "--budget", "2", "--out", str(tmp_path / "o")]) == 2
        err = capsys.readouterr().err.strip()
        assert needle in err and "\n" not in err, err
        assert not (tmp_path / "o").exists()  # nothing ran
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "notes.txt").write_text("x")
    assert main(["search", SCENARIO, "--planner", "idm", "--budget", "2", "--out", str(tmp_path / "full")]) == 2
    assert "is not empty (notes.txt); pass --resume" in capsys.readouterr().err
    from cosim.suite import FolderLock

    held = FolderLock(tmp_path / "held")  # as a running search or suite holds its folder
    assert main(["search", SCENARIO, "--planner", "idm", "--budget", "2", "--out", str(tmp_path / "held")]) == 2
    assert "a search or suite is running in this folder (pid" in capsys.readouterr().err
    held.release()
    for kw in (dict(objective="nope"), dict(sampler="nope"), dict(budget=0)):
        with pytest.raises(SearchError):
            run_search(SCENARIO, **{**dict(budget=2, planner="idm", out=tmp_path / "api"), **kw})


def test_the_command_line_offers_every_objective_and_sampler():
    from cosim.search import cli, search
    from cosim.search.objective import OBJECTIVES

    assert cli.OBJECTIVE_CHOICES == OBJECTIVES and cli.SAMPLER_CHOICES == search.SAMPLERS


def test_cmaes_without_its_package_is_one_line(monkeypatch, tmp_path, capsys):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "cmaes" else real(name, *a))
    assert main(["search", SCENARIO, "--sampler", "cmaes", "--budget", "2", "--out", str(tmp_path / "o")]) == 2
    assert "--sampler cmaes needs the cmaes package: pip install cmaes" in capsys.readouterr().err


# ---- real searches ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def searched(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("search") / "a"
    run_search(SCENARIO, out=out, **SEARCH)
    return out


def _json(out: Path) -> str:
    return (out / "search.json").read_text()


def test_a_search_records_its_trials_and_writes_its_summary_and_report(searched):
    recs = trial_records(searched / "results.jsonl")
    assert [r["trial"] for r in recs] == [0, 1, 2, 3] and [r["batch_start"] for r in recs] == [0, 0, 2, 2]
    for r in recs:
        assert r["status"] == "ok" and set(r["params"]) == {"events.0.action.side", "events.0.action.gap_m",
                                                           "events.0.action.rel_speed_mps"}
        assert r["value"] is not None and "min_ttc_s" in r["metrics"] and isinstance(r["takeover_reasons"], dict)
        assert r["failed"] == bool(r["takeovers"] or r["metrics"]["collision"])
    s = json.loads(_json(searched))
    assert s["trials"] == 4 and s["failures"] == sum(r["failed"] for r in recs) >= 1
    assert s["failure_curve"][-1] == s["failures"] and s["distinct_curve"][-1] == s["distinct_failures"] >= 1
    assert s["best"]["value"] == min(r["value"] for r in recs)
    for f in s["failed_trials"]:
        assert (searched / f["yaml"]).is_file()
    for name in ("report.md", "report.html", "failures.png", "params.png", "search.yaml"):
        assert (searched / name).is_file()
    assert "found/t" in (searched / "report.md").read_text()


def test_a_fixed_seed_gives_the_same_search(searched, tmp_path):
    run_search(SCENARIO, out=tmp_path / "b", **SEARCH)
    assert _json(tmp_path / "b") == _json(searched)


def test_a_found_scenario_reproduces_its_failure_under_cosim_run(searched, tmp_path):
    s = json.loads(_json(searched))
    d = s["distinct"][0]
    rec = next(r for r in trial_records(searched / "results.jsonl") if r["trial"] == d["trial"])
    found = searched / d["yaml"]
    assert yaml.safe_load(found.read_text())["events"][0]["action"]["gap_m"] == rec["params"]["events.0.action.gap_m"]
    assert main(["run", str(found), "--planner", "constant_speed", "--out", str(tmp_path / "run"), "--no-replay"]) == 0
    metrics = json.loads((tmp_path / "run" / "metrics.json").read_text())
    assert metrics["takeovers"] == rec["takeovers"] and metrics["takeovers"][0]["reason"] == d["reason"]
    # the search ran no expert reference (the takeover objective does not need it): the rest is the same
    same = [k for k in rec["metrics"] if k not in EXPERT_METRICS]
    assert rec["metrics"]["l2_yaw_m"] is None and metrics["l2_yaw_m"] is not None
    assert {k: metrics[k] for k in same} == {k: rec["metrics"][k] for k in same}


def test_resumed_searches_give_the_same_summary(searched, tmp_path):
    # killed mid-batch: batch 0 and one trial of batch 1 recorded, the next line cut off
    killed = tmp_path / "killed"
    shutil.copytree(searched, killed)
    for name in ("search.json", "found", "report.md"):
        shutil.rmtree(killed / name) if (killed / name).is_dir() else (killed / name).unlink()
    lines = (killed / "results.jsonl").read_text().splitlines(keepends=True)
    (killed / "results.jsonl").write_text("".join(lines[:3]) + lines[3][:200])
    with pytest.warns(UserWarning, match="cut-off record"):
        run_search(SCENARIO, out=killed, resume=True, **SEARCH)
    assert _json(killed) == _json(searched)
    # a budget of 2, then resumed to 4
    grown = tmp_path / "grown"
    run_search(SCENARIO, out=grown, **{**SEARCH, "budget": 2})
    assert json.loads(_json(grown))["trials"] == 2
    with pytest.raises(SearchError, match="is not empty"):
        run_search(SCENARIO, out=grown, **SEARCH)
    with pytest.raises(SearchError, match="another seed"):
        run_search(SCENARIO, out=grown, resume=True, **{**SEARCH, "seed": 2})
    run_search(SCENARIO, out=grown, resume=True, **SEARCH)
    assert _json(grown) == _json(searched)


@pytest.mark.parametrize("objective,planner,expert", [("takeover", "constant_speed", False), ("min_gap", "idm", False),
                                                       ("nuplan", "constant_speed", True),
                                                       ("takeover", "expert_projection", True)])
def test_a_trial_runs_the_expert_only_where_the_objective_or_planner_needs_it(objective, planner, expert):
    cfg, _ = make_config(SCENARIO, planner, None, objective, "random", 0)
    assert cfg.expert_reference is expert


def test_promote_writes_each_distinct_failure_once_as_a_fixed_scenario(searched, tmp_path, monkeypatch):
    from cosim.scenarios.schema import load_scenario
    from cosim.scenarios.variation import distributions
    from cosim.search.regressions import promote

    monkeypatch.chdir(ROOT)
    s = json.loads(_json(searched))
    files = promote(searched, tmp_path / "regressions")
    assert [f.name for f in files] == [f"search_cut_in_tpe{SEARCH['seed']}_{d['id']}_{d['reason']}.yaml" for d in s["distinct"]]
    for f, d in zip(files, s["distinct"]):
        text = f.read_text()
        assert str(ROOT) not in text and "tests/scenarios/search_cut_in.yaml" in text
        assert distributions(yaml.safe_load(text)) == [] and load_scenario(f).duration_s > 0
        assert text.endswith((searched / d["yaml"]).read_text().split("\n", 3)[-1])
    assert promote(searched, tmp_path / "regressions") == files  # again: the same files, kept
