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

import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch

from driveirl.api import PlannerConfigError
from driveirl.learning.augment import ROLLOUT_DRAW
from driveirl.learning.cache import build_cache, build_jobs, progress_bar, sha256_file
from driveirl.learning.config import ConfigError, TrainConfig, config_dict
from driveirl.learning.loss import batch_of, evaluate, focal_nll, scene_log_softmax
from driveirl.learning.samples import Split, apply_label_filter, load_split, subsample_windows
from driveirl.planning.prediction import PredictionConfig
from driveirl.planning.safety import SafetyConfig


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
    try:
        init, meta = load_checkpoint(path)
    except PlannerConfigError as err:
        raise ConfigError(f"field 'init_checkpoint': {err}") from None
    for what, mine in (("model config", mcfg), ("feature config", fcfg)):
        if meta[what.replace(" ", "_")] != mine:
            raise ConfigError(f"{path}: field 'init_checkpoint': its {what} differs from the "
                              f"training config's")
    return init.state_dict(), {"path": str(path), "sha256": sha256_file(Path(path)), "name": meta.get("name")}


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
    from driveirl.planning.checkpoint import ModelConfig
    from driveirl.planning.model import ScoringNetwork, count_parameters, save_checkpoint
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
    splits = {s: load_split(ms, ps, names) for s, (ms, ps) in by_split.items()}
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
        for bi in progress_bar(batches, nb, f"epoch {epoch + 1}/{cfg.epochs}", cfg.progress):
            idx = order[bi * cfg.batch_size:(bi + 1) * cfg.batch_size]
            feats, scene, gt = batch_of(tr, idx, names)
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
        "trained": True, "name": cfg.name, "train_config": config_dict(cfg),
        "proposal_config": config_dict(cfg.proposal_cfg()),
        "prediction_config": config_dict(PredictionConfig()), "safety_config": config_dict(SafetyConfig()),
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
