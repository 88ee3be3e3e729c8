"""Planar geometry: angles, polylines (arc length, projection, interpolation), oriented boxes,
and where the ego is along its route (``RouteProjector``, a windowed projection that follows
the ego forward, so a route that passes near itself never makes the position jump).

The functions are pure and vectorised; leading batch dimensions broadcast.
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.api import Route


_TWO_PI = 2.0 * np.pi


def wrap_angle(a: np.ndarray | float) -> np.ndarray:
    """Principal value of an angle in [-pi, pi) [rad]: (a + pi) % (2 pi) - pi, bit for bit, but
    without the slow float modulo where a + pi lies in [-2 pi, 4 pi) (e.g. differences of
    wrapped angles): there the modulo is one exact subtraction or the same rounded addition."""
    y = np.asarray(a, float) + np.pi
    if y.size and not (y.min() >= -_TWO_PI and y.max() < 2.0 * _TWO_PI):  # NaN, inf, far out
        return y % _TWO_PI - np.pi
    y -= _TWO_PI * (y >= _TWO_PI)
    y += _TWO_PI * (y < 0.0)
    y -= np.pi
    return y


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
    The nearest segment wins, the first of equally near ones.
    """
    if s is None:
        s = arc_length(poly)
    p = np.asarray(points, dtype=float)
    px, py = p[..., 0].reshape(-1, 1), p[..., 1].reshape(-1, 1)  # (N, 1)
    seg = _Segments(poly)
    k, u = _nearest(px, py, seg.x[None], seg.y[None], seg.dx[None], seg.dy[None], seg.l2[None])
    return tuple(v.reshape(p.shape[:-1]) for v in seg.pose(px[:, 0], py[:, 0], k, u, s))


def project_to_polylines(point: np.ndarray, polys: list[np.ndarray], arcs: list[np.ndarray]):
    """Project one point (2,) onto each of n polylines polys[i] (K_i, 2) with arc lengths
    arcs[i] (K_i,): (s_proj, lateral, heading), each (n,), as :func:`project_to_polyline` per
    polyline."""
    n, m = len(polys), max(len(c) for c in polys) - 1  # polylines, most segments
    a, b = np.full((2, n, m, 2), 1e30)  # padding: zero-length segments far away, never nearest
    s = np.zeros((n, m))
    for i, (c, si) in enumerate(zip(polys, arcs)):
        a[i, : len(c) - 1], b[i, : len(c) - 1], s[i, : len(c) - 1] = c[:-1], c[1:], si[:-1]
    seg = _Segments(a.reshape(-1, 2), b.reshape(-1, 2))
    px, py = np.full((n, 1), float(point[0])), np.full((n, 1), float(point[1]))
    k, u = _nearest(px, py, *(v.reshape(n, m) for v in (seg.x, seg.y, seg.dx, seg.dy, seg.l2)))
    return seg.pose(px[:, 0], py[:, 0], k + m * np.arange(n), u, s.reshape(-1))


class _Segments:
    """Segments a -> b of a polyline (or any), as flat arrays: start x, y [m], direction dx, dy
    [m] and squared length l2 [m^2] (at least 1e-12)."""

    def __init__(self, a: np.ndarray, b: np.ndarray | None = None):
        if b is None:  # the polyline a (K, 2)
            a, b = a[:-1], a[1:]
        self.x, self.y = np.ascontiguousarray(a.T)
        self.dx, self.dy = b[:, 0] - self.x, b[:, 1] - self.y
        self.l2 = np.maximum(self.dx * self.dx + self.dy * self.dy, 1e-12)

    def pose(self, px, py, k, u, s):
        """(s_proj, lateral, heading) of points (N,) at u (N,) along their segments k (N,);
        s: arc length [m] at each segment's start."""
        dx, dy = self.dx[k], self.dy[k]
        length = np.sqrt(self.l2[k])
        lateral = (dx * (py - self.y[k]) - dy * (px - self.x[k])) / length
        return s[k] + u * length, lateral, np.arctan2(dy, dx)


