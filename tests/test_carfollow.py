"""`driveirl eval-cf`: closed-loop car-following replay on NGSIM pairs (no SUMO)."""
from __future__ import annotations

import argparse
import dataclasses
import json
import math

import numpy as np
import pytest

from driveirl.baselines.idm import IDMParams
from driveirl.evaluation.carfollow import (SPEED_LIMIT_MPS, add_eval_cf_parser, evaluate, replay_idm_batch, replay_pair,
                                scene)
from driveirl.learning.data.ngsim import COLUMNS, Pair, load_pairs
from driveirl.registry import make_planner
from tests.test_ngsim import write_shared_format

JSON_KEYS = {"spacing_rmse_mean_m", "speed_rmse_mean_mps", "collision_free_frac", "min_gap_m", "n_pairs",
             "planner", "per_pair", "lag_mean_m"}


def make_pair(pair_id: str, x_f, v_f, x_l, v_l, leader_length=4.5, dt=0.1) -> Pair:
    n = len(x_f)
    cols = dict(t=dt * np.arange(n), x_follower=np.asarray(x_f, float), v_follower=np.asarray(v_f, float),
                a_follower=np.gradient(np.asarray(v_f, float), dt), x_leader=np.asarray(x_l, float),
                v_leader=np.asarray(v_l, float), a_leader=np.gradient(np.asarray(v_l, float), dt),
                leader_length=np.full(n, float(leader_length)))
    return Pair(pair_id=pair_id, **cols)


def idm_equilibrium_gap(v: float, p: IDMParams, v0: float) -> float:
    s_star = p.min_gap_m + v * p.headway_s
    return s_star / math.sqrt(1.0 - (v / v0) ** p.delta)


def steady_pair(v=10.0, seconds=30.0, gap=None) -> Pair:
    n = int(round(seconds / 0.1)) + 1
    t = 0.1 * np.arange(n)
    gap = idm_equilibrium_gap(v, IDMParams(), SPEED_LIMIT_MPS) if gap is None else gap
    x_f = 100.0 + v * t
    return make_pair("steady", x_f, np.full(n, v), x_f + gap + 4.5, np.full(n, v))


def braking_pair() -> Pair:
    """Both at 15 m/s, 20 m net gap; from t = 3 s the leader brakes at 6 m/s^2 to a stop."""
    n = 201
    t = 0.1 * np.arange(n)
    v_l = np.clip(15.0 - 6.0 * np.clip(t - 3.0, 0.0, None), 0.0, None)
    x_l = 150.0 + np.concatenate([[0.0], np.cumsum(0.5 * (v_l[1:] + v_l[:-1]) * 0.1)])
    x_f = x_l[0] - 24.5 + 15.0 * t  # the human follower (its real path does not matter here)
    return make_pair("braking", x_f, np.full(n, 15.0), x_l, v_l)


def test_scene_is_a_straight_lane_covering_the_pair():
    p = steady_pair()
    origin, ctx, route = scene(p)
    assert len(ctx.lanes) == 1 and route.lane_ids == (ctx.lanes[0].id,)
    assert route.centerline[0, 0] <= p.x_follower[0] - origin - 4.5
    assert route.centerline[-1, 0] >= p.x_leader.max() - origin + 300.0
    assert np.allclose(route.centerline[:, 1], 0.0) and np.allclose(np.diff(route.s), 1.0)


def test_idm_on_a_steady_pair_is_accurate_and_collision_free():
    r = replay_pair(steady_pair(), make_planner("idm"), keep_series=True)
    assert r.collision_free and r.min_gap_m > 10.0
    assert r.spacing_rmse_m < 0.2
    assert r.speed_rmse_mps < 0.05
    assert r.x_sim[0] == pytest.approx(100.0)  # the ego starts as the real follower


def test_mean_lag_is_the_position_deficit_to_the_human():
    # the human follower (x_f) drives 2 m/s faster than the leader and closes in; the replayed
    # constant-speed follower keeps the leader's speed, so it falls behind the human linearly
    n = 101
    t = 0.1 * np.arange(n)
    x_l = 200.0 + 10.0 * t
    x_f = 150.0 + 12.0 * t
    pair = make_pair("lag", x_f, np.r_[10.0, np.full(n - 1, 12.0)], x_l, np.full(n, 10.0))
    r = replay_pair(pair, make_planner("constant_speed"), keep_series=True)
    assert np.allclose(r.x_sim, 150.0 + 10.0 * t)
    assert r.mean_lag_m == pytest.approx(np.mean(2.0 * t))
    # the sign convention: simulated minus real net gap
    sim_gap = pair.x_leader - r.x_sim - pair.leader_length
    assert r.mean_lag_m == pytest.approx(np.mean(sim_gap - pair.net_gap))
    s = evaluate([pair], "constant_speed")
    assert s["lag_mean_m"] == pytest.approx(r.mean_lag_m) and "mean_lag_m" in s["per_pair"][0]
    # the vectorised IDM path reports it too, equal to the loop
    fast = replay_idm_batch([pair], make_planner("idm"))[0]
    assert fast.mean_lag_m == pytest.approx(replay_pair(pair, make_planner("idm")).mean_lag_m, abs=1e-6)


