"""Fit the SUMO expert driver's car-following parameters to the NGSIM I-80 training pairs.

Protocol (free simulation, as in the NGSIM paper's held-out evaluation): for every pair, the
real leader is replayed from the data and the follower, the expert vehicle type (EIDM, the
attributes of ``cosim.sumo.backend.EXPERT_VTYPE_DEFAULTS`` with the candidate values), drives
freely behind it from the real follower's initial position and speed; the objective is the
mean over pairs of the spacing RMSE [m] between the simulated and the real follower.

One SUMO simulation (libsumo, ``--step-length 0.1``, 10 Hz like the data) holds all pairs at
once: pair i runs on its own single-lane road ``r<i>`` (a generated network of parallel,
unconnected straight roads, so pairs cannot interact), starting at simulation time 0. After the
insertion step the vehicles stand at their initial positions (data sample 0); before every
step the leader (speedMode 0, no checks) gets the speed that brings its front bumper exactly
to the data's next position (``setSpeed``; SUMO's Euler update moves it by speed x 0.1 s), so
its replay matches the data to float precision and its reported speed is the data's mean speed
over the step. Vehicles are removed when their pair ends. Collisions only warn and SUMO never
teleports (``--time-to-teleport -1``); both are counted. The pairs cannot interact physically;
EIDM's random estimation errors (kept: they are part of the expert) draw from SUMO's shared
random streams, so a pair's noise realization depends on the set simulated with it; for a given
set and seed everything is deterministic.

Search: scipy's differential evolution (fixed seed, deferred updating, so the result does not
depend on the number of worker processes; the starting vector is in its first population) over
a few EIDM attributes within bounds, on the training pairs (or a deterministic subsample), then
a short bounded Nelder-Mead polish from the best point; the result is then evaluated on all
training pairs and on the held-out pairs, never searched.

Split: the project's shared 3:1:1 split by pair id (:func:`driveirl.learning.data.split.split_of`, split
seed 0), the one DriveIRL trains, validates and is tested on (``driveirl eval-cf --split
irl-*``): the search sees only the ``train`` pairs (56 of the 100), and the fit is reported on
``val`` (22) and ``test`` (22). So the expert that records the SUMO demonstrations was never
fitted to a pair DriveIRL is validated or tested on. ``cosim calibrate-expert`` writes
``cosim/expert_params.json``, which ``cosim.sumo.backend`` then loads into ``EXPERT_VTYPE``.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from driveirl.argtypes import int_at_least
from driveirl.learning.data.ngsim import Pair, load_pairs
from driveirl.learning.data.split import split_of

STEP_S = 0.1  # [s] SUMO step = the data's sample step
ROAD_SPEED_MPS = 65 * 0.44704  # [m/s] lane speed of the calibration roads (65 mph freeway)
START_POS_M = 10.0  # [m] the follower's front bumper at the start, from the road's start
ROAD_SPACING_M = 20.0  # [m] between the parallel roads
FOLLOWER_WIDTH_M = 1.8
EXPERT_PARAMS_PATH = Path(__file__).resolve().parent / "expert_params.json"

# The attributes fitted by default and their search bounds. Others (e.g. "treaction",
# "jerkmax", "delta", "sigmagap") can be added with --params NAME:LO:HI.
# A one-at-a-time sensitivity check on the 80 training pairs (start 4.70 m) showed tau, minGap,
# accel, decel and treaction to matter (0.05-1 m); delta, tpreview and speedFactor do not
# (< 0.01 m: the pairs stay far below the desired speed); the estimation-error sigmas only
# add noise (they are the expert's human-like imperfections and are kept, not fitted).
# Lower bounds keep the expert usable on the Strip: with decel free down to 0.5 m/s^2 the
# search ran to that bound (b = 0.53, train 4.39 m, val 5.12 m), a driver that brakes for
# red lights and stopped queues from far away; SUMO also uses decel in its safe-speed checks.
DEFAULT_BOUNDS: dict[str, tuple[float, float]] = {
    "accel": (0.5, 4.0),  # [m/s^2]
    "decel": (1.0, 5.0),  # [m/s^2] comfortable deceleration (IDM's b)
    "tau": (0.3, 2.5),  # [s] desired time headway
    "minGap": (0.5, 5.0),  # [m] standstill gap (IDM's s0)
    "treaction": (0.1, 2.0),  # [s] EIDM's maximal reaction time
}
# EIDM's own defaults (SUMO's MSCFModel_EIDM) for attributes the expert type does not set:
# used as the starting point when such an attribute is fitted.
EIDM_DEFAULTS = {"delta": 4.0, "treaction": 0.5, "tpreview": 4.0, "tPersDrive": 3.0, "tPersEstimate": 10.0,
                 "ccoolness": 0.99, "sigmaleader": 0.02, "sigmagap": 0.1, "sigmaerror": 0.04,
                 "jerkmax": 3.0, "epsilonacc": 1.0, "taccmax": 1.2, "Mflatness": 2.0, "Mbegin": 0.7}


def start_vtype() -> dict[str, str]:
    """The expert's unfitted attributes: EXPERT_VTYPE_DEFAULTS of the harness (not the fitted file)."""
    from cosim.sumo.backend import EXPERT_VTYPE_DEFAULTS

    return dict(EXPERT_VTYPE_DEFAULTS)


