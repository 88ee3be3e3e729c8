"""Max-entropy IRL training: loss pieces, GT projection, tiny end-to-end run."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from driveirl.train import (TrainConfig, focal_nll, perturb_ego, projection, scene_log_softmax,
                            split_of, train)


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


def _tiny(tmp_path, name):
    cfg = TrainConfig.load("driveirl/configs/train_tiny.yaml")
    return TrainConfig(**{**cfg.__dict__, "cache_dir": str(tmp_path / f"cache_{name}"),
                          "out": str(tmp_path / f"{name}.pt"), "progress": False,
                          "sources": {"ngsim": {"stride_s": 4.0, "max_pairs": 6}}, "epochs": 3})


def test_tiny_training_end_to_end(tmp_path):
    from driveirl.model import load_checkpoint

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
