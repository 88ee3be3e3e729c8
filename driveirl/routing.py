"""Where the ego is along its route: windowed projection that follows the ego forward, so a
route that passes near itself (a loop, the way back) never makes the position jump."""
from __future__ import annotations

import numpy as np

from driveirl.api import Route
from driveirl.geometry import project_to_polyline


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
