"""Maximum-entropy IRL training of the scoring network (paper Sec. 3.4 and 4; ``driveirl train``).

Pipeline (``train(config)``):

1. Data. Demonstrations (:mod:`driveirl.learning.data.demos`) from the configured sources:
   ``sumo_expert`` - the RunLogs recorded by ``cosim record`` (dataset folder with
   ``index.json``, ``logs/*.npz``, ``map_<net>.npz``), and ``ngsim`` - the vendored NGSIM I-80
   pairs (``driveirl.learning.data.ngsim.load_pairs``). Windows every ``stride_s``.
2. Split 3:1:1 train/val/test BY ``scenario_id`` (recorded run id / NGSIM pair id):
   ``sha256(f"{split_seed}:{scenario_id}")`` mod 5 -> 0,1,2 train, 3 val, 4 test.
3. Candidates per window exactly as the planner makes them: ``generation.generate`` from the
   ego state at t0, ``prediction.predict`` of the road users within 120 m, then the safety
   filter first. The ground truth is projected onto the SAFE set by average L2 (the safe
   candidate with the least mean position distance to the expert future over the candidates'
   horizon, 8 s); windows without a safe candidate are skipped and counted. The softmax runs
   over the safe candidates of the scene (the set the planner chooses from).
   Label filter (off by default; the paper's handling of "possibly unsafe" demonstrations,
   extended; issue 4): TRAIN samples whose projected label is far from the expert are
   dropped as well - ``label_max_end_m``: the label's position at the horizon (8 s) is more
   than this [m] from the expert's; ``label_max_l2_m``: its average L2 exceeds this [m].
   Such a label is a different manoeuvre than the expert's (on NGSIM: a slower one, because
   the safety filter's braking world rules out the human's short time gaps), and copying it
   biases the model. Dropped samples are counted per source; val / test are never filtered,
   so their NLL / top-1 stay comparable across runs.
4. Augmentation of the initial state (train split only): the ego at t0 is perturbed
   (zero-mean Gaussian, longitudinal / lateral offset in the ego frame, heading, speed clamped
   at 0; low noise 1.2 m, 0.8 m, 0.1 rad, 0.1 m/s, high noise 2.5, 1.5, 0.3, 0.2) and the
   candidates are regenerated from it; the expert future stays. ``augment.copies`` = K draws
   per window are pre-computed once into the feature cache; epoch e uses draw
   ``(e + window_hash) mod K`` of each window. Val / test use the unperturbed state.
   Optional acceleration augmentation (``accel_aug_mps2`` > 0, off by default; issue 4): on
   the same train draws, a constant offset da ~ U(-A, A) (with probability
   ``accel_aug_prob``) is added to the ego's current acceleration and to the acceleration of
   every state of its 1 s history; with ``accel_aug_kinematic`` the history stays
   consistent with it (v(tau) += da tau, position += da tau^2 / 2 along the heading, tau < 0
   the age of the state; speed clamped at 0). The current position / speed and so the
   candidates and the label are unchanged: only the features that see the acceleration
   (MaxJerk, PastCoupling) move, so the network cannot read the label off the current
   acceleration alone and learns to recover from its own acceleration in closed loop (the
   spirit of the paper's initial-state augmentation). Its own random stream
   ``[seed, hash(scenario), k0, draw, 0xACC]``: the pose draws stay those of a run without it.
5. Feature cache on disk (``cache_dir``): one shard per log / NGSIM pair holding all its
   windows x draws (features float16, the GT index, projection errors). The shard key is a
   sha256 of the log's bytes (or the pair's arrays), the window / split / augmentation
   settings and the proposal, prediction, safety and feature configs, so a changed config
   recomputes. Shards are computed by ``workers`` spawn processes.
6. Loss: focal max-entropy NLL, -(1 - P)^gamma log P with gamma = 2, P the softmax of the
   rewards over each scene's OWN candidates (batches concatenate scenes; padded per batch to
   the largest scene with -inf logits), averaged over the scenes of the batch.
7. Optimiser: Adam lr 1e-3, batch 64 scenes, CosineAnnealingWarmRestarts(T_0 = 7 epochs,
   eta_min = 1e-4) stepped after every batch with the fractional epoch e + i / n_batches;
   20 epochs. The checkpoint is the model after the last epoch (the per-epoch table is kept).
8. Determinism: ``seed`` seeds torch (``torch.manual_seed``) and every numpy Generator (data
   order, augmentation draws); the data order is a permutation of the sorted window list.
   Two runs with the same config, thread count and cache give identical losses.

Reported per epoch: train / val NLL (mean -log P; train in training mode on the augmented
draws as the epoch sees them), the focal loss, top-1 agreement with the projected ground
truth (argmax reward == projected index), and the expert-projection L2 of the candidate set
(appendix A.1: mean over windows of the average L2 between the expert future and its
projection), also with yaw (per step L2 + 2.5 |heading difference|, principal value).

BatchNorm running statistics are buffers of the state dict, so the checkpoint carries the
input normalisation. Data balancing (appendix "Data balancing", off by default): train
windows carrying a rare tag are repeated ``factor[tag]`` times per epoch (max over their tags);
the augmentation draws give the copies variation.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import multiprocessing as mp
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import torch

from driveirl.learning.data.split import split_of
from driveirl.api import PlannerInput
from driveirl.planning.features import FEATURE_NAMES, FeatureConfig, compute_features
from driveirl.planning.generation import ProposalConfig, generate
from driveirl.geometry import wrap_angle
from driveirl.planning.prediction import PredictionConfig, predict
from driveirl.planning.proposals import ProposalSet
from driveirl.planning.safety import SafetyConfig, safety_filter
from driveirl.yamlfile import read_mapping

CACHE_VERSION = 3  # 2: stop lines carry their heading in training scenes (demos.signals_at); a standing ego is not at fault; 3: a creeping one is (safety.py)
AUG_NOISE = {"low": (1.2, 0.8, 0.1, 0.1), "high": (2.5, 1.5, 0.3, 0.2), "none": (0.0, 0.0, 0.0, 0.0)}
YAW_WEIGHT = 2.5  # [m/rad] "l2 with yaw"
LABEL_CHOICES = {"label_set": ("safe", "all"), "projection": ("l2", "l2_yaw"),
                 "demo": ("projection", "ground_truth")}
LABEL_DEFAULTS = {k: v[0] for k, v in LABEL_CHOICES.items()}
AGENT_RANGE_M = 120.0  # [m] as DriveIRLPlanner.agent_range_m


# ------------------------------------------------------------------------------ config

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


@dataclass(frozen=True)
class TrainConfig:
    name: str = "driveirl"
    seed: int = 0
    split_seed: int = 0
    sources: dict = field(default_factory=dict)  # 'sumo_expert': {...}, 'ngsim': {...}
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
        v = d.get("label_filter_sources")
        if v is not None:
            if not isinstance(v, (list, tuple)) or not v or any(x not in ("sumo_expert", "ngsim") for x in v):
                raise ConfigError(f"{path}: field 'label_filter_sources': expected a list of sources "
                                  f"(sumo_expert, ngsim) or null, got {v!r}")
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


def _cfg_dict(obj) -> dict:
    d = dataclasses.asdict(obj)
    return json.loads(json.dumps(d, default=lambda x: list(x) if isinstance(x, tuple) else str(x)))


# ------------------------------------------------------------------------------ splits

def _u32(s: str) -> int:
    return int(hashlib.sha256(s.encode()).hexdigest()[:8], 16)


# ------------------------------------------------------------------------------ one window

def perturb_ego(ego, rng: np.random.Generator, noise=AUG_NOISE["low"]):
    """The ego state with Gaussian noise: longitudinal / lateral offset (ego frame), heading,
    speed (clamped at 0)."""
    s_lon, s_lat, s_yaw, s_v = noise
    dl, dt_, dy, dv = rng.normal(size=4) * np.array([s_lon, s_lat, s_yaw, s_v])
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    return replace(ego, x=ego.x + c * dl - s * dt_, y=ego.y + s * dl + c * dt_,
                   yaw=float(wrap_angle(ego.yaw + dy)), v=max(ego.v + dv, 0.0))


ACCEL_STREAM = 0xACC  # extra seed word of the acceleration augmentation's random stream


def accel_rng(seed: int, scenario_id: str, k0: int, draw: int) -> np.random.Generator:
    """The acceleration augmentation's own stream for one window draw (independent of the
    pose perturbation's ``[seed, hash, k0, draw]``)."""
    return np.random.default_rng([seed, _u32(scenario_id), int(k0), int(draw), ACCEL_STREAM])


