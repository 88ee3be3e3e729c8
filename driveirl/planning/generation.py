"""Trajectory proposals: constant-acceleration speed profiles along Dubins paths back to the route.

Paper, Sec. 3.2: "The generator integrates a desired acceleration profile along the route ahead of
the ego ... a range of constant acceleration profiles ranging from a hard brake (-5.0 m/s^2) to a
moderate acceleration (1.5 m/s^2) ... we smoothly connect the initial ego pose with the route
with Dubins paths where turning radii are a fixed set of parameters."

Paths. When the ego is on the route centreline (lateral offset < ``on_route_tol_m`` and heading
error < ``on_route_tol_rad``) there is one path: the centreline from the ego's projection on.
Otherwise there is one path per turning radius r: the shortest Dubins path (CSC / CCC) from the
ego pose to the pose ON the centreline a lookahead L(r, d, e) ahead (heading = route heading
there), then the centreline beyond that join point. L starts at the length a two-arc S-curve
of radius r needs to absorb the lateral offset d (2 sqrt(r |d|)) plus r |e| for the heading
error e, at least ``join_min_m``; it grows by 25 % while the Dubins path would loop (turn more
than |e| + pi in total). Past the end of the route the path continues straight along the
route's final heading so that every proposal covers its horizon. Radii below ``r_min`` are
raised to it, so the Dubins parts satisfy |curvature| <= 1 / r_min; beyond the join point the
curvature is the route centreline's own (the map's geometry, not bounded here).

Speed profiles. For every path and every acceleration a in the grid, v(t) = clip(v0 + a t, 0,
v_max) integrated exactly (and the held variants below) (never reversing; the realised acceleration is 0 once clamped).
``v_max`` is the route speed limit (max over the stretch the horizon can reach) unless set in
the config; if the ego is already faster than that, positive profiles hold its speed.

Accelerate / brake, then hold. A profile may also end its acceleration after a hold time
t_h and keep the speed reached: v(t) = clip(v0 + a min(t, t_h), 0, v_max). Constant profiles
alone only settle at 0 or at v_max, so an expert who brakes to a slower lead's speed, or
accelerates to a cruise speed below the limit, was unreachable (issue 4: on recorded SUMO
expert windows the mean expert-projection L2 onto the safe set fell from 0.94 m to 0.79 m
with these profiles, on NGSIM windows from 5.9 m to 3.2 m).

Default grid: 27 accelerations -5.0, -4.75, ..., +1.5 m/s^2 (step 0.25) x 5 radii
(6, 9, 14, 22, 35 m) = 135 proposals off the centreline; on it, the single centreline path
with the 27 constant profiles plus the 26 nonzero accelerations held after 1, 2 and 4 s
(27 + 3 x 26 = 105 proposals; before issue 4: 66 constant profiles at step 0.1); 8.0 s
horizon at 0.1 s (81 samples incl. t = 0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from driveirl.api import EgoState, Route
from driveirl.geometry import dubins_shortest, project_near, project_to_polyline, sample_dubins, wrap_angle
from driveirl.planning.proposals import ProposalSet

_DEFAULT_ACCELS = tuple(float(a) for a in np.round(np.arange(-5.0, 1.5 + 1e-9, 0.25), 2))
_ON_ROUTE_ACCELS = _DEFAULT_ACCELS
_ON_ROUTE_HOLDS = (1.0, 2.0, 4.0)


@dataclass(frozen=True)
class ProposalConfig:
    accelerations: tuple[float, ...] = _DEFAULT_ACCELS  # [m/s^2] constant profiles, -5.0 .. +1.5
    # [m/s^2] grid used when the ego is on the centreline (one path instead of one per
    # radius); with ``hold_times_on_route`` the set keeps 50-150 proposals in both cases
    accelerations_on_route: tuple[float, ...] = _ON_ROUTE_ACCELS
    radii: tuple[float, ...] = (6.0, 9.0, 14.0, 22.0, 35.0)  # [m] Dubins turning radii (>= r_min)
    horizon: float = 8.0  # [s] long enough to stop from 15.6 m/s under the safety filter's rule
    dt: float = 0.1  # [s] time step of the proposals
    v_max: float | None = None  # [m/s] speed cap; None: the route's speed limit ahead
    speed_limit_factor: float = 1.0  # [-] multiplies the route speed limit when v_max is None
    r_min: float = 5.5  # [m] minimum turning radius of the vehicle
    on_route_tol_m: float = 0.2  # [m] lateral offset below which the ego counts as on the route
    on_route_tol_rad: float = 0.05  # [rad] heading error below which it counts as on the route
    join_min_m: float = 3.0  # [m] shortest lookahead to the join point on the route
    path_step_m: float = 0.25  # [m] sampling step of the Dubins part of a path
    # [s] accelerate / brake for this long, then hold the speed reached: every nonzero
    # acceleration also gets one profile per hold time (after the plain constant profiles)
    hold_times: tuple[float, ...] = ()
    hold_times_on_route: tuple[float, ...] = _ON_ROUTE_HOLDS

    @property
    def t(self) -> np.ndarray:
        n = int(round(self.horizon / self.dt))
        return np.arange(n + 1) * self.dt

    @property
    def n_steps(self) -> int:
        return int(round(self.horizon / self.dt)) + 1


# ------------------------------------------------------------------------------------------
# Route helpers
# ------------------------------------------------------------------------------------------

_HEADING_CACHE: dict[int, tuple[Route, np.ndarray]] = {}


def route_vertex_headings(route: Route) -> np.ndarray:
    """Unwrapped heading (M,) [rad] at each route vertex (central difference inside).

    Cached per Route object (routes are frozen; the cache holds the last few).
    """
    hit = _HEADING_CACHE.get(id(route))
    if hit is not None and hit[0] is route:
        return hit[1]
    h = _route_vertex_headings(route)
    if len(_HEADING_CACHE) >= 8:
        _HEADING_CACHE.pop(next(iter(_HEADING_CACHE)))
    _HEADING_CACHE[id(route)] = (route, h)
    return h


def _route_vertex_headings(route: Route) -> np.ndarray:
    c = route.centerline
    if len(c) < 2:
        return np.zeros(len(c))
    d = np.empty_like(c)
    d[1:-1] = c[2:] - c[:-2]
    d[0] = c[1] - c[0]
    d[-1] = c[-1] - c[-2]
    return np.unwrap(np.arctan2(d[:, 1], d[:, 0]))


def route_speed_limit_at(route: Route, s_values: np.ndarray) -> np.ndarray:
    """Speed limit [m/s] at route arc lengths s (any shape): the value of the vertex at or before s.

    Beyond the ends the first / last vertex's limit applies.
    """
    s_values = np.asarray(s_values, dtype=float)
    k = np.clip(np.searchsorted(route.s, s_values, side="right") - 1, 0, len(route.s) - 1)
    return np.asarray(route.speed_limit, dtype=float)[k]


def ego_route_s(route: Route, x: float, y: float) -> tuple[float, float, float]:
    """Projection of a point on the route: (s [m], lateral [m], heading [rad])."""
    s0, lat, hd = project_to_polyline(np.array([x, y]), route.centerline, route.s)
    return float(s0), float(lat), float(hd)


def route_s_of_proposals(proposals: ProposalSet, route: Route, window: float = 10.0) -> np.ndarray:
    """Route arc length (P, T) [m] of every proposal point (windowed projection, cheap).

    Proposals follow the route, so the point at path distance s lies near route arc
    s0 + s (a Dubins detour is only longer); the projection searches +-window around it.
    Points beyond the route's end get s extrapolated along the final straight.
    """
    p0 = proposals.xy[0, 0]
    s0, _, _ = ego_route_s(route, p0[0], p0[1])
    guess = np.minimum(s0 + proposals.s, route.s[-1])
    s_proj, _, _ = project_near(proposals.xy, route.centerline, route.s, guess, window)
    # extrapolate past the end: distance along the final heading
    end = route.centerline[-1]
    hd = np.arctan2(*(route.centerline[-1] - route.centerline[-2])[::-1])
    along = (proposals.xy[..., 0] - end[0]) * np.cos(hd) + (proposals.xy[..., 1] - end[1]) * np.sin(hd)
    return np.where(along > 0.0, route.s[-1] + along, s_proj)


def speed_limit_along(proposals: ProposalSet, route: Route) -> np.ndarray:
    """Speed limit (P, T) [m/s] at every proposal point."""
    return route_speed_limit_at(route, route_s_of_proposals(proposals, route))


# ------------------------------------------------------------------------------------------
# Speed profiles
# ------------------------------------------------------------------------------------------

def speed_profiles(v0: float, accels: np.ndarray, t: np.ndarray, v_max: float,
                   hold: np.ndarray | None = None):
    """Exact integration of clamped constant-acceleration profiles.

    Returns s (A, T) [m], v (A, T) [m/s], a (A, T) [m/s^2] realised (0 once clamped).
    The upper clamp is max(v_max, v0) so an ego already above v_max never jumps down.
    ``hold`` (A,) [s]: profile i accelerates for at most hold[i] and then keeps the speed it
    reached (inf: only the clamps end the acceleration).
    """
    a = np.asarray(accels, dtype=float)[:, None]  # (A, 1)
    t = np.asarray(t, dtype=float)[None, :]  # (1, T)
    v0 = max(float(v0), 0.0)
    upper = max(float(v_max), v0)
    tb = np.full(a.shape, np.inf)  # time at which the profile hits its clamp (inf when a == 0)
    np.divide(upper - v0, a, out=tb, where=a > 0)
    np.divide(v0, -a, out=tb, where=a < 0)
    vb = np.where(a > 0, upper, 0.0)
    if hold is not None:
        th = np.asarray(hold, dtype=float)[:, None]
        early = th < tb
        tb = np.where(early, th, tb)
        vb = np.where(early, v0 + a * np.where(np.isfinite(th), th, 0.0), vb)
    tbf = np.where(np.isfinite(tb), tb, 0.0)
    sb = v0 * tbf + 0.5 * a * tbf ** 2
    after = t >= tb  # (A, T) clamped (or holding)
    s = 0.5 * a * t  # v0 t + a t^2 / 2 before, sb + vb (t - tbf) after
    s *= t
    s += v0 * t
    np.copyto(s, vb * (t - tbf) + sb, where=after)
    v = a * t
    v += v0
    np.copyto(v, vb, where=after)
    acc = np.zeros(after.shape)
    np.copyto(acc, a, where=~after)
    return s, v, acc


# ------------------------------------------------------------------------------------------
# Paths
# ------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Path:
    xy: np.ndarray  # (K, 2) [m]
    s: np.ndarray  # (K,) [m] arc length from the ego, s[0] = 0
    heading: np.ndarray  # (K,) [rad] unwrapped
    radius: float  # [m] Dubins radius, inf for the plain centreline
    join_s: float  # [m] path arc length where the path joins the route centreline
    route_join_s: float  # [m] route arc length of the join point


def _centerline_path(route, hd_route, s_from, start_xy, start_heading, s_needed, prefix_len=0.0):
    """Route centreline from route arc s_from on (prefixed by the start point) until the path
    (prefix included) is s_needed [m] long, extended straight beyond the route's end."""
    c, rs = route.centerline, route.s
    i0 = int(np.searchsorted(rs, s_from + 1e-6, side="left"))
    i1 = int(np.searchsorted(rs, s_from + (s_needed - prefix_len) + 1.0, side="right")) + 1
    cw, hw = c[i0:i1], hd_route[i0:i1]
    xy = np.concatenate([start_xy[None, :], cw], axis=0)
    # route headings are unwrapped already: shift them next to the start heading
    if len(hw):
        hw = hw + 2.0 * math.pi * round((start_heading - float(hw[0])) / (2.0 * math.pi))
    hd = np.concatenate([[start_heading], hw])
    d = xy[1:] - xy[:-1]
    d *= d
    s = prefix_len + np.concatenate([[0.0], np.cumsum(np.sqrt(d[:, 0] + d[:, 1]))])
    if s[-1] < s_needed:  # extend straight beyond the route's end
        h_end = hd[-1]
        extra = s_needed - s[-1] + 1.0
        n = max(int(np.ceil(extra / 1.0)), 1)
        ds = np.linspace(extra / n, extra, n)
        ext = xy[-1] + ds[:, None] * np.array([np.cos(h_end), np.sin(h_end)])
        xy = np.concatenate([xy, ext])
        s = np.concatenate([s, s[-1] + ds])
        hd = np.concatenate([hd, np.full(n, h_end)])
    return xy, s, hd