def start_value(name: str) -> float:
    vt = start_vtype()
    if name in vt:
        return float(vt[name])
    if name in EIDM_DEFAULTS:
        return EIDM_DEFAULTS[name]
    raise KeyError(f"no starting value known for '{name}'")


@dataclass(frozen=True)
class PairRun:
    """The free simulation of one pair."""

    pair_id: str
    x_follower: np.ndarray  # (n,) [m] simulated follower front bumper, data frame
    v_follower: np.ndarray  # (n,) [m/s]
    x_leader: np.ndarray  # (n,) [m] replayed leader front bumper as SUMO had it, data frame
    spacing_rmse_m: float
    speed_rmse_mps: float
    min_gap_m: float  # [m] minimum net gap (simulated follower behind the real leader)
    collision_free: bool
    max_jump_m: float  # [m] largest |position step - speed x dt| of the follower (teleport check)


@dataclass(frozen=True)
class SimResult:
    runs: list[PairRun]
    teleports: int  # SUMO teleports, all pairs (must be 0)
    collisions: int  # SUMO collision events, all pairs
    wall_s: float

    @property
    def mean_spacing_rmse_m(self) -> float:
        return float(np.mean([r.spacing_rmse_m for r in self.runs]))

    @property
    def mean_speed_rmse_mps(self) -> float:
        return float(np.mean([r.speed_rmse_mps for r in self.runs]))


# --- the network of parallel roads ---------------------------------------------------------
_NET_CACHE: dict[tuple[int, int], Path] = {}


def road_length_m(pairs: list[Pair]) -> int:
    """[m] long enough for every pair (follower start to the leader's furthest point), +100 m."""
    need = max(float(p.x_leader.max() - p.x_follower[0]) for p in pairs) + START_POS_M + 100.0
    return int(math.ceil(need / 100.0) * 100)


def build_network(n_roads: int, length_m: int, folder: Path | None = None) -> Path:
    """A net of ``n_roads`` parallel, unconnected single-lane straight roads ``r<i>`` (cached)."""
    key = (n_roads, length_m)
    if folder is None and key in _NET_CACHE and _NET_CACHE[key].exists():
        return _NET_CACHE[key]
    from cosim.sumo.networks import netconvert_binary

    folder = Path(folder) if folder is not None else Path(tempfile.mkdtemp(prefix="cosim_calib_net_"))
    folder.mkdir(parents=True, exist_ok=True)
    nodes = ["<nodes>"]
    edges = ["<edges>"]
    for i in range(n_roads):
        y = i * ROAD_SPACING_M
        nodes.append(f'  <node id="a{i}" x="0" y="{y:.1f}" type="dead_end"/>')
        nodes.append(f'  <node id="b{i}" x="{length_m}" y="{y:.1f}" type="dead_end"/>')
        edges.append(f'  <edge id="r{i}" from="a{i}" to="b{i}" numLanes="1" speed="{ROAD_SPEED_MPS:.4f}" width="3.7"/>')
    (folder / "roads.nod.xml").write_text("\n".join(nodes + ["</nodes>"]) + "\n")
    (folder / "roads.edg.xml").write_text("\n".join(edges + ["</edges>"]) + "\n")
    net = folder / "roads.net.xml"
    cmd = [str(netconvert_binary()), "-n", "roads.nod.xml", "-e", "roads.edg.xml", "-o", net.name,
           "--offset.disable-normalization", "true", "--no-turnarounds", "true", "--no-internal-links", "true"]
    out = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=300)
    if out.returncode != 0 or not net.exists():
        raise RuntimeError(f"netconvert failed: {out.stderr.strip()}")
    if key not in _NET_CACHE:
        _NET_CACHE[key] = net
    return net


