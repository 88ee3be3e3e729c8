"""Reading checkpoints without torch (driveirl/planning/checkpoint.py) against torch.load."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import torch

from driveirl.api import PlannerConfigError
from driveirl.planning.checkpoint import ModelConfig, default_checkpoint_path, read_checkpoint
from driveirl.planning.features import FeatureConfig
from driveirl.planning.model import save_checkpoint, untrained_model

SHIPPED = sorted((default_checkpoint_path() or __import__("pathlib").Path("/nonexistent")).parent.glob("*.pt"))


def assert_same_as_torch(path):
    ck = read_checkpoint(path)
    want = torch.load(path, map_location="cpu", weights_only=True)
    assert list(ck.state) == list(want["state_dict"])
    for k, v in want["state_dict"].items():
        got = ck.state[k]
        assert got.dtype == v.numpy().dtype and got.shape == tuple(v.shape), k
        np.testing.assert_array_equal(got, v.numpy(), err_msg=k)
    assert ck.model_config == ModelConfig.from_dict(want["model_config"])
    assert ck.feature_config == FeatureConfig.from_dict(want["feature_config"])
    assert ck.meta == want["meta"] and ck.trained == want["trained"]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_checkpoints_read_bit_for_bit(path):
    assert_same_as_torch(path)


@pytest.mark.parametrize("mcfg", [ModelConfig(), ModelConfig(input_norm=False), ModelConfig(arch="siloed_fc")])
def test_fresh_checkpoints_read_bit_for_bit(tmp_path, mcfg):
    model = untrained_model(seed=3, cfg=mcfg, feature_cfg=FeatureConfig().without("ttc"))
    path = save_checkpoint(tmp_path / "m.pt", model, meta={"note": "x", "n": np.int64(4)}, trained=False)
    assert_same_as_torch(path)


def test_views_into_a_shared_storage(tmp_path):
    """Tensors saved as views (an offset and strides into one storage) come back as torch's."""
    base = torch.arange(24, dtype=torch.float64).reshape(4, 6)
    path = tmp_path / "views.pt"
    torch.save({"state_dict": {"t": base.t(), "row": base[2], "col": base[:, 3], "n": torch.tensor(7)},
                "model_config": {}, "feature_config": {}}, path)
    st = read_checkpoint(path).state
    np.testing.assert_array_equal(st["t"], base.t().numpy())
    np.testing.assert_array_equal(st["row"], [12, 13, 14, 15, 16, 17])
    np.testing.assert_array_equal(st["col"], [3, 9, 15, 21])
    assert st["n"].shape == () and st["n"] == 7 and st["n"].dtype == np.int64


@pytest.mark.parametrize("content", [b"", b"not a zip at all", b"PK\x03\x04 truncated"])
def test_unreadable_files_are_config_errors(tmp_path, content):
    path = tmp_path / "bad.pt"
    path.write_bytes(content)
    with pytest.raises(PlannerConfigError, match="bad.pt: not a readable DriveIRL checkpoint"):
        read_checkpoint(path)


def test_foreign_classes_are_refused(tmp_path):
    """A pickle naming any class beyond a tensor dict's is refused, never run."""
    path = tmp_path / "foreign.pt"
    torch.save({"state_dict": {}, "model_config": {}, "feature_config": {}, "x": ModelConfig()}, path)
    with pytest.raises(PlannerConfigError, match="UnpicklingError"):
        read_checkpoint(path)
    with pytest.raises(PlannerConfigError, match="is a folder"):
        read_checkpoint(tmp_path)


def test_the_planner_never_imports_torch():
    code = textwrap.dedent("""
        import sys, warnings
        warnings.simplefilter("ignore")
        from driveirl.registry import make_planner
        make_planner("driveirl")
        assert "torch" not in sys.modules, "torch imported"
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