def _wrap(a: float) -> float:
    """Scalar :func:`wrap_angle` [rad]."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _join(ego: EgoState, route: Route, hd_route: np.ndarray, r: float, s0: float, lat: float,
          herr: float, cfg: ProposalConfig):
    """The shortest Dubins path of radius r [m] from the ego to the route that does not loop
    (see the module doc): (route arc of the join [m], join point (2,) [m], route heading there
    [rad], DubinsPath)."""
    s_end = float(route.s[-1])
    L = max(cfg.join_min_m, 2.0 * math.sqrt(r * abs(lat)) + r * abs(herr))
    for _ in range(12):
        sj = min(s0 + L, s_end)
        gxy = np.array([np.interp(sj, route.s, route.centerline[:, 0]),
                        np.interp(sj, route.s, route.centerline[:, 1])])
        gh = float(np.interp(sj, route.s, hd_route))
        dp = dubins_shortest((ego.x, ego.y, ego.yaw), (gxy[0], gxy[1], gh), r)
        if dp.turning() <= abs(herr) + math.pi or sj >= s_end:
            break
        L *= 1.25
    return sj, gxy, gh, dp


def _linspace(stop: float, n: int) -> np.ndarray:
    """np.linspace(0, stop, n + 1) (the same values), without its overhead."""
    out = np.arange(n + 1) * (stop / n)
    out[-1] = stop
    return out


def build_paths(ego: EgoState, route: Route, cfg: ProposalConfig, s_needed: float,
                s0: float | None = None, lat: float | None = None) -> list[Path]:
    """The ego's paths back to the route: one per radius, or the centreline when on it.

    s0, lat: the ego's projection on the route (computed when not given).
    """
    hd_route = route_vertex_headings(route)
    if s0 is None or lat is None:
        s0, lat, _ = ego_route_s(route, ego.x, ego.y)
    h0 = float(np.interp(s0, route.s, hd_route))
    herr = _wrap(ego.yaw - h0)
    if abs(lat) < cfg.on_route_tol_m and abs(herr) < cfg.on_route_tol_rad:
        # the centreline from the ego's projection on, headings continuous with the ego yaw
        xy, s, hd = _centerline_path(route, hd_route, s0, np.array([ego.x, ego.y]), ego.yaw,
                                     s_needed)
        return [Path(xy, s, hd, np.inf, 0.0, s0)]

    radii = [max(float(r), cfg.r_min) for r in cfg.radii]
    joins = [_join(ego, route, hd_route, r, s0, lat, herr, cfg) for r in radii]
    sd = [_linspace(dp.length, max(int(math.ceil(dp.length / cfg.path_step_m)), 1)) for *_, dp in joins]
    dxy, dhd = sample_dubins([dp for *_, dp in joins], sd)  # all Dubins parts, concatenated
    paths, b = [], 0
    for r, (sj, gxy, gh, dp), sdi in zip(radii, joins, sd):
        e = b + len(sdi) - 1  # the join sample (replaced by the centreline's first point)
        # the route heading at the join, unwrapped next to the Dubins end heading
        gh_unwrapped = float(dhd[e]) + _wrap(gh - float(dhd[e]))
        cxy, cs, chd = _centerline_path(route, hd_route, sj, gxy, gh_unwrapped, s_needed,
                                        prefix_len=dp.length)
        paths.append(Path(np.concatenate([dxy[b:e], cxy]), np.concatenate([sdi[:-1], cs]),
                          np.concatenate([dhd[b:e], chd]), r, dp.length, sj))
        b = e + 1
    return paths


# ------------------------------------------------------------------------------------------
# Proposals
# ------------------------------------------------------------------------------------------

def resolve_v_max(ego: EgoState, route: Route, cfg: ProposalConfig, s0: float | None = None) -> float:
    """Speed cap [m/s]: cfg.v_max, or the route's speed limit over the reachable stretch."""
    if cfg.v_max is not None:
        return float(cfg.v_max)
    if s0 is None:
        s0, _, _ = ego_route_s(route, ego.x, ego.y)
    reach = s0 + max(ego.v, 0.0) * cfg.horizon + 0.5 * max(cfg.accelerations) * cfg.horizon ** 2
    lim = np.asarray(route.speed_limit, dtype=float)
    k0 = min(max(int(np.searchsorted(route.s, s0, side="right")) - 1, 0), len(lim) - 1)
    k1 = min(max(int(np.searchsorted(route.s, reach, side="right")), k0 + 1), len(lim))
    return float(lim[k0:k1].max()) * cfg.speed_limit_factor


