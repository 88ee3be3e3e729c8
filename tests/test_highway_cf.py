"""The synthetic highway car-following set (real SUMO) and eval-cf's speed bands."""
from __future__ import annotations

import numpy as np
import pytest

from cosim.highway_cf import V_TARGET_MPS, leader_pairs, main_highway_cf, simulate
from driveirl.evaluation.carfollow import PairResult, evaluate, speed_bands
from driveirl.learning.data.ngsim import load_pairs


def test_leaders_are_deterministic_and_in_range():
    a, b = leader_pairs(8, 3, 30.0), leader_pairs(8, 3, 30.0)
    for p, q in zip(a, b):
        assert p.pair_id == q.pair_id and np.array_equal(p.v_leader, q.v_leader)
        assert p.v_leader.min() >= 0.0 and p.v_leader.max() <= V_TARGET_MPS[1] + 1e-9
        assert np.abs(np.diff(p.v_leader)).max() / 0.1 < 6.5  # the lag bounds the acceleration
        assert np.allclose(np.diff(p.x_leader), 0.05 * (p.v_leader[1:] + p.v_leader[:-1]))
        assert p.net_gap[0] > 2.0  # the follower starts behind, 2 m + a headway
    assert not np.array_equal(a[0].v_leader, leader_pairs(1, 4, 30.0)[0].v_leader)  # the seed matters


def test_simulated_followers_are_the_expert_behind_the_leader(tmp_path):
    pairs = simulate(6, seed=1, duration_s=20.0)
    again = simulate(6, seed=1, duration_s=20.0)
    assert all(np.array_equal(p.x_follower, q.x_follower) for p, q in zip(pairs, again))
    for p in pairs:
        assert p.n == 201 and (p.net_gap > 0.0).all()  # the expert never hits its leader
        assert np.allclose(np.diff(p.x_follower), p.v_follower[1:] * 0.1, atol=1e-3)  # SUMO's Euler step
        assert p.v_follower.max() <= 29.06 + 1e-6  # the road's 65 mph
    assert np.mean([p.v_follower.mean() for p in pairs]) > 12.0  # highway speeds, not congestion

    class Args:
        pairs, seed, duration, out = 6, 1, 20.0, tmp_path / "hw"

    assert main_highway_cf(Args) == 0
    loaded = load_pairs(tmp_path / "hw")
    assert [p.pair_id for p in loaded] == [p.pair_id for p in pairs]
    assert np.allclose(loaded[0].x_follower, pairs[0].x_follower, atol=1e-2)  # float32 on disk
    s = evaluate(loaded, "idm_ngsim")
    assert s["n_pairs"] == 6 and s["collision_free_frac"] == 1.0
    assert sum(b["n_pairs"] for b in s["speed_bands"]) == 6
    Args.duration = 5.0
    assert main_highway_cf(Args) == 2  # shorter than a training window


def test_bad_output_folder_is_one_line_exit_2(tmp_path, capsys):
    from cosim.cli import main

    (tmp_path / "f").write_text("")
    assert main(["highway-cf", "--pairs", "2", "--out", str(tmp_path / "f" / "hw")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--out" in err and "is a file, expected a folder" in err


def _result(v, rmse):
    return PairResult(pair_id=f"p{v}", n_steps=10, duration_s=0.9, spacing_rmse_m=rmse, speed_rmse_mps=1.0,
                      collision_free=True, min_gap_m=1.0, first_collision_t_s=None, real_min_gap_m=1.0,
                      mean_plan_ms=None, mean_lag_m=rmse, real_mean_speed_mps=v)


def test_speed_bands_group_by_the_humans_mean_speed():
    bands = speed_bands([_result(5.0, 1.0), _result(9.99, 3.0), _result(16.0, 10.0), _result(40.0, 7.0)])
    assert [(b["band_mps"], b["n_pairs"], b["spacing_rmse_mean_m"]) for b in bands] == [
        ([0.0, 10.0], 2, pytest.approx(2.0)), ([16.0, 22.0], 1, pytest.approx(10.0)), ([22.0, None], 1, pytest.approx(7.0))]