def _attrs(d: dict) -> str:
    return " ".join(f"{k}={quoteattr(str(v))}" for k, v in d.items() if v is not None)


def expert_vtype(params: dict[str, float]) -> dict[str, str]:
    """The expert's vType attributes with ``params`` in place of the defaults."""
    vt = start_vtype()
    vt.update({k: _fmt(v) for k, v in params.items()})
    return vt


def _fmt(v) -> str:
    return f"{float(v):.6g}" if isinstance(v, (int, float, np.floating)) else str(v)


def write_routes(path: Path, pairs: list[Pair], vtype: dict[str, str]) -> None:
    lines = ["<routes>"]
    lines.append(f"  <vType {_attrs(dict(id='expert', vClass='passenger', length=_fmt(pairs[0].follower_length), width=FOLLOWER_WIDTH_M, **{k: v for k, v in vtype.items() if k not in ('id', 'length', 'width', 'vClass')}))}/>")
    for i, p in enumerate(pairs):
        lines.append(f"  <vType {_attrs(dict(id=f'lead{i}', vClass='passenger', length=_fmt(p.leader_length[0]), width=FOLLOWER_WIDTH_M, carFollowModel='Krauss', accel=10, decel=10, emergencyDecel=20, sigma=0, minGap=0.5, speedFactor=1, speedDev=0))}/>")
    for i, p in enumerate(pairs):
        origin = float(p.x_follower[0]) - START_POS_M
        lines.append(f'  <route id="route{i}" edges="r{i}"/>')
        lines.append(f"  <vehicle {_attrs(dict(id=f'L{i}', type=f'lead{i}', route=f'route{i}', depart='0', departLane='0', departPos=f'{float(p.x_leader[0]) - origin:.4f}', departSpeed=f'{max(float(p.v_leader[0]), 0.0):.4f}', insertionChecks='none'))}/>")
        lines.append(f"  <vehicle {_attrs(dict(id=f'F{i}', type='expert', route=f'route{i}', depart='0', departLane='0', departPos=f'{START_POS_M:.4f}', departSpeed=f'{max(float(p.v_follower[0]), 0.0):.4f}', insertionChecks='none'))}/>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")


