"""The road user ahead of the ego along each proposal: gap, speed and index.

Shared by the ACCInfo feature and the safety filter's distance check. Vectorised over
proposals x time x agents without Python loops, on the sparse (proposal, time, road user)
triples of the shared geometry pass (:func:`driveirl.planning.near.near`) whose road-user box
can meet the corridor ahead within range.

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

from driveirl.planning.near import Near, near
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


def ahead_gaps(nr: Near, ego_length: float, corridor: float, max_range: float) -> np.ndarray:
    """(M,) [m] gap from the front bumper to the road user of each triple of ``nr`` (inf when
    it is not ahead within ``max_range``); corridor [m]: half width of the lateral corridor."""
    hl = 0.5 * float(ego_length)
    c = float(corridor)
    cx, ex, ey = nr.cx, nr.ex, nr.ey
    acy = np.abs(nr.cy)
    ok = (acy < c + ey) & (cx + ex > hl)
    g = np.where(ok, cx - ex - hl, np.inf)
    # boxes that only partly overlap the corridor: exact clip of the quad to the strip
    part = np.flatnonzero(ok & (acy + ey > c) & (g <= max_range))
    if part.size:
        sx = np.array([1.0, 1.0, -1.0, -1.0])
        sy = np.array([1.0, -1.0, -1.0, 1.0])
        ox = sx * nr.hla[part][:, None]
        oy = sy * nr.hwa[part][:, None]
        c_, s_ = nr.cr[part][:, None], nr.sr[part][:, None]
        lx = cx[part][:, None] + c_ * ox - s_ * oy
        ly = nr.cy[part][:, None] + s_ * ox + c_ * oy
        xmin, xmax = clipped_x_range(lx, ly, c)
        g[part] = np.where(xmax > hl, xmin - hl, np.inf)
    g[g > max_range] = np.inf
    return g


def track_ahead(
    ego_xy: np.ndarray,
    ego_yaw: np.ndarray,
    ego_length: float,
    ego_width: float,
    agents: PredictedAgents,
    lateral_margin: float = 0.3,
    max_range: float = 100.0,
) -> Ahead:
    """The nearest road user ahead of the ego at every (proposal, time).

    ego_xy (P, T, 2) [m] box centre, ego_yaw (P, T) [rad]; ``agents`` on the same time grid.
    lateral_margin [m] widens the corridor on each side; max_range [m] caps the gap.
    The lowest-index road user wins exact ties.
    """
    P, T = np.shape(ego_yaw)
    gap = np.full(P * T, np.inf)
    vproj = np.zeros(P * T)
    index = np.full(P * T, -1, dtype=np.int64)
    hl = 0.5 * float(ego_length)
    c = 0.5 * float(ego_width) + float(lateral_margin)
    nr = near(ego_xy, ego_yaw, agents, hl, hl + float(max_range), c)
    g = ahead_gaps(nr, ego_length, c, max_range)
    fin = np.flatnonzero(np.isfinite(g))
    if fin.size:
        f, g, n = nr.p[fin] * T + nr.t[fin], g[fin], nr.n[fin]
        np.minimum.at(gap, f, g)
        best = np.flatnonzero(g == gap[f])
        n_min = np.full(P * T, np.iinfo(np.int64).max)
        np.minimum.at(n_min, f[best], n[best])
        win = best[n[best] == n_min[f[best]]]
        fw, nw = f[win], n[win]
        vproj[fw] = np.asarray(agents.v, float)[nr.idx_valid[nw], nr.t[fin[win]]] * nr.cr[fin[win]]
        index[fw] = nr.idx_valid[nw]
    return Ahead(gap.reshape(P, T), vproj.reshape(P, T), index.reshape(P, T))
