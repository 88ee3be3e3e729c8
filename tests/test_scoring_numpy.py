"""The numpy inference of the scoring network (driveirl/planning/scoring.py) against torch."""
import copy
import warnings

import numpy as np
import pytest
import torch

from driveirl.planning.features import FEATURE_NAMES, FeatureConfig
from driveirl.planning.checkpoint import ModelConfig, default_checkpoint_path
from driveirl.planning.model import load_checkpoint, save_checkpoint, untrained_model
from driveirl.planning.planner import DriveIRLPlanner
from driveirl.planning.scoring import NumpyScorer, supports

TOL = 1e-5  # against the float64 model: torch's own float32 scores are up to ~6e-6 off it


@pytest.fixture(autouse=True, scope="module")
def one_torch_thread():
    """Like the planner: torch's intra-op threads make these tiny models crawl on a busy machine."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def random_features(fcfg: FeatureConfig, P: int, seed: int = 0) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return {n: torch.randn(P, l, d, generator=g) * 3 + 1 for n, (l, d) in fcfg.shapes().items()}


def trained_looking(mcfg: ModelConfig, fcfg: FeatureConfig, seed: int = 0):
    """An untrained model with non-trivial BatchNorm statistics and head weights."""
    model = untrained_model(seed=seed, cfg=mcfg, feature_cfg=fcfg)
    g = torch.Generator().manual_seed(seed + 1)
    with torch.no_grad():
        for n in model.names:
            bn = model.norm[n].bn
            if bn is not None:
                bn.running_mean.uniform_(-1, 1, generator=g)
                bn.running_var.uniform_(0.5, 2, generator=g)
                bn.weight.uniform_(0.5, 1.5, generator=g)
                bn.bias.uniform_(-0.5, 0.5, generator=g)
        model.w.mul_(torch.linspace(0.5, 2.0, len(model.names)))
    return model


def torch_scores(model, feats) -> np.ndarray:
    with torch.inference_mode():
        return model(feats).double().numpy()


def exact_scores(model, feats) -> np.ndarray:
    """The same network in float64: the function both float32 paths round."""
    with torch.no_grad():
        return copy.deepcopy(model).double()({n: x.double() for n, x in feats.items()}).numpy()


def assert_matches(model, feats):
    """The numpy scorer is as close to the exact function as torch's float32 model is."""
    got = NumpyScorer.from_model(model)(feats)
    want = exact_scores(model, feats)
    assert got.dtype == np.float64 and got.shape == want.shape
    assert np.abs(got - want).max(initial=0.0) < TOL
    assert np.abs(torch_scores(model, feats) - want).max(initial=0.0) < TOL


@pytest.mark.skipif(default_checkpoint_path() is None, reason="no shipped checkpoint")
@pytest.mark.parametrize("P", [0, 1, 7, 150])
def test_shipped_checkpoint(P):
    model, _ = load_checkpoint(default_checkpoint_path())
    assert supports(model.cfg)
    assert_matches(model, random_features(model.feature_cfg, P, seed=P))


CONFIGS = [ModelConfig(), ModelConfig(input_norm=False), ModelConfig(attention_mask=False),
           ModelConfig(residual=False), ModelConfig(num_heads=4, lstm_hidden=12, embed_dim=96)]


@pytest.mark.parametrize("mcfg", CONFIGS, ids=lambda c: f"n{int(c.input_norm)}-m{int(c.attention_mask)}"
                         f"-r{int(c.residual)}-h{c.num_heads}")
@pytest.mark.parametrize("fcfg", [FeatureConfig(), FeatureConfig(sample_times=(1.0, 3.0)),
                                  *(FeatureConfig().without(n) for n in FEATURE_NAMES)],
                         ids=["default", "short", *(f"no_{n}" for n in FEATURE_NAMES)])
def test_untrained_variants(mcfg, fcfg):
    model = trained_looking(mcfg, fcfg)
    assert_matches(model, random_features(fcfg, 33, seed=2))
    assert_matches(model, random_features(fcfg, 1, seed=3))


@pytest.mark.parametrize("mcfg", [ModelConfig(), ModelConfig(attention_mask=False, residual=False)])
def test_float64_is_the_same_function(mcfg):
    """In float64 the rearranged weights give the float64 torch model's scores (the float32
    differences are rounding, not algebra)."""
    model = trained_looking(mcfg, FeatureConfig())
    feats = random_features(model.feature_cfg, 25, seed=6)
    got = NumpyScorer.from_model(model, np.float64)(feats)
    assert np.abs(got - exact_scores(model, feats)).max() < 1e-11


def test_rows_sharing_their_first_steps_and_identical_rows():
    """The planner's past_coupling starts with the ego's past, the same in every row (the
    numpy path computes those steps once); identical proposals score exactly the same."""
    model = trained_looking(ModelConfig(), FeatureConfig())
    feats = random_features(model.feature_cfg, 40, seed=4)
    feats["past_coupling"][:, :5] = feats["past_coupling"][:1, :5]
    assert_matches(model, feats)
    same = {n: x[:1].repeat(6, 1, 1) for n, x in feats.items()}
    assert_matches(model, same)
    assert np.unique(NumpyScorer.from_model(model)(same)).size == 1
    same["past_coupling"][3, 2] += 1.0
    assert_matches(model, same)
    r = NumpyScorer.from_model(model)(same)
    assert r[3] != r[0] and np.unique(np.delete(r, 3)).size == 1


@pytest.mark.parametrize("arch", ["monofeature_fc", "siloed_fc"])
def test_fc_ablations_fall_back_to_torch(tmp_path, arch):
    model = trained_looking(ModelConfig(), FeatureConfig())
    fc = untrained_model(cfg=ModelConfig(arch=arch))
    assert supports(model.cfg) and not supports(fc.cfg)
    with pytest.raises(ValueError, match=arch):
        NumpyScorer.from_model(fc)
    path = save_checkpoint(tmp_path / f"{arch}.pt", fc, trained=True)
    planner = DriveIRLPlanner(checkpoint=path)
    assert planner._numpy_scorer is None
    feats = random_features(fc.feature_cfg, 5)
    np.testing.assert_array_equal(planner._score(feats, None), torch_scores(fc, feats))


def test_planner_scores_with_numpy():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        planner = DriveIRLPlanner()
    assert isinstance(planner._numpy_scorer, NumpyScorer)
    feats = random_features(planner.feature_cfg, 20, seed=5)
    got = planner._score(feats, None)
    assert np.abs(got - exact_scores(planner.model, feats)).max() < TOL
    numpy_feats = {n: x.numpy() for n, x in feats.items()}  # arrays as well as tensors
    np.testing.assert_array_equal(planner._score(numpy_feats, None), got)
