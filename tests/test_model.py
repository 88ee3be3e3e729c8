"""The scoring network (driveirl/planning/model.py): size, ablation variants, determinism, checkpoints."""
import numpy as np
import pytest
import torch

from driveirl.api import Agents, EgoState, MapContext, PlannerInput, Route
from driveirl.planning.features import FEATURE_NAMES, FeatureConfig, compute_features
from driveirl.planning.checkpoint import ARCHS, ModelConfig, default_checkpoint_path
from driveirl.planning.model import (ScoringNetwork, collate_features, count_parameters, load_checkpoint,
                                     save_checkpoint, untrained_model)
from driveirl.planning.proposals import PredictedAgents, ProposalSet

PAPER_PARAMS = 88_700


def random_features(fcfg: FeatureConfig, P: int = 12, seed: int = 0) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return {n: torch.randn(P, l, d, generator=g) * 3 + 1 for n, (l, d) in fcfg.shapes().items()}


def test_parameter_count_matches_paper():
    n = count_parameters(untrained_model())
    print(f"\nbase model trainable parameters: {n} (paper ~{PAPER_PARAMS}, "
          f"{100 * (n - PAPER_PARAMS) / PAPER_PARAMS:+.1f} %)")
    assert abs(n - PAPER_PARAMS) <= 0.1 * PAPER_PARAMS
    # the arithmetic of the model.py docstring
    D = sum(d for _, d in FeatureConfig().shapes().values())
    assert D == 62
    expected = 2 * D + (80 * D + 6 * 1760) + 6 * (20 * 120 + 120) + (4 * 120 * 120 + 4 * 120) \
        + 6 * 121 + 6
    assert n == expected == 89_576


VARIANTS = [ModelConfig(arch=a) for a in ARCHS] + [
    ModelConfig(input_norm=False),
    ModelConfig(attention_mask=False),
    ModelConfig(residual=False),
    ModelConfig(arch="siloed_fc", input_norm=False),
    ModelConfig(arch="monofeature_fc", input_norm=False),
]


@pytest.mark.parametrize("drop", [None, *FEATURE_NAMES])
@pytest.mark.parametrize("mcfg", VARIANTS, ids=lambda c: f"{c.arch}-n{int(c.input_norm)}"
                         f"-m{int(c.attention_mask)}-r{int(c.residual)}")
def test_variants_build_score_and_backprop(mcfg, drop):
    fcfg = FeatureConfig() if drop is None else FeatureConfig().without(drop)
    model = ScoringNetwork(mcfg, fcfg).train()
    feats = random_features(fcfg, P=9)
    r = model(feats)
    assert r.shape == (9,) and r.dtype == torch.float32 and torch.isfinite(r).all()
    # a max-entropy IRL step: -log softmax of the "expert" proposal 0 (plus a term that is not
    # invariant to a common shift of all rewards, so that output biases get a gradient too)
    loss = -torch.log_softmax(r, 0)[0] + 0.01 * r.square().mean()
    loss.backward()
    # single-tuple features (L = 1) run one LSTM step from the zero state: W_hh is inert
    inert = {f"lstm.{n}.weight_hh_l0" for n, (L, _) in fcfg.shapes().items() if L == 1}
    for name, p in model.named_parameters():
        assert p.grad is not None and torch.isfinite(p.grad).all(), name
        assert (p.grad.abs().sum() > 0) != (name in inert), name
    with torch.no_grad():
        model.eval()
        assert model(feats).shape == (9,)