# --- one simulation of many pairs ----------------------------------------------------------
def simulate_pairs(pairs: list[Pair], params: dict[str, float] | None = None, seed: int = 0,
                   work_dir: Path | None = None) -> SimResult:
    """Free simulation of the expert type (with ``params``) behind every pair's real leader."""
    import libsumo as tc
    from libsumo import constants as K

    wall0 = time.perf_counter()
    if not pairs:
        raise ValueError("no pairs to simulate")
    for p in pairs:
        if abs(p.dt - STEP_S) > 1e-6:
            raise ValueError(f"pair {p.pair_id}: sample step {p.dt} s, expected {STEP_S} s")
    net = build_network(len(pairs), road_length_m(pairs))
    tmp = None
    if work_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="cosim_calib_")
        work_dir = Path(tmp.name)
    work_dir = Path(work_dir)
    routes = work_dir / "pairs.rou.xml"
    write_routes(routes, pairs, expert_vtype(params or {}))
    m = len(pairs)
    n = np.array([p.n for p in pairs])
    origin = np.array([float(p.x_follower[0]) - START_POS_M for p in pairs])
    x_f = np.full((m, n.max()), np.nan)
    v_f = np.full((m, n.max()), np.nan)
    x_l = np.full((m, n.max()), np.nan)
    teleports = collisions = 0
    tc.start(["sumo", "-n", str(net), "-r", str(routes), "--step-length", str(STEP_S), "--seed", str(seed),
              "--begin", "0", "--collision.action", "warn", "--collision.mingap-factor", "0",
              "--time-to-teleport", "-1", "--no-step-log", "true", "--duration-log.disable", "true",
              "--no-warnings", "true", "--log", os.devnull])
    try:
        tc.simulationStep()  # the insertion step: everyone stands at data sample 0
        ids = set(tc.vehicle.getIDList())
        missing = [f"{c}{i}" for i in range(m) for c in "LF" if f"{c}{i}" not in ids]
        if missing:
            raise RuntimeError(f"SUMO did not insert {missing[:4]}")
        for i in range(m):
            tc.vehicle.setSpeedMode(f"L{i}", 0)
            tc.vehicle.setLaneChangeMode(f"F{i}", 0)
            tc.vehicle.subscribe(f"L{i}", [K.VAR_LANEPOSITION])
            tc.vehicle.subscribe(f"F{i}", [K.VAR_LANEPOSITION, K.VAR_SPEED])
        leaders_x = [np.asarray(p.x_leader, float) - origin[i] for i, p in enumerate(pairs)]
        active = list(range(m))
        for k in range(int(n.max())):
            res = tc.vehicle.getAllSubscriptionResults()
            for i in active:
                rf = res[f"F{i}"]
                x_f[i, k] = rf[K.VAR_LANEPOSITION] + origin[i]
                v_f[i, k] = rf[K.VAR_SPEED]
                x_l[i, k] = res[f"L{i}"][K.VAR_LANEPOSITION] + origin[i]
            still = []
            for i in active:
                if k + 1 < n[i]:
                    pos = res[f"L{i}"][K.VAR_LANEPOSITION]
                    tc.vehicle.setSpeed(f"L{i}", max((leaders_x[i][k + 1] - pos) / STEP_S, 0.0))
                    still.append(i)
                else:  # the pair is over
                    for vid in (f"L{i}", f"F{i}"):
                        tc.vehicle.unsubscribe(vid)
                        tc.vehicle.remove(vid)
            active = still
            if not active:
                break
            tc.simulationStep()
            teleports += tc.simulation.getStartingTeleportNumber()
            collisions += tc.simulation.getCollidingVehiclesNumber()
    finally:
        tc.close()
        if tmp is not None:
            tmp.cleanup()
    runs = []
    for i, p in enumerate(pairs):
        xs, vs, xl = x_f[i, : p.n], v_f[i, : p.n], x_l[i, : p.n]
        gap = p.x_leader - xs - p.leader_length
        jump = np.abs(np.diff(xs) - vs[1:] * STEP_S) if p.n > 1 else np.zeros(1)
        runs.append(PairRun(
            pair_id=p.pair_id, x_follower=xs, v_follower=vs, x_leader=xl,
            spacing_rmse_m=float(np.sqrt(np.mean((xs - p.x_follower) ** 2))),
            speed_rmse_mps=float(np.sqrt(np.mean((vs - p.v_follower) ** 2))),
            min_gap_m=float(gap.min()), collision_free=bool((gap > 0.0).all()), max_jump_m=float(jump.max())))
    return SimResult(runs=runs, teleports=int(teleports), collisions=int(collisions),
                     wall_s=time.perf_counter() - wall0)


# --- the search ----------------------------------------------------------------------------
def subsample(pairs: list[Pair], n: int | None, seed: int = 0) -> list[Pair]:
    """A deterministic subset of ``n`` pairs (ranked by a hash of the pair id), in input order."""
    if n is None or n >= len(pairs):
        return list(pairs)
    key = lambda p: hashlib.sha256(f"calib:{seed}:{p.pair_id}".encode()).digest()  # noqa: E731
    keep = {p.pair_id for p in sorted(pairs, key=key)[:n]}
    return [p for p in pairs if p.pair_id in keep]


SPLITS = ("train", "val", "test")  # the parts of split_of; the search uses "train" only


def split_parts(pairs: list[Pair], split_seed: int = 0) -> dict[str, list[Pair]]:
    """{'train', 'val', 'test'}: ``pairs`` by the shared 3:1:1 split (``split_of``), in input order."""
    parts: dict[str, list[Pair]] = {k: [] for k in SPLITS}
    for p in pairs:
        parts[split_of(p.pair_id, split_seed)].append(p)
    return parts