def perturb_accel(inp: PlannerInput, rng: np.random.Generator, max_mps2: float,
                  prob: float = 1.0, kinematic: bool = True) -> PlannerInput:
    """The scene with the ego's current acceleration and its history's accelerations offset by
    one da ~ U(-max_mps2, max_mps2) (applied with probability ``prob``, else unchanged).

    ``kinematic``: the history stays consistent with the extra acceleration: a state of age
    tau < 0 gets v + da tau (clamped at 0) and its position moves da tau^2 / 2 along its
    heading. The current position and speed (so the candidates and the label) are untouched.
    Both numbers are always drawn (u, then da), so the stream does not depend on ``prob``.
    """
    u, da = rng.random(), rng.uniform(-max_mps2, max_mps2)
    if max_mps2 <= 0.0 or u >= prob:
        return inp
    ego = replace(inp.ego, a=float(inp.ego.a + da))
    hist = []
    for h in inp.ego_history:
        if kinematic:
            tau = float(h.t - inp.t)
            sh = 0.5 * da * tau * tau
            h = replace(h, v=max(float(h.v + da * tau), 0.0), x=float(h.x + sh * math.cos(h.yaw)),
                        y=float(h.y + sh * math.sin(h.yaw)))
        hist.append(replace(h, a=float(h.a + da)))
    return replace(inp, ego=ego, ego_history=tuple(hist))


def endpoint_error(prop_xy: np.ndarray, expert, idx: int) -> float:
    """[m] distance between candidate idx's last sample (the horizon) and the expert's position
    at the same time."""
    T = prop_xy.shape[1]
    return float(np.hypot(prop_xy[idx, T - 1, 0] - expert.x[T - 1], prop_xy[idx, T - 1, 1] - expert.y[T - 1]))


def projection(prop_xy: np.ndarray, prop_yaw: np.ndarray, expert, safe: np.ndarray,
               metric: str = "l2"):
    """Projection of the expert future onto the candidates where ``safe`` holds: the one with
    the least average L2 (``metric`` 'l2') or L2 with yaw ('l2_yaw').

    prop_xy (P, T, 2), prop_yaw (P, T) on the relative grid 0, dt, ..; ``expert`` a Trajectory
    at the same dt with at least T samples. Returns (index or -1, L2 of every candidate (P,),
    L2-with-yaw of every candidate (P,)).
    """
    T = prop_xy.shape[1]
    exy = np.stack([expert.x[:T], expert.y[:T]], -1)
    d = np.linalg.norm(prop_xy - exy[None], axis=-1).mean(1)
    dyaw = np.abs(wrap_angle(prop_yaw - np.asarray(expert.yaw[:T])[None])).mean(1)
    dy = d + YAW_WEIGHT * dyaw
    if not np.any(safe):
        return -1, d, dy
    idx = np.flatnonzero(safe)
    cost = dy if metric == "l2_yaw" else d
    return int(idx[np.argmin(cost[idx])]), d, dy


def expert_proposal(expert, t: np.ndarray) -> ProposalSet:
    """The expert's future on the candidates' grid ``t`` as a one-member ProposalSet (the
    "GT as demo" label); its profile acceleration is the mean over the horizon."""
    T = len(t)
    x, y = np.asarray(expert.x[:T], float), np.asarray(expert.y[:T], float)
    if len(x) < T or abs(expert.dt - float(t[1] - t[0])) > 1e-6:
        raise ValueError("the expert future must cover the candidates' grid at the same step")
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    a = np.asarray(expert.a[:T], float)
    return ProposalSet(t=t, xy=np.stack([x, y], -1)[None], yaw=np.asarray(expert.yaw[:T], float)[None],
                       v=np.asarray(expert.v[:T], float)[None], a=a[None], s=s[None],
                       accel=np.array([a.mean()]), radius=np.array([np.inf]))


def _concat_proposals(a: ProposalSet, b: ProposalSet) -> ProposalSet:
    return ProposalSet(t=a.t, **{f: np.concatenate([getattr(a, f), getattr(b, f)])
                                 for f in ("xy", "yaw", "v", "a", "s", "accel", "radius")})


def candidates(inp: PlannerInput, pcfg: ProposalConfig, pred_cfg: PredictionConfig,
               safety_cfg: SafetyConfig):
    """(proposals, predicted, safe mask) exactly as DriveIRLPlanner.plan makes them."""
    from driveirl.planning.planner import subset_agents

    ego = inp.ego
    props = generate(ego, inp.route, pcfg)
    a = inp.agents
    d = np.hypot(a.xy[:, 0] - ego.x, a.xy[:, 1] - ego.y)
    keep = np.flatnonzero(np.asarray(a.valid, bool) & (d <= AGENT_RANGE_M))
    predicted = predict(subset_agents(a, keep), inp.map, props.t, pred_cfg, ego=ego)
    sres = safety_filter(props, predicted, ego.length, ego.width, safety_cfg)
    return props, predicted, sres.safe


