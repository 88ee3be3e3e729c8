"""Planar geometry: angles, polylines (arc length, projection, interpolation), oriented boxes,
and where the ego is along its route (``RouteProjector``, a windowed projection that follows
the ego forward, so a route that passes near itself never makes the position jump).

The functions are pure and vectorised; leading batch dimensions broadcast.
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.api import Route


def wrap_angle(a: np.ndarray | float) -> np.ndarray:
    """Principal value of an angle in [-pi, pi) [rad]."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def arc_length(poly: np.ndarray) -> np.ndarray:
    """Cumulative arc length (K,) [m] of a polyline (K, 2), starting at 0."""
    seg = np.linalg.norm(np.diff(poly, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample(poly: np.ndarray, step: float) -> np.ndarray:
    """Resample a polyline (K, 2) at a uniform arc-length step [m], keeping both ends."""
    s = arc_length(poly)
    n = max(int(np.ceil(s[-1] / step)), 1)
    si = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(si, s, poly[:, 0]), np.interp(si, s, poly[:, 1])], axis=1)


def polyline_headings(poly: np.ndarray) -> np.ndarray:
    """Heading (K,) [rad] of each vertex: of the segment leaving it (last: the one entering)."""
    d = np.diff(poly, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.concatenate([h, h[-1:]])


def project_to_polyline(points: np.ndarray, poly: np.ndarray, s: np.ndarray | None = None):
    """Project points (..., 2) onto a polyline (K, 2).

    Returns (s_proj, lateral, heading): arc length of the foot point [m], signed lateral offset
    [m] (positive to the left of the direction of travel) and the segment heading [rad].
    Points beyond the ends are clamped to the end segments (lateral stays perpendicular).
    """
    if s is None:
        s = arc_length(poly)
    p = np.asarray(points, dtype=float)
    a = poly[:-1]  # (K-1, 2)
    d = poly[1:] - a
    seg_len2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    rel = p[..., None, :] - a  # (..., K-1, 2)
    u = np.clip(np.einsum("...ij,ij->...i", rel, d) / seg_len2, 0.0, 1.0)
    foot = a + u[..., None] * d
    dist2 = np.sum((p[..., None, :] - foot) ** 2, axis=-1)
    k = np.argmin(dist2, axis=-1)
    dk = d[k]
    relk = np.take_along_axis(rel, k[..., None, None].repeat(2, -1), axis=-2)[..., 0, :]
    uk = np.take_along_axis(u, k[..., None], axis=-1)[..., 0]
    seg = np.sqrt(seg_len2[k])
    s_proj = s[k] + uk * seg
    cross = dk[..., 0] * relk[..., 1] - dk[..., 1] * relk[..., 0]
    lateral = cross / seg
    heading = np.arctan2(dk[..., 1], dk[..., 0])
    return s_proj, lateral, heading


def interpolate_polyline(poly: np.ndarray, s: np.ndarray, s_query: np.ndarray):
    """Points (..., 2) and headings (...,) [rad] at arc lengths s_query, clamped to the ends."""
    sq = np.clip(s_query, s[0], s[-1])
    x = np.interp(sq, s, poly[:, 0])
    y = np.interp(sq, s, poly[:, 1])
    hd = polyline_headings(poly)
    k = np.clip(np.searchsorted(s, sq, side="right") - 1, 0, len(s) - 2)
    return np.stack([x, y], axis=-1), hd[k]


def box_corners(xy: np.ndarray, yaw: np.ndarray, length, width) -> np.ndarray:
    """Corners (..., 4, 2) of oriented boxes centred at xy (..., 2) with heading yaw (...)."""
    c, s_ = np.cos(yaw), np.sin(yaw)
    hl = np.asarray(length) / 2.0
    hw = np.asarray(width) / 2.0
    fx, fy = c * hl, s_ * hl  # half-length along heading
    lx, ly = -s_ * hw, c * hw  # half-width to the left
    signs = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]], dtype=float)  # FL, FR, RR, RL
    dx = signs[:, 0] * fx[..., None] + signs[:, 1] * lx[..., None]
    dy = signs[:, 0] * fy[..., None] + signs[:, 1] * ly[..., None]
    return np.stack([xy[..., 0:1] + dx, xy[..., 1:2] + dy], axis=-1)


def boxes_overlap(corners_a: np.ndarray, corners_b: np.ndarray) -> np.ndarray:
    """Separating-axis test between convex quads (..., 4, 2); True where they overlap.

    Touching boxes (zero gap) count as overlapping.
    """
    def axes(c):
        e = np.roll(c, -1, axis=-2) - c  # edges (..., 4, 2)
        return np.stack([-e[..., :2, 1], e[..., :2, 0]], axis=-1)  # 2 normals per rectangle

    ax = np.concatenate([axes(corners_a), axes(corners_b)], axis=-2)  # (..., 4, 2)
    pa = np.einsum("...kd,...ad->...ak", corners_a, ax)  # (..., 4 axes, 4 corners)
    pb = np.einsum("...kd,...ad->...ak", corners_b, ax)
    separated = (pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))
    return ~np.any(separated, axis=-1)


