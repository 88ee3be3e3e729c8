"""A synthetic highway car-following set: SUMO leaders at 0-30 m/s, the calibrated expert behind.

The NGSIM I-80 pairs are congested traffic (follower mean speed mostly below 15 m/s) and the
Strip's limit is 15.6 m/s, so neither shows a follower at highway speed. This set does: every
pair is a leader with a scripted speed profile and a follower driven by SUMO's expert type
(EIDM with the parameters fitted to the NGSIM training pairs, ``cosim/expert_params.json``),
simulated by :func:`cosim.calibration.simulate_pairs` (one single-lane 65 mph road per pair,
the leader replayed exactly). The result is a ``pairs.npz`` of the NGSIM format, so
``driveirl eval-cf --pairs DIR`` grades a planner on it and ``driveirl train`` reads it as a
``pairs`` source; its held-out split is the project's 3:1:1 split by pair id
(``--split irl-val`` / ``irl-test``).

Leader profile of pair i (``default_rng([seed, i])``): a start speed ~ U(16, 28) m/s, then
segments of U(4, 12) s, each one of: cruise (hold the speed), change to a new target speed
~ U(14, 28.5) m/s at U(0.4, 1.5) m/s^2 up or U(0.5, 3) m/s^2 down, or (probability 0.1) a hard
brake at U(3, 6) m/s^2 to U(0, 10) m/s; the commanded acceleration passes a first-order lag
(0.6 s) so the leader's jerk is bounded, plus a small AR(1) speed wobble (0.1 m/s^2). The
follower starts at the leader's speed + U(-2, 2) m/s with a net gap of 2 m + U(0.8, 2.2) s x
its speed. Leader length ~ U(4.2, 5.2) m. Deterministic for a seed and a count (SUMO's EIDM
noise draws from the simulation's shared streams, so the whole set is one simulation).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from driveirl.argtypes import int_at_least
from driveirl.learning.data.ngsim import FOLLOWER_LENGTH_M, NPZ_NAME, Pair, load_pairs, save_pairs

DT_S = 0.1  # [s] sample step (SUMO step = the NGSIM pairs' 10 Hz)
DEFAULT_PAIRS = 300
DEFAULT_DURATION_S = 60.0  # [s] per pair
DEFAULT_OUT = Path("results/cache/highway_cf")
V_START_MPS = (16.0, 28.0)  # [m/s] leader start speed range
V_TARGET_MPS = (14.0, 28.5)  # [m/s] targets of the speed changes (below the road's 29.06 m/s)
SEGMENT_S = (4.0, 12.0)  # [s] duration of one profile segment
ACCEL_UP_MPS2 = (0.4, 1.5)
ACCEL_DOWN_MPS2 = (0.5, 3.0)
HARD_BRAKE_P = 0.1
HARD_BRAKE_MPS2 = (3.0, 6.0)
HARD_BRAKE_TO_MPS = (0.0, 10.0)
LAG_S = 0.6  # [s] first-order lag of the commanded acceleration
WOBBLE_MPS2 = 0.1  # [m/s^2] AR(1) acceleration noise
FOLLOWER_DV_MPS = 2.0  # [m/s] follower start speed = leader's +- this
HEADWAY_S = (0.8, 2.2)  # [s] follower start time gap
LEADER_LENGTH_M = (4.2, 5.2)


def leader_speed(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n,) [m/s] one leader speed profile at DT_S (see the module doc)."""
    target = np.empty(n)  # [m/s] the segment's target speed at every step
    rate = np.empty(n)  # [m/s^2] the segment's acceleration bound (0: cruise)
    v0 = rng.uniform(*V_START_MPS)
    last, k = v0, 0
    while k < n:
        seg = slice(k, k + int(round(rng.uniform(*SEGMENT_S) / DT_S)))
        kind = rng.uniform()
        if kind < HARD_BRAKE_P:
            last, r = rng.uniform(*HARD_BRAKE_TO_MPS), rng.uniform(*HARD_BRAKE_MPS2)
        elif kind < 0.4:
            r = 0.0  # cruise: hold the speed reached
        else:
            new = rng.uniform(*V_TARGET_MPS)
            r = rng.uniform(*(ACCEL_UP_MPS2 if new > last else ACCEL_DOWN_MPS2))
            last = new
        target[seg], rate[seg] = last, r
        k = seg.stop
    v = np.empty(n)
    v[0] = v0
    a = wobble = 0.0
    alpha = DT_S / LAG_S
    for i in range(1, n):
        want = min(max((target[i] - v[i - 1]) / DT_S, -rate[i]), rate[i])
        a += alpha * (want - a)
        wobble = 0.95 * wobble + rng.normal(0.0, WOBBLE_MPS2 * 0.3)
        v[i] = min(max(v[i - 1] + (a + wobble) * DT_S, 0.0), V_TARGET_MPS[1])
    return v