def window_sample(demo, pcfg, fcfg, pred_cfg, safety_cfg, ego=None, inp=None, label=None):
    """Candidates, safety, GT projection and features of one (possibly perturbed) window:
    ``inp`` (a perturbed scene) or ``ego`` (a perturbed ego in the demo's scene) or the demo's
    own scene; ``label`` the demonstration options (``LABEL_DEFAULTS`` when None). Returns a
    dict; ``skip`` names the reason when no candidate is in the label set. ``cand_l2`` (R, 2):
    average L2 and L2 with yaw of every kept candidate to the expert (open-loop metrics)."""
    from driveirl.planning.planner import _subset_proposals

    label = {**LABEL_DEFAULTS, **(label or {})}
    if inp is None:
        inp = demo.scene if ego is None else replace(demo.scene, ego=ego)
    props, predicted, safe = candidates(inp, pcfg, pred_cfg, safety_cfg)
    pool = np.ones(props.n, bool) if label["label_set"] == "all" else safe
    gt, d, dy = projection(props.xy, props.yaw, demo.expert, pool, label["projection"])
    dmin_all = float(d.min()) if d.size else float("nan")
    if gt < 0:
        return {"skip": "no_safe", "n": props.n, "l2_all": dmin_all}
    idx = np.flatnonzero(pool)
    sub = props if idx.size == props.n else _subset_proposals(props, idx)
    gt_sub, cand = int(np.searchsorted(idx, gt)), np.stack([d[idx], dy[idx]], -1)
    l2, l2y, acc, end = float(d[gt]), float(dy[gt]), float(props.accel[gt]), endpoint_error(props.xy, demo.expert, gt)
    if label["demo"] == "ground_truth":  # the expert itself is the label, appended to the set
        sub = _concat_proposals(sub, expert_proposal(demo.expert, props.t))
        gt_sub, l2, l2y, end = sub.n - 1, 0.0, 0.0, 0.0
        acc = float(sub.accel[-1])
        cand = np.concatenate([cand, [[0.0, 0.0]]])
    feats = compute_features(sub, predicted, inp, fcfg)
    return {"skip": None, "feats": {k: v.numpy().astype(np.float16) for k, v in feats.items()},
            "gt": gt_sub, "n": props.n, "n_safe": int(sub.n), "l2": l2, "l2_yaw": l2y,
            "l2_all": dmin_all, "accel": acc, "end": end, "cand_l2": cand.astype(np.float16)}


# ------------------------------------------------------------------------------ rollouts

ROLLOUT_DRAW = 1000  # draw index of a rollout sample in a shard's rows (pose draws are 0..K-1)


def rollout_scenes(pair, demos, planner) -> list:
    """The scene of each NGSIM window of ``pair`` with the ego where ``planner`` drives it.

    ``planner`` replays the whole pair in closed loop exactly as ``driveirl eval-cf`` does
    (:func:`driveirl.evaluation.carfollow.replay_pair`); at each window's t0 the ego state and its 1 s
    history are replaced by the rollout's (moved from eval-cf's frame to the log's, times
    those of the demonstration), while the leader and the expert future stay the human's.
    """
    from driveirl.evaluation import carfollow

    res = carfollow.replay_pair(pair, planner, keep_states=True)
    origin, _, _ = carfollow.scene(pair)
    states = res.ego_states
    n_hist = int(round(carfollow.HISTORY_S / carfollow.DT_S))
    out = []
    for d in demos:
        k = int(d.k0)
        dt = float(d.scene.t) - float(states[k].t)  # eval-cf's clock -> the log's
        moved = [replace(e, x=float(e.x + origin), t=float(e.t + dt)) for e in states[max(k - n_hist, 0):k + 1]]
        out.append(replace(d.scene, ego=moved[-1], ego_history=tuple(moved[:-1])))
    return out


# ------------------------------------------------------------------------------ shards

def _load_source_log(job):
    from driveirl.learning.data.demos import ngsim_log, ngsim_map
    from driveirl.learning.data.mapio import load_map
    from driveirl.runlog import RunLog

    if job["kind"] == "log":
        return RunLog.load(job["path"]), load_map(job["map"]), set(job.get("junctions") or []) or None
    from driveirl.learning.data.ngsim import load_pairs

    pairs = {p.pair_id: p for p in load_pairs(job.get("path"))}
    return ngsim_log(pairs[job["pair_id"]]), ngsim_map(), None


def compute_shard(job: dict) -> dict:
    """Worker: every window x draw of one log / pair -> one npz shard (skips when cached)."""
    torch.set_num_threads(1)
    out = Path(job["out"])
    if out.exists():
        return json.loads(Path(str(out) + ".json").read_text())
    from driveirl.learning.data.demos import windows

    pcfg = ProposalConfig(**{k: tuple(v) if isinstance(v, list) else v
                             for k, v in job["proposals"].items()})
    fcfg = FeatureConfig.from_dict(job["features"])
    pred_cfg, safety_cfg = PredictionConfig(), SafetyConfig()
    log, ctx, junctions = _load_source_log(job)
    demos = windows(log, ctx, job["stride_s"], source=job["source"], scenario_id=job["scenario_id"],
                    run_id=job["scenario_id"], junctions=junctions)
    if job.get("keep") is not None:
        keep = set(job["keep"])
        demos = [d for d in demos if d.k0 in keep]
    noise = AUG_NOISE[job["augment"]]
    acc = job.get("accel_aug")
    draws = int(job["draws"])
    rolled = None
    if job.get("rollout"):
        from driveirl.registry import make_planner
        from driveirl.learning.data.ngsim import load_pairs

        pair = {p.pair_id: p for p in load_pairs(job.get("path"))}[job["pair_id"]]
        rolled = rollout_scenes(pair, demos, make_planner(job["rollout"]["planner"],
                                                          job["rollout"].get("options")))
    feats: dict[str, list] = {}
    cand_l2 = []
    rows = []
    skipped = {"no_safe": 0}
    for i, d in enumerate(demos):
        for j in range(draws):
            inp, draw = d.scene, j
            if rolled is not None:
                inp, draw = rolled[i], ROLLOUT_DRAW + j
            elif job["augmented"]:
                rng = np.random.default_rng([job["seed"], _u32(job["scenario_id"]), d.k0, j])
                inp = replace(inp, ego=perturb_ego(d.scene.ego, rng, noise))
                if acc:
                    inp = perturb_accel(inp, accel_rng(job["seed"], job["scenario_id"], d.k0, j),
                                        acc["max_mps2"], acc["prob"], acc["kinematic"])
            r = window_sample(d, pcfg, fcfg, pred_cfg, safety_cfg, inp=inp, label=job.get("label"))
            if r["skip"]:
                skipped[r["skip"]] += 1
                rows.append((d.k0, draw, -1, 0, r["n"], math.nan, math.nan, r["l2_all"], math.nan,
                             math.nan))
                continue
            for k, v in r["feats"].items():
                feats.setdefault(k, []).append(v)
            cand_l2.append(r["cand_l2"])
            rows.append((d.k0, draw, r["gt"], r["n_safe"], r["n"], r["l2"], r["l2_yaw"], r["l2_all"],
                         r["accel"], r["end"]))
    # columns: k0, draw, gt (-1 = skipped), n_safe, n, l2, l2_yaw, l2_all, label accel,
    # label endpoint error [m] (the last column is missing in shards of older versions)
    rows_a = np.array(rows, float).reshape(-1, 10)
    tags = {d.k0: d.tags for d in demos}
    arrays = {f"feat_{k}": np.concatenate(v) for k, v in feats.items()}
    arrays["rows"] = rows_a
    arrays["cand_l2"] = np.concatenate(cand_l2) if cand_l2 else np.zeros((0, 2), np.float16)
    tmp = out.with_name(out.stem + ".tmp.npz")
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(tmp, **arrays)
    tmp.replace(out)
    meta = {"scenario_id": job["scenario_id"], "source": job["source"], "split": job["split"],
            "windows": len(demos), "draws": draws, "skipped": skipped, "rollout": rolled is not None,
            "tags": {str(k): list(v) for k, v in tags.items()}}
    Path(str(out) + ".json").write_text(json.dumps(meta))
    return meta


