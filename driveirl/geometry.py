"""Planar geometry: angles, polylines (arc length, projection, interpolation), oriented boxes.

All functions are pure and vectorised; leading batch dimensions broadcast.
"""
from __future__ import annotations

import numpy as np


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
