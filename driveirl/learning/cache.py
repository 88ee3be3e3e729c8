"""The sharded feature cache (train.py step 5): one job per log / NGSIM pair and split with its
cache key, shards computed by spawn workers, and the progress bar they report through."""
from __future__ import annotations

import hashlib
import json
import math
import multiprocessing as mp
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from driveirl.learning.augment import (AUG_NOISE, ROLLOUT_DRAW, accel_rng, perturb_accel, perturb_ego,
                                       rollout_scenes, scenario_hash)
from driveirl.learning.config import TrainConfig, config_dict, source_kind
from driveirl.learning.data.split import split_of
from driveirl.learning.labels import window_sample
from driveirl.planning.features import FEATURE_NAMES, FeatureConfig
from driveirl.planning.generation import ProposalConfig
from driveirl.planning.prediction import PredictionConfig
from driveirl.planning.safety import SafetyConfig

CACHE_VERSION = 3  # 2: stop lines carry their heading in training scenes (demos.signals_at); a standing ego is not at fault; 3: a creeping one is (safety.py)


def _load_source_log(job):
    from driveirl.learning.data.demos import ngsim_log, ngsim_map
    from driveirl.learning.data.mapio import load_map
    from driveirl.runlog import RunLog

    if job["kind"] == "log":  # a `cosim record` log; else a car-following pair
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
                    run_id=job["scenario_id"], junctions=junctions, history_s=fcfg.history_needed_s)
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
                                                          job["rollout"].get("options")),
                                fcfg.history_needed_s)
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
                rng = np.random.default_rng([job["seed"], scenario_hash(job["scenario_id"]), d.k0, j])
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


def progress_bar(it, total, desc, on=True):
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


def sha256_file(p: Path) -> str:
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
    common = {"proposals": config_dict(pcfg), "features": fcfg.to_dict(),
              "prediction": config_dict(PredictionConfig()), "safety": config_dict(SafetyConfig()),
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
        kind = source_kind(source, scfg)
        if kind == "sumo_expert":
            d = Path(scfg.get("dir", "results/cache/demos/sumo_expert"))
            index_p = d / "index.json"
            if not index_p.exists():
                rc = scfg.get("record_config", "scenarios/record/record_default.yaml")
                raise FileNotFoundError(
                    f"{index_p} not found: record the SUMO-expert demonstrations first with "
                    f"`cosim record {rc} --out {d}`")
            index = json.loads(index_p.read_text())
            junctions = {net: j for net, j in index.get("intersections", {}).items()}
            prov[source] = {"index": str(index_p), "index_sha256": sha256_file(index_p),
                            "runs": len(index["runs"]), "logs": {}}
            for run in index["runs"]:
                lp = d / "logs" / f"{run['run_id']}.npz"
                sha = run.get("log_sha256") or sha256_file(lp)
                prov[source]["logs"][run["run_id"]] = sha
                net = index["networks"][0] if len(index["networks"]) == 1 else "strip"
                src_jobs.append({"kind": "log", "path": str(lp), "map": str(d / f"map_{net}.npz"),
                                 "junctions": junctions.get(net), "source": source,
                                 "scenario_id": run["run_id"], "data_sha": sha,
                                 "n_windows": int(run.get("windows", -1)), "stride_s": stride})
        else:  # pairs
            from driveirl.learning.data.ngsim import load_pairs

            if scfg.get("path") and not Path(scfg["path"]).exists():
                raise FileNotFoundError(f"{scfg['path']} not found: create the pairs first (the synthetic "
                                        f"highway set: `cosim highway-cf --out {scfg['path']}`)")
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
                src_jobs.append({"kind": "pair", "path": scfg.get("path"), "pair_id": p.pair_id,
                                 "source": source, "scenario_id": p.pair_id, "data_sha": sha,
                                 "n_windows": n_w, "stride_s": stride})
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
        from driveirl.planning.checkpoint import default_checkpoint_path

        ck = spec["options"].get("checkpoint") or default_checkpoint_path()
        if ck is None or not Path(ck).is_file():
            raise FileNotFoundError(f"rollout_aug: checkpoint not found: {ck}")
        spec["options"]["checkpoint"] = str(ck)
        spec["checkpoint_sha256"] = sha256_file(Path(ck))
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
    ks = window_starts(log, job["stride_s"], FeatureConfig.from_dict(job["features"]).history_needed_s)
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
                for _ in progress_bar(pool.imap_unordered(compute_shard, todo), len(todo),
                                   "features", progress):
                    pass
        else:
            for j in progress_bar(todo, len(todo), "features", progress):
                compute_shard(j)
    return [json.loads(Path(j["out"] + ".json").read_text()) for j in jobs]