@dataclass
class Split:
    """Cached samples of one split: features concatenated over samples (rows = candidates)."""

    feats: dict  # name -> float16 (R, L, D)
    start: np.ndarray  # (S,) first row of each sample
    count: np.ndarray  # (S,) candidates of each sample
    gt: np.ndarray  # (S,) projected GT index within the sample's candidates
    window: np.ndarray  # (S,) window id (samples of one window share it; draws differ)
    draw: np.ndarray  # (S,)
    l2: np.ndarray  # (S,) [m] expert-projection L2
    l2_yaw: np.ndarray  # (S,)
    tags: list  # per window id: tuple of tags
    n_windows: int = 0
    end: np.ndarray | None = None  # (S,) [m] label endpoint error (NaN: not in the shard)
    source: np.ndarray | None = None  # (S,) source name of each sample
    cand_l2: np.ndarray | None = None  # (R, 2) [m] each candidate's L2 / L2 with yaw to the expert (NaN: not in the shard)

    def take(self, m: np.ndarray) -> "Split":
        """The samples where m (bool (S,)) holds; features and window ids are shared."""
        return Split(self.feats, self.start[m], self.count[m], self.gt[m], self.window[m],
                     self.draw[m], self.l2[m], self.l2_yaw[m], self.tags, self.n_windows,
                     None if self.end is None else self.end[m],
                     None if self.source is None else self.source[m], self.cand_l2)


def subsample_windows(split: Split, n: int | None) -> Split:
    """Keep the samples of n windows evenly spaced over the window ids (deterministic)."""
    if n is None or split.n_windows <= n:
        return split
    ids = np.unique(split.window)
    keep = set(ids[np.linspace(0, len(ids) - 1, n).round().astype(int)].tolist())
    m = np.array([w in keep for w in split.window], bool)
    return split.take(m)


def label_filter_mask(split: Split, max_end_m: float | None = None,
                      max_l2_m: float | None = None, sources=None) -> np.ndarray:
    """bool (S,): the samples the label filter keeps (label endpoint error <= max_end_m and
    average L2 <= max_l2_m; None = no bound). ``sources``: only samples of these sources are
    filtered, the others are all kept (None: every source)."""
    keep = np.ones(len(split.gt), bool)
    if max_end_m is not None:
        end = split.end if split.end is not None else np.full(len(split.gt), np.nan)
        if np.any(np.isnan(end)):
            raise RuntimeError("label_max_end_m needs the label endpoint error, which these "
                               "cached shards lack (written by an older version): delete them")
        keep &= end <= max_end_m
    if max_l2_m is not None:
        keep &= split.l2 <= max_l2_m
    if sources is not None:
        if split.source is None:
            raise RuntimeError("label_filter_sources needs the samples' sources")
        keep |= ~np.isin(split.source, list(sources))
    return keep


def apply_label_filter(split: Split, max_end_m: float | None = None,
                       max_l2_m: float | None = None, sources=None) -> tuple[Split, dict]:
    """The split without the samples over the thresholds, and counts per source
    (samples, dropped, the mean L2 / endpoint error of the kept and of all samples)."""
    keep = label_filter_mask(split, max_end_m, max_l2_m, sources)
    src = split.source if split.source is not None else np.full(len(split.gt), "all")
    out = {}
    for s in sorted(set(src.tolist())):
        m = src == s
        k = m & keep
        f = lambda a, mm: float(np.mean(a[mm])) if np.any(mm) and a is not None else float("nan")
        out[s] = {"samples": int(m.sum()), "dropped": int((m & ~keep).sum()),
                  "l2_all_m": f(split.l2, m), "l2_kept_m": f(split.l2, k),
                  "end_all_m": f(split.end, m), "end_kept_m": f(split.end, k)}
    return split.take(keep), out


def _load_split(metas, paths, names) -> Split:
    feats = {n: [] for n in names}
    cand_l2 = []
    start, count, gt, window, draw, l2, l2y, tags, end, src = [], [], [], [], [], [], [], [], [], []
    row0 = 0
    wid = 0
    for meta, p in zip(metas, paths):
        with np.load(p) as z:
            rows = z["rows"]
            arr = {n: z[f"feat_{n}"] for n in names} if len(rows) and np.any(rows[:, 2] >= 0) else None
            if arr is not None:
                n_rows = len(arr[names[0]])
                cand_l2.append(z["cand_l2"] if "cand_l2" in z.files else np.full((n_rows, 2), np.nan, np.float16))
        if arr is not None:
            for n in names:
                feats[n].append(arr[n])
        win_ids = {}
        r_off = 0
        for r in rows:
            k0, j, g, ns = int(r[0]), int(r[1]), int(r[2]), int(r[3])
            if k0 not in win_ids:
                win_ids[k0] = wid
                tags.append(tuple(meta["tags"].get(str(k0), ())))
                wid += 1
            if g < 0:
                continue
            start.append(row0 + r_off)
            count.append(ns)
            gt.append(g)
            window.append(win_ids[k0])
            draw.append(j)
            l2.append(r[5])
            l2y.append(r[6])
            end.append(r[9] if len(r) > 9 else math.nan)
            src.append(meta["source"])
            r_off += ns
        row0 += r_off
    cat = {n: (np.concatenate(v) if v else np.zeros((0,) + (1, 1), np.float16)) for n, v in feats.items()}
    return Split(cat, np.array(start, np.int64), np.array(count, np.int64), np.array(gt, np.int64),
                 np.array(window, np.int64), np.array(draw, np.int64), np.array(l2, float),
                 np.array(l2y, float), tags, wid, np.array(end, float), np.array(src, dtype=str),
                 np.concatenate(cand_l2).astype(float) if cand_l2 else np.zeros((0, 2)))


