"""The road user ahead of the ego along each proposal: gap, speed and index.

Shared by the ACCInfo feature and the safety filter's distance check. Vectorised over
proposals x time x agents without Python loops: a conservative (t, n) pre-test against all
proposals at once (:func:`candidate_pairs`) keeps only the pairs that can be ahead of some
proposal within range; the exact geometry then runs densely over those pairs x proposals.

Definition. At time t the ego frame has its origin at the ego box centre and +x along the
ego yaw. A road user is *ahead* when its oriented box, with corners projected into that frame,

* overlaps the ego's lateral corridor ``|y| < ego_width / 2 + lateral_margin`` and
* the part of the box inside the corridor reaches beyond the ego's front bumper
  (``x > ego_length / 2``); it may also overlap the ego box, which gives ``gap <= 0``.

``gap`` is the distance from the front bumper to the nearest (smallest x) point of the part
of the box inside the corridor; the nearest such user within ``max_range`` is reported.
The corridor clip is exact: the smallest / largest x of a convex quad clipped to a strip is
attained at a corner inside the strip or where an edge crosses the strip's border.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.planning.proposals import PredictedAgents


@dataclass(frozen=True)
class Ahead:
    """Per proposal and time step: the road user ahead."""

    gap: np.ndarray  # (P, T) [m] front bumper -> nearest point of the user ahead; inf when none
    v: np.ndarray  # (P, T) [m/s] its speed projected on the ego heading; 0 when none
    index: np.ndarray  # (P, T) int, agent index into PredictedAgents, -1 when none


def clipped_x_range(lx: np.ndarray, ly: np.ndarray, c: float):
    """Min and max x of convex quads (M, 4) clipped to the strip |y| <= c (+inf / -inf where empty)."""
    inside = np.abs(ly) <= c  # (M, 4)
    big = np.inf
    xmin = np.where(inside, lx, big).min(axis=1)
    xmax = np.where(inside, lx, -big).max(axis=1)
    x0, y0 = lx, ly
    x1, y1 = np.roll(lx, -1, axis=1), np.roll(ly, -1, axis=1)
    dy = y1 - y0
    safe_dy = np.where(np.abs(dy) > 1e-12, dy, 1.0)
    for border in (c, -c):
        u = (border - y0) / safe_dy
        ok = (np.abs(dy) > 1e-12) & (u >= 0.0) & (u <= 1.0)
        xi = x0 + u * (x1 - x0)
        xmin = np.minimum(xmin, np.where(ok, xi, big).min(axis=1))
        xmax = np.maximum(xmax, np.where(ok, xi, -big).max(axis=1))
    return xmin, xmax


def _abs_sin_cos_max(lo: np.ndarray, hi: np.ndarray):
    """max |sin x| and max |cos x| over the intervals [lo, hi] (elementwise, lo <= hi)."""
    half = 0.5 * np.pi
    k_s = np.ceil((lo - half) / np.pi)  # first x = pi/2 + k pi >= lo
    has_s = half + k_s * np.pi <= hi
    k_c = np.ceil(lo / np.pi)  # first x = k pi >= lo
    has_c = k_c * np.pi <= hi
    s = np.where(has_s, 1.0, np.maximum(np.abs(np.sin(lo)), np.abs(np.sin(hi))))
    c = np.where(has_c, 1.0, np.maximum(np.abs(np.cos(lo)), np.abs(np.cos(hi))))
    return s, c


def agent_extents(ego_yaw: np.ndarray, a_yaw: np.ndarray, hla: np.ndarray, hwa: np.ndarray):
    """Bounds, valid in every proposal's frame at each time, of the agents' boxes.

    ego_yaw (P, T), a_yaw (N, T), half length / width (N,). Returns ex_max, ey_max (N, T):
    the largest x / y half extent of each agent box in any ego frame at t, and the reference
    yaw (T,) (proposal 0) with the spread dpsi (T,) of the ego yaws about it.
    """
    ref = ego_yaw[0]
    dpsi = np.abs((ego_yaw - ref[None] + np.pi) % (2 * np.pi) - np.pi).max(axis=0)
    rel = (a_yaw - ref[None] + np.pi) % (2 * np.pi) - np.pi
    s_max, c_max = _abs_sin_cos_max(rel - dpsi[None], rel + dpsi[None])
    ex = hla[:, None] * c_max + hwa[:, None] * s_max
    ey = hla[:, None] * s_max + hwa[:, None] * c_max
    return ex, ey, ref, dpsi


def candidate_pairs(ego_xy, ref, dpsi, a_xy, x_lo, x_hi, y_lim):
    """(t, n) pairs, t-major, for which *some* proposal p may have agent n's centre inside
    the ego-frame window x_lo <= cx <= x_hi, |cy| <= y_lim (arrays (N, T)) at time t.

    Conservative: tested in a per-time reference frame (yaw ref (T,)) against the bounding
    box of all ego centres there, the window widened for the ego yaw spread dpsi (T,).
    """
    cr, sr = np.cos(ref), np.sin(ref)
    u = cr[None] * ego_xy[..., 0] + sr[None] * ego_xy[..., 1]  # (P, T)
    w = cr[None] * ego_xy[..., 1] - sr[None] * ego_xy[..., 0]
    ua = cr[None] * a_xy[..., 0] + sr[None] * a_xy[..., 1]  # (N, T)
    wa = cr[None] * a_xy[..., 1] - sr[None] * a_xy[..., 0]
    sd = np.where(dpsi < 0.5 * np.pi, np.sin(dpsi), np.inf)[None]  # (1, T)
    xabs = np.maximum(np.abs(x_lo), np.abs(x_hi))
    # (du, dw) = R(delta) (cx, cy) with |delta| <= dpsi
    du_hi = x_hi + sd * y_lim
    du_lo = np.minimum(x_lo, 0.0) - sd * y_lim
    dw = y_lim + sd * xabs
    near = ((ua - u.max(axis=0)[None] <= du_hi) & (ua - u.min(axis=0)[None] >= du_lo)
            & (wa <= w.max(axis=0)[None] + dw) & (wa >= w.min(axis=0)[None] - dw))
    n_i, t_i = np.nonzero(near)
    order = np.argsort(t_i, kind="stable")
    return t_i[order], n_i[order]


@dataclass(frozen=True)
class Frames:
    """Precomputed per-(proposal, time) ego frames and the agents' extent bounds in them,
    shared by the track-ahead and box-overlap tests over the same ego and agents."""

    ceT: np.ndarray  # (T, P) cos(ego yaw)
    seT: np.ndarray  # (T, P) sin(ego yaw)
    xT: np.ndarray  # (T, P) [m] ego x
    yT: np.ndarray  # (T, P) [m] ego y
    idx_valid: np.ndarray  # (N',) the valid agents
    ex_m: np.ndarray  # (N', T) [m] bound of the x half extent of each box in any ego frame
    ey_m: np.ndarray  # (N', T) [m] same for y
    ref: np.ndarray  # (T,) [rad] reference yaw (proposal 0)
    dpsi: np.ndarray  # (T,) [rad] spread of the ego yaws about it


def frames(ego_xy: np.ndarray, ego_yaw: np.ndarray, agents: PredictedAgents) -> Frames:
    idx_valid = np.flatnonzero(np.asarray(agents.valid, bool))
    hla = 0.5 * np.asarray(agents.length, float)[idx_valid]
    hwa = 0.5 * np.asarray(agents.width, float)[idx_valid]
    ex_m, ey_m, ref, dpsi = agent_extents(ego_yaw, agents.yaw[idx_valid], hla, hwa)
    return Frames(np.cos(ego_yaw.T), np.sin(ego_yaw.T), np.ascontiguousarray(ego_xy[..., 0].T),
                  np.ascontiguousarray(ego_xy[..., 1].T), idx_valid, ex_m, ey_m, ref, dpsi)


def track_ahead(
    ego_xy: np.ndarray,
    ego_yaw: np.ndarray,
    ego_length: float,
    ego_width: float,
    agents: PredictedAgents,
    lateral_margin: float = 0.3,
    max_range: float = 100.0,
    *,
    pre: Frames | None = None,
) -> Ahead:
    """The nearest road user ahead of the ego at every (proposal, time).

    ego_xy (P, T, 2) [m] box centre, ego_yaw (P, T) [rad]; ``agents`` on the same time grid.
    lateral_margin [m] widens the corridor on each side; max_range [m] caps the gap.
    ``pre``: :func:`frames` of the same ego and agents, when the caller already has them.
    """
    ego_xy = np.asarray(ego_xy, dtype=float)
    ego_yaw = np.asarray(ego_yaw, dtype=float)
    P, T = ego_yaw.shape
    gap = np.full((P, T), np.inf)
    vproj = np.zeros((P, T))
    index = np.full((P, T), -1, dtype=np.int64)
    if P == 0 or T == 0 or not np.any(agents.valid):
        return Ahead(gap, vproj, index)
    if pre is None:
        pre = frames(ego_xy, ego_yaw, agents)
    idx_valid = pre.idx_valid

    hl = 0.5 * float(ego_length)
    c = 0.5 * float(ego_width) + float(lateral_margin)
    a_len = np.asarray(agents.length, float)[idx_valid]
    a_wid = np.asarray(agents.width, float)[idx_valid]
    hla_n, hwa_n = 0.5 * a_len, 0.5 * a_wid
    a_xy = agents.xy[idx_valid]

    # 1) coarse: (t, n) pairs that can be ahead of some proposal at t
    ex_m, ey_m = pre.ex_m, pre.ey_m
    t_i, n_i = candidate_pairs(ego_xy, pre.ref, pre.dpsi, a_xy, hl - ex_m,
                               hl + float(max_range) + ex_m, c + ey_m)
    if t_i.size == 0:
        return Ahead(gap, vproj, index)

    # 2) dense over the (K, P) pairs x proposals (rows of the (T, P) transposes are gathered
    #    as contiguous copies): the agent box in each ego frame, exact x / y half extents
    ce, se = pre.ceT[t_i], pre.seT[t_i]  # (K, P)
    dx = a_xy[n_i, t_i, 0][:, None] - pre.xT[t_i]
    dy = a_xy[n_i, t_i, 1][:, None] - pre.yT[t_i]
    cx = ce * dx + se * dy
    cy = ce * dy - se * dx
    a_yaw = agents.yaw[idx_valid][n_i, t_i]
    ca, sa = np.cos(a_yaw)[:, None], np.sin(a_yaw)[:, None]
    cr = ca * ce + sa * se  # cos(agent yaw - ego yaw)
    sr = sa * ce - ca * se  # sin(agent yaw - ego yaw)
    acr, asr = np.abs(cr), np.abs(sr)
    hla, hwa = hla_n[n_i][:, None], hwa_n[n_i][:, None]
    ex = hla * acr + hwa * asr
    ey = hla * asr + hwa * acr
    acy = np.abs(cy)
    ok = (acy < c + ey) & (cx + ex > hl)
    g = np.where(ok, cx - ex - hl, np.inf)

    # 3) boxes that only partly overlap the corridor: exact clip of the quad to the strip
    part = ok & (acy + ey > c) & (g <= max_range)
    if np.any(part):
        kk, pp = np.nonzero(part)
        sx = np.array([1.0, 1.0, -1.0, -1.0])
        sy = np.array([1.0, -1.0, -1.0, 1.0])
        ox = sx * hla_n[n_i[kk]][:, None]
        oy = sy * hwa_n[n_i[kk]][:, None]
        c_, s_ = cr[kk, pp][:, None], sr[kk, pp][:, None]
        lx = cx[kk, pp][:, None] + c_ * ox - s_ * oy
        ly = cy[kk, pp][:, None] + s_ * ox + c_ * oy
        xmin, xmax = clipped_x_range(lx, ly, c)
        g[kk, pp] = np.where(xmax > hl, xmin - hl, np.inf)
    g[g > max_range] = np.inf

    # 4) nearest per (p, t): the pairs are t-major, so each t is a contiguous run of rows;
    #    the first (lowest-index) agent wins exact ties
    seg = np.flatnonzero(np.r_[True, t_i[1:] != t_i[:-1]])
    gmin = np.minimum.reduceat(g, seg, axis=0)  # (S, P)
    rep = np.repeat(gmin, np.diff(np.r_[seg, t_i.size]), axis=0)
    rows = np.where((g == rep) & np.isfinite(g), np.arange(t_i.size)[:, None], t_i.size)
    kmin = np.minimum.reduceat(rows, seg, axis=0)  # (S, P)
    s_f, p_f = np.nonzero(kmin < t_i.size)
    k_f = kmin[s_f, p_f]
    tt = t_i[seg][s_f]
    gap[p_f, tt] = gmin[s_f, p_f]
    vproj[p_f, tt] = agents.v[idx_valid][n_i[k_f], tt] * cr[k_f, p_f]
    index[p_f, tt] = idx_valid[n_i[k_f]]
    return Ahead(gap, vproj, index)