def profile_grid(cfg: ProposalConfig, on_route: bool) -> tuple[np.ndarray, np.ndarray]:
    """(accelerations (A,), hold times (A,)): the constant profiles first (hold = inf), then
    every nonzero acceleration once per hold time."""
    acc = np.asarray(cfg.accelerations_on_route if on_route else cfg.accelerations, dtype=float)
    holds = cfg.hold_times_on_route if on_route else cfg.hold_times
    nz = acc[acc != 0.0]
    a_all = np.concatenate([acc] + [nz for _ in holds])
    h_all = np.concatenate([np.full(acc.size, np.inf)] + [np.full(nz.size, float(h)) for h in holds])
    return a_all, h_all


def generate(ego: EgoState, route: Route, cfg: ProposalConfig = ProposalConfig(),
             s_hint: float | None = None) -> ProposalSet:
    """All proposals: every path x every acceleration, on the grid cfg.t.

    s_hint [m]: where on the route the ego was last (e.g. the previous planning step); the
    ego is then projected only on the route within 30 m of it (long or looping routes).
    """
    t = cfg.t
    if s_hint is None:
        s0, lat, _ = ego_route_s(route, ego.x, ego.y)
    else:
        s0, lat, _ = project_near(np.array([ego.x, ego.y]), route.centerline, route.s,
                                  np.asarray(float(s_hint)), window=30.0)
        s0, lat = float(s0), float(lat)
    v_max = resolve_v_max(ego, route, cfg, s0)
    a_top = max(max(cfg.accelerations), max(cfg.accelerations_on_route))
    s_far = float(speed_profiles(ego.v, np.array([a_top]), t, v_max)[0].max())
    paths = build_paths(ego, route, cfg, s_far + 1.0, s0, lat)
    on_route = len(paths) == 1 and not np.isfinite(paths[0].radius)
    accels, hold = profile_grid(cfg, on_route)
    s_prof, v_prof, a_prof = speed_profiles(ego.v, accels, t, v_max, hold)  # (A, T)
    A, T = s_prof.shape
    P = A * len(paths)
    xy = np.empty((P, T, 2))
    yaw = np.empty((P, T))
    for i, path in enumerate(paths):
        sl = slice(i * A, (i + 1) * A)
        xy[sl, :, 0] = np.interp(s_prof, path.s, path.xy[:, 0])
        xy[sl, :, 1] = np.interp(s_prof, path.s, path.xy[:, 1])
        yaw[sl] = np.interp(s_prof, path.s, path.heading)
    n_paths = len(paths)
    return ProposalSet(
        t=t,
        xy=xy,
        yaw=wrap_angle(yaw),
        v=np.concatenate([v_prof] * n_paths),
        a=np.concatenate([a_prof] * n_paths),
        s=np.concatenate([s_prof] * n_paths),
        accel=np.concatenate([accels] * n_paths),
        radius=np.repeat([p.radius for p in paths], A).astype(float),
    )