def _nearest(px, py, ax, ay, dx, dy, l2):
    """The nearest of the segments a + u d, u in [0, 1] (arrays broadcasting to (N, W)) to
    points (N, 1): its column (N,) (the first of equally near ones) and its u (N,)."""
    relx, rely = px - ax, py - ay
    u = relx * dx
    u += rely * dy
    u /= l2
    np.minimum(np.maximum(u, 0.0, out=u), 1.0, out=u)
    ex = dx * u
    ex += ax
    np.subtract(px, ex, out=ex)
    ex *= ex
    ey = dy * u
    ey += ay
    np.subtract(py, ey, out=ey)
    ey *= ey
    ex += ey
    j = np.argmin(ex, axis=1)
    return j, u[np.arange(j.size), j]


def interpolate_polyline(poly: np.ndarray, s: np.ndarray, s_query: np.ndarray):
    """Points (..., 2) and headings (...,) [rad] at arc lengths s_query, clamped to the ends."""
    sq = np.clip(s_query, s[0], s[-1])
    x = np.interp(sq, s, poly[:, 0])
    y = np.interp(sq, s, poly[:, 1])
    k = np.clip(np.searchsorted(s, sq, side="right") - 1, 0, len(s) - 2)
    d = poly[k + 1] - poly[k]  # polyline_headings(poly)[k], without the headings of every vertex
    return np.stack([x, y], axis=-1), np.arctan2(d[..., 1], d[..., 0])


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


def _dubins_word(word: str, a: float, b: float, d: float, trig: tuple):
    """Normalised segment lengths (t, p, q) [rad or units of r] of one word, None if infeasible;
    trig: sin a, sin b, cos a, cos b, cos(a - b)."""
    sa, sb, ca, cb, cab = trig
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
        return sum(abs(_SEG_SIGN[c]) / self.radius * ll for c, ll in zip(self.word, self.lengths.tolist()))

    def segments(self) -> np.ndarray:
        """(3, 5): per segment its start pose x [m], y [m], yaw [rad], curvature [1/m] and start
        arc length [m]."""
        x, y, th = self.start.tolist()
        rows, s = [], 0.0
        for c, ll in zip(self.word, self.lengths.tolist()):
            k = _SEG_SIGN[c] / self.radius
            rows.append((x, y, th, k, s))
            x, y, th = _advance_scalar(x, y, th, k, ll)
            s += ll
        return np.array(rows)

    def sample(self, s: np.ndarray):
        """Poses at arc lengths s (K,) [m] (clamped to [0, length]): xy (K, 2), yaw (K,)."""
        return sample_dubins([self], [s])

    def end_pose(self) -> np.ndarray:
        xy, yaw = self.sample(np.array([self.length]))
        return np.array([xy[0, 0], xy[0, 1], yaw[0]])


def sample_dubins(paths: list[DubinsPath], s: list[np.ndarray]):
    """Poses of several Dubins paths at their arc lengths s[i] (K_i,) [m] (clamped to [0, length]),
    concatenated: xy (sum K_i, 2), yaw (sum K_i,)."""
    seg = np.concatenate([p.segments() for p in paths])  # (3 n, 5)
    n = [len(si) for si in s]
    first = np.repeat(np.arange(0, 3 * len(paths), 3), n)  # (K,) row of each sample's path
    sq = np.concatenate([np.asarray(si, dtype=float) for si in s])
    length = np.repeat([p.length for p in paths], n)
    sq = np.minimum(np.maximum(sq, 0.0), length)
    row = first + (sq >= seg[first + 1, 4]) + (sq >= seg[first + 2, 4])  # segment of each sample
    x, y, th, k, s0 = seg[row].T
    xs, ys, ths = _advance(x, y, th, k, sq - s0)
    return np.stack([xs, ys], axis=-1), ths


def _advance_scalar(x: float, y: float, th: float, k: float, ds: float):
    """Scalar :func:`_advance` (plain floats, math)."""
    th1 = th + k * ds
    if abs(k) < 1e-12:
        return x + ds * math.cos(th), y + ds * math.sin(th), th1
    return x + (math.sin(th1) - math.sin(th)) / k, y - (math.cos(th1) - math.cos(th)) / k, th1