# ------------------------------------------------------------------------------ loss

def scene_log_softmax(logits: torch.Tensor, scene: torch.Tensor, n_scenes: int):
    """Per-scene log-softmax of concatenated rewards: returns (B, Pmax) log-probs with -inf in
    the padding, and the padding mask (True = a real candidate)."""
    counts = torch.bincount(scene, minlength=n_scenes)
    pmax = int(counts.max()) if counts.numel() else 0
    first = torch.cumsum(counts, 0) - counts
    pos = torch.arange(scene.numel()) - first[scene]
    padded = torch.full((n_scenes, max(pmax, 1)), float("-inf"), dtype=logits.dtype)
    padded = padded.index_put((scene, pos), logits)
    mask = torch.zeros_like(padded, dtype=torch.bool).index_put((scene, pos), torch.tensor(True))
    return torch.log_softmax(padded, dim=1), mask


def focal_nll(logp_gt: torch.Tensor, gamma: float = 2.0) -> torch.Tensor:
    """-(1 - P)^gamma log P per scene."""
    p = logp_gt.exp()
    return -((1.0 - p) ** gamma) * logp_gt


def _batch(split: Split, idx: np.ndarray, names):
    rows = np.concatenate([np.arange(split.start[i], split.start[i] + split.count[i]) for i in idx])
    feats = {n: torch.from_numpy(split.feats[n][rows].astype(np.float32)) for n in names}
    scene = torch.from_numpy(np.repeat(np.arange(len(idx)), split.count[idx]))
    gt = torch.from_numpy(split.gt[idx])
    return feats, scene, gt


def evaluate(model, split: Split, names, gamma: float, batch_size: int = 256,
             per_tag: bool = False) -> dict:
    """NLL, focal loss and top-1 of a split; ``ol_l2_m`` / ``ol_l2_yaw``: the open-loop average
    L2 (and with yaw) of the chosen (argmax) candidate to the expert future over the horizon
    (NaN when the shards predate the per-candidate column); with ``per_tag`` also
    ``ol_l2_yaw_by_tag`` {tag: [mean, samples]}."""
    model.eval()
    n = len(split.gt)
    nll = foc = top1 = 0.0
    chosen = np.zeros(n, np.int64)
    with torch.no_grad():
        for b0 in range(0, n, batch_size):
            idx = np.arange(b0, min(b0 + batch_size, n))
            feats, scene, gt = _batch(split, idx, names)
            logp, _ = scene_log_softmax(model(feats), scene, len(idx))
            lg = logp[torch.arange(len(idx)), gt]
            nll += float(-lg.sum())
            foc += float(focal_nll(lg, gamma).sum())
            top1 += float((logp.argmax(1) == gt).sum())
            chosen[idx] = logp.argmax(1).numpy()
    out = {"nll": nll / max(n, 1), "focal": foc / max(n, 1), "top1": top1 / max(n, 1)}
    if split.cand_l2 is not None and n:
        ol = split.cand_l2[split.start + chosen]  # (S, 2)
        out["ol_l2_m"], out["ol_l2_yaw"] = (float(np.mean(ol[:, 0])), float(np.mean(ol[:, 1])))
        if per_tag:
            from driveirl.learning.data.demos import TAGS

            tags = [split.tags[w] for w in split.window]
            out["ol_l2_yaw_by_tag"] = {"all": [out["ol_l2_yaw"], n]}
            for t in TAGS:
                m = np.array([t in tg for tg in tags], bool)
                out["ol_l2_yaw_by_tag"][t] = [float(np.mean(ol[m, 1])) if m.any() else float("nan"), int(m.sum())]
    return out


# ------------------------------------------------------------------------------ progress

def _progress(it, total, desc, on=True):
    try:  # tqdm when installed
        from tqdm import tqdm  # type: ignore

        yield from tqdm(it, total=total, desc=desc, disable=not on)
        return
    except ImportError:
        pass
    t0 = time.perf_counter()
    last = 0.0
    for i, x in enumerate(it):
        yield x
        now = time.perf_counter()
        if on and (now - last > 1.0 or i + 1 == total):
            last = now
            w = 30
            f = int(w * (i + 1) / max(total, 1))
            el = now - t0
            eta = el / (i + 1) * (total - i - 1)
            print(f"\r{desc} [{'#' * f}{'.' * (w - f)}] {i + 1}/{total} {el:6.0f}s eta {eta:5.0f}s",
                  end="", flush=True)
    if on:
        print(flush=True)


# ------------------------------------------------------------------------------ data jobs

def _sha256_file(p: Path) -> str:
    return hashlib.sha256(Path(p).read_bytes()).hexdigest()


def _even_subset(items, n):
    if n is None or len(items) <= n:
        return items
    sel = np.linspace(0, len(items) - 1, n).round().astype(int)
    return [items[i] for i in sorted(set(sel))]


