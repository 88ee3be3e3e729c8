"""The training config (``driveirl train CONFIG.yaml``): ``TrainConfig``, read and checked
field by field, so a bad value is one line naming the file and field (``ConfigError``)."""
from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from driveirl.planning.features import FeatureConfig
from driveirl.planning.generation import ProposalConfig
from driveirl.yamlfile import read_mapping

LABEL_CHOICES = {"label_set": ("safe", "all"), "projection": ("l2", "l2_yaw"),
                 "demo": ("projection", "ground_truth")}
LABEL_DEFAULTS = {k: v[0] for k, v in LABEL_CHOICES.items()}

# Lower bounds of the numeric fields: (bound, strict).
FIELD_MIN = {"epochs": (0, False), "batch_size": (1, False), "t0_epochs": (1, False), "augment_copies": (1, False),
             "workers": (1, False), "threads": (1, False), "lr": (0.0, True), "eta_min": (0.0, False),
             "focal_gamma": (0.0, False), "stride_s": (0.0, True), "accel_aug_mps2": (0.0, False)}


def _yaml_number_hint(value) -> str:
    """PyYAML reads exponents without a dot (1e-3) as strings: say how to write the number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        return ""
    if not np.isfinite(number):
        return ""
    return f" (YAML reads it as text: write {np.format_float_positional(number, trim='-')})"


class ConfigError(ValueError):
    """A bad training config; the message is one line naming the file and field."""


SOURCE_KINDS = ("sumo_expert", "pairs")
_DEFAULT_KIND = {"sumo_expert": "sumo_expert", "ngsim": "pairs"}


def source_kind(name: str, scfg: dict | None) -> str:
    """The kind of a configured source: its ``kind`` option, else 'sumo_expert' for the source
    named so and 'pairs' for 'ngsim' (the vendored NGSIM I-80 pairs unless ``path`` is given).
    Another name needs ``kind``, and a ``pairs`` source other than 'ngsim' needs ``path``
    (a pairs.npz or its folder, e.g. `cosim highway-cf`'s output). ValueError when not so."""
    if scfg is not None and not isinstance(scfg, dict):
        raise ValueError(f"expected a mapping of options or null, got {scfg!r}")
    scfg = scfg or {}
    kind = scfg.get("kind", _DEFAULT_KIND.get(name))
    if kind not in SOURCE_KINDS:
        raise ValueError(f"'kind' must be one of {', '.join(SOURCE_KINDS)}, got {kind!r}")
    if kind == "pairs" and name != "ngsim" and not scfg.get("path"):
        raise ValueError("a pairs source needs 'path' (a pairs.npz or the folder holding it)")
    return kind


@dataclass(frozen=True)
class TrainConfig:
    name: str = "driveirl"
    seed: int = 0
    split_seed: int = 0
    # name -> options: 'sumo_expert': {dir, ..}, 'ngsim': {..}, or any name with a 'kind'
    # (sumo_expert: a `cosim record` folder; pairs: a car-following pairs file, see source_kind)
    sources: dict = field(default_factory=dict)
    stride_s: float = 0.5  # [s] window stride (a source may override)
    proposals: dict = field(default_factory=dict)  # ProposalConfig overrides
    features: dict = field(default_factory=dict)  # FeatureConfig overrides
    model: dict = field(default_factory=dict)  # ModelConfig overrides
    augment: str = "low"  # 'low' | 'high' | 'none'
    augment_copies: int = 2  # K pre-drawn augmented copies per train window
    epochs: int = 20
    batch_size: int = 64
    lr: float = 1e-3
    t0_epochs: int = 7
    eta_min: float = 1e-4
    scheduler_step: str = "batch"  # 'batch' (fractional epochs) | 'epoch'
    focal_gamma: float = 2.0
    balance: bool = False
    balance_factors: dict = field(default_factory=lambda: {"right": 4, "left": 4, "close": 2,
                                                           "asv": 2, "intersection": 1})
    cache_dir: str = "results/cache/train_features"
    workers: int = 2
    threads: int = 2  # torch threads for training
    out: str = "driveirl/checkpoints/driveirl_default.pt"
    max_windows_per_source: int | None = None  # cap (evenly spaced) for quick configs
    progress: bool = True
    note: str = ""  # free text stored in the checkpoint meta (e.g. a reduced-budget notice)
    # reduced budgets: train / validate on this many windows, evenly spaced over the sorted
    # window list (all their cached draws kept); None = all
    max_train_windows: int | None = None
    max_val_windows: int | None = None
    # label filter (train split only; None = off): drop samples whose projected label ends
    # more than label_max_end_m [m] from the expert at the horizon, or whose average L2 to the
    # expert exceeds label_max_l2_m [m]
    label_max_end_m: float | None = None
    label_max_l2_m: float | None = None
    label_filter_sources: tuple | None = None  # filter only these sources' samples (None: all)
    # acceleration augmentation of the train draws (0 = off): offset ~ U(-A, A) [m/s^2] on the
    # ego's current and 1 s history accelerations, with probability accel_aug_prob per draw;
    # accel_aug_kinematic: shift the history's speeds / positions consistently
    accel_aug_mps2: float = 0.0
    accel_aug_prob: float = 1.0
    accel_aug_kinematic: bool = True
    # the demonstration of the TRAIN split (the paper's loss ablations; defaults = its base model):
    # label_set 'safe' projects onto and normalises over the safety filter's survivors, 'all'
    # over every candidate ("possibly unsafe demo"); projection 'l2' (average L2) or 'l2_yaw'
    # ("demo w/ weighted yaw", L2 + 2.5 |yaw error|); demo 'projection' or 'ground_truth' (the
    # expert's own future added to the set as the label: "GT as demo")
    label_set: str = "safe"
    projection: str = "l2"
    demo: str = "projection"
    # closed-loop rollout augmentation of the NGSIM train pairs (DAgger rounds; None = off):
    # {planner: NAME, options: {...}} or a list of them: each planner drives each train pair as
    # in eval-cf and every window gets one more sample per planner whose ego state and 1 s
    # history are the rollout's at t0 (the leader and the human's future unchanged), so the
    # label is the safe candidate that best rejoins the human from where the policy actually is
    rollout_aug: dict | list | None = None
    # warm start (None = the paper's fresh initialisation): the weights and BatchNorm statistics
    # of this checkpoint, whose model and feature configs must equal this config's; the
    # schedule above then fine-tunes it (a DAgger round that keeps the policy it rolled out)
    init_checkpoint: str | None = None

    @staticmethod
    def load(path: str | Path, overrides: dict | None = None) -> "TrainConfig":
        """Read a training config; ``ConfigError`` (one line: file, field) on bad input."""
        d = read_mapping(path, ConfigError, empty_ok=True)
        d.update(overrides or {})
        known = {f.name: f for f in dataclasses.fields(TrainConfig)}
        bad = sorted(set(d) - set(known))
        if bad:
            raise ConfigError(f"{path}: field '{bad[0]}': unknown key")
        for key, value in d.items():
            default = getattr(TrainConfig, key, None)
            if isinstance(default, (int, float)) and not isinstance(default, bool) and not isinstance(value, (int, float)):
                raise ConfigError(f"{path}: field '{key}': expected a number, got {value!r}" + _yaml_number_hint(value))
            if isinstance(default, int) and not isinstance(default, bool):
                if isinstance(value, float) and not value.is_integer():
                    raise ConfigError(f"{path}: field '{key}': expected an integer, got {value!r}")
                d[key] = int(value)
        for key, (lo, strict) in FIELD_MIN.items():
            if key in d and (d[key] <= lo if strict else d[key] < lo):
                raise ConfigError(f"{path}: field '{key}': expected a number {'>' if strict else '>='} {lo}, "
                                  f"got {d[key]!r}")
        for key in ("label_max_end_m", "label_max_l2_m"):
            v = d.get(key)
            if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float)) or v <= 0):
                raise ConfigError(f"{path}: field '{key}': expected a positive number or null, got {v!r}")
        for key, allowed in LABEL_CHOICES.items():
            if key in d and d[key] not in allowed:
                raise ConfigError(f"{path}: field '{key}': expected one of {list(allowed)}, got {d[key]!r}")
        sources = d.get("sources") or {}
        if not isinstance(sources, dict):
            raise ConfigError(f"{path}: field 'sources': expected a mapping of source name -> options, got {sources!r}")
        for name, scfg in sources.items():
            try:
                source_kind(name, scfg)
            except ValueError as err:
                raise ConfigError(f"{path}: field 'sources.{name}': {err}") from None
        v = d.get("label_filter_sources")
        if v is not None:
            names = sorted(set(sources) | set(_DEFAULT_KIND))
            if not isinstance(v, (list, tuple)) or not v or any(x not in names for x in v):
                raise ConfigError(f"{path}: field 'label_filter_sources': expected a list of sources "
                                  f"({', '.join(names)}) or null, got {v!r}")
            d["label_filter_sources"] = tuple(v)
        v = d.get("rollout_aug")
        specs = v if isinstance(v, list) and v else [v]
        if v is not None and not all(isinstance(r, dict) and isinstance(r.get("planner"), str)
                                     and isinstance(r.get("options", {}), dict)
                                     and set(r) <= {"planner", "options"} for r in specs):
            raise ConfigError(f"{path}: field 'rollout_aug': expected a mapping with 'planner' (a name) "
                              f"and optional 'options' (a mapping), or a list of them, got {v!r}")
        v = d.get("init_checkpoint")
        if v is not None and not isinstance(v, str):
            raise ConfigError(f"{path}: field 'init_checkpoint': expected a checkpoint path or null, got {v!r}")
        if "accel_aug_prob" in d and not 0.0 <= d["accel_aug_prob"] <= 1.0:
            raise ConfigError(f"{path}: field 'accel_aug_prob': must be in [0, 1]")
        return TrainConfig(**d)

    def accel_aug(self) -> dict | None:
        """The acceleration augmentation settings, None when off."""
        if not self.accel_aug_mps2:
            return None
        return {"max_mps2": float(self.accel_aug_mps2), "prob": float(self.accel_aug_prob),
                "kinematic": bool(self.accel_aug_kinematic)}

    def rollout_planners(self) -> list[dict]:
        """The rollout planners of ``rollout_aug`` (empty when off)."""
        if not self.rollout_aug:
            return []
        return list(self.rollout_aug) if isinstance(self.rollout_aug, list) else [self.rollout_aug]

    def label_options(self) -> dict:
        """The demonstration options that differ from the paper's base model (enter the cache key)."""
        return {k: getattr(self, k) for k, v in LABEL_DEFAULTS.items() if getattr(self, k) != v}

    def proposal_cfg(self) -> ProposalConfig:
        kw = {k: tuple(v) if isinstance(v, list) else v for k, v in self.proposals.items()}
        return ProposalConfig(**kw)

    def feature_cfg(self) -> FeatureConfig:
        return FeatureConfig.from_dict({**FeatureConfig().to_dict(), **self.features})


def config_dict(obj) -> dict:
    d = dataclasses.asdict(obj)
    return json.loads(json.dumps(d, default=lambda x: list(x) if isinstance(x, tuple) else str(x)))
