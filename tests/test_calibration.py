"""Calibration of the SUMO expert on NGSIM pairs (integration tests with libsumo, kept short)."""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from cosim.calibration import (DEFAULT_BOUNDS, EXPERT_PARAMS_PATH, Objective, calibrate, parse_param_bounds,
                               road_length_m, simulate_pairs, split_parts, start_value, subsample)
from driveirl.learning.data.ngsim import COLUMNS, load_pairs, select_split
from driveirl.learning.data.split import split_of


def _short(p, n):
    return dataclasses.replace(p, **{c: getattr(p, c)[:n] for c in COLUMNS})


@pytest.fixture(scope="module")
def short_pairs():
    pairs = load_pairs()
    return [_short(pairs[0], 150), _short(pairs[3], 120)]


def test_one_pair_runs_finite_no_teleport_and_exact_leader(short_pairs):
    p = short_pairs[0]
    r = simulate_pairs([p])
    (run,) = r.runs
    assert np.isfinite(run.spacing_rmse_m) and np.isfinite(run.speed_rmse_mps)
    assert np.isfinite(run.x_follower).all() and len(run.x_follower) == p.n
    assert r.teleports == 0
    assert run.max_jump_m < 1e-6  # every step moved by exactly speed x dt: never teleported
    assert np.all(np.diff(run.x_follower) >= -1e-9)
    assert np.abs(run.x_leader - p.x_leader).max() < 0.1  # the replay matches the data
    assert run.x_follower[0] == pytest.approx(p.x_follower[0], abs=1e-6)  # starts as the human
    assert run.v_follower[0] == pytest.approx(p.v_follower[0], abs=1e-3)


def test_pairs_in_one_simulation_do_not_interact(short_pairs):
    # without EIDM's random estimation errors a pair runs the same alone or with others (with
    # them, the vehicles share SUMO's random streams, so only the noise realization differs)
    quiet = {"sigmaleader": 0.0, "sigmagap": 0.0, "sigmaerror": 0.0}
    both = simulate_pairs(short_pairs, quiet)
    alone = [simulate_pairs([p], quiet).runs[0] for p in short_pairs]
    for a, b in zip(both.runs, alone):
        assert a.pair_id == b.pair_id
        assert np.allclose(a.x_follower, b.x_follower, atol=1e-9)


def test_objective_is_deterministic_and_reacts_to_parameters(short_pairs):
    obj = Objective(["tau", "minGap"], short_pairs)
    x = [start_value("tau"), start_value("minGap")]
    f1, f2 = obj(x), obj(x)
    assert f1 == f2 and np.isfinite(f1)
    assert obj([2.4, 4.5]) != f1


def _renamed_pairs(short_pairs, want=(("train", 4), ("val", 1), ("test", 1))):
    """Copies of the short pairs renamed so that the shared split gives ``want`` of each part."""
    need, out, k = dict(want), [], 0
    while any(need.values()):
        p = short_pairs[k % len(short_pairs)]
        q = dataclasses.replace(p, pair_id=f"{p.pair_id}_{k}")
        part = split_of(q.pair_id, 0)
        if need.get(part, 0) > 0:
            need[part] -= 1
            out.append(q)
        k += 1
    return out


def test_tiny_calibration_never_gets_worse_than_the_start(short_pairs):
    pairs = _renamed_pairs(short_pairs)
    rec = calibrate(pairs, {"tau": DEFAULT_BOUNDS["tau"], "minGap": DEFAULT_BOUNDS["minGap"]}, budget=16,
                    workers=1, polish_budget=6, log=lambda *_: None)
    assert set(rec["vtype"]) == {"tau", "minGap"}
    assert rec["search"]["fitted"]["spacing_rmse_mean_m"] <= rec["search"]["start"]["spacing_rmse_mean_m"] + 1e-9
    assert rec["train"]["fitted"]["teleports"] == 0
    # the search sees only the shared split's train part; val and test are held out and reported
    assert {p.pair_id for p in pairs if split_of(p.pair_id, 0) == "train"} == set(rec["pairs"]["train"])
    assert set(rec["pairs"]["search"]) <= set(rec["pairs"]["train"])
    assert len(rec["pairs"]["val"]) == 1 and len(rec["pairs"]["test"]) == 1
    assert rec["val"]["fitted"]["n_pairs"] == 1 and rec["test"]["fitted"]["n_pairs"] == 1
    assert rec["split"]["fit"] == "train" and rec["split"]["seed"] == 0
    assert set(rec) >= {"vtype", "start_vtype", "bounds", "train", "val", "search", "pairs", "split",
                        "optimizer", "sumo", "timing_s"}
    json.dumps(rec)  # JSON-ready


def test_split_is_the_shared_one():
    pairs = load_pairs()
    parts = split_parts(pairs)
    assert {k: len(v) for k, v in parts.items()} == {"train": 56, "val": 22, "test": 22}
    for k, v in parts.items():  # the trainer's and eval-cf's irl-* parts, pair for pair
        assert [p.pair_id for p in v] == [p.pair_id for p in select_split(pairs, f"irl-{k}")]


def test_no_training_pair_is_an_error(short_pairs):
    pairs = [q for q in _renamed_pairs(short_pairs, (("val", 1), ("test", 1)))]
    with pytest.raises(ValueError, match="no training pairs"):
        calibrate(pairs, {"tau": DEFAULT_BOUNDS["tau"]}, budget=4, workers=1, polish_budget=0, log=lambda *_: None)


def test_helpers():
    pairs = load_pairs()
    assert road_length_m(pairs) >= 500
    sub = subsample(pairs, 10)
    assert len(sub) == 10 and sub == subsample(list(reversed(pairs)), 10)[::-1]
    assert parse_param_bounds(["tau", "jerkmax:1:6"]) == {"tau": DEFAULT_BOUNDS["tau"], "jerkmax": (1.0, 6.0)}
    with pytest.raises(ValueError):
        parse_param_bounds(["tau:3:1"])


def test_the_harness_uses_the_fitted_parameters():
    from cosim.sumo import backend

    if not EXPERT_PARAMS_PATH.exists():
        assert backend.EXPERT_VTYPE == backend.EXPERT_VTYPE_DEFAULTS
        return
    fitted = json.loads(EXPERT_PARAMS_PATH.read_text())["vtype"]
    for k, v in fitted.items():
        assert float(backend.EXPERT_VTYPE[k]) == pytest.approx(v)
    for k, v in backend.EXPERT_VTYPE_DEFAULTS.items():
        if k not in fitted:
            assert backend.EXPERT_VTYPE[k] == v