# --------------------------------------------------------------------------------------------
# Dubins paths (shortest forward-only paths of bounded curvature; LaValle, Planning Algorithms,
# ch. 15.3). Words CSC (LSL, RSR, LSR, RSL) and CCC (RLR, LRL); L = left (+1/r), S = straight,
# R = right (-1/r).
# --------------------------------------------------------------------------------------------

_DUBINS_WORDS = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")
_SEG_SIGN = {"L": 1.0, "S": 0.0, "R": -1.0}


_TWO_PI = 2.0 * math.pi


def _mod2pi(a: float) -> float:
    return a % _TWO_PI


def _dubins_word(word: str, a: float, b: float, d: float):
    """Normalised segment lengths (t, p, q) [rad or units of r] of one word, None if infeasible."""
    sa, sb, ca, cb = math.sin(a), math.sin(b), math.cos(a), math.cos(b)
    cab = math.cos(a - b)
    if word == "LSL":
        p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)
        if p2 < 0:
            return None
        tmp = math.atan2(cb - ca, d + sa - sb)
        return _mod2pi(-a + tmp), math.sqrt(p2), _mod2pi(b - tmp)
    if word == "RSR":
        p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)
        if p2 < 0:
            return None
        tmp = math.atan2(ca - cb, d - sa + sb)
        return _mod2pi(a - tmp), math.sqrt(p2), _mod2pi(-b + tmp)
    if word == "LSR":
        p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb)
        if p2 < 0:
            return None
        p = math.sqrt(p2)
        tmp = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
        return _mod2pi(-a + tmp), p, _mod2pi(-_mod2pi(b) + tmp)
    if word == "RSL":
        p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb)
        if p2 < 0:
            return None
        p = math.sqrt(p2)
        tmp = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
        return _mod2pi(a - tmp), p, _mod2pi(b - tmp)
    if word == "RLR":
        tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0
        if abs(tmp) > 1.0:
            return None
        p = _mod2pi(2.0 * math.pi - math.acos(tmp))
        t = _mod2pi(a - math.atan2(ca - cb, d - sa + sb) + p / 2.0)
        return t, p, _mod2pi(a - b - t + p)
    if word == "LRL":
        tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0
        if abs(tmp) > 1.0:
            return None
        p = _mod2pi(2.0 * math.pi - math.acos(tmp))
        t = _mod2pi(-a - math.atan2(ca - cb, d + sa - sb) + p / 2.0)
        return t, p, _mod2pi(_mod2pi(b) - a - t + p)
    raise ValueError(word)


