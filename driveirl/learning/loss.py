"""The focal max-entropy loss over each scene's own candidates (train.py step 6) and the
evaluation of a split with it (NLL, focal loss, top-1, open-loop L2 of the chosen candidate)."""
from __future__ import annotations

import numpy as np
import torch

from driveirl.learning.samples import Split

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


def batch_of(split: Split, idx: np.ndarray, names):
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
            feats, scene, gt = batch_of(split, idx, names)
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