def build_jobs(cfg: TrainConfig, log=print) -> tuple[list[dict], dict]:
    """One job per log / pair and split, with its cache path; and the data provenance."""
    from driveirl.learning.data.demos import window_starts, ngsim_log

    pcfg = cfg.proposal_cfg()
    # the cache always holds every feature: the feature ablations ("No TTC", ..) share the
    # base model's shards and the network reads only its enabled features
    fcfg = replace(cfg.feature_cfg(), enabled=FEATURE_NAMES)
    common = {"proposals": _cfg_dict(pcfg), "features": fcfg.to_dict(),
              "prediction": _cfg_dict(PredictionConfig()), "safety": _cfg_dict(SafetyConfig()),
              "augment": cfg.augment, "copies": cfg.augment_copies, "seed": cfg.seed,
              "split_seed": cfg.split_seed, "cache_version": CACHE_VERSION}
    jobs, prov = [], {}
    cache = Path(cfg.cache_dir)
    # the rollout planners with their checkpoints' sha256 (each checkpoint hashed once)
    rollouts = [_rollout_spec(ro) for ro in cfg.rollout_planners()]
    for source, scfg in sorted(cfg.sources.items()):
        scfg = dict(scfg or {})
        stride = float(scfg.get("stride_s", cfg.stride_s))
        src_jobs = []
        if source == "sumo_expert":
            d = Path(scfg.get("dir", "results/cache/demos/sumo_expert"))
            index_p = d / "index.json"
            if not index_p.exists():
                rc = scfg.get("record_config", "scenarios/record/record_default.yaml")
                raise FileNotFoundError(
                    f"{index_p} not found: record the SUMO-expert demonstrations first with "
                    f"`cosim record {rc} --out {d}`")
            index = json.loads(index_p.read_text())
            junctions = {net: j for net, j in index.get("intersections", {}).items()}
            prov[source] = {"index": str(index_p), "index_sha256": _sha256_file(index_p),
                            "runs": len(index["runs"]), "logs": {}}
            for run in index["runs"]:
                lp = d / "logs" / f"{run['run_id']}.npz"
                sha = run.get("log_sha256") or _sha256_file(lp)
                prov[source]["logs"][run["run_id"]] = sha
                net = index["networks"][0] if len(index["networks"]) == 1 else "strip"
                src_jobs.append({"kind": "log", "path": str(lp), "map": str(d / f"map_{net}.npz"),
                                 "junctions": junctions.get(net), "source": source,
                                 "scenario_id": run["run_id"], "data_sha": sha,
                                 "n_windows": int(run.get("windows", -1)), "stride_s": stride})
        elif source == "ngsim":
            from driveirl.learning.data.ngsim import load_pairs

            pairs = load_pairs(scfg.get("path"))
            if scfg.get("max_pairs"):
                pairs = sorted(pairs, key=lambda p: p.pair_id)[: int(scfg["max_pairs"])]
            prov[source] = {"path": str(scfg.get("path") or "driveirl/learning/data/ngsim_i80"), "pairs": {}}
            for p in sorted(pairs, key=lambda p: p.pair_id):
                h = hashlib.sha256()
                for a in (p.t, p.x_follower, p.v_follower, p.a_follower, p.x_leader, p.v_leader,
                          p.a_leader, p.leader_length):
                    h.update(np.ascontiguousarray(a, np.float64).tobytes())
                sha = h.hexdigest()
                prov[source]["pairs"][p.pair_id] = sha
                n_w = len(window_starts(ngsim_log(p), stride))
                src_jobs.append({"kind": "ngsim", "path": scfg.get("path"), "pair_id": p.pair_id,
                                 "source": source, "scenario_id": p.pair_id, "data_sha": sha,
                                 "n_windows": n_w, "stride_s": stride})
        else:
            raise ValueError(f"unknown source {source!r} (sumo_expert | ngsim)")
        cap = scfg.get("max_windows", cfg.max_windows_per_source)
        if cap is not None:  # keep evenly spaced logs until the cap
            total = sum(max(j["n_windows"], 0) for j in src_jobs)
            if total > cap:
                frac = cap / total
                for j in src_jobs:
                    j["max_windows"] = max(int(round(j["n_windows"] * frac)), 1)
        for j in src_jobs:
            split = split_of(j["scenario_id"], cfg.split_seed)
            aug = split == "train" and cfg.augment != "none"
            j.update(split=split, augmented=aug, draws=cfg.augment_copies if aug else 1,
                     augment=cfg.augment, seed=cfg.seed, proposals=common["proposals"],
                     features=common["features"])
            kd = {**common, "data": j["data_sha"], "stride": stride, "split": split, "aug": aug,
                  "draws": j["draws"], "max_windows": j.get("max_windows")}
            if not aug:  # unperturbed shards (val / test) are shared by every augmentation setting
                for k in ("augment", "copies", "seed"):
                    kd.pop(k)
            # options added after CACHE_VERSION 1 enter the key only when on, so the shards of
            # configs without them keep their keys
            if aug and cfg.accel_aug():
                j["accel_aug"] = cfg.accel_aug()
                kd["accel_aug"] = j["accel_aug"]
            if split == "train" and cfg.label_max_end_m is not None:
                kd["endpoint_column"] = True  # the filter needs the label endpoint error
            if split == "train" and cfg.label_options():  # val / test keep the base label
                j["label"] = kd["label"] = cfg.label_options()
            key = hashlib.sha256(json.dumps(kd, sort_keys=True).encode()).hexdigest()[:24]
            j["out"] = str(cache / f"{source}_{j['scenario_id']}_{key}.npz")
            jobs.append(j)
            for ro in (rollouts if source == "ngsim" and split == "train" else []):
                # one more shard per train pair and rollout planner: its windows with the ego
                # where the planner drives it (separate windows, so every epoch sees them)
                jr = {**{k: v for k, v in j.items() if k not in ("accel_aug", "out")},
                      "augmented": False, "draws": 1, "rollout": ro}
                kr = {**{k: v for k, v in kd.items() if k not in ("augment", "copies", "accel_aug")},
                      "aug": False, "draws": 1, "rollout": _rollout_key(ro)}
                key = hashlib.sha256(json.dumps(kr, sort_keys=True).encode()).hexdigest()[:24]
                jr["out"] = str(cache / f"{source}_rollout_{j['scenario_id']}_{key}.npz")
                jobs.append(jr)
    if rollouts:
        prov["rollout_aug"] = rollouts
    return jobs, prov


def _rollout_spec(ro: dict) -> dict:
    """The rollout planner of ``rollout_aug`` with its checkpoint's sha256 (a cache key part):
    a ``driveirl`` planner without a checkpoint option rolls out the shipped model."""
    spec = {"planner": ro["planner"], "options": dict(ro.get("options") or {})}
    if spec["planner"] == "driveirl":
        from driveirl.planning.model import default_checkpoint_path

        ck = spec["options"].get("checkpoint") or default_checkpoint_path()
        if ck is None or not Path(ck).is_file():
            raise FileNotFoundError(f"rollout_aug: checkpoint not found: {ck}")
        spec["options"]["checkpoint"] = str(ck)
        spec["checkpoint_sha256"] = _sha256_file(Path(ck))
    return spec


def _rollout_key(spec: dict) -> dict:
    """A rollout spec as a cache key part: a checkpoint is named by its sha256, not its path,
    so moving or renaming it keeps its shards."""
    if "checkpoint_sha256" not in spec:
        return spec
    return {**spec, "options": {k: v for k, v in spec["options"].items() if k != "checkpoint"}}


def _resolve_keep(job: dict) -> dict:
    """For capped jobs: the evenly spaced window starts to keep."""
    if job.get("max_windows") is None:
        return job
    from driveirl.learning.data.demos import window_starts

    log, _, _ = _load_source_log(job)
    ks = window_starts(log, job["stride_s"])
    return dict(job, keep=_even_subset(ks, job["max_windows"]))


def build_cache(jobs: list[dict], workers: int, progress=True) -> list[dict]:
    todo = [j for j in jobs if not Path(j["out"]).exists()]
    todo = [_resolve_keep(j) for j in todo]
    if todo:
        # biggest first: better load balance
        order = sorted(range(len(todo)), key=lambda i: -max(todo[i]["n_windows"], 0) * todo[i]["draws"])
        todo = [todo[i] for i in order]
        if workers > 1 and len(todo) > 1:
            ctx = mp.get_context("spawn")
            with ctx.Pool(workers) as pool:
                for _ in _progress(pool.imap_unordered(compute_shard, todo), len(todo),
                                   "features", progress):
                    pass
        else:
            for j in _progress(todo, len(todo), "features", progress):
                compute_shard(j)
    return [json.loads(Path(j["out"] + ".json").read_text()) for j in jobs]


# ------------------------------------------------------------------------------ train