def leader_pairs(n_pairs: int, seed: int, duration_s: float) -> list[Pair]:
    """The leaders with the follower's start state (its arrays hold only the start: the
    simulation fills them in)."""
    n = int(round(duration_s / DT_S)) + 1
    t = np.arange(n) * DT_S
    out = []
    for i in range(n_pairs):
        rng = np.random.default_rng([seed, i])
        vl = leader_speed(rng, n)
        length = rng.uniform(*LEADER_LENGTH_M)
        vf0 = min(max(vl[0] + rng.uniform(-FOLLOWER_DV_MPS, FOLLOWER_DV_MPS), 0.0), V_TARGET_MPS[1])
        gap0 = 2.0 + rng.uniform(*HEADWAY_S) * vf0
        xl = np.concatenate([[0.0], np.cumsum(0.5 * (vl[1:] + vl[:-1]) * DT_S)]) + gap0 + length
        al = np.gradient(vl, DT_S)
        out.append(Pair(pair_id=f"hwcf_s{seed}_{i:04d}", t=t, x_follower=np.zeros(n), v_follower=np.full(n, vf0),
                        a_follower=np.zeros(n), x_leader=xl, v_leader=vl, a_leader=al,
                        leader_length=np.full(n, length), source="highway_cf"))
    return out


def simulate(n_pairs: int = DEFAULT_PAIRS, seed: int = 0, duration_s: float = DEFAULT_DURATION_S) -> list[Pair]:
    """Every pair with its follower driven by the calibrated expert in SUMO."""
    from cosim.calibration import simulate_pairs
    from cosim.sumo.backend import EXPERT_PARAMS_FILE

    params = json.loads(EXPERT_PARAMS_FILE.read_text())["vtype"] if EXPERT_PARAMS_FILE.exists() else {}
    leaders = leader_pairs(n_pairs, seed, duration_s)
    sim = simulate_pairs(leaders, params, seed=seed)
    if sim.teleports:
        raise RuntimeError(f"highway_cf: SUMO teleported {sim.teleports} vehicles")
    out = []
    for p, r in zip(leaders, sim.runs):
        x_f = np.asarray(r.x_follower, float)
        v_f = np.asarray(r.v_follower, float)
        out.append(Pair(pair_id=p.pair_id, t=p.t, x_follower=x_f, v_follower=v_f,
                        a_follower=np.gradient(v_f, DT_S), x_leader=np.asarray(r.x_leader, float),
                        v_leader=p.v_leader, a_leader=p.a_leader, leader_length=p.leader_length,
                        source="highway_cf", follower_length=FOLLOWER_LENGTH_M))
    return out


def manifest(pairs: list[Pair], seed: int, duration_s: float) -> dict:
    v = np.concatenate([p.v_follower for p in pairs])
    return {"generator": "cosim highway-cf", "seed": seed, "pairs": len(pairs), "duration_s": duration_s,
            "follower_speed_mps": {"mean": round(float(v.mean()), 3),
                                   "p5_p50_p95": [round(float(q), 3) for q in np.percentile(v, [5, 50, 95])]},
            "collision_free_frac": float(np.mean([bool((p.net_gap > 0).all()) for p in pairs])),
            "min_net_gap_m": round(float(min(p.net_gap.min() for p in pairs)), 3)}


# --- command line (wired into `cosim` by cosim/cli.py) ---------------------------------------
def add_highway_cf_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "highway-cf", help="generate the synthetic highway car-following pairs (SUMO leaders, calibrated expert follower)",
        description="Write DIR/pairs.npz (NGSIM format) for `driveirl eval-cf --pairs DIR` and training.")
    p.add_argument("--pairs", type=int_at_least(1), default=DEFAULT_PAIRS, help=f"number of pairs (default {DEFAULT_PAIRS})")
    p.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    p.add_argument("--duration", type=float, default=DEFAULT_DURATION_S, help=f"[s] per pair (default {DEFAULT_DURATION_S:g})")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    p.set_defaults(func=main_highway_cf)
    return p


def main_highway_cf(args) -> int:
    from cosim.cli import UsageError, check_writable_dir

    try:
        if not 11.0 <= args.duration <= 600.0:
            raise UsageError(f"--duration: expected 11-600 s (a training window needs 11 s), got {args.duration:g}")
        check_writable_dir(args.out, "--out")
    except UsageError as err:
        print(f"cosim highway-cf: error: {err}", file=sys.stderr)
        return 2
    wall0 = time.perf_counter()
    pairs = simulate(args.pairs, args.seed, args.duration)
    path = save_pairs(pairs, args.out / NPZ_NAME)
    man = manifest(pairs, args.seed, args.duration)
    (args.out / "manifest.json").write_text(json.dumps(man, indent=1) + "\n")
    assert len(load_pairs(path)) == len(pairs)
    print(f"wrote {len(pairs)} pairs to {path} in {time.perf_counter() - wall0:.1f} s; follower speed "
          f"mean {man['follower_speed_mps']['mean']} m/s (p5/p50/p95 {man['follower_speed_mps']['p5_p50_p95']}), "
          f"collision-free {man['collision_free_frac'] * 100:.0f} %")
    return 0
