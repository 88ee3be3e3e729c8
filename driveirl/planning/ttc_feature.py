"""The TTC feature's core (``features.py``, "TTC"): per proposal and sample time, the time
until the ego's box, continuing along the proposal, first meets a forecast road user's box.

One compiled pass over (proposal, road user, search step) (``_ttc_search``): an axis-aligned
bounds test in the ego's current frame (where traffic mostly runs along the axes) skips the
pairs that cannot meet, and the separating-axis test of the two oriented boxes decides the
rest; onset times are interpolated on the per-axis separations of the step before an overlap.
It replaced a sparse numpy search (groups of proposals, pruned triples; issue 19) with the same
tests in the same arithmetic, so the same overlaps and onsets (a test against brute force).
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.planning.jit import kernel
from driveirl.planning.timegrid import grid_step, interp_weights


def ttc_seconds(tg, e_xy, e_yaw, ego_len, ego_wid, a_xy, a_yaw, a_len, a_wid, cfg, yaw0=0.0):
    """TTC (P, K) [s] on the search grid tg (T,): ego (P, T, ...), valid agents (N, T, ...);
    K = cfg.ttc_times. 0 where the boxes overlap at t_k (between grid steps: the separations
    interpolated, for the pairs overlapping at either end), else the first onset in
    (t_k, t_k + cfg.ttc_saturation], else the saturation."""
    P, T = e_yaw.shape
    times = np.asarray(cfg.ttc_times, float)
    sat = float(cfg.ttc_saturation)
    if a_xy.shape[0] == 0 or P == 0:
        return np.full((P, len(times)), sat)
    c0, s0 = math.cos(yaw0), math.sin(yaw0)

    def rot(xy):
        return c0 * xy[..., 0] + s0 * xy[..., 1], c0 * xy[..., 1] - s0 * xy[..., 0]

    (ex, ey), (ax, ay) = rot(e_xy), rot(a_xy)
    e_yaw, a_yaw = e_yaw - yaw0, a_yaw - yaw0
    hle, hwe = 0.5 * ego_len, 0.5 * ego_wid
    ec, es = np.cos(e_yaw), np.sin(e_yaw)
    ehx = hle * np.abs(ec) + hwe * np.abs(es)  # (P, T) axis-aligned half extents
    ehy = hle * np.abs(es) + hwe * np.abs(ec)
    ac, as_ = np.cos(a_yaw), np.sin(a_yaw)
    m = cfg.ttc_prune_margin
    ahx = 0.5 * (a_len[:, None] * np.abs(ac) + a_wid[:, None] * np.abs(as_)) + m  # (N, T)
    ahy = 0.5 * (a_len[:, None] * np.abs(as_) + a_wid[:, None] * np.abs(ac)) + m
    i0, w = interp_weights(tg, times)
    f8 = [np.asarray(x, float) for x in (ex, ey, ec, es, ehx, ehy, ax, ay, ac, as_, ahx, ahy)]
    return _ttc_search(np.asarray(tg, float), *f8[:6], float(hle), float(hwe), *f8[6:],
                       0.5 * np.asarray(a_len, float), 0.5 * np.asarray(a_wid, float), times,
                       np.asarray(i0, np.int64), np.asarray(w, float), sat, float(grid_step(tg)))


@kernel("float64(float64, float64, float64, float64, float64, float64, float64, float64, float64, float64, "
        "float64, float64, float64[::1])")
def _sep(ex, ey, ca, sa, hle, hwe, ax, ay, cb, sb, hlb, hwb, out):
    """Per-axis separating-axis separations (4,) [m] of the ego box (centre ex, ey, cos / sin
    ca, sa, half length / width hle, hwe) and a road-user box (ax, ay, cb, sb, hlb, hwb), on
    the axes (ego heading, ego normal, road-user heading, road-user normal): |d . u| - r_A(u)
    - r_B(u). The max is > 0 iff the boxes are apart, <= 0 when they overlap or touch."""
    dx, dy = ax - ex, ay - ey
    cd = abs(ca * cb + sa * sb)  # |cos(yaw_b - yaw_a)|
    sd = abs(sa * cb - ca * sb)  # |sin(yaw_b - yaw_a)|
    out[0] = abs(dx * ca + dy * sa) - hle - (hlb * cd + hwb * sd)
    out[1] = abs(dy * ca - dx * sa) - hwe - (hlb * sd + hwb * cd)
    out[2] = abs(dx * cb + dy * sb) - hlb - (hle * cd + hwe * sd)
    out[3] = abs(dy * cb - dx * sb) - hwb - (hle * sd + hwe * cd)
    return max(max(out[0], out[1]), max(out[2], out[3]))


@kernel("float64[:, ::1](float64[:], float64[:, :], float64[:, :], float64[:, :], float64[:, :], float64[:, :], "
        "float64[:, :], float64, float64, float64[:, :], float64[:, :], float64[:, :], float64[:, :], float64[:, :], "
        "float64[:, :], float64[:], float64[:], float64[:], int64[:], float64[:], float64, float64)")
def _ttc_search(tg, ex, ey, ec, es, ehx, ehy, hle, hwe, ax, ay, ac, as_, ahx, ahy, hla, hwa,
                times, i0, w, sat, dt):
    P, T = ex.shape
    N, K = ax.shape[0], times.size
    out = np.full((P, K), sat)
    ov = np.zeros(T, np.bool_)
    s_a, s_b = np.empty(4), np.empty(4)

    def sep_at(p, n, j, out):  # the separations of ego p and road user n at step j
        return _sep(ex[p, j], ey[p, j], ec[p, j], es[p, j], hle, hwe, ax[n, j], ay[n, j],
                    ac[n, j], as_[n, j], hla[n], hwa[n], out)

    for p in range(P):
        zero = np.zeros(K, np.bool_)
        for n in range(N):
            hit = False
            for j in range(T):  # overlap at each search step: bounds first, then the boxes
                ov[j] = (ax[n, j] + ahx[n, j] > ex[p, j] - ehx[p, j]
                         and ax[n, j] - ahx[n, j] < ex[p, j] + ehx[p, j]
                         and ay[n, j] + ahy[n, j] > ey[p, j] - ehy[p, j]
                         and ay[n, j] - ahy[n, j] < ey[p, j] + ehy[p, j]
                         and sep_at(p, n, j, s_a) <= 0.0)
                hit = hit or ov[j]
            if not hit:
                continue
            for j in range(1, T):  # onsets: the boxes touch once every axis has closed
                if ov[j] and not ov[j - 1]:
                    sep_at(p, n, j - 1, s_a)
                    sep_at(p, n, j, s_b)
                    frac = 0.0
                    for i in range(4):
                        if s_a[i] > 0.0:
                            frac = max(frac, s_a[i] / max(s_a[i] - s_b[i], 1e-12))
                    tc = tg[j - 1] + dt * min(max(frac, 0.0), 1.0)
                    for k in range(K):
                        if times[k] < tc <= times[k] + sat:
                            out[p, k] = min(out[p, k], tc - times[k])
            for k in range(K):  # overlapping at t_k
                j = i0[k]
                if w[k] == 0.0:
                    zero[k] = zero[k] or ov[j]
                elif j + 1 < T and (ov[j] or ov[j + 1]):
                    sep_at(p, n, j, s_a)
                    sep_at(p, n, j + 1, s_b)
                    closed = True
                    for i in range(4):
                        closed = closed and (1.0 - w[k]) * s_a[i] + w[k] * s_b[i] <= 0.0
                    zero[k] = zero[k] or closed
        for k in range(K):
            if zero[k]:
                out[p, k] = 0.0
    return out