def _epoch_samples(split: Split, epoch: int, cfg: TrainConfig, rng: np.random.Generator):
    """Sample indices of one epoch: one draw per window ((epoch + window hash) mod K),
    repeated per the balancing factors, shuffled."""
    by_window: dict[int, list[int]] = {}
    for i, w in enumerate(split.window):
        by_window.setdefault(int(w), []).append(i)
    chosen = []
    for w in sorted(by_window):
        opts = by_window[w]
        pick = opts[(epoch + w * 7919) % len(opts)]
        rep = 1
        if cfg.balance:
            rep = max([int(cfg.balance_factors.get(t, 1)) for t in split.tags[w]] + [1])
        chosen.extend([pick] * rep)
    chosen = np.array(chosen, np.int64)
    return chosen[rng.permutation(len(chosen))]


def warm_start(path: str, mcfg, fcfg) -> tuple[dict, dict]:
    """The weights (and BatchNorm statistics) of checkpoint ``path`` and its provenance;
    ``ConfigError`` when its model or feature config differs from ``mcfg`` / ``fcfg`` (checked
    before the feature cache is built, so a wrong checkpoint fails at once)."""
    from driveirl.planning.model import load_checkpoint

    if not Path(path).is_file():
        raise FileNotFoundError(f"init_checkpoint: checkpoint not found: {path}")
    init, meta = load_checkpoint(path)
    for what, mine in (("model config", mcfg), ("feature config", fcfg)):
        if meta[what.replace(" ", "_")] != mine:
            raise ConfigError(f"{path}: field 'init_checkpoint': its {what} differs from the "
                              f"training config's")
    return init.state_dict(), {"path": str(path), "sha256": _sha256_file(Path(path)), "name": meta.get("name")}


def _table(rows: list[dict]) -> str:
    head = (f"{'epoch':>5} {'lr':>8} {'train_nll':>9} {'train_top1':>10} {'val_nll':>8} "
            f"{'val_focal':>9} {'val_top1':>8} {'proj_l2_tr':>10} {'proj_l2_val':>11} "
            f"{'proj_l2yaw_val':>14} {'time_s':>7}")
    lines = [head]
    for r in rows:
        lines.append(f"{r['epoch']:>5d} {r['lr']:>8.2e} {r['train_nll']:>9.4f} {r['train_top1']:>10.3f} "
                     f"{r['val_nll']:>8.4f} {r['val_focal']:>9.4f} {r['val_top1']:>8.3f} "
                     f"{r['train_proj_l2_m']:>10.3f} {r['val_proj_l2_m']:>11.3f} "
                     f"{r['val_proj_l2_yaw']:>14.3f} {r['time_s']:>7.1f}")
    return "\n".join(lines)


