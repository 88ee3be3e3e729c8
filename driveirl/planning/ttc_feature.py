"""The TTC feature's core (``features.py``, "TTC"): per proposal and sample time, the time
until the ego's box, continuing along the proposal, first meets a forecast road user's box.

Separating-axis tests of oriented boxes on compact groups of proposals, with exact pruning of
pairs that cannot meet (docstring of :func:`ttc_seconds`).
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.planning.timegrid import grid_step, interp_weights


def unique_sorted(x: np.ndarray) -> np.ndarray:
    """np.unique of a 1-D array by one sort (np.unique's hashing is slower on these sizes)."""
    x = np.sort(x)
    keep = np.ones(x.size, bool)
    np.not_equal(x[1:], x[:-1], out=keep[1:])
    return x[keep]


def _sep_axes(dx, dy, ca, sa, hla, hwa, cb, sb, hlb, hwb) -> np.ndarray:
    """Per-axis separating-axis separations (4, ...) [m] of oriented boxes A and B.

    dx, dy: centre of B minus centre of A; (ca, sa), (cb, sb): cos/sin of their yaws; h*:
    half lengths / widths. Axis u in (A heading, A normal, B heading, B normal):
    |d . u| - r_A(u) - r_B(u). The max over the axes is > 0 iff the boxes are apart (then a
    lower bound of their distance), <= 0 when they overlap or touch.
    """
    cd = np.abs(ca * cb + sa * sb)  # |cos(yaw_b - yaw_a)|
    sd = np.abs(sa * cb - ca * sb)  # |sin(yaw_b - yaw_a)|
    return np.stack([
        np.abs(dx * ca + dy * sa) - hla - (hlb * cd + hwb * sd),
        np.abs(dy * ca - dx * sa) - hwa - (hlb * sd + hwb * cd),
        np.abs(dx * cb + dy * sb) - hlb - (hla * cd + hwa * sd),
        np.abs(dy * cb - dx * sb) - hwb - (hla * sd + hwa * cd)])


def _proposal_groups(fx: np.ndarray, fy: np.ndarray, size: int) -> np.ndarray:
    """Compact groups of <= size proposals, (G, S) indices, short groups padded with one of
    their own members. fx, fy (P,): a longitudinal / lateral position of each proposal (ego
    frame): lateral bands (quantiles of fy), each sorted by fx, cut into runs of ``size``.
    """
    P = fx.shape[0]
    G = -(-P // size)
    nb = max(1, int(round(math.sqrt(G))))
    band = (np.argsort(np.argsort(fy, kind="stable"), kind="stable") * nb) // P
    order = np.lexsort((fx, band))
    S = -(-P // G)
    pad = G * S - P  # <= G - 1: the last `pad` groups get one copy each
    if pad:
        # the short groups hold S - 1 members each
        short = order[(G - pad) * S:].reshape(pad, S - 1)
        full = order[:(G - pad) * S].reshape(G - pad, S)
        return np.concatenate([full, np.concatenate([short, short[:, :1]], axis=1)])
    return order.reshape(G, S)


class _Boxes:
    """Ego boxes (P, T) and road-user boxes (N, T) with their cos/sin, for SAT queries."""

    def __init__(self, e_xy, ec, es, hle, hwe, a_xy, ac, as_, hla, hwa):
        self.e_xy, self.ec, self.es, self.hle, self.hwe = e_xy, ec, es, hle, hwe
        self.a_xy, self.ac, self.as_, self.hla, self.hwa = a_xy, ac, as_, hla, hwa

    def sep(self, p, n, j):
        """Per-axis separations (4, M) of (ego p, road user n) at time index j."""
        return _sep_axes(self.a_xy[n, j, 0] - self.e_xy[p, j, 0],
                         self.a_xy[n, j, 1] - self.e_xy[p, j, 1],
                         self.ec[p, j], self.es[p, j], self.hle, self.hwe,
                         self.ac[n, j], self.as_[n, j], self.hla[n], self.hwa[n])


def ttc_seconds(tg, e_xy, e_yaw, ego_len, ego_wid, a_xy, a_yaw, a_len, a_wid, cfg, yaw0=0.0):
    """TTC (P, K) on the search grid tg (T,): ego (P, T, ...), valid agents (N, T, ...).

    Sparse. Everything is rotated into the ego's current frame, where traffic mostly runs
    along the axes and axis-aligned bounds of the boxes are tight. (0) road users whose
    bounds never meet the bounds of all proposals are dropped; (1) proposals are split into
    compact groups and (group, road user, time) triples pruned the same way; (2) for the
    members of surviving triples the SAT separation along the ego's two axes, and (3) only
    where that does not separate the boxes the full 4-axis test. Onset times are
    interpolated on the per-axis separations of the step before an overlap.
    """
    P, T = e_yaw.shape
    times = np.asarray(cfg.ttc_times, float)
    sat = float(cfg.ttc_saturation)
    out = np.full((P, len(times)), sat)
    if a_xy.shape[0] == 0 or P == 0:
        return out
    dt = grid_step(tg)
    c0, s0 = math.cos(yaw0), math.sin(yaw0)

    def rot(xy):
        return np.stack([c0 * xy[..., 0] + s0 * xy[..., 1], c0 * xy[..., 1] - s0 * xy[..., 0]], -1)

    e_xy, a_xy = rot(e_xy), rot(a_xy)
    e_yaw, a_yaw = e_yaw - yaw0, a_yaw - yaw0
    hle, hwe = 0.5 * ego_len, 0.5 * ego_wid
    ec, es = np.cos(e_yaw), np.sin(e_yaw)
    ehx = hle * np.abs(ec) + hwe * np.abs(es)  # (P, T) axis-aligned half extents
    ehy = hle * np.abs(es) + hwe * np.abs(ec)
    ac, as_ = np.cos(a_yaw), np.sin(a_yaw)
    m = cfg.ttc_prune_margin
    ahx = 0.5 * (a_len[:, None] * np.abs(ac) + a_wid[:, None] * np.abs(as_)) + m  # (N, T)
    ahy = 0.5 * (a_len[:, None] * np.abs(as_) + a_wid[:, None] * np.abs(ac)) + m
    ax_, ay_ = a_xy[..., 0], a_xy[..., 1]
    # 0) road users against the bounds of all proposals
    lox, hix = (e_xy[..., 0] - ehx).min(0), (e_xy[..., 0] + ehx).max(0)  # (T,)
    loy, hiy = (e_xy[..., 1] - ehy).min(0), (e_xy[..., 1] + ehy).max(0)
    near0 = (ax_ + ahx > lox) & (ax_ - ahx < hix) & (ay_ + ahy > loy) & (ay_ - ahy < hiy)
    keep = np.flatnonzero(near0.any(axis=1))
    if keep.size == 0:
        return out
    a_xy, ac, as_, ahx, ahy = a_xy[keep], ac[keep], as_[keep], ahx[keep], ahy[keep]
    a_len, a_wid = a_len[keep], a_wid[keep]
    ax_, ay_ = a_xy[..., 0], a_xy[..., 1]
    N = keep.size
    bx = _Boxes(e_xy, ec, es, hle, hwe, a_xy, ac, as_, 0.5 * a_len, 0.5 * a_wid)
    # 1) groups, laid out (G, S, T); short groups padded with copies of their first member
    mem = _proposal_groups(e_xy[:, -1, 0], e_xy[:, T // 2, 1], cfg.ttc_group_size)  # (G, S)
    lay = np.stack([e_xy[..., 0], e_xy[..., 1], ec, es, ehx, ehy])[:, mem]
    gx, gy, gc, gs, gex, gey = lay  # each (G, S, T)
    glox, ghix = (gx - gex).min(1), (gx + gex).max(1)  # (G, T)
    gloy, ghiy = (gy - gey).min(1), (gy + gey).max(1)
    near = ((ax_ + ahx)[None] > glox[:, None]) & ((ax_ - ahx)[None] < ghix[:, None])
    near &= ((ay_ + ahy)[None] > gloy[:, None]) & ((ay_ - ahy)[None] < ghiy[:, None])
    g_i, n_i, j_i = np.nonzero(near)  # (G, N, T) survivors
    if g_i.size == 0:
        return out
    # 2) their members, (M, S) rows: separation along the ego's two axes
    ex, ey, ecc, ess = lay[:4, g_i, :, j_i].transpose(1, 0, 2)  # (M, S)
    lin = n_i * T + j_i
    cb, sb = ac.ravel()[lin][:, None], as_.ravel()[lin][:, None]
    dx = ax_.ravel()[lin][:, None] - ex
    dy = ay_.ravel()[lin][:, None] - ey
    hlb, hwb = 0.5 * a_len[n_i][:, None], 0.5 * a_wid[n_i][:, None]
    cd = np.abs(ecc * cb + ess * sb)
    sd = np.abs(ess * cb - ecc * sb)
    s1 = np.abs(dx * ecc + dy * ess) - hle - (hlb * cd + hwb * sd)
    s2 = np.abs(dy * ecc - dx * ess) - hwe - (hlb * sd + hwb * cd)
    r_, c_ = np.nonzero(np.maximum(s1, s2) <= 0.0)
    if r_.size == 0:
        return out
    # 3) the full test; overlapping (p, n, j) triples sorted by key (padding copies removed)
    key = unique_sorted((mem[g_i[r_], c_] * N + n_i[r_]) * T + j_i[r_])
    p_i, n_i, j_i = key // (N * T), (key // T) % N, key % T
    ov = bx.sep(p_i, n_i, j_i).max(axis=0) <= 0.0
    key, p_i, n_i, j_i = key[ov], p_i[ov], n_i[ov], j_i[ov]
    if key.size == 0:
        return out

    def is_overlap(k):
        pos = np.minimum(np.searchsorted(key, k), key.size - 1)
        return key[pos] == k

    # 4) onsets: overlapping at j, apart at j - 1; the boxes touch once every axis is closed,
    # i.e. at the latest of the axes' (linearly interpolated) zero crossings in the step
    o = np.flatnonzero((j_i > 0) & ~is_overlap(key - 1))
    tc = np.zeros(0)
    if o.size:
        p_o, n_o, j_o = p_i[o], n_i[o], j_i[o]
        a0, a1 = bx.sep(p_o, n_o, j_o - 1), bx.sep(p_o, n_o, j_o)  # a1 <= 0
        frac = np.where(a0 > 0.0, a0 / np.maximum(a0 - a1, 1e-12), 0.0).max(axis=0)
        tc = tg[j_o - 1] + dt * np.clip(frac, 0.0, 1.0)
    # 5) per sample time: overlapping at t_k -> 0, else the first onset after t_k
    i0, w = interp_weights(tg, times)
    for k, tk in enumerate(times):
        if tc.size:
            sel = (tc > tk) & (tc <= tk + sat)
            if np.any(sel):
                best = np.full(P, np.inf)
                np.minimum.at(best, p_o[sel], tc[sel] - tk)
                out[:, k] = np.minimum(out[:, k], best)
        if w[k] == 0.0:
            out[p_i[j_i == i0[k]], k] = 0.0
        else:  # between grid steps: interpolate the axes of pairs overlapping at either end
            cand = np.flatnonzero((j_i == i0[k]) | (j_i == i0[k] + 1))
            if cand.size:
                pn = unique_sorted(key[cand] - j_i[cand])
                pp, nn = pn // (N * T), (pn // T) % N
                jj = np.full(pp.shape, i0[k])
                s = (1 - w[k]) * bx.sep(pp, nn, jj) + w[k] * bx.sep(pp, nn, jj + 1)
                out[pp[s.max(axis=0) <= 0.0], k] = 0.0
    return out