def _advance(x, y, th, k, ds):
    """Pose (x, y, yaw) after travelling ds [m] with constant curvature k [1/m] (k may be 0)
    from (x, y, th); arrays of one shape."""
    th1 = th + k * ds
    straight = np.abs(k) < 1e-12
    ks = np.where(straight, 1.0, k)
    s0, c0 = np.sin(th), np.cos(th)
    xs = np.where(straight, x + ds * c0, x + (np.sin(th1) - s0) / ks)
    ys = np.where(straight, y + ds * s0, y - (np.cos(th1) - c0) / ks)
    return xs, ys, th1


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
    trig = (math.sin(a), math.sin(b), math.cos(a), math.cos(b), math.cos(a - b))
    best, best_len = None, np.inf
    for w in words:
        res = _dubins_word(w, a, b, d, trig)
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
    like :func:`project_to_polyline` (the nearest segment, the first of equally near ones).
    """
    p = np.asarray(points, dtype=float)
    shape = p.shape[:-1]
    px, py = p[..., 0].reshape(-1, 1), p[..., 1].reshape(-1, 1)  # (N, 1)
    K = len(s)
    w = min(int(np.ceil(window / _min_spacing(s))) + 1, K - 1)
    W = min(2 * w, K - 1)  # segments searched per point
    g = np.asarray(s_guess, dtype=float)
    k0 = np.searchsorted(s, (g if g.shape == shape else np.broadcast_to(g, shape)).reshape(-1), side="right")
    k0 -= 1 + w
    np.minimum(np.maximum(k0, 0, out=k0), max(K - 1 - 2 * w, 0), out=k0)  # (N,) first segment searched
    lo, hi = int(k0.min(initial=0)), int(k0.max(initial=0)) + W  # the segments any window reaches
    seg = _Segments(poly[lo:hi + 1])
    k0 -= lo
    j, u = _nearest(px, py, *(_windows(a, W)[k0] for a in (seg.x, seg.y, seg.dx, seg.dy, seg.l2)))
    return tuple(v.reshape(shape) for v in seg.pose(px[:, 0], py[:, 0], k0 + j, u, s[lo:]))


def guess_segment_distance(points: np.ndarray, poly: np.ndarray, s: np.ndarray,
                           s_guess: np.ndarray) -> np.ndarray:
    """Distance (...) [m] from points (..., 2) to the segment of a polyline (K, 2) at arc
    length s_guess (...) [m] (the first / last segment beyond the ends).

    That segment is inside every window of :func:`project_near`, so the segment it matches is
    at most this far and its |lateral| is at most this (up to rounding): a cheap upper bound.
    """
    p = np.asarray(points, dtype=float)
    k = np.minimum(np.maximum(np.searchsorted(s, s_guess, side="right") - 1, 0), len(s) - 2)
    ax, ay = poly[k, 0], poly[k, 1]
    dx, dy = poly[k + 1, 0] - ax, poly[k + 1, 1] - ay
    relx, rely = p[..., 0] - ax, p[..., 1] - ay
    u = np.minimum(np.maximum((relx * dx + rely * dy) / np.maximum(dx * dx + dy * dy, 1e-12), 0.0), 1.0)
    return np.hypot(p[..., 0] - (ax + u * dx), p[..., 1] - (ay + u * dy))


def _windows(a: np.ndarray, n: int) -> np.ndarray:
    """(len(a) - n + 1, n) view of a contiguous 1-D array a: row i is a[i:i + n]."""
    return np.ndarray((a.size - n + 1, n), a.dtype, a, 0, (a.itemsize, a.itemsize))


_SPACING: tuple = (None, 1.0)  # (arc lengths array, its spacing) of the last call


def _min_spacing(s: np.ndarray) -> float:
    """Smallest vertex spacing [m] of arc lengths s (K,), at least 1e-3 (1 for one vertex);
    remembered for the last array (routes are immutable)."""
    global _SPACING
    last, spacing = _SPACING
    if last is not s:
        spacing = max(float(np.min(np.diff(s))) if len(s) > 1 else 1.0, 1e-3)
        _SPACING = (s, spacing)
    return spacing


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
