"""The scoring network's checkpoint file: its architecture switches and reading it without torch.

A checkpoint is what ``model.save_checkpoint`` writes with ``torch.save``: a dict of the
``state_dict`` (name -> tensor), ``model_config`` and ``feature_config`` (plain dicts), ``meta``
and ``trained``. The planner needs only numpy arrays from it, and importing torch costs 1.4-3 s
of a run's start-up, so :func:`read_checkpoint` reads torch's zip format itself: ``data.pkl``
unpickled with a restricted unpickler that knows only what a tensor dict needs (tensor rebuild,
typed storages, OrderedDict; anything else is refused, like ``torch.load(weights_only=True)``),
each storage a ``data/<key>`` member read with ``np.frombuffer``. Same arrays, bit for bit, as
``torch.load`` (a test). Training and the non-base architectures still load through torch
(``model.load_checkpoint``).
"""
from __future__ import annotations

import collections
import io
import pickle
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from driveirl.api import PlannerConfigError
from driveirl.planning.features import FeatureConfig

ARCHS = ("base", "monofeature_fc", "siloed_fc")
CHECKPOINT_FORMAT = 1
BN_EPS = 1e-5  # torch.nn.BatchNorm1d's default eps, which ScoringNetwork's BatchNorms use


@dataclass(frozen=True)
class ModelConfig:
    """Architecture switches; the features themselves come from ``FeatureConfig``."""

    arch: str = "base"  # "base" | "monofeature_fc" | "siloed_fc"
    input_norm: bool = True  # per-feature BatchNorm1d on the inputs
    attention_mask: bool = True  # zero-masking of the queries (position encoding)
    lstm_hidden: int = 20
    embed_dim: int = 120
    num_heads: int = 2
    residual: bool = True  # z_i = e_i + attention_i
    mono_hidden: tuple[int, ...] = (256, 112)
    silo_hidden: int = 64

    def __post_init__(self):
        if self.arch not in ARCHS:
            raise ValueError(f"arch must be one of {ARCHS}, got {self.arch!r}")
        object.__setattr__(self, "mono_hidden", tuple(int(h) for h in self.mono_hidden))

    def to_dict(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}

    @staticmethod
    def from_dict(d: dict) -> "ModelConfig":
        return ModelConfig(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in d.items()})


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint's content as numpy: ``state`` (parameter name -> array, torch's dtypes)."""

    state: dict[str, np.ndarray]
    model_config: ModelConfig
    feature_config: FeatureConfig
    meta: dict
    trained: bool


_STORAGE_DTYPES = {
    "FloatStorage": np.float32, "DoubleStorage": np.float64, "HalfStorage": np.float16,
    "LongStorage": np.int64, "IntStorage": np.int32, "ShortStorage": np.int16,
    "CharStorage": np.int8, "ByteStorage": np.uint8, "BoolStorage": np.bool_,
}


class _StorageType:
    """Stands for ``torch.<X>Storage`` in the pickle: only its dtype is needed."""

    def __init__(self, name: str):
        self.dtype = np.dtype(_STORAGE_DTYPES[name])


def _rebuild_tensor(storage: np.ndarray, offset: int, size, stride, *_ignored) -> np.ndarray:
    """``torch._utils._rebuild_tensor_v2``: a view of the storage (offsets and strides in
    elements), copied so it owns its memory."""
    item = storage.itemsize
    view = np.lib.stride_tricks.as_strided(storage[offset:], shape=tuple(size),
                                           strides=tuple(s * item for s in stride))
    return np.array(view)


class _TensorUnpickler(pickle.Unpickler):
    """Unpickles a ``torch.save`` dict of tensors into numpy arrays; refuses other classes."""

    def __init__(self, data: bytes, archive: zipfile.ZipFile, root: str):
        super().__init__(io.BytesIO(data))
        self.archive, self.root = archive, root

    def find_class(self, module: str, name: str):
        if (module, name) == ("torch._utils", "_rebuild_tensor_v2"):
            return _rebuild_tensor
        if module == "torch" and name in _STORAGE_DTYPES:
            return _StorageType(name)
        if (module, name) == ("collections", "OrderedDict"):
            return collections.OrderedDict
        raise pickle.UnpicklingError(f"{module}.{name} is not part of a tensor checkpoint")

    def persistent_load(self, pid):
        kind, storage_type, key, _location, numel = pid
        if kind != "storage" or not isinstance(storage_type, _StorageType):
            raise pickle.UnpicklingError(f"unknown persistent id {kind!r}")
        raw = self.archive.read(f"{self.root}/data/{key}")
        return np.frombuffer(raw, storage_type.dtype, count=int(numel))


def _read_torch_zip(path: Path) -> dict:
    with zipfile.ZipFile(path) as archive:
        pkl = [n for n in archive.namelist() if n.endswith("/data.pkl") and n.count("/") == 1]
        if len(pkl) != 1:
            raise ValueError("no single data.pkl")
        root = pkl[0].split("/")[0]
        order = f"{root}/byteorder"
        if order in archive.namelist() and archive.read(order).decode().strip() != "little":
            raise ValueError("not a little-endian checkpoint")
        return _TensorUnpickler(archive.read(pkl[0]), archive, root).load()


def read_checkpoint(path) -> Checkpoint:
    """The checkpoint at ``path`` as numpy, without importing torch. A file that is not a
    readable checkpoint of this format (truncated, random bytes, a folder, another kind of
    pickle) is a ``PlannerConfigError`` naming the file."""
    path = Path(path)
    if path.is_dir():
        raise PlannerConfigError(f"checkpoint {path}: is a folder, expected a .pt file")
    try:
        ck = _read_torch_zip(path)
        state = {str(k): np.asarray(v) for k, v in ck["state_dict"].items()}
        cfg = ModelConfig.from_dict(ck["model_config"])
        fcfg = FeatureConfig.from_dict(ck["feature_config"])
    except FileNotFoundError:
        raise
    except Exception as err:  # zip, unpickling, key and config errors alike
        raise PlannerConfigError(f"checkpoint {path}: not a readable DriveIRL checkpoint "
                                 f"({type(err).__name__})") from None
    return Checkpoint(state, cfg, fcfg, dict(ck.get("meta", {})), bool(ck.get("trained", False)))


def default_checkpoint_path() -> Path | None:
    """driveirl/checkpoints/driveirl_default.pt when it exists, else None."""
    p = Path(__file__).resolve().parents[1] / "checkpoints" / "driveirl_default.pt"
    return p if p.is_file() else None