def test_constant_speed_into_a_braking_leader_collides():
    r = replay_pair(braking_pair(), make_planner("constant_speed"))
    assert not r.collision_free
    assert r.min_gap_m < 0.0 and r.first_collision_t_s is not None and r.first_collision_t_s > 3.0
    idm = replay_pair(braking_pair(), make_planner("idm"))
    assert idm.first_collision_t_s is None or idm.first_collision_t_s > r.first_collision_t_s


def test_idm_ngsim_preset():
    p = make_planner("idm_ngsim")
    assert p.name == "idm_ngsim"
    assert (p.p.target_speed_mps, p.p.headway_s, p.p.accel_mps2, p.p.decel_mps2, p.p.min_gap_m, p.p.delta) == \
        (35.0, 1.2, 1.30, 1.5, 2.38, 4.0)
    assert make_planner("idm_ngsim", {"headway_s": 2.0}).p.headway_s == 2.0


def _short(p: Pair, n: int) -> Pair:
    return dataclasses.replace(p, **{c: getattr(p, c)[:n] for c in COLUMNS})


@pytest.mark.parametrize("name", ["idm", "idm_ngsim"])
def test_vectorised_idm_path_equals_the_planner_loop(name):
    pairs = [_short(p, 250) for p in load_pairs()[:4]] + [braking_pair()]
    planner = make_planner(name)
    fast = replay_idm_batch(pairs, planner)
    for p, f in zip(pairs, fast):
        slow = replay_pair(p, planner, keep_series=True)
        assert np.abs(slow.x_sim - f.x_sim).max() < 1e-6
        assert np.abs(slow.v_sim - f.v_sim).max() < 1e-6
        assert slow.collision_free == f.collision_free
        assert slow.spacing_rmse_m == pytest.approx(f.spacing_rmse_m, abs=1e-6)


def test_evaluate_summary_and_workers_do_not_change_results():
    pairs = [steady_pair(), braking_pair()]
    one = evaluate(pairs, "constant_speed", workers=1)
    two = evaluate(pairs, "constant_speed", workers=2)
    assert JSON_KEYS <= set(one)
    assert one["n_pairs"] == 2 and one["collision_free_frac"] == 0.5
    assert [r["spacing_rmse_m"] for r in one["per_pair"]] == [r["spacing_rmse_m"] for r in two["per_pair"]]
    assert one["min_gap_m"] == min(r["min_gap_m"] for r in one["per_pair"])


def _parse(argv):
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command", required=True)
    add_eval_cf_parser(sub)
    return ap.parse_args(argv)


def test_eval_cf_command_on_a_shared_format_folder(tmp_path, capsys):
    p = steady_pair(seconds=10.0)
    ft = {c: getattr(p, c) / (1.0 if c == "t" else 0.3048) for c in COLUMNS}
    name = "ngsim_final_I80_trajectories-0400pm-0415pm_runfinal_I80_trajectories-0400pm-0415pm_f7_l5_00001"
    folder = write_shared_format(tmp_path / "ft", {name: ft})
    out = tmp_path / "cf.json"
    args = _parse(["eval-cf", "--pairs", str(folder), "--planner", "idm", "--out", str(out)])
    assert args.func(args) == 0
    rep = json.loads(out.read_text())
    assert JSON_KEYS <= set(rep)
    assert rep["planner"] == "idm" and rep["n_pairs"] == 1 and rep["collision_free_frac"] == 1.0
    assert rep["per_pair"][0]["pair_id"] == "i80_0400pm_f7_l5"
    assert rep["spacing_rmse_mean_m"] < 0.5
    assert "spacing RMSE" in capsys.readouterr().out


def test_eval_cf_command_vendored_val_split(tmp_path):
    out = tmp_path / "cf.json"
    args = _parse(["eval-cf", "--planner", "idm_ngsim", "--split", "val", "--out", str(out)])
    assert args.func(args) == 0
    rep = json.loads(out.read_text())
    assert rep["n_pairs"] == 20 and rep["split"] == "val"
    assert rep["collision_free_frac"] == 1.0
    assert 1.0 < rep["spacing_rmse_mean_m"] < 10.0


def test_eval_cf_bad_planner_is_exit_2(capsys):
    args = _parse(["eval-cf", "--planner", "nosuch", "--limit", "1"])
    assert args.func(args) == 2
    assert "unknown planner" in capsys.readouterr().err


def test_expert_projection_gets_the_real_follower_as_its_reference():
    # the human brakes at 0.5 m/s^2 for 4 s from 10 m/s, then holds 8 m/s, far behind a 12 m/s
    # leader: "brake for 4 s, then hold" is one of the proposals, so the oracle, handed the real
    # follower's path by eval-cf, drives it within the replanning's slack (a planner without the
    # reference would not know it; a reference held at the pair's end reads as a stop: 2.3 m)
    n = 201
    t = 0.1 * np.arange(n)
    v_f = np.clip(10.0 - 0.5 * t, 8.0, None)
    x_f = 100.0 + np.concatenate([[0.0], np.cumsum(0.5 * (v_f[1:] + v_f[:-1]) * 0.1)])
    pair = make_pair("oracle", x_f, v_f, 200.0 + 12.0 * t, np.full(n, 12.0))
    r = replay_pair(pair, make_planner("expert_projection"))
    assert r.collision_free
    assert r.spacing_rmse_m < 0.5 and r.speed_rmse_mps < 0.1
    assert replay_pair(pair, make_planner("constant_speed")).spacing_rmse_m > 5.0