def test_eval_deterministic_and_permutation_equivariant():
    model = untrained_model(seed=1)
    feats = random_features(FeatureConfig(), P=20, seed=2)
    with torch.no_grad():
        r1, r2 = model(feats), model(feats)
        perm = torch.randperm(20, generator=torch.Generator().manual_seed(3))
        rp = model({k: v[perm] for k, v in feats.items()})
    assert torch.equal(r1, r2)
    torch.testing.assert_close(rp, r1[perm], rtol=1e-5, atol=1e-6)
    # a proposal's score does not depend on the other proposals in the batch (eval mode)
    with torch.no_grad():
        r_single = model({k: v[5:6] for k, v in feats.items()})
    torch.testing.assert_close(r_single, r1[5:6], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("mcfg", [ModelConfig(), ModelConfig(residual=False)])
def test_inference_path_equals_autograd_path(mcfg):
    """Without autograd the base model runs a reassociated attention (model.py): same values."""
    model = untrained_model(seed=4, cfg=mcfg)
    # a trained-looking state: non-trivial BatchNorm statistics and weights
    with torch.no_grad():
        for n in model.names:
            bn = model.norm[n].bn
            bn.running_mean.uniform_(-1, 1)
            bn.running_var.uniform_(0.5, 2)
        model.w.mul_(torch.linspace(0.5, 2.0, len(model.names)))
    feats = random_features(FeatureConfig(), P=30, seed=5)
    with torch.enable_grad():
        ref = model(feats).detach()
    with torch.no_grad():
        fast = model(feats)
    with torch.inference_mode():
        fast2 = model(feats)
    torch.testing.assert_close(fast, ref, rtol=1e-5, atol=2e-6)
    torch.testing.assert_close(fast2, ref, rtol=1e-5, atol=2e-6)
    # the cached weight products follow in-place updates of the weights
    with torch.no_grad():
        model.attn.in_proj_weight.mul_(1.5)
        model.head["ttc"].weight.add_(0.1)
    with torch.enable_grad():
        ref2 = model(feats).detach()
    with torch.no_grad():
        fast3 = model(feats)
    assert not torch.allclose(ref2, ref)
    torch.testing.assert_close(fast3, ref2, rtol=1e-5, atol=2e-6)


def test_stacked_scenes_score_like_separate_scenes():
    model = untrained_model(seed=6)
    a = random_features(FeatureConfig(), P=7, seed=7)
    b = random_features(FeatureConfig(), P=11, seed=8)
    both, index = collate_features([a, b])
    with torch.no_grad():
        r = model(both)
        torch.testing.assert_close(r[index == 0], model(a), rtol=1e-5, atol=1e-6)
        torch.testing.assert_close(r[index == 1], model(b), rtol=1e-5, atol=1e-6)


def test_untrained_model_is_deterministic_and_leaves_global_rng():
    torch.manual_seed(123)
    before = torch.rand(1)
    torch.manual_seed(123)
    m1 = untrained_model(seed=0)
    after = torch.rand(1)
    assert torch.equal(before, after)
    m2 = untrained_model(seed=0)
    m3 = untrained_model(seed=1)
    s1, s2, s3 = m1.state_dict(), m2.state_dict(), m3.state_dict()
    assert all(torch.equal(s1[k], s2[k]) for k in s1)
    assert not all(torch.equal(s1[k], s3[k]) for k in s1)
    assert not m1.training


@pytest.mark.parametrize("mcfg,fcfg", [
    (ModelConfig(), FeatureConfig()),
    (ModelConfig(arch="siloed_fc", input_norm=False), FeatureConfig().without("ttc")),
    (ModelConfig(arch="monofeature_fc"), FeatureConfig(sample_times=(1.0, 3.0))),
])
def test_checkpoint_round_trip(tmp_path, mcfg, fcfg):
    model = untrained_model(seed=9, cfg=mcfg, feature_cfg=fcfg)
    # move the BatchNorm statistics away from their defaults: they must round-trip too
    model.train()
    with torch.no_grad():
        model(random_features(fcfg, P=16, seed=10))
    model.eval()
    feats = random_features(fcfg, P=10, seed=11)
    with torch.no_grad():
        ref = model(feats)
    path = save_checkpoint(tmp_path / "ck" / "m.pt", model, mcfg, fcfg,
                           meta={"epoch": 3, "note": "test", "trained": False})
    loaded, meta = load_checkpoint(path)
    assert not loaded.training
    assert meta["epoch"] == 3 and meta["note"] == "test" and meta["trained"] is False
    assert meta["model_config"] == mcfg and meta["feature_config"] == fcfg
    assert loaded.cfg == mcfg and loaded.feature_cfg == fcfg
    with torch.no_grad():
        out = loaded(feats)
    assert torch.equal(out, ref)
    raw = torch.load(path, weights_only=True)
    assert set(raw) >= {"state_dict", "model_config", "feature_config", "meta", "trained"}
    save_checkpoint(tmp_path / "t.pt", model, meta={"epoch": np.int64(4), "loss": np.float32(0.5),
                                                    "curve": np.arange(3.0), "dir": tmp_path})
    _, meta2 = load_checkpoint(tmp_path / "t.pt")
    assert meta2["trained"] is True and meta2["epoch"] == 4 and meta2["curve"] == [0.0, 1.0, 2.0]
    assert meta2["dir"] == str(tmp_path)


def test_default_checkpoint_path():
    p = default_checkpoint_path()
    assert p is None or (p.is_file() and p.name == "driveirl_default.pt")


def test_scores_real_features_end_to_end():
    T, P = 81, 25
    t = np.arange(T) * 0.1
    v0 = np.linspace(0.0, 15.0, P)
    x = v0[:, None] * t
    props = ProposalSet(t=t, xy=np.stack([x, 0 * x], -1), yaw=np.zeros((P, T)),
                        v=np.repeat(v0[:, None], T, 1), a=np.zeros((P, T)), s=x,
                        accel=np.zeros(P), radius=np.full(P, np.inf))
    start = np.array([[30.0, 0.0], [10.0, 3.5]])
    vel = np.array([5.0, 8.0])
    xy = start[:, None, :] + np.stack([vel[:, None] * t, 0 * t[None].repeat(2, 0)], -1)
    pred = PredictedAgents(t=t, xy=xy, yaw=np.zeros((2, T)), v=np.repeat(vel[:, None], T, 1),
                           length=np.full(2, 4.5), width=np.full(2, 1.8),
                           kind=np.zeros(2, np.int8), valid=np.ones(2, bool))
    s = np.arange(0.0, 301.0)
    route = Route(("l",), np.stack([s - 10, 0 * s], -1), s, np.full(s.shape, 13.9))
    inp = PlannerInput(step=0, t=0.0, ego=EgoState(0.0, 0.0, 0.0, 0.0, 8.0, 0.0, 0.0),
                       agents=Agents.empty(0), map=MapContext(lanes=()), route=route)
    feats = compute_features(props, pred, inp)
    model = untrained_model()
    with torch.no_grad():
        r = model(feats)
    assert r.shape == (25,) and torch.isfinite(r).all()
    s = model.score(feats)
    assert isinstance(s, np.ndarray) and s.shape == (25,)
    np.testing.assert_allclose(s, r.numpy(), rtol=1e-6)


def test_bad_config_rejected():
    with pytest.raises(ValueError):
        ModelConfig(arch="transformer")
