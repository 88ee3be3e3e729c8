"""One window's sample (train.py step 3): the candidates exactly as the planner makes them, the
expert's future projected onto the label set, and the features of the kept candidates."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from driveirl.api import PlannerInput
from driveirl.geometry import wrap_angle
from driveirl.learning.config import LABEL_DEFAULTS
from driveirl.planning.features import compute_features
from driveirl.planning.generation import ProposalConfig, generate
from driveirl.planning.prediction import PredictionConfig, predict
from driveirl.planning.proposals import ProposalSet
from driveirl.planning.safety import SafetyConfig, safety_filter

YAW_WEIGHT = 2.5  # [m/rad] "l2 with yaw"
AGENT_RANGE_M = 120.0  # [m] as DriveIRLPlanner.agent_range_m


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
    return {"skip": None, "feats": {k: v.astype(np.float16) for k, v in feats.items()},
            "gt": gt_sub, "n": props.n, "n_safe": int(sub.n), "l2": l2, "l2_yaw": l2y,
            "l2_all": dmin_all, "accel": acc, "end": end, "cand_l2": cand.astype(np.float16)}
