"""Augmentation of the training windows (train split only; train.py steps 4 and the DAgger
rollouts): the perturbed initial pose, the acceleration offset, and scenes whose ego is where a
planner drives it in closed loop."""
from __future__ import annotations

import hashlib
import math
from dataclasses import replace

import numpy as np

from driveirl.api import DEFAULT_HISTORY_S, PlannerInput
from driveirl.geometry import wrap_angle

AUG_NOISE = {"low": (1.2, 0.8, 0.1, 0.1), "high": (2.5, 1.5, 0.3, 0.2), "none": (0.0, 0.0, 0.0, 0.0)}


def scenario_hash(s: str) -> int:
    return int(hashlib.sha256(s.encode()).hexdigest()[:8], 16)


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
    return np.random.default_rng([seed, scenario_hash(scenario_id), int(k0), int(draw), ACCEL_STREAM])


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


ROLLOUT_DRAW = 1000  # draw index of a rollout sample in a shard's rows (pose draws are 0..K-1)


def rollout_scenes(pair, demos, planner, history_s: float = DEFAULT_HISTORY_S) -> list:
    """The scene of each NGSIM window of ``pair`` with the ego where ``planner`` drives it.

    ``planner`` replays the whole pair in closed loop exactly as ``driveirl eval-cf`` does
    (:func:`driveirl.evaluation.carfollow.replay_pair`); at each window's t0 the ego state and its
    ``history_s`` of history are replaced by the rollout's (moved from eval-cf's frame to the log's, times
    those of the demonstration), while the leader and the expert future stay the human's.
    """
    from driveirl.evaluation import carfollow

    res = carfollow.replay_pair(pair, planner, keep_states=True)
    origin, _, _ = carfollow.scene(pair)
    states = res.ego_states
    n_hist = int(round(history_s / carfollow.DT_S))
    out = []
    for d in demos:
        k = int(d.k0)
        dt = float(d.scene.t) - float(states[k].t)  # eval-cf's clock -> the log's
        moved = [replace(e, x=float(e.x + origin), t=float(e.t + dt)) for e in states[max(k - n_hist, 0):k + 1]]
        out.append(replace(d.scene, ego=moved[-1], ego_history=tuple(moved[:-1])))
    return out
