"""The cached samples of one split as arrays (``Split``), read from the feature shards, and the
reductions the trainer applies to them: reduced budgets and the label filter."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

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


def load_split(metas, paths, names) -> Split:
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
