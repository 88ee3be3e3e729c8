"""Drivable-area compliance: how far a box lies outside the union of vehicle lanes.

Each lane is the set of points within half its width of its centerline (segments with round
caps); junction-internal lanes are included, so the junction area between them is covered by
the turning lanes. Pure numpy, unit-tested on synthetic segments.
"""
from __future__ import annotations

import numpy as np

from driveirl.geometry import point_segment_distance


def outside_distance(points: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray,
                     half_width: np.ndarray, search_m: float = 40.0) -> float:
    """Largest distance [m] by which any of ``points`` (K, 2) lies outside every lane (0 if all inside)."""
    c = points.mean(axis=0)
    lo = np.minimum(seg_a, seg_b) - search_m
    hi = np.maximum(seg_a, seg_b) + search_m
    near = np.all((c >= lo) & (c <= hi), axis=1)
    if not near.any():
        return float(search_m)  # no lane within the search window: at least this far out
    dist = point_segment_distance(points, seg_a[near], seg_b[near]) - half_width[near][None]
    return float(max(0.0, dist.min(axis=1).max()))
