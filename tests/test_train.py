"""Max-entropy IRL training: loss pieces, GT projection, tiny end-to-end run."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from driveirl.learning.augment import accel_rng, perturb_accel, perturb_ego
from driveirl.learning.config import ConfigError, TrainConfig
from driveirl.learning.data.split import split_of
from driveirl.learning.labels import endpoint_error, projection
from driveirl.learning.loss import focal_nll, scene_log_softmax
from driveirl.learning.samples import Split, apply_label_filter, label_filter_mask
from driveirl.learning.train import train


def test_focal_loss_hand_computed():
    logits = torch.tensor([0.0, 1.0, 2.0])
    scene = torch.zeros(3, dtype=torch.long)
    logp, mask = scene_log_softmax(logits, scene, 1)
    P = math.e ** 2 / (1 + math.e + math.e ** 2)
    assert float(logp[0, 2].exp()) == pytest.approx(P, rel=1e-6)
    loss = float(focal_nll(logp[0, 2:3], 2.0)[0])
    assert loss == pytest.approx(-(1 - P) ** 2 * math.log(P), rel=1e-6)
    assert mask.all()


def test_softmax_is_per_scene_with_padding():
    logits = torch.tensor([0.5, -1.0, 2.0, 3.0, 0.0])  # scene 0: 3 candidates, scene 1: 2
    scene = torch.tensor([0, 0, 0, 1, 1])
    logp, mask = scene_log_softmax(logits, scene, 2)
    assert logp.shape == (2, 3)
    torch.testing.assert_close(logp[0], torch.log_softmax(logits[:3], 0))
    torch.testing.assert_close(logp[1, :2], torch.log_softmax(logits[3:], 0))
    assert logp[1, 2] == float("-inf") and not mask[1, 2] and mask[1, :2].all()
    # each scene's probabilities sum to one on its own candidates
    torch.testing.assert_close(logp.exp().sum(1), torch.ones(2))
    # gradients reach only real candidates
    x = logits.clone().requires_grad_(True)
    lp, _ = scene_log_softmax(x, scene, 2)
    (-lp[0, 2] - lp[1, 0]).backward()
    assert torch.isfinite(x.grad).all()


def test_projection_picks_nearest_safe_candidate():
    T = 81
    t = np.arange(T) * 0.1
    xs = np.stack([t * v for v in (8.0, 10.0, 12.0)])  # 3 candidates at 8, 10, 12 m/s
    xy = np.stack([xs, np.zeros_like(xs)], -1)
    yaw = np.zeros((3, T))
    expert = SimpleNamespace(x=t * 10.1, y=np.zeros(T), yaw=np.zeros(T))
    gt, d, dy = projection(xy, yaw, expert, np.array([True, True, True]))
    assert gt == 1
    # the nearest one is unsafe: the nearest SAFE one wins
    gt, d, _ = projection(xy, yaw, expert, np.array([True, False, True]))
    assert gt == 2 and d[2] < d[0]
    np.testing.assert_allclose(d[1], np.mean(np.abs(0.1 * t)))
    # nothing safe: skipped
    gt, _, _ = projection(xy, yaw, expert, np.zeros(3, bool))
    assert gt == -1
    # yaw weighting: 2.5 x mean |heading difference|
    _, d0, dy0 = projection(xy, yaw + 0.2, expert, np.ones(3, bool))
    np.testing.assert_allclose(dy0 - d0, 2.5 * 0.2)


def test_split_is_deterministic_and_roughly_3_1_1():
    ids = [f"run_{i}" for i in range(2000)]
    s = [split_of(i) for i in ids]
    assert s == [split_of(i) for i in ids]
    frac = {k: s.count(k) / len(s) for k in ("train", "val", "test")}
    assert abs(frac["train"] - 0.6) < 0.04 and abs(frac["val"] - 0.2) < 0.04


def test_augmentation_noise_and_clamp():
    from driveirl.api import EgoState

    e = EgoState(t=0.0, x=10.0, y=5.0, yaw=0.3, v=0.05, a=0.0, steering=0.0)
    rng = np.random.default_rng(0)
    out = [perturb_ego(e, rng) for _ in range(2000)]
    v = np.array([o.v for o in out])
    assert v.min() >= 0.0
    c, s = math.cos(0.3), math.sin(0.3)
    lon = np.array([(o.x - 10) * c + (o.y - 5) * s for o in out])
    lat = np.array([-(o.x - 10) * s + (o.y - 5) * c for o in out])
    assert lon.std() == pytest.approx(1.2, rel=0.08) and lat.std() == pytest.approx(0.8, rel=0.08)
    assert np.std([o.yaw - 0.3 for o in out]) == pytest.approx(0.1, rel=0.08)


def _synthetic_split(l2, end, source):
    n = len(l2)
    return Split(feats={}, start=np.arange(n) * 3, count=np.full(n, 3), gt=np.zeros(n, np.int64),
                 window=np.arange(n) // 2, draw=np.arange(n) % 2, l2=np.asarray(l2, float),
                 l2_yaw=np.asarray(l2, float), tags=[()] * ((n + 1) // 2), n_windows=(n + 1) // 2,
                 end=np.asarray(end, float), source=np.asarray(source))


def test_label_filter_drops_exactly_the_samples_over_the_threshold():
    l2 = [0.2, 1.0, 2.5, 0.4, 3.0, 0.9]
    end = [0.5, 5.0, 5.01, 12.0, 1.0, 4.99]
    src = ["ngsim", "ngsim", "ngsim", "sumo_expert", "sumo_expert", "sumo_expert"]
    sp = _synthetic_split(l2, end, src)
    # endpoint bound 5 m: exactly 5.0 is kept, 5.01 and 12 are dropped
    np.testing.assert_array_equal(label_filter_mask(sp, 5.0), [1, 1, 0, 0, 1, 1])
    # average-L2 bound only
    np.testing.assert_array_equal(label_filter_mask(sp, None, 1.0), [1, 1, 0, 1, 0, 1])
    # both: a sample must pass both
    np.testing.assert_array_equal(label_filter_mask(sp, 5.0, 1.0), [1, 1, 0, 0, 0, 1])
    np.testing.assert_array_equal(label_filter_mask(sp, None, None), np.ones(6, bool))
    # only NGSIM filtered: the SUMO sample at 12 m is kept
    np.testing.assert_array_equal(label_filter_mask(sp, 5.0, sources=("ngsim",)), [1, 1, 0, 1, 1, 1])
    kept, counts = apply_label_filter(sp, 5.0)
    np.testing.assert_array_equal(kept.l2, [0.2, 1.0, 3.0, 0.9])
    np.testing.assert_array_equal(kept.start, [0, 3, 12, 15])  # rows of the kept samples
    np.testing.assert_array_equal(kept.window, [0, 0, 2, 2])
    assert counts["ngsim"]["samples"] == 3 and counts["ngsim"]["dropped"] == 1
    assert counts["sumo_expert"]["samples"] == 3 and counts["sumo_expert"]["dropped"] == 1
    assert counts["ngsim"]["end_kept_m"] == pytest.approx(2.75)
    # shards without the endpoint column cannot be filtered by it
    old = _synthetic_split(l2, [math.nan] * 6, src)
    with pytest.raises(RuntimeError, match="endpoint"):
        label_filter_mask(old, 5.0)
    assert label_filter_mask(old, None, 1.0).sum() == 4


def test_endpoint_error_of_the_label():
    T = 81
    t = np.arange(T) * 0.1
    xy = np.stack([np.stack([t * v, np.zeros(T)], -1) for v in (8.0, 10.0)])
    expert = SimpleNamespace(x=t * 10.0 + 0.3, y=np.full(T, 0.4), yaw=np.zeros(T))
    assert endpoint_error(xy, expert, 1) == pytest.approx(0.5)
    assert endpoint_error(xy, expert, 0) == pytest.approx(math.hypot(16.3, 0.4))


def test_label_filter_config_validation(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("label_max_end_m: -1\n")
    with pytest.raises(ConfigError, match="label_max_end_m"):
        TrainConfig.load(f)
    f.write_text("label_filter_sources: [waymo]\n")
    with pytest.raises(ConfigError, match="label_filter_sources"):
        TrainConfig.load(f)
    f.write_text("label_filter_sources: [ngsim]\n")
    assert TrainConfig.load(f).label_filter_sources == ("ngsim",)
    f.write_text("accel_aug_prob: 1.5\n")
    with pytest.raises(ConfigError, match="accel_aug_prob"):
        TrainConfig.load(f)
    cfg = TrainConfig.load("driveirl/learning/configs/train_cf_fix.yaml")
    assert cfg.label_max_end_m == 5.0 and cfg.label_max_l2_m is None
    assert cfg.accel_aug() == {"max_mps2": 1.0, "prob": 1.0, "kinematic": True}
    assert cfg.out == "results/cache/driveirl_cf_fix.pt"  # not the shipped model
    d = TrainConfig.load("driveirl/learning/configs/train_default.yaml")  # the shipped model's start: no label
    assert d.label_max_end_m is None and d.label_max_l2_m is None  # filter, the accel. augmentation
    assert d.accel_aug() == {"max_mps2": 1.0, "prob": 1.0, "kinematic": True}
    assert d.out == "driveirl/checkpoints/driveirl_round0.pt"
    s = TrainConfig.load("driveirl/learning/configs/train_rollout.yaml")  # + rollouts of the session-4 model
    assert s.out == "results/cache/driveirl_rollout.pt"  # not shipped
    assert s.rollout_planners() == [{"planner": "driveirl", "options": {"checkpoint": d.out}}]
    assert {k: v for k, v in s.__dict__.items() if k not in ("name", "rollout_aug", "out")} == \
        {k: v for k, v in d.__dict__.items() if k not in ("name", "rollout_aug", "out")}
    f = TrainConfig.load("driveirl/learning/configs/train_finetune.yaml")  # the shipped model: round 1's
    assert f.out == "driveirl/checkpoints/driveirl_strip.pt"  # data, from the session-4 model
    assert f.init_checkpoint == d.out and f.rollout_aug == s.rollout_aug
    assert (f.epochs, f.t0_epochs, f.lr, f.eta_min) == (7, 7, 3e-4, 1e-5)


def _scene_with_history():
    from driveirl.api import EgoState, PlannerInput
    from driveirl.learning.data.demos import ngsim_map, route_of, ngsim_log
    from driveirl.learning.data.ngsim import load_pairs

    pair = sorted(load_pairs(), key=lambda p: p.pair_id)[0]
    route = route_of(ngsim_log(pair))
    hist = tuple(EgoState(t=10.0 - 0.1 * i, x=50.0 - 6.0 * 0.1 * i, y=0.0, yaw=0.0, v=6.0,
                          a=0.3, steering=0.0, length=4.5, width=1.9) for i in range(10, 0, -1))
    ego = EgoState(t=10.0, x=50.0, y=0.0, yaw=0.0, v=6.0, a=0.3, steering=0.0, length=4.5,
                   width=1.9)
    from driveirl.api import Agents

    return PlannerInput(step=100, t=10.0, ego=ego, agents=Agents.empty(0), map=ngsim_map(),
                        route=route, ego_history=hist, agents_history=())


def test_accel_augmentation_bounded_consistent_and_deterministic():
    inp = _scene_with_history()
    A = 1.0
    offsets = []
    for j in range(300):
        out = perturb_accel(inp, accel_rng(0, "pair_x", 100, j), A)
        da = out.ego.a - inp.ego.a
        assert -A <= da <= A
        offsets.append(da)
        # the current pose / speed are untouched: candidates and label stay the same
        assert (out.ego.x, out.ego.y, out.ego.v, out.ego.yaw) == (inp.ego.x, inp.ego.y, inp.ego.v, inp.ego.yaw)
        for h0, h1 in zip(inp.ego_history, out.ego_history):
            tau = h0.t - inp.t
            assert h1.a - h0.a == pytest.approx(da)  # the same offset on the whole history
            assert h1.v == pytest.approx(max(h0.v + da * tau, 0.0))  # kinematically consistent
            assert h1.x - h0.x == pytest.approx(0.5 * da * tau ** 2)
            assert h1.t == h0.t and h1.y == h0.y
    offsets = np.array(offsets)
    assert offsets.min() < -0.8 and offsets.max() > 0.8 and abs(offsets.mean()) < 0.1
    # deterministic per seed and draw; other seeds / draws give other offsets
    a1 = perturb_accel(inp, accel_rng(0, "pair_x", 100, 1), A)
    a2 = perturb_accel(inp, accel_rng(0, "pair_x", 100, 1), A)
    assert a1 == a2
    assert perturb_accel(inp, accel_rng(1, "pair_x", 100, 1), A).ego.a != a1.ego.a
    assert perturb_accel(inp, accel_rng(0, "pair_x", 100, 0), A).ego.a != a1.ego.a
    # without kinematics only the accelerations move
    k0 = perturb_accel(inp, accel_rng(0, "pair_x", 100, 1), A, kinematic=False)
    assert k0.ego.a == a1.ego.a
    assert all(h1.v == h0.v and h1.x == h0.x for h0, h1 in zip(inp.ego_history, k0.ego_history))
    # prob 0 or A = 0: unchanged
    assert perturb_accel(inp, accel_rng(0, "pair_x", 100, 1), A, prob=0.0) is inp
    assert perturb_accel(inp, accel_rng(0, "pair_x", 100, 1), 0.0) is inp
    # prob 0.5: about half the draws are perturbed
    n = sum(perturb_accel(inp, accel_rng(0, "p", 100, j), A, prob=0.5) is not inp for j in range(400))
    assert 160 < n < 240


def _tiny(tmp_path, name):
    cfg = TrainConfig.load("driveirl/learning/configs/train_tiny.yaml")
    return TrainConfig(**{**cfg.__dict__, "cache_dir": str(tmp_path / f"cache_{name}"),
                          "out": str(tmp_path / f"{name}.pt"), "progress": False,
                          "sources": {"ngsim": {"stride_s": 4.0, "max_pairs": 6}}, "epochs": 3})


def test_tiny_training_end_to_end(tmp_path):
    from driveirl.planning.model import load_checkpoint

    cfg = _tiny(tmp_path, "a")
    r1 = train(cfg, log=lambda *a: None)
    m = r1["metrics"]
    assert len(m) == 3
    assert m[-1]["train_nll"] < m[0]["train_nll"]  # the loss falls
    assert m[-1]["val_nll"] < m[0]["val_nll"]
    # deterministic: a second run (fresh cache) gives identical losses
    r2 = train(_tiny(tmp_path, "b"), log=lambda *a: None)
    for a, b in zip(m, r2["metrics"]):
        for k in ("train_nll", "train_top1", "val_nll", "val_top1", "val_focal"):
            assert a[k] == b[k], k
    # checkpoint round trip
    model, meta = load_checkpoint(cfg.out)
    assert meta["trained"] is True
    assert meta["metrics"][-1]["val_nll"] == pytest.approx(m[-1]["val_nll"])
    assert "train_config" in meta and "data_hashes" in meta and meta["provenance"]["time_utc"]
    assert meta["feature_config"] == r1["model"].feature_cfg
    sd1, sd2 = r1["model"].state_dict(), model.state_dict()
    assert any("running_mean" in k for k in sd2)  # BatchNorm statistics travel in the state dict
    for k in sd1:
        torch.testing.assert_close(sd1[k], sd2[k])
    # cached shards are reused (no recomputation): same result again, fast
    r3 = train(TrainConfig(**{**cfg.__dict__, "epochs": 1}), log=lambda *a: None)
    assert r3["metrics"][0]["train_nll"] == m[0]["train_nll"]


def test_tiny_training_with_label_filter_and_accel_augmentation(tmp_path):
    base = _tiny(tmp_path, "fix")
    cfg = TrainConfig(**{**base.__dict__, "label_max_end_m": 5.0, "accel_aug_mps2": 1.0,
                         "epochs": 1})
    r = train(cfg, log=lambda *a: None)
    lf = r["stats"]["label_filter"]["per_source"]["ngsim"]
    assert 0 < lf["dropped"] < lf["samples"]
    assert lf["end_kept_m"] <= 5.0 < lf["end_all_m"]
    assert r["stats"]["train_samples_kept"] == lf["samples"] - lf["dropped"]
    assert r["meta"]["train_config"]["accel_aug_mps2"] == 1.0
    # the same pose draws as without the acceleration augmentation: same labels before filtering
    r0 = train(TrainConfig(**{**base.__dict__, "epochs": 1, "cache_dir": base.cache_dir + "_0"}),
               log=lambda *a: None)
    assert r0["stats"]["train_proj_l2_m"] == pytest.approx(r["stats"]["train_proj_l2_m"])
    assert r0["stats"]["val_proj_l2_m"] == pytest.approx(r["stats"]["val_proj_l2_m"])


def test_projection_by_l2_with_yaw_prefers_the_aligned_candidate():
    T = 81
    t = np.arange(T) * 0.1
    xy = np.stack([np.stack([t * 10.0, np.zeros(T)], -1), np.stack([t * 10.0 + 0.3, np.zeros(T)], -1)])
    yaw = np.stack([np.full(T, 0.2), np.zeros(T)])  # candidate 0: on the expert's path, yawed 0.2 rad
    expert = SimpleNamespace(x=t * 10.0, y=np.zeros(T), yaw=np.zeros(T))
    gt, d, dy = projection(xy, yaw, expert, np.ones(2, bool))
    assert gt == 0  # average L2: 0 vs 0.3 m
    gt_yaw, _, _ = projection(xy, yaw, expert, np.ones(2, bool), metric="l2_yaw")
    assert gt_yaw == 1  # with yaw: 0 + 2.5 * 0.2 = 0.5 vs 0.3 m
    np.testing.assert_allclose(dy, [0.5, 0.3])


def test_expert_proposal_is_the_expert_on_the_candidates_grid():
    from driveirl.api import Trajectory
    from driveirl.learning.labels import expert_proposal

    t = np.arange(101) * 0.1
    ex = Trajectory(t=100.0 + t, x=3.0 + 10.0 * t, y=np.full(101, -2.0), yaw=np.zeros(101),
                    v=np.full(101, 10.0), a=np.full(101, 0.5))
    p = expert_proposal(ex, t[:81])
    assert p.n == 1 and p.xy.shape == (1, 81, 2)
    np.testing.assert_allclose(p.xy[0, :, 0], 3.0 + 10.0 * t[:81])
    np.testing.assert_allclose(p.s[0, -1], 80.0)  # 8 s at 10 m/s
    assert p.accel[0] == pytest.approx(0.5) and np.isinf(p.radius[0])
    with pytest.raises(ValueError):
        expert_proposal(ex, np.arange(81) * 0.2)  # another step


def test_label_options_validated_and_in_the_train_cache_key_only(tmp_path):
    from driveirl.learning.cache import build_jobs

    p = tmp_path / "c.yaml"
    p.write_text("demo: expert_itself\n")
    with pytest.raises(ConfigError, match=r"c.yaml: field 'demo': expected one of"):
        TrainConfig.load(p)
    base = _tiny(tmp_path, "keys")
    keys = lambda cfg: {(j["scenario_id"], j["split"]): j["out"] for j in build_jobs(cfg, log=lambda *a: None)[0]}
    k0 = keys(base)
    for change in ({"demo": "ground_truth"}, {"label_set": "all"}, {"projection": "l2_yaw"},
                   {"augment": "high"}, {"augment": "none"}):
        k1 = keys(TrainConfig(**{**base.__dict__, **change}))
        for sid, split in k0:
            same = k0[sid, split] == k1[sid, split]
            assert same == (split != "train"), (change, split)  # val / test shards are shared
    # a feature ablation reads the base shards (the cache holds every feature)
    k2 = keys(TrainConfig(**{**base.__dict__, "features": {"enabled": ["ttc", "acc_info"]}}))
    assert k2 == k0


def test_open_loop_l2_of_the_chosen_candidate():
    from driveirl.learning.loss import evaluate

    class Fixed(torch.nn.Module):  # reward = the 'r' feature: the argmax is known
        def forward(self, feats):
            return feats["r"][:, 0, 0]

    # two samples of 3 candidates; the model picks candidate 2 of sample 0 and 0 of sample 1
    r = np.array([0.0, 1.0, 2.0, 5.0, 1.0, 0.0], np.float16).reshape(6, 1, 1)
    cand = np.array([[1, 1.5], [2, 2.5], [3, 3.5], [4, 4.5], [5, 5.5], [6, 6.5]], float)
    sp = Split(feats={"r": r}, start=np.array([0, 3]), count=np.array([3, 3]), gt=np.array([2, 1]),
               window=np.array([0, 1]), draw=np.zeros(2, np.int64), l2=np.zeros(2), l2_yaw=np.zeros(2),
               tags=[("straight", "close"), ("straight",)], n_windows=2, cand_l2=cand)
    out = evaluate(Fixed(), sp, ["r"], gamma=2.0, per_tag=True)
    assert out["top1"] == 0.5
    assert out["ol_l2_m"] == pytest.approx((3 + 4) / 2) and out["ol_l2_yaw"] == pytest.approx((3.5 + 4.5) / 2)
    assert out["ol_l2_yaw_by_tag"]["close"] == [pytest.approx(3.5), 1]
    assert out["ol_l2_yaw_by_tag"]["straight"] == [pytest.approx(4.0), 2]
    assert out["ol_l2_yaw_by_tag"]["right"][1] == 0


def test_tiny_training_with_the_loss_ablations(tmp_path):
    base = _tiny(tmp_path, "loss")
    r0 = train(TrainConfig(**{**base.__dict__, "epochs": 1}), log=lambda *a: None)
    gt = train(TrainConfig(**{**base.__dict__, "epochs": 1, "demo": "ground_truth"}), log=lambda *a: None)
    unsafe = train(TrainConfig(**{**base.__dict__, "epochs": 1, "label_set": "all"}), log=lambda *a: None)
    # GT as demo: the label is the expert itself, appended to the safe set
    assert gt["stats"]["train_proj_l2_m"] == 0.0
    assert gt["stats"]["train_candidates_mean"] == pytest.approx(r0["stats"]["train_candidates_mean"] + 1)
    # possibly unsafe demo: every candidate enters, so the label is at least as close
    assert unsafe["stats"]["train_candidates_mean"] > r0["stats"]["train_candidates_mean"]
    assert unsafe["stats"]["train_proj_l2_m"] < r0["stats"]["train_proj_l2_m"]
    # val is never modified: the same samples and labels for every variant
    for r in (gt, unsafe):
        assert r["stats"]["val_samples"] == r0["stats"]["val_samples"]
        assert r["stats"]["val_proj_l2_m"] == pytest.approx(r0["stats"]["val_proj_l2_m"])
    assert "expert's own future" in gt["meta"]["loss"]
    assert np.isfinite(r0["test"]["ol_l2_yaw"])


def test_rollout_scenes_put_the_ego_where_the_planner_drives_it():
    """Constant speed from the follower's first state: at t0 the ego is x0 + v0 t0 ahead of its
    start (log frame), its history 10 states at v0 0.1 s apart; leader and expert unchanged."""
    from driveirl.baselines.constant_speed import ConstantSpeedPlanner
    from driveirl.learning.data.demos import ngsim_log, ngsim_map, windows
    from driveirl.learning.data.ngsim import load_pairs
    from driveirl.learning.augment import rollout_scenes

    pair = sorted(load_pairs(None), key=lambda p: p.pair_id)[0]
    demos = windows(ngsim_log(pair), ngsim_map(), 3.0, source="ngsim", scenario_id=pair.pair_id)
    scenes = rollout_scenes(pair, demos, ConstantSpeedPlanner())
    v0 = max(float(pair.v_follower[0]), 0.0)
    x0 = float(pair.x_follower[0]) - float(pair.follower_length) / 2
    assert len(scenes) == len(demos) >= 2
    for d, sc in zip(demos, scenes):
        t0 = d.scene.t
        assert sc.ego.x == pytest.approx(x0 + v0 * t0, abs=1e-6)
        assert sc.ego.v == pytest.approx(v0) and sc.ego.y == pytest.approx(0.0)
        assert sc.ego.t == pytest.approx(d.scene.ego.t)
        assert len(sc.ego_history) == 10
        for i, h in enumerate(sc.ego_history):
            age = (10 - i) * 0.1
            assert h.t == pytest.approx(t0 - age) and h.x == pytest.approx(sc.ego.x - v0 * age, abs=1e-6)
        assert sc.agents is d.scene.agents and sc.agents_history is d.scene.agents_history
    # the human's own state differs from the rollout's (the point of the augmentation)
    assert any(abs(sc.ego.x - d.scene.ego.x) > 1.0 for d, sc in zip(demos, scenes))


def test_tiny_training_with_rollout_augmentation(tmp_path):
    base = _tiny(tmp_path, "ro")
    with pytest.raises(ConfigError, match="rollout_aug"):
        TrainConfig.load("driveirl/learning/configs/train_tiny.yaml", {"rollout_aug": {"options": {}}})
    cfg = TrainConfig(**{**base.__dict__, "epochs": 1, "rollout_aug": {"planner": "constant_speed"}})
    r = train(cfg, log=lambda *a: None)
    r0 = train(TrainConfig(**{**base.__dict__, "epochs": 1}), log=lambda *a: None)
    ro, st = r["stats"]["rollout"], r["stats"]
    # one more sample per NGSIM train window, counted on their own (not as more windows)
    assert ro["windows"] == st["per_source"]["ngsim"]["windows_by_split"]["train"] > 0
    assert st["per_source"] == r0["stats"]["per_source"]
    assert st["train_samples"] == r0["stats"]["train_samples"] + ro["samples"]
    assert ro["samples"] == ro["windows"] - ro["no_safe"]
    assert st["train_windows"] == r0["stats"]["train_windows"] + ro["windows"]
    assert st["val_samples"] == r0["stats"]["val_samples"]
    assert r["meta"]["data_hashes"]["rollout_aug"] == [{"planner": "constant_speed", "options": {}}]
    # constant speed drifts from the human: its labels are farther from the expert
    assert ro["proj_l2_m"] > r0["stats"]["train_proj_l2_m"]
    # a list of planners (DAgger rounds): one more sample per planner; the first one's shards reused
    two = TrainConfig(**{**cfg.__dict__, "rollout_aug": [{"planner": "constant_speed"}, {"planner": "idm"}]})
    r2 = train(two, log=lambda *a: None)
    assert r2["stats"]["rollout"]["windows"] == 2 * ro["windows"]
    assert r2["stats"]["rollout"]["shards"] == 2 * ro["shards"]
    assert r2["stats"]["train_samples"] == st["train_samples"] + r2["stats"]["rollout"]["samples"] - ro["samples"]


def test_warm_start_loads_the_checkpoint_and_checks_its_configs(tmp_path):
    import shutil

    from driveirl.learning.cache import build_jobs

    base = _tiny(tmp_path, "ws")
    fresh = train(base, log=lambda *a: None)  # 3 epochs
    # no epochs: the model is exactly the checkpoint's, BatchNorm statistics included
    r0 = train(TrainConfig(**{**base.__dict__, "epochs": 0, "init_checkpoint": base.out,
                              "out": str(tmp_path / "ws0.pt")}), log=lambda *a: None)
    for k, v in fresh["model"].state_dict().items():
        torch.testing.assert_close(r0["model"].state_dict()[k], v)
    assert r0["meta"]["data_hashes"]["init_checkpoint"]["path"] == base.out
    # one epoch from the trained weights starts below where the fresh run's first epoch was
    r1 = train(TrainConfig(**{**base.__dict__, "epochs": 1, "init_checkpoint": base.out,
                              "out": str(tmp_path / "ws1.pt")}), log=lambda *a: None)
    assert r1["metrics"][0]["train_nll"] < fresh["metrics"][0]["train_nll"]
    # another architecture cannot start from it
    with pytest.raises(ConfigError, match="init_checkpoint.*model config"):
        train(TrainConfig(**{**base.__dict__, "init_checkpoint": base.out, "model": {"embed_dim": 60}}),
              log=lambda *a: None)
    with pytest.raises(ConfigError, match="init_checkpoint"):
        TrainConfig.load("driveirl/learning/configs/train_tiny.yaml", {"init_checkpoint": 3})
    # a rollout checkpoint's shards are keyed by its content, not its path
    moved = tmp_path / "moved.pt"
    shutil.copy(base.out, moved)
    outs = [[j["out"] for j in build_jobs(TrainConfig(**{**base.__dict__, "rollout_aug": {
        "planner": "driveirl", "options": {"checkpoint": str(ck)}}}), log=lambda *a: None)[0]
        if j.get("rollout")] for ck in (base.out, moved)]
    assert outs[0] and outs[0] == outs[1]


def test_sources_of_any_name_by_kind(tmp_path):
    """A pairs source other than the vendored NGSIM names its file; its jobs read those pairs
    and keep their own source name (shards and per-source counts apart from ngsim's)."""
    from driveirl.learning.cache import build_jobs
    from driveirl.learning.data.ngsim import load_pairs, save_pairs

    f = tmp_path / "c.yaml"
    for body, match in (("sources: {hw: {}}\n", r"sources.hw': 'kind' must be one of sumo_expert, pairs"),
                        ("sources: {hw: {kind: pairs}}\n", r"sources.hw': a pairs source needs 'path'"),
                        ("sources: {hw: 3}\n", r"sources.hw': expected a mapping"),
                        ("sources: [ngsim]\n", r"field 'sources': expected a mapping")):
        f.write_text(body)
        with pytest.raises(ConfigError, match=match):
            TrainConfig.load(f)
    pairs = sorted(load_pairs(), key=lambda p: p.pair_id)[:4]
    npz = save_pairs(pairs, tmp_path / "hw" / "pairs.npz")
    f.write_text(f"sources: {{hw: {{kind: pairs, path: {npz.parent}}}}}\nlabel_filter_sources: [hw]\n")
    assert TrainConfig.load(f).label_filter_sources == ("hw",)
    base = _tiny(tmp_path, "src")
    jobs, prov = build_jobs(TrainConfig(**{**base.__dict__, "sources": {
        "ngsim": {"stride_s": 4.0, "max_pairs": 4},
        "hw": {"kind": "pairs", "path": str(npz.parent), "stride_s": 4.0}}}), log=lambda *a: None)
    by_src = {s: [j for j in jobs if j["source"] == s] for s in ("ngsim", "hw")}
    assert [j["pair_id"] for j in by_src["hw"]] == [p.pair_id for p in pairs]
    assert [j["data_sha"] for j in by_src["hw"]] == [j["data_sha"] for j in by_src["ngsim"]]  # the same data
    assert not {j["out"] for j in by_src["hw"]} & {j["out"] for j in by_src["ngsim"]}  # kept apart
    assert prov["hw"]["path"] == str(npz.parent) and len(prov["hw"]["pairs"]) == 4