class DubinsPath:
    """A Dubins path from ``start`` (x, y, yaw) with turning radius ``radius`` [m]."""

    def __init__(self, start, word: str, lengths, radius: float):
        self.start = np.asarray(start, dtype=float)  # (3,) x [m], y [m], yaw [rad]
        self.word = word  # e.g. 'LSR'
        self.lengths = np.asarray(lengths, dtype=float)  # (3,) [m] segment lengths
        self.radius = float(radius)  # [m]

    @property
    def length(self) -> float:
        return float(self.lengths.sum())

    @property
    def curvatures(self) -> np.ndarray:
        """(3,) [1/m] signed curvature of each segment (+ left)."""
        return np.array([_SEG_SIGN[c] for c in self.word]) / self.radius

    def turning(self) -> float:
        """Total absolute heading change [rad] along the path."""
        return float(np.sum(np.abs(self.curvatures) * self.lengths))

    def sample(self, s: np.ndarray):
        """Poses at arc lengths s (K,) [m] (clamped to [0, length]): xy (K, 2), yaw (K,)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        k = self.curvatures
        # start pose of each segment
        x, y, th = (float(v) for v in self.start)
        starts = []
        for kk, ll in zip(k.tolist(), self.lengths.tolist()):
            starts.append((x, y, th))
            x, y, th = _advance_scalar(x, y, th, kk, ll)
        bounds = np.concatenate([[0.0], np.cumsum(self.lengths)])
        seg = np.clip(np.searchsorted(bounds, s, side="right") - 1, 0, 2)
        st = np.array(starts)[seg]  # (K, 3)
        ds = s - bounds[seg]
        xs, ys, ths = _advance(st[:, 0], st[:, 1], st[:, 2], k[seg], ds)
        return np.stack([xs, ys], axis=-1), ths

    def end_pose(self) -> np.ndarray:
        xy, yaw = self.sample(np.array([self.length]))
        return np.array([xy[0, 0], xy[0, 1], yaw[0]])


def _advance_scalar(x: float, y: float, th: float, k: float, ds: float):
    """Scalar :func:`_advance` (plain floats, math)."""
    th1 = th + k * ds
    if abs(k) < 1e-12:
        return x + ds * math.cos(th), y + ds * math.sin(th), th1
    return x + (math.sin(th1) - math.sin(th)) / k, y - (math.cos(th1) - math.cos(th)) / k, th1


def _advance(x, y, th, k, ds):
    """Pose after travelling ds [m] with constant curvature k [1/m] (k may be 0); vectorised."""
    x, y, th, k, ds = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, y, th, k, ds)))
    th1 = th + k * ds
    straight = np.abs(k) < 1e-12
    ks = np.where(straight, 1.0, k)
    xa = x + (np.sin(th1) - np.sin(th)) / ks
    ya = y - (np.cos(th1) - np.cos(th)) / ks
    xs = x + ds * np.cos(th)
    ys = y + ds * np.sin(th)
    out = (np.where(straight, xs, xa), np.where(straight, ys, ya), th1)
    if out[0].ndim == 0:
        return tuple(float(v) for v in out)
    return out


def dubins_shortest(start, goal, radius: float, words=_DUBINS_WORDS) -> DubinsPath:
    """Shortest Dubins path between poses (x, y, yaw) [m, m, rad] with turning radius [m]."""
    x0, y0, th0 = (float(v) for v in start)
    x1, y1, th1 = (float(v) for v in goal)
    radius = float(radius)
    dx, dy = x1 - x0, y1 - y0
    d = math.hypot(dx, dy) / radius
    theta = _mod2pi(math.atan2(dy, dx)) if d > 1e-12 else 0.0
    a = _mod2pi(th0 - theta)
    b = _mod2pi(th1 - theta)
    best, best_len = None, np.inf
    for w in words:
        res = _dubins_word(w, a, b, d)
        if res is None:
            continue
        tot = res[0] + res[1] + res[2]
        if tot < best_len - 1e-12:
            best, best_len = (w, res), tot
    if best is None:  # cannot happen for CSC+CCC (some CSC word always exists)
        raise ValueError("no Dubins path")
    w, (t, p, q) = best
    return DubinsPath((x0, y0, th0), w, np.array([t, p, q]) * radius, radius)


def project_near(points: np.ndarray, poly: np.ndarray, s: np.ndarray, s_guess: np.ndarray,
                 window: float = 8.0):
    """Project points (..., 2) onto a polyline (K, 2) searching only near ``s_guess`` (...) [m].

    Only the segments within ``window`` [m] of s_guess (in arc length) are considered, which
    makes it O(points x window) instead of O(points x K). Returns (s_proj, lateral, heading)
    like :func:`project_to_polyline`.
    """
    p = np.asarray(points, dtype=float)
    K = len(s)
    spacing = max(float(np.min(np.diff(s))) if K > 1 else 1.0, 1e-3)
    w = int(np.ceil(window / spacing)) + 1
    w = min(w, K - 1)
    k0 = np.clip(np.searchsorted(s, s_guess, side="right") - 1 - w, 0, max(K - 1 - 2 * w, 0))
    offs = np.arange(min(2 * w, K - 1))
    kk = k0[..., None] + offs  # (..., W) segment indices
    a = poly[kk]  # (..., W, 2)
    d = poly[kk + 1] - a
    seg_len2 = np.maximum(np.sum(d * d, axis=-1), 1e-12)
    rel = p[..., None, :] - a
    u = np.clip(np.sum(rel * d, axis=-1) / seg_len2, 0.0, 1.0)
    foot = a + u[..., None] * d
    dist2 = np.sum((p[..., None, :] - foot) ** 2, axis=-1)
    j = np.argmin(dist2, axis=-1)[..., None]
    kj = np.take_along_axis(kk, j, axis=-1)[..., 0]
    uj = np.take_along_axis(u, j, axis=-1)[..., 0]
    dj = poly[kj + 1] - poly[kj]
    relj = p - poly[kj]
    seg = np.sqrt(np.maximum(np.sum(dj * dj, axis=-1), 1e-12))
    s_proj = s[kj] + uj * seg
    lateral = (dj[..., 0] * relj[..., 1] - dj[..., 1] * relj[..., 0]) / seg
    heading = np.arctan2(dj[..., 1], dj[..., 0])
    return s_proj, lateral, heading


def to_box_frame(xy, yaw, pts: np.ndarray) -> np.ndarray:
    """Points (..., 2) [m] in the frame of a box with centre xy (..., 2) and yaw (...) [rad]
    (+x along the yaw, +y to its left); leading dimensions broadcast."""
    rel = pts - np.asarray(xy, float)
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], axis=-1)


def box_point_distance(xy, yaw, length: float, width: float, pts: np.ndarray) -> np.ndarray:
    """(...) [m]: distance from a box (centre xy, yaw, length x width) to points (..., 2), 0 inside."""
    out = np.abs(to_box_frame(xy, yaw, pts)) - np.array([length, width]) / 2.0
    return np.hypot(*np.moveaxis(np.maximum(out, 0.0), -1, 0))


def box_separation(dx, dy, yaw_a, hla, hwa, yaw_b, hlb, hwb):
    """Signed separating-axis separation [m] of oriented rectangles A and B (broadcasting).

    dx, dy: centre of B minus centre of A [m]; hl*, hw*: half length / half width [m].
    The max over the 4 rectangle axes u of |d . u| - r_A(u) - r_B(u): > 0 when apart (a lower
    bound of their distance), <= 0 when they overlap or touch (same verdict as boxes_overlap).
    """
    ca, sa = np.cos(yaw_a), np.sin(yaw_a)
    cb, sb = np.cos(yaw_b), np.sin(yaw_b)
    cd = np.abs(ca * cb + sa * sb)  # |cos(yaw_b - yaw_a)|
    sd = np.abs(sa * cb - ca * sb)  # |sin(yaw_b - yaw_a)|
    s1 = np.abs(dx * ca + dy * sa) - hla - (hlb * cd + hwb * sd)
    s2 = np.abs(dy * ca - dx * sa) - hwa - (hlb * sd + hwb * cd)
    s3 = np.abs(dx * cb + dy * sb) - hlb - (hla * cd + hwa * sd)
    s4 = np.abs(dy * cb - dx * sb) - hwb - (hla * sd + hwa * cd)
    return np.maximum(np.maximum(s1, s2), np.maximum(s3, s4))


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances (K, S) [m] from points p (K, 2) to segments a->b (S, 2)."""
    d = b - a
    L2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    rel = p[:, None, :] - a[None]
    u = np.clip(np.einsum("ksj,sj->ks", rel, d) / L2, 0.0, 1.0)
    foot = a[None] + u[..., None] * d[None]
    return np.linalg.norm(p[:, None, :] - foot, axis=-1)


