"""The shared geometry pass of the track-ahead and box-overlap tests (safety filter, ACCInfo).

:func:`near` finds the sparse (proposal, time, road user) triples whose road-user box can meet
a window fixed in the ego frame (``x_lo <= x <= x_hi``, ``|y| <= y_lim``; the ego frame has its
origin at the ego box centre and +x along the ego yaw) and returns, per triple, the road user's
centre and heading in that ego frame. The tests then run on those triples only
(:func:`driveirl.planning.ahead.ahead_gaps`, :func:`driveirl.planning.safety.overlapping`).

Pruning is exact: it drops only triples whose road-user box provably misses the window by more
than ``MARGIN`` (far above float rounding), and for those every test reads "nothing here". At
each time t, in a reference frame (the yaw of proposal 0 at t), the axis-aligned bounds of each
road-user box (first its circumcircle) are tested against bounds of the windows of all
proposals, then against those of groups of ``group`` proposals (neighbours in mean position
along the reference axis), then, per triple, the road-user box's ego-frame bounds against the
window itself. Trigonometry (slow: ~25 ns a value) runs only on what survives: the window
bounds use cos / sin bounds of the ego's turn from the reference (:func:`_window_reach`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.planning.proposals import PredictedAgents

MARGIN = 1e-3  # [m] slack of the pruning bounds


@dataclass(frozen=True)
class Near:
    """Per kept triple (M,): indices and the road-user box relative to the ego."""

    p: np.ndarray  # (M,) int, proposal
    t: np.ndarray  # (M,) int, time index
    n: np.ndarray  # (M,) int, road user: index into ``idx_valid``
    idx_valid: np.ndarray  # (N',) int, the valid road users (indices into the agents)
    dx: np.ndarray  # (M,) [m] road-user centre minus ego centre, world x
    dy: np.ndarray  # (M,) [m] same, world y
    ca: np.ndarray  # (M,) cos(road-user yaw)
    sa: np.ndarray  # (M,) sin(road-user yaw)
    cx: np.ndarray  # (M,) [m] road-user centre, ego-frame x
    cy: np.ndarray  # (M,) [m] road-user centre, ego-frame y
    cr: np.ndarray  # (M,) cos(road-user yaw - ego yaw)
    sr: np.ndarray  # (M,) sin(road-user yaw - ego yaw)
    hla: np.ndarray  # (M,) [m] road-user half length
    hwa: np.ndarray  # (M,) [m] road-user half width
    ex: np.ndarray  # (M,) [m] ego-frame x half extent of the road-user box
    ey: np.ndarray  # (M,) [m] ego-frame y half extent


TWO_PI = 2.0 * np.pi


def _empty(idx_valid: np.ndarray) -> Near:
    z, zi = np.zeros(0), np.zeros(0, np.int64)
    return Near(zi, zi, zi, idx_valid, *([z] * 12))


def _window_reach(delta, x_lo: float, x_hi: float, y_lim: float):
    """Reach (lo, hi along the reference axis, |across|) [m] of the window x_lo <= x <= x_hi,
    |y| <= y_lim of a pose turned by at most delta [rad] from the reference, relative to the
    pose: |sin| <= min(delta, 1) and 1 >= cos >= 1 - delta^2 / 2."""
    s = np.minimum(delta, 1.0)
    c = 1.0 - 0.5 * delta * delta
    return (np.minimum(x_lo, x_lo * c) - y_lim * s, np.maximum(x_hi, x_hi * c) + y_lim * s,
            max(abs(x_lo), abs(x_hi)) * s + y_lim)


def _groups(u: np.ndarray, group: int) -> np.ndarray:
    """(G, S) proposals in runs of ``group`` by mean u (reference axis); -1 pads the last run."""
    P = u.shape[0]
    group = min(group, P)
    order = np.argsort(u.sum(axis=1), kind="stable")
    G = -(-P // group)
    return np.concatenate([order, np.full(G * group - P, -1)]).reshape(G, group)


def _group_bounds(mem, u, w, delta, x_lo, x_hi, y_lim):
    """Bounds (4, G, T) (lo u, hi u, lo w, hi w) [m] of the windows of each group of ``mem``."""
    rows = np.where(mem >= 0, mem, mem[:, :1])  # pads: copies of the first member
    ug, wg = u[rows], w[rows]  # (G, S, T)
    lo, hi, across = _window_reach(delta[rows].max(axis=1), x_lo, x_hi, y_lim)
    return np.stack([ug.min(axis=1) + lo, ug.max(axis=1) + hi,
                     wg.min(axis=1) - across, wg.max(axis=1) + across])


def near(ego_xy: np.ndarray, ego_yaw: np.ndarray, agents: PredictedAgents, x_lo: float, x_hi: float,
         y_lim: float, group: int = 16) -> Near:
    """The triples whose road-user box may meet the ego-frame window (see the module docstring).

    ego_xy (P, T, 2) [m] box centre, ego_yaw (P, T) [rad]; ``agents`` (valid ones only) on the
    same time grid.
    """
    ego_xy = np.ascontiguousarray(ego_xy, dtype=float)
    ego_yaw = np.asarray(ego_yaw, dtype=float)
    P, T = ego_yaw.shape
    vi = np.flatnonzero(np.asarray(agents.valid, bool))
    if P == 0 or T == 0 or vi.size == 0:
        return _empty(vi)
    a_xy = np.ascontiguousarray(agents.xy[vi], dtype=float)
    a_yaw = np.asarray(agents.yaw, float)[vi]
    hla_n = 0.5 * np.asarray(agents.length, float)[vi]
    hwa_n = 0.5 * np.asarray(agents.width, float)[vi]

    # 1) bounds in the reference frame at t (proposal 0's yaw): ego centres, their turn from it
    ref = ego_yaw[0]
    cr, sr = np.cos(ref), np.sin(ref)  # (T,)
    x, y = ego_xy[..., 0], ego_xy[..., 1]
    u, w = cr * x + sr * y, cr * y - sr * x  # (P, T)
    d = ego_yaw - ref
    delta = np.abs(d - TWO_PI * np.rint(d / TWO_PI)) + 1e-9  # >= |wrapped turn|
    mem = _groups(u, group)
    gb = _group_bounds(mem, u, w, delta, x_lo, x_hi, y_lim)  # (4, G, T)

    # 2) road-user circles against all proposals, then road-user boxes against the groups
    ua = cr * a_xy[..., 0] + sr * a_xy[..., 1]  # (N, T)
    wa = cr * a_xy[..., 1] - sr * a_xy[..., 0]
    rad = (np.sqrt(hla_n * hla_n + hwa_n * hwa_n) + MARGIN)[:, None]
    n_k, t_k = np.nonzero((ua + rad >= gb[0].min(axis=0)) & (ua - rad <= gb[1].max(axis=0))
                          & (wa + rad >= gb[2].min(axis=0)) & (wa - rad <= gb[3].max(axis=0)))
    if n_k.size == 0:
        return _empty(vi)
    yaw_k = a_yaw[n_k, t_k]
    ca, sa = np.cos(yaw_k), np.sin(yaw_k)  # (K,)
    cd = np.abs(ca * cr[t_k] + sa * sr[t_k])  # |cos(yaw - ref)|
    sd = np.abs(sa * cr[t_k] - ca * sr[t_k])
    hl_k, hw_k = hla_n[n_k], hwa_n[n_k]
    hu_k = hl_k * cd + hw_k * sd + MARGIN  # half extents in the reference frame
    hv_k = hl_k * sd + hw_k * cd + MARGIN
    ua_k, wa_k = ua[n_k, t_k], wa[n_k, t_k]
    g = gb[:, :, t_k]  # (4, G, K)
    g_i, k_i = np.nonzero((ua_k + hu_k >= g[0]) & (ua_k - hu_k <= g[1])
                          & (wa_k + hv_k >= g[2]) & (wa_k - hv_k <= g[3]))
    S = mem.shape[1]
    p = mem[g_i].ravel()  # (M,), -1: padding
    k = np.repeat(k_i, S)
    real = np.flatnonzero(p >= 0)
    p, k = p[real], k[real]
    t, n = t_k[k], n_k[k]

    # 3) the exact geometry: cos / sin of the ego yaw only where needed
    f = p * T + t
    need = np.zeros(P * T, bool)
    need[f] = True
    fu = np.flatnonzero(need)
    ce, se = np.empty(P * T), np.empty(P * T)
    yu = ego_yaw.ravel()[fu]
    ce[fu], se[fu] = np.cos(yu), np.sin(yu)
    fa = n * T + t
    e_ce, e_se = ce.take(f), se.take(f)
    dx = a_xy.ravel().take(2 * fa) - ego_xy.ravel().take(2 * f)
    dy = a_xy.ravel().take(2 * fa + 1) - ego_xy.ravel().take(2 * f + 1)
    cx = e_ce * dx + e_se * dy
    cy = e_ce * dy - e_se * dx
    a_c, a_s = ca.take(k), sa.take(k)
    c_r = a_c * e_ce + a_s * e_se  # cos(agent yaw - ego yaw)
    s_r = a_s * e_ce - a_c * e_se  # sin(agent yaw - ego yaw)
    hla, hwa = hla_n.take(n), hwa_n.take(n)
    acr, asr = np.abs(c_r), np.abs(s_r)
    ex = hla * acr + hwa * asr
    ey = hla * asr + hwa * acr
    keep = np.flatnonzero((cx + ex >= x_lo - MARGIN) & (cx - ex <= x_hi + MARGIN)
                          & (np.abs(cy) - ey <= y_lim + MARGIN))
    return Near(p.take(keep), t.take(keep), n.take(keep), vi, dx.take(keep), dy.take(keep),
                a_c.take(keep), a_s.take(keep), cx.take(keep), cy.take(keep), c_r.take(keep),
                s_r.take(keep), hla.take(keep), hwa.take(keep), ex.take(keep), ey.take(keep))