class Objective:
    """Mean spacing RMSE [m] over ``pairs`` of the expert with the parameters ``x`` (picklable)."""

    def __init__(self, names: list[str], pairs: list[Pair], seed: int = 0):
        self.names, self.pairs, self.seed = list(names), list(pairs), seed

    def params(self, x) -> dict[str, float]:
        return {k: float(v) for k, v in zip(self.names, x)}

    def __call__(self, x) -> float:
        try:
            r = simulate_pairs(self.pairs, self.params(x), seed=self.seed)
        except Exception:  # a SUMO failure for an odd candidate: rank it last, keep searching
            return 1e6
        return r.mean_spacing_rmse_m


def _pool_map(workers: int):
    """A map over ``workers`` spawned processes (each runs its own libsumo), or None."""
    if workers <= 1:
        return None, None
    import multiprocessing as mp

    pool = mp.get_context("spawn").Pool(workers)
    return pool, pool.map


def calibrate(pairs: list[Pair], bounds: dict[str, tuple[float, float]] | None = None, budget: int = 1500,
              search_pairs: int | None = None, seed: int = 0, split_seed: int = 0,
              workers: int = 2, sumo_seed: int = 0, polish_budget: int = 200, log=print) -> dict:
    """Fit ``bounds``' attributes on the ``train`` part of ``pairs`` (shared split, :func:`split_parts`);
    the JSON-ready record, with the fit also evaluated on the held-out ``val`` and ``test`` parts.

    Differential evolution (``budget`` evaluations, the starting vector in its first
    population, so the result is never worse than the start on the search pairs), then a
    bounded Nelder-Mead polish from its best point (``polish_budget`` evaluations, sequential)."""
    from scipy.optimize import differential_evolution, minimize

    wall0 = time.perf_counter()
    bounds = dict(bounds or DEFAULT_BOUNDS)
    names = list(bounds)
    parts = split_parts(pairs, split_seed)
    train = parts["train"]
    if not train:
        raise ValueError("no training pairs (split_of(pair_id) == 'train') to fit on")
    search = subsample(train, search_pairs, seed=seed)
    x0 = np.array([min(max(start_value(k), bounds[k][0]), bounds[k][1]) for k in names])
    obj = Objective(names, search, seed=sumo_seed)
    popsize = max(4, int(round(min(8, budget / (10 * len(names))))))  # individuals per parameter
    pop = popsize * len(names)
    maxiter = max(1, budget // pop - 1)  # the initial population counts as one generation
    log(f"calibrate: {len(names)} params {names}, {len(search)}/{len(train)} training pairs in the search, "
        f"DE popsize {pop} x {maxiter + 1} generations (budget {budget}), {workers} worker(s)")
    history: list[float] = []
    t_gen = [time.perf_counter()]

    def callback(intermediate_result):
        history.append(time.perf_counter() - t_gen[0])
        xk = intermediate_result.x
        log(f"  generation {len(history)}: best {float(intermediate_result.fun):.4f} m at "
            f"{dict(zip(names, np.round(xk, 3).tolist()))}  ({history[-1]:.0f} s)")

    pool, mapper = _pool_map(workers)
    try:
        res = differential_evolution(
            obj, [bounds[k] for k in names], x0=x0, seed=seed, popsize=popsize, maxiter=maxiter,
            tol=1e-3, mutation=(0.5, 1.0), recombination=0.7, init="latinhypercube", polish=False,
            updating="deferred", workers=mapper if mapper is not None else 1, callback=callback)
    finally:
        if pool is not None:
            pool.close()
            pool.join()
    de_s = time.perf_counter() - wall0
    best_x, best_f, polish = np.asarray(res.x, float), float(res.fun), None
    log(f"calibrate: DE done in {de_s:.0f} s, {res.nfev} evaluations, best {best_f:.4f} m")
    if polish_budget > 0:
        lo = np.array([bounds[k][0] for k in names])
        hi = np.array([bounds[k][1] for k in names])
        simplex = [best_x]
        for j in range(len(names)):  # 5 % of each range, inwards at an upper bound
            step = 0.05 * (hi[j] - lo[j])
            v = best_x.copy()
            v[j] = v[j] + step if v[j] + step <= hi[j] else v[j] - step
            simplex.append(v)
        pr = minimize(obj, best_x, method="Nelder-Mead", bounds=list(zip(lo, hi)),
                      options={"maxfev": polish_budget, "initial_simplex": np.array(simplex),
                               "xatol": 1e-3, "fatol": 1e-4})
        polish = {"method": "Nelder-Mead", "nfev": int(pr.nfev), "from_m": round(best_f, 4),
                  "to_m": round(float(pr.fun), 4)}
        if pr.fun < best_f:
            best_x, best_f = np.clip(np.asarray(pr.x, float), lo, hi), float(pr.fun)
        log(f"calibrate: polish {pr.nfev} evaluations, best {best_f:.4f} m")
    search_s = time.perf_counter() - wall0
    fitted = obj.params(best_x)
    start = {k: start_value(k) for k in names}
    log(f"calibrate: search done in {search_s:.0f} s; evaluating on train, val and test")
    evals = {}
    for label, params in (("fitted", fitted), ("start", start)):
        for split_name, ps in (("train", train), ("val", parts["val"]), ("test", parts["test"]),
                               ("search", search)):
            evals[(label, split_name)] = simulate_pairs(ps, params, seed=sumo_seed) if ps else None

    def summary(r: SimResult | None) -> dict:
        if r is None:  # an empty held-out part (only with a few pairs)
            return {"n_pairs": 0}
        return {"spacing_rmse_mean_m": round(r.mean_spacing_rmse_m, 4),
                "spacing_rmse_median_m": round(float(np.median([x.spacing_rmse_m for x in r.runs])), 4),
                "speed_rmse_mean_mps": round(r.mean_speed_rmse_mps, 4),
                "collision_free_frac": float(np.mean([x.collision_free for x in r.runs])),
                "min_gap_m": round(float(min(x.min_gap_m for x in r.runs)), 4),
                "teleports": r.teleports, "n_pairs": len(r.runs)}
    record = {
        "vtype": {k: float(_fmt(v)) for k, v in fitted.items()},
        "start_vtype": {k: float(v) for k, v in start.items()},
        "bounds": {k: list(v) for k, v in bounds.items()},
        "model": start_vtype().get("carFollowModel", "EIDM"),
        "objective": "mean over pairs of the spacing RMSE [m], free simulation behind the replayed leader",
        "train": {"fitted": summary(evals[("fitted", "train")]), "start": summary(evals[("start", "train")])},
        "val": {"fitted": summary(evals[("fitted", "val")]), "start": summary(evals[("start", "val")])},
        "test": {"fitted": summary(evals[("fitted", "test")]), "start": summary(evals[("start", "test")])},
        "search": {"fitted": summary(evals[("fitted", "search")]), "start": summary(evals[("start", "search")]),
                   "best_objective_m": round(best_f, 4)},
        "pairs": {"search": [p.pair_id for p in search], "train": [p.pair_id for p in train],
                  "val": [p.pair_id for p in parts["val"]], "test": [p.pair_id for p in parts["test"]]},
        "split": {"seed": split_seed, "method": "driveirl.learning.data.split.split_of (3:1:1 by sha256 of "
                  "'seed:pair_id'), shared with driveirl train and eval-cf --split irl-*",
                  "fit": "train", "held_out": ["val", "test"]},
        "optimizer": {"method": "scipy.optimize.differential_evolution", "seed": seed, "budget": budget,
                      "popsize_total": pop, "generations": int(res.nit), "nfev": int(res.nfev),
                      "message": str(res.message), "workers": workers, "polish": polish},
        "sumo": {"step_length_s": STEP_S, "seed": sumo_seed, "road_speed_mps": round(ROAD_SPEED_MPS, 3),
                 "version": _sumo_version()},
        "timing_s": {"search": round(search_s, 1), "total": round(time.perf_counter() - wall0, 1)},
    }
    return record


def _sumo_version() -> str:
    try:
        import sumolib

        return str(getattr(sumolib, "__version__", ""))
    except Exception:
        return ""


def parse_param_bounds(specs: list[str] | None) -> dict[str, tuple[float, float]]:
    """['accel:0.3:4', 'tau'] -> bounds (a bare name takes its default bounds)."""
    if not specs:
        return dict(DEFAULT_BOUNDS)
    out = {}
    for spec in specs:
        parts = spec.split(":")
        if len(parts) == 1 and parts[0] in DEFAULT_BOUNDS:
            out[parts[0]] = DEFAULT_BOUNDS[parts[0]]
        elif len(parts) == 3:
            lo, hi = float(parts[1]), float(parts[2])
            if not lo < hi:
                raise ValueError(f"--params {spec}: need LO < HI")
            out[parts[0]] = (lo, hi)
        else:
            raise ValueError(f"--params {spec}: expected NAME:LO:HI (or a default name: {', '.join(DEFAULT_BOUNDS)})")
        start_value(parts[0])  # a KeyError for unknown names
    return out


# --- command line (wired into `cosim` by cosim/cli.py) -------------------------------------
def add_calibrate_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``calibrate-expert`` on an argparse sub-parsers object; ``func`` = :func:`main_calibrate`."""
    p = subparsers.add_parser(
        "calibrate-expert", help="fit the expert's EIDM car-following parameters to the NGSIM training pairs",
        description="Free simulation in SUMO of the expert type behind each pair's replayed leader; "
                    "differential evolution on the mean spacing RMSE over the training pairs of the shared "
                    "3:1:1 split (split_of == 'train'), reported on them and on the held-out val and test "
                    "pairs; writes cosim/expert_params.json.")
    p.add_argument("--pairs", default=None,
                   help="vendored folder (default driveirl/learning/data/ngsim_i80), a pairs.npz, or the shared format folder")
    p.add_argument("--budget", type=int_at_least(1), default=1500, help="objective evaluations of the search (default 1500)")
    p.add_argument("--search-pairs", type=int_at_least(0), default=0,
                   help="training pairs used in the search (deterministic subsample; default 0 = all)")
    p.add_argument("--params", nargs="*", default=None,
                   help=f"attributes to fit as NAME:LO:HI (default {' '.join(f'{k}:{lo}:{hi}' for k, (lo, hi) in DEFAULT_BOUNDS.items())})")
    p.add_argument("--polish", type=int_at_least(0), default=200,
                   help="Nelder-Mead evaluations after the DE search (default 200, 0 = none)")
    p.add_argument("--seed", type=int, default=0, help="optimizer and subsample seed (default 0)")
    p.add_argument("--workers", type=int_at_least(1), default=2, help="processes for the search (default 2; same result for any)")
    p.add_argument("--out", default=str(EXPERT_PARAMS_PATH), help=f"output JSON (default {EXPERT_PARAMS_PATH})")
    p.set_defaults(func=main_calibrate)
    return p


def main_calibrate(args) -> int:
    try:
        bounds = parse_param_bounds(args.params)
        pairs = load_pairs(args.pairs)
        if not split_parts(pairs)["train"]:
            raise ValueError("no training pairs (split_of(pair_id) == 'train') among the pairs")
    except (FileNotFoundError, ValueError, KeyError) as err:
        print(f"cosim calibrate-expert: error: {err}", file=sys.stderr)
        return 2
    record = calibrate(pairs, bounds, budget=args.budget, search_pairs=args.search_pairs or None,
                       seed=args.seed, workers=args.workers, polish_budget=args.polish)
    record["pairs_source"] = str(args.pairs or "vendored")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(record, indent=1) + "\n")
    print(format_record(record))
    print(f"wrote {out}")
    return 0


def format_record(rec: dict) -> str:
    rows = ["| parameter | start | fitted | bounds |", "|---|---|---|---|"]
    for k, v in rec["vtype"].items():
        lo, hi = rec["bounds"][k]
        rows.append(f"| {k} | {rec['start_vtype'][k]:g} | {v:g} | [{lo:g}, {hi:g}] |")
    rows += ["", "| split | pairs | spacing RMSE start [m] | spacing RMSE fitted [m] | speed RMSE start / fitted [m/s] |",
             "|---|---|---|---|---|"]
    for split in ("train", "val", "test"):
        if split not in rec or not rec[split]["fitted"].get("n_pairs"):
            continue
        s, f = rec[split]["start"], rec[split]["fitted"]
        rows.append(f"| {split} | {f['n_pairs']} | {s['spacing_rmse_mean_m']:.3f} | {f['spacing_rmse_mean_m']:.3f} | "
                    f"{s['speed_rmse_mean_mps']:.3f} / {f['speed_rmse_mean_mps']:.3f} |")
    pol = rec["optimizer"].get("polish") or {}
    rows.append(f"\nsearch {rec['timing_s']['search']:.0f} s, total {rec['timing_s']['total']:.0f} s, "
                f"{rec['optimizer']['nfev']} DE + {pol.get('nfev', 0)} polish evaluations")
    return "\n".join(rows)