def train(cfg: TrainConfig, log=print) -> dict:
    from driveirl.planning.model import ModelConfig, ScoringNetwork, count_parameters, save_checkpoint
    from driveirl.learning.data.demos import TAGS

    timings = {}
    t_all = time.perf_counter()
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(max(int(cfg.threads), 1))
    fcfg = cfg.feature_cfg()
    names = list(fcfg.enabled)
    mcfg = ModelConfig.from_dict({**ModelConfig().to_dict(), **cfg.model})
    init_state, init_prov = warm_start(cfg.init_checkpoint, mcfg, fcfg) if cfg.init_checkpoint else (None, None)

    t0 = time.perf_counter()
    jobs, prov = build_jobs(cfg, log)
    metas = build_cache(jobs, cfg.workers, cfg.progress)
    timings["cache_s"] = round(time.perf_counter() - t0, 1)

    by_split = {"train": ([], []), "val": ([], []), "test": ([], [])}
    for j, m in zip(jobs, metas):
        by_split[j["split"]][0].append(m)
        by_split[j["split"]][1].append(j["out"])
    splits = {s: _load_split(ms, ps, names) for s, (ms, ps) in by_split.items()}
    # dataset statistics
    stats = {"per_source": {}, "skipped": {}}
    for j, m in zip(jobs, metas):
        if m.get("rollout"):  # the same windows once more (rollout_aug): counted on their own
            ro = stats.setdefault("rollout", {"shards": 0, "windows": 0, "no_safe": 0})
            ro["shards"] += 1
            ro["windows"] += m["windows"]
            ro["no_safe"] += m["skipped"]["no_safe"]
            continue
        st = stats["per_source"].setdefault(m["source"], {
            "scenarios": 0, "windows": 0, "windows_by_split": {"train": 0, "val": 0, "test": 0},
            "tags": {t: 0 for t in TAGS}})
        st["scenarios"] += 1
        st["windows"] += m["windows"]
        st["windows_by_split"][m["split"]] += m["windows"]
        for tags in m["tags"].values():
            for t in tags:
                st["tags"][t] += 1
        sk = stats["skipped"].setdefault(m["source"], {"no_safe": 0, "samples": 0})
        sk["no_safe"] += m["skipped"]["no_safe"]
        sk["samples"] += m["windows"] * m["draws"]
    for s, sp in splits.items():
        stats[f"{s}_samples"] = int(len(sp.gt))
        stats[f"{s}_windows"] = int(sp.n_windows)
        stats[f"{s}_proj_l2_m"] = float(np.mean(sp.l2)) if len(sp.l2) else float("nan")
        stats[f"{s}_proj_l2_yaw"] = float(np.mean(sp.l2_yaw)) if len(sp.l2_yaw) else float("nan")
        stats[f"{s}_proj_l2_frac_gt_1p5"] = float(np.mean(sp.l2 > 1.5)) if len(sp.l2) else float("nan")
        stats[f"{s}_candidates_mean"] = float(np.mean(sp.count)) if len(sp.count) else float("nan")
    if "rollout" in stats:
        tr_ro = splits["train"].draw >= ROLLOUT_DRAW
        stats["rollout"]["samples"] = int(tr_ro.sum())
        stats["rollout"]["proj_l2_m"] = float(np.mean(splits["train"].l2[tr_ro])) if tr_ro.any() else float("nan")
    log(f"data: {json.dumps({k: v for k, v in stats.items() if k != 'per_source'})}")
    if cfg.label_max_end_m is not None or cfg.label_max_l2_m is not None:
        splits["train"], lf = apply_label_filter(splits["train"], cfg.label_max_end_m,
                                                 cfg.label_max_l2_m, cfg.label_filter_sources)
        stats["label_filter"] = {"max_end_m": cfg.label_max_end_m, "max_l2_m": cfg.label_max_l2_m,
                                 "sources": cfg.label_filter_sources,
                                 "per_source": lf}
        stats["train_samples_kept"] = int(len(splits["train"].gt))
        stats["train_proj_l2_kept_m"] = (float(np.mean(splits["train"].l2))
                                         if len(splits["train"].gt) else float("nan"))
        log(f"label filter (end > {cfg.label_max_end_m} m or L2 > {cfg.label_max_l2_m} m): "
            + "; ".join(f"{s} dropped {v['dropped']} of {v['samples']} train samples (L2 "
                        f"{v['l2_all_m']:.3f} -> {v['l2_kept_m']:.3f} m, end error "
                        f"{v['end_all_m']:.3f} -> {v['end_kept_m']:.3f} m)" for s, v in lf.items()))
    if cfg.accel_aug():
        stats["accel_aug"] = cfg.accel_aug()
    if len(splits["train"].gt) == 0 or len(splits["val"].gt) == 0:
        raise RuntimeError("no training or validation samples (check the sources)")

    if cfg.max_train_windows is not None or cfg.max_val_windows is not None:
        splits["train"] = subsample_windows(splits["train"], cfg.max_train_windows)
        splits["val"] = subsample_windows(splits["val"], cfg.max_val_windows)
        stats["train_samples_used"] = int(len(splits["train"].gt))
        stats["train_windows_used"] = int(len(np.unique(splits["train"].window)))
        stats["val_samples_used"] = int(len(splits["val"].gt))
        log(f"reduced budget: training on {stats['train_windows_used']} windows, validating on "
            f"{stats['val_samples_used']} samples")
    torch.manual_seed(cfg.seed)
    model = ScoringNetwork(mcfg, fcfg)
    if init_state is not None:
        model.load_state_dict(init_state)
        prov["init_checkpoint"] = init_prov
        log(f"warm start from {cfg.init_checkpoint} (sha256 {init_prov['sha256'][:12]})")
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingWarmRestarts(opt, T_0=cfg.t0_epochs,
                                                                 eta_min=cfg.eta_min)
    rng = np.random.default_rng(cfg.seed)
    rows = []
    tr = splits["train"]
    t_train = time.perf_counter()
    for epoch in range(cfg.epochs):
        te = time.perf_counter()
        model.train()
        order = _epoch_samples(tr, epoch, cfg, rng)
        nb = int(math.ceil(len(order) / cfg.batch_size))
        lr_epoch = opt.param_groups[0]["lr"]
        s_nll = s_foc = s_top = 0.0
        n_seen = 0
        batches = range(nb)
        for bi in _progress(batches, nb, f"epoch {epoch + 1}/{cfg.epochs}", cfg.progress):
            idx = order[bi * cfg.batch_size:(bi + 1) * cfg.batch_size]
            feats, scene, gt = _batch(tr, idx, names)
            logp, _ = scene_log_softmax(model(feats), scene, len(idx))
            lg = logp[torch.arange(len(idx)), gt]
            loss = focal_nll(lg, cfg.focal_gamma).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            if cfg.scheduler_step == "batch":
                sched.step(epoch + (bi + 1) / nb)
            with torch.no_grad():
                s_nll += float(-lg.sum())
                s_foc += float(loss) * len(idx)
                s_top += float((logp.argmax(1) == gt).sum())
                n_seen += len(idx)
        if cfg.scheduler_step != "batch":
            sched.step()
        val = evaluate(model, splits["val"], names, cfg.focal_gamma)
        row = {"epoch": epoch + 1, "lr": lr_epoch, "train_nll": s_nll / n_seen,
               "train_focal": s_foc / n_seen, "train_top1": s_top / n_seen,
               "val_nll": val["nll"], "val_focal": val["focal"], "val_top1": val["top1"],
               "train_proj_l2_m": stats["train_proj_l2_m"], "val_proj_l2_m": stats["val_proj_l2_m"],
               "val_proj_l2_yaw": stats["val_proj_l2_yaw"], "time_s": time.perf_counter() - te}
        rows.append(row)
        log(f"epoch {epoch + 1}: train nll {row['train_nll']:.4f} top1 {row['train_top1']:.3f} | "
            f"val nll {row['val_nll']:.4f} focal {row['val_focal']:.4f} top1 {row['val_top1']:.3f}")
    timings["epochs_s"] = round(time.perf_counter() - t_train, 1)
    test = evaluate(model, splits["test"], names, cfg.focal_gamma, per_tag=True) if len(splits["test"].gt) else {}
    timings["total_s"] = round(time.perf_counter() - t_all, 1)
    table = _table(rows)
    log(table)
    log(f"expert-projection L2 (val, unperturbed): {stats['val_proj_l2_m']:.3f} m, with yaw "
        f"{stats['val_proj_l2_yaw']:.3f}; train (augmented): {stats['train_proj_l2_m']:.3f} m")
    if test:
        log(f"test: nll {test['nll']:.4f} top1 {test['top1']:.3f}")
    try:
        import importlib.metadata as md

        version = md.version("driveirl-cosim")
    except Exception:  # pragma: no cover
        version = None
    meta = {
        "trained": True, "name": cfg.name, "train_config": _cfg_dict(cfg),
        "proposal_config": _cfg_dict(cfg.proposal_cfg()),
        "prediction_config": _cfg_dict(PredictionConfig()), "safety_config": _cfg_dict(SafetyConfig()),
        "normalisation": "per-feature BatchNorm1d; running mean/var are buffers in state_dict",
        "metrics": rows, "table": table, "test": test, "dataset": stats,
        "data_hashes": prov, "timings": timings, "parameters": count_parameters(model),
        "provenance": {"package": "driveirl-cosim", "version": version,
                       "time_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                       "python": sys.version.split()[0], "torch": str(torch.__version__),
                       "numpy": str(np.__version__)},
        "loss": (f"focal max-ent NLL, gamma {cfg.focal_gamma}, softmax per scene over its "
                 f"{'candidates' if cfg.label_set == 'all' else 'safe candidates'}, label: "
                 + ("the expert's own future" if cfg.demo == "ground_truth" else
                    f"projection by {'L2 with yaw' if cfg.projection == 'l2_yaw' else 'average L2'}")),
    }
    if cfg.note:
        meta["note"] = cfg.note
    if cfg.out:
        save_checkpoint(cfg.out, model, mcfg, fcfg, meta=meta, trained=True)
        log(f"wrote {cfg.out}")
    return {"model": model, "metrics": rows, "meta": meta, "test": test, "stats": stats,
            "timings": timings}


def main(args) -> int:
    overrides = {}
    if getattr(args, "out", None):
        overrides["out"] = args.out
    if getattr(args, "epochs", None) is not None:
        overrides["epochs"] = args.epochs
    if getattr(args, "workers", None) is not None:
        overrides["workers"] = args.workers
    if getattr(args, "cache_dir", None):
        overrides["cache_dir"] = args.cache_dir
    if getattr(args, "threads", None) is not None:
        overrides["threads"] = args.threads
    try:
        cfg = TrainConfig.load(args.config, overrides)
        train(cfg)
    except (ConfigError, FileNotFoundError) as err:
        print(f"driveirl train: error: {err}", file=sys.stderr)
        return 2
    return 0
