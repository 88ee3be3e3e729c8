"""Route projections of a run log for the metrics, in memory bounded by a chunk size.

:func:`driveirl.geometry.project_to_polyline` builds (points x route segments) arrays, so all
T steps of a long run against an M-vertex route at once take GiBs (5,438 steps x 10,512
segments: ~3.5 GiB). Each point's projection is independent, so projecting a fixed number of
point x segment pairs at a time gives the same numbers bit for bit with memory flat in T.
"""
from __future__ import annotations

import numpy as np

from driveirl.geometry import interpolate_polyline, project_to_polyline
from driveirl.runlog import RunLog

ROUTE_CHUNK_PAIRS = 250_000  # point x route-segment pairs per projection chunk (~20 MB of temporaries)


def project_chunked(xy: np.ndarray, route: np.ndarray, route_s: np.ndarray,
                    chunk_pairs: int | None = None) -> np.ndarray:
    """Arc length (T,) [m] of the projection of points xy (T, 2) onto route (M, 2), with its
    arc lengths route_s (M,) [m]: project_to_polyline's s_proj, at most ``chunk_pairs``
    (default ROUTE_CHUNK_PAIRS) point x segment pairs, but at least one point, per call."""
    xy = np.asarray(xy, float)
    pairs = ROUTE_CHUNK_PAIRS if chunk_pairs is None else chunk_pairs
    n = max(1, pairs // max(len(route) - 1, 1))  # points per chunk
    s = np.empty(len(xy))
    for i in range(0, len(xy), n):
        s[i : i + n] = project_to_polyline(xy[i : i + n], route, route_s)[0]
    return s


def route_arc_length(log: RunLog, xy: np.ndarray | None = None) -> np.ndarray:
    """Arc length s (T,) [m] along log.route_xy of the projection of xy (default: the ego centre)."""
    xy = log.ego_xy if xy is None else xy
    return project_chunked(xy, np.asarray(log.route_xy, float), np.asarray(log.route_s, float))


def route_distance(log: RunLog, xy: np.ndarray | None = None, s: np.ndarray | None = None) -> np.ndarray:
    """Euclidean distance (T,) [m] from xy (default: the ego centre) to the route polyline.

    ``s``: :func:`route_arc_length` of the same xy when the caller has it (saves a projection).
    """
    xy = log.ego_xy if xy is None else xy
    s = route_arc_length(log, xy) if s is None else s
    foot, _ = interpolate_polyline(np.asarray(log.route_xy, float), np.asarray(log.route_s, float), s)
    return np.linalg.norm(xy - foot, axis=-1)


def progress(log: RunLog) -> tuple[float, float]:
    """(route_progress [m], max_route_deviation [m]).

    route_progress = s(last) - s(first), s the arc length of the ego centre's projection onto
    the route centerline (negative when the ego went backwards). max_route_deviation = max over
    steps of the Euclidean distance from the ego centre to the route polyline.
    """
    if log.n_steps == 0:
        return 0.0, 0.0
    s = route_arc_length(log)
    return float(s[-1] - s[0]), float(route_distance(log, s=s).max())