def projected_contact(a_xy, a_yaw, a_v, a_length, a_width, b_xy, b_yaw, b_v, b_length, b_width,
                      taus: np.ndarray) -> np.ndarray:
    """(C, Tau) bool: C pairs of boxes, each moved at constant speed along its heading (xy (C, 2)
    [m], yaw, v [m/s], length, width (C,) or scalars), overlap or touch after tau (Tau,) [s]:
    the constant-velocity projection of nuPlan's TTC, shared by the metric and the planner."""
    taus = np.asarray(taus, float)

    def corners(xy, yaw, v, length, width):
        yaw = np.asarray(yaw, float)
        u = np.stack([np.cos(yaw), np.sin(yaw)], -1)  # (C, 2)
        pos = np.asarray(xy, float)[:, None, :] + (np.asarray(v, float)[:, None] * taus)[..., None] * u[:, None, :]
        rep = np.repeat(yaw[:, None], taus.size, 1)
        return box_corners(pos, rep, np.asarray(length, float)[..., None], np.asarray(width, float)[..., None])

    return boxes_overlap(corners(a_xy, a_yaw, a_v, a_length, a_width), corners(b_xy, b_yaw, b_v, b_length, b_width))


# ------------------------------------------------------------------ route progress
class RouteProjector:
    """Arc position [m] and lateral offset [m] of points along a Route, tracked over time."""

    def __init__(self, route: Route, back_m: float = 20.0, ahead_m: float = 60.0):
        self.route, self.back_m, self.ahead_m = route, back_m, ahead_m
        self.s_hint: float | None = None

    def window(self, s_from: float, s_to: float) -> slice:
        s = self.route.s
        lo = max(0, int(np.searchsorted(s, s_from)) - 1)
        hi = min(len(s), int(np.searchsorted(s, s_to)) + 1)
        return slice(lo, max(hi, lo + 2))

    def project(self, xy: np.ndarray, s_from: float | None = None, s_to: float | None = None):
        """(s, lateral, heading) of points (..., 2) against the route between s_from and s_to."""
        r = self.route
        w = self.window(-np.inf if s_from is None else s_from, np.inf if s_to is None else s_to)
        s, lat, hd = project_to_polyline(xy, r.centerline[w], r.s[w] - r.s[w.start])
        return s + r.s[w.start], lat, hd

    def update(self, xy: np.ndarray) -> tuple[float, float]:
        """Track the ego: (s [m], lateral offset [m]) near the previous position."""
        if self.s_hint is None:
            s, lat, _ = self.project(np.asarray(xy, float))
        else:
            s, lat, _ = self.project(np.asarray(xy, float), self.s_hint - self.back_m, self.s_hint + self.ahead_m)
        self.s_hint = float(s)
        return float(s), float(lat)
