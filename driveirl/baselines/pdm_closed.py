"""PDM-Closed (Dauner et al., "Parting with Misconceptions about Learning-based Vehicle Motion
Planning", CoRL 2023; tuplan_garage's ``PDMClosedPlanner``) behind the ``api.Planner`` contract.

One planning step (``plan``), vectorised over the 15 proposals:

1. **Forecast**: the road users within ``map_radius_m`` (50 m) at constant velocity along their
   heading; red (and still stoppable yellow) stop lines ahead as standing boxes
   (``planning.prediction.with_stop_lines``, the harness's rule).
2. **Proposals**: the route centreline and its parallels at -1 and +1 m, IDM along each toward
   20, 40, 60, 80 and 100 % of the speed limit (path-major order: centre first, as PDM), 8 s at
   0.1 s (the proposals are its first 4 s; the chosen one is output whole, as PDM extends it).
   Each proposal starts where the ego projects onto its path. IDM (PDM's BatchIDMPolicy:
   s0 = 1 m, T = 1.5 s, a = 1.5 m/s^2, b = 3 m/s^2, exponent 10, acceleration clipped to
   [-b, a], explicit Euler) behind the nearest forecast box that overlaps the path's corridor
   (ego half width each side, from the ego to 8 s at the highest target speed ahead) with its
   centre ahead of the proposal, re-searched every 2 steps (the box's Frenet extent along the
   centreline; PDM: shapely polygons), its speed projected onto the path; none: the route's end
   when it is that near, else a free road. Stop lines and blocked crosswalks are such boxes
   (standing).
3. **Simulation**: each proposal tracked by the LQR on a kinematic bicycle (``pdm_tracker``)
   from the ego's state for 4 s.
4. **Scoring**: nuPlan's closed-loop metrics on the simulated states (``pdm_scorer``) against
   the forecast road users (stop lines and crosswalk boxes only steer the IDM, as PDM's red
   lights), with the route corridor as drivable area (``pdm_route``).
5. **Choice**: the best score (first on ties). PDM's emergency brake: when the best proposal
   has an at-fault collision within ``brake_time_s`` (2 s), a stop at ``brake_decel_mps2``
   (4.05 m/s^2, nuPlan's comfort bound) along the centreline at the ego's current offset,
   status SAFETY_FALLBACK: no proposal is free of an at-fault collision, which the harness's
   safety driver takes over on ("no safe proposal"), as for DriveIRL's fallback;
   ``flag_emergency_brake=False`` reports it NOMINAL (PDM's own view: braking is its plan).

Where ours differs from PDM-Closed and why:

* Target speeds are fractions of the route's speed *envelope* at the proposal's position (the
  limit, braked at b into a slower stretch ahead, as ``idm.py``), not of the current lane's limit:
  the strip's U-turns are slower than the road that leads to them.
* IDM's desired gap is s0 + max(0, ...) (Treiber's; PDM leaves a fast leader's negative term in).
  PDM reads zeros as the first step's leader (its update runs on even steps only); ours searches
  at step 1, 3, 5, ...
* Pedestrians crossing: besides their forecast boxes, a crosswalk the harness's yielding rule
  (``planning.crosswalk.blocked_crosswalks``) says is in use becomes a standing box at the route's
  entry into it, unless the ego's front is already ``committed_m`` in (SUMO's drivers yield there;
  the harness takes over otherwise).
* PDM brakes only at <= 5 m/s (``brake_max_speed_mps``; ours: no cap by default, since a TTC
  below 1 s is a takeover here).
* Forecasts are evaluated at every 0.1 s step (PDM: every 0.2 s, held); a road user the ego
  overlaps is ignored at that planning step only (PDM remembers it for the rest of the run);
  speeds never go negative (the IDM's Euler step is clamped at 0).
* The tracker and scorer docstrings list theirs (harness wheelbase and actuator limits; at-fault
  rules; the drivable corridor; the speed-limit term with nuPlan's weight 4).
"""
from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np

from driveirl.api import Agents, MapContext, PlannerInput, PlanResult, PlanStatus, Route, Trajectory, as_config
from driveirl.baselines.pdm_route import RouteTables, crossing_runs, route_tables
from driveirl.baselines.pdm_scorer import EgoFrenet, Forecast, ScorerConfig, score_proposals
from driveirl.baselines.pdm_tracker import TrackerConfig, simulate
from driveirl.geometry import RouteProjector, box_corners, project_near, project_to_polyline, wrap_angle
from driveirl.planning.crosswalk import CrosswalkConfig, blocked_crosswalks
from driveirl.planning.prediction import PredictionConfig, with_stop_lines


@dataclass(frozen=True)
class PDMConfig:
    speed_fractions: tuple[float, ...] = (0.2, 0.4, 0.6, 0.8, 1.0)  # [-] of the speed limit (PDM)
    lateral_offsets_m: tuple[float, ...] = (0.0, -1.0, 1.0)  # [m] + left; centreline first (PDM)
    proposal_steps: int = 40  # [steps] scored horizon, 4 s (PDM proposal_sampling)
    trajectory_steps: int = 80  # [steps] output horizon, 8 s (PDM trajectory_sampling)
    step_s: float = 0.1  # [s]
    idm_min_gap_m: float = 1.0  # [m] s0 (PDM)
    idm_headway_s: float = 1.5  # [s] T (PDM)
    idm_accel_mps2: float = 1.5  # [m/s^2] a (PDM)
    idm_decel_mps2: float = 3.0  # [m/s^2] b (PDM)
    idm_exponent: float = 10.0  # [-] delta (PDM)
    leader_update_steps: int = 2  # [steps] leading-agent search rate (PDM)
    map_radius_m: float = 50.0  # [m] road users farther from the ego are ignored (PDM)
    brake_time_s: float = 2.0  # [s] emergency brake: at-fault collision of the best within this (PDM)
    brake_decel_mps2: float = 4.05  # [m/s^2] its deceleration (PDM: nuPlan's comfort bound)
    brake_max_speed_mps: float | None = None  # [m/s] brake only this slow (PDM: 5.0; ours: no cap)
    flag_emergency_brake: bool = True  # the brake's status: SAFETY_FALLBACK (True) or NOMINAL
    behind_m: float = 10.0  # [m] route window behind the ego
    default_lane_width_m: float = 3.2  # [m] for route lanes the map lacks
    junction_margin_m: float = 2.0  # [m] the corridor widened by this on junction-internal lanes
    crosswalk_yield: bool = True  # blocked crosswalks are standing boxes (ours)
    gate_box_m: tuple[float, float] = (1.0, 3.2)  # [m] length, width of a stop-line / crosswalk box


class PDMClosedPlanner:
    """PDM-Closed: 15 IDM proposals, LQR-simulated, scored with nuPlan's metrics (see above)."""

    name = "pdm_closed"

    def __init__(self, config: PDMConfig | dict | None = None, tracker: TrackerConfig | dict | None = None,
                 scorer: ScorerConfig | dict | None = None, crosswalk_cfg: CrosswalkConfig | dict | None = None,
                 **overrides):
        cfg = as_config(PDMConfig, config, "config")
        if overrides:  # PDMConfig fields given flat: make_planner('pdm_closed', {'map_radius_m': 60})
            cfg = as_config(PDMConfig, {**dataclasses.asdict(cfg), **overrides}, "options")
        self.cfg = cfg
        self.tracker = as_config(TrackerConfig, tracker, "tracker")
        self.scorer = as_config(ScorerConfig, scorer, "scorer")
        self.crosswalk_cfg = as_config(CrosswalkConfig, crosswalk_cfg, "crosswalk_cfg")
        self._stop_cfg = PredictionConfig(stop_line_decel=cfg.idm_decel_mps2, stop_line_box=cfg.gate_box_m)
        nf, no = len(cfg.speed_fractions), len(cfg.lateral_offsets_m)
        self.path_of = np.repeat(np.arange(no), nf)  # (P,) path index of each proposal
        self.fraction = np.tile(np.asarray(cfg.speed_fractions, float), no)  # (P,)
        self.offset = np.asarray(cfg.lateral_offsets_m, float)[self.path_of]  # (P,) [m]
        self.route: Route | None = None
        self.map: MapContext | None = None

    # -------------------------------------------------------------------------- protocol
    def reset(self, map: MapContext, route: Route) -> None:
        self.map = map
        self._prepare(map, route)

    def _prepare(self, map_: MapContext, route: Route) -> None:
        self.route = route
        self.projector = RouteProjector(route)
        self.tables: RouteTables = route_tables(map_, route, self.cfg.idm_decel_mps2, self.cfg.default_lane_width_m,
                                                self.cfg.junction_margin_m)
        self.ahead_m = float(np.max(self.tables.limit, initial=0.0)) * self.cfg.trajectory_steps * self.cfg.step_s + 30.0
        self._crossings_for = None

    def plan(self, inp: PlannerInput) -> PlanResult:
        t_start = time.perf_counter()
        timing: dict[str, float] = {}
        cfg, ego, dt = self.cfg, inp.ego, self.cfg.step_s
        route = inp.route if inp.route is not None else self.route
        map_ = inp.map if inp.map is not None else self.map
        if route is not self.route:
            self._prepare(map_, route)
        s0, lat0 = self.projector.update(np.array([ego.x, ego.y]))
        w = self._window(s0)

        t0 = time.perf_counter()
        fc, obst = self._forecast(inp, map_, route, s0, w)
        timing["forecast"] = (time.perf_counter() - t0) * 1e3

        t0 = time.perf_counter()
        ref = self._proposals(ego, s0, w, obst)
        timing["proposals"] = (time.perf_counter() - t0) * 1e3

        t0 = time.perf_counter()
        T = cfg.proposal_steps
        sim = simulate(ref["rear_xy"], ref["rear_yaw"], ref["v"], ref["kappa"],
                       (ego.x, ego.y, ego.yaw, ego.v, ego.a, ego.steering), T, dt, self.tracker)
        timing["simulate"] = (time.perf_counter() - t0) * 1e3

        t0 = time.perf_counter()
        fr = self._frenet(sim, ref["s_c"][:, :T + 1], ego, w)
        sc = score_proposals(sim, fr, fc, ego.length, ego.width, dt, self.scorer, 0.5 * self.tracker.wheelbase_m)
        timing["score"] = (time.perf_counter() - t0) * 1e3

        scores = sc.score
        best = int(np.argmax(scores))
        brake = sc.collision_time_s[best] <= cfg.brake_time_s + 1e-9 and (
            cfg.brake_max_speed_mps is None or ego.v <= cfg.brake_max_speed_mps)
        n_out = cfg.trajectory_steps + 1
        t_abs = inp.t + dt * np.arange(n_out)
        if brake:
            traj = self._brake(ego, s0, lat0, w, t_abs)
            status = PlanStatus.SAFETY_FALLBACK if cfg.flag_emergency_brake else PlanStatus.NOMINAL
            chosen = -1
        else:
            traj = Trajectory(t=t_abs, x=ref["xy"][best, :, 0].copy(), y=ref["xy"][best, :, 1].copy(),
                              yaw=wrap_angle(ref["yaw"][best]), v=ref["v"][best].copy(), a=ref["a"][best].copy())
            status, chosen = PlanStatus.NOMINAL, best
        timing["total"] = (time.perf_counter() - t_start) * 1e3
        safe = sc.multiplier > 0  # the multiplicative terms (a property: computed once here)
        info: dict[str, object] = {
            "n_proposals": int(scores.size), "n_safe": int(safe.sum()), "n_agents": int(fc.yaw.size),
            "n_obstacles": int(obst["v"].shape[0]), "best_score": float(scores[best]),
            "chosen_offset_m": float(self.offset[best]), "chosen_speed_fraction": float(self.fraction[best]),
            "emergency_brake": bool(brake),
            "score_terms": {k: getattr(sc, k) for k in ("no_collision", "drivable", "direction", "progress", "ttc",
                                                         "speed_limit", "comfort", "collision_time_s")},
            "simulated_xy": sim.xy,
        }
        return PlanResult(trajectory=traj, status=status, proposals_xy=ref["xy"][:, :T + 1].copy(),
                          safe_mask=safe, scores=scores, chosen=chosen, timing_ms=timing, info=info)

    # -------------------------------------------------------------------------- stages
    def _window(self, s0: float) -> dict:
        """The route around the ego: centreline, its parallels and their arc lengths."""
        tb, cfg = self.tables, self.cfg
        i0 = max(int(np.searchsorted(tb.s, s0 - cfg.behind_m)) - 1, 0)
        i1 = min(int(np.searchsorted(tb.s, s0 + self.ahead_m)) + 2, tb.s.size)
        i1 = max(i1, min(i0 + 2, tb.s.size))
        sl = slice(i0, i1)
        s, xy, h = tb.s[sl], tb.xy[sl], tb.heading[sl]
        n = np.stack([-np.sin(h), np.cos(h)], -1)
        offs = np.asarray(cfg.lateral_offsets_m, float)
        paths = xy[None] + offs[:, None, None] * n[None]  # (O, K, 2)
        seg = np.hypot(*np.moveaxis(np.diff(paths, axis=1), -1, 0))  # (O, K - 1)
        s_o = s[0] + np.concatenate([np.zeros((offs.size, 1)), np.cumsum(np.maximum(seg, 1e-6), 1)], 1)
        coarse = np.unique(np.concatenate([np.arange(0, s.size, 4), [s.size - 1]]))
        return dict(s=s, xy=xy, h=h, kappa=tb.kappa[sl], env=tb.envelope[sl], limit=tb.limit[sl],
                    left=tb.left[sl], right=tb.right[sl], half=tb.lane_half[sl], junction=tb.junction[sl],
                    s_o=s_o, cs=s[coarse], cxy=xy[coarse], end_c=float(min(s[-1], s0 + self.ahead_m - 30.0)),
                    at_route_end=i1 >= tb.s.size)

    def _to_path(self, s_c: np.ndarray, w: dict) -> np.ndarray:
        """Centreline arc positions (...) -> each path's arc positions (O, ...)."""
        return np.stack([np.interp(s_c, w["s"], so) for so in w["s_o"]])

    @staticmethod
    def _centre_table(w: dict) -> dict:
        """The paths' arc lengths stacked into one increasing table (path p shifted by p x 1e7 m),
        so that one np.interp maps arc positions on any path to the centreline's."""
        so = w["s_o"]
        O = so.shape[0]
        big = 1e7
        return dict(big=big, lo=so[:, 0], hi=so[:, -1], xs=(so + big * np.arange(O)[:, None]).ravel(),
                    s=np.tile(w["s"], O), env=np.tile(w["env"], O))

    @staticmethod
    def _stacked(s_o: np.ndarray, path: np.ndarray, tab: dict) -> np.ndarray:
        """Arc positions s_o (P, ...) on paths path (P,) as positions in the stacked table."""
        sh = (-1,) + (1,) * (s_o.ndim - 1)
        return np.minimum(np.maximum(s_o, tab["lo"][path].reshape(sh)), tab["hi"][path].reshape(sh)) \
            + (tab["big"] * path).reshape(sh)

    def _forecast(self, inp: PlannerInput, map_: MapContext, route: Route, s0: float, w: dict):
        """The scored road users (Forecast) and the IDM obstacles at the leader-search times."""
        cfg, ego, ag = self.cfg, inp.ego, inp.agents
        d = np.hypot(ag.xy[:, 0] - ego.x, ag.xy[:, 1] - ego.y)
        keep = np.flatnonzero(np.asarray(ag.valid, bool) & (d <= cfg.map_radius_m))
        xy0, yaw, v = ag.xy[keep].astype(float), ag.yaw[keep].astype(float), ag.v[keep].astype(float)
        length, width = ag.length[keep].astype(float), ag.width[keep].astype(float)
        H = cfg.proposal_steps + 1 + max(self.scorer.ttc_steps)
        u = np.stack([np.cos(yaw), np.sin(yaw)], -1)
        t = cfg.step_s * np.arange(H)
        fc = Forecast(xy=xy0[:, None] + (v[:, None] * t)[..., None] * u[:, None], yaw=yaw, v=v,
                      half_length=0.5 * length, half_width=0.5 * width)
        # IDM obstacles: the road users plus standing boxes (stop lines, crosswalks in use)
        g_xy, g_yaw = [], []
        if map_.signals:
            lines = with_stop_lines(Agents.empty(0), map_, ego, self._stop_cfg)
            g_xy, g_yaw = list(lines.xy), list(lines.yaw)
        for s_entry in self._blocked_entries(inp, map_, route, s0, w):
            c = np.array([np.interp(s_entry + 0.5 * cfg.gate_box_m[0], w["s"], w["xy"][:, k]) for k in (0, 1)])
            g_xy.append(c)
            g_yaw.append(float(np.interp(s_entry, w["s"], w["h"])))
        m = len(g_xy)
        o_xy = np.concatenate([xy0, np.asarray(g_xy, float).reshape(m, 2)])
        o_yaw = np.concatenate([yaw, np.asarray(g_yaw, float)])
        o_v = np.concatenate([v, np.zeros(m)])
        o_hl = np.concatenate([0.5 * length, np.full(m, 0.5 * cfg.gate_box_m[0])])
        o_hw = np.concatenate([0.5 * width, np.full(m, 0.5 * cfg.gate_box_m[1])])
        return fc, self._obstacles_frenet(o_xy, o_yaw, o_v, o_hl, o_hw, ego, s0, w)

    def _blocked_entries(self, inp: PlannerInput, map_: MapContext, route: Route, s0: float, w: dict) -> list[float]:
        """Route arc positions [m] where the route enters a crosswalk in use ahead."""
        if not self.cfg.crosswalk_yield or not map_.crosswalks:
            return []
        if self._crossings_for is None or self._crossings_for[0] is not map_.crosswalks:
            self._crossings_for = (map_.crosswalks, *crossing_runs(map_.crosswalks, route))
        _, crossings, runs = self._crossings_for
        blocked = blocked_crosswalks(map_.crosswalks, route, inp.agents, inp.ego.width, self.crosswalk_cfg,
                                     crossings=crossings)
        front = s0 + 0.5 * inp.ego.length
        out = []
        for poly in blocked:
            for a, b in (runs[id(poly)].runs if id(poly) in runs else ()):
                if b > front and a > front - self.crosswalk_cfg.committed_m and a < w["end_c"]:
                    out.append(a)
        return out

    def _obstacles_frenet(self, xy0, yaw, v, hl, hw, ego, s0: float, w: dict) -> dict:
        """Each obstacle's Frenet box at the leader-search times (steps 1, 3, 5, ...)."""
        cfg = self.cfg
        ks = np.arange(1, cfg.trajectory_steps + 1, cfg.leader_update_steps)
        t = cfg.step_s * ks
        N, U, O = xy0.shape[0], ks.size, len(cfg.lateral_offsets_m)
        if N == 0:
            e = np.zeros((O, 0, U))
            return dict(ks=ks, inter=e.astype(bool), s_cen=e, s_rear=e, v=np.zeros((0, U)))
        sn, _, hd = project_to_polyline(xy0, w["cxy"], w["cs"])
        v_al0 = v * np.cos(yaw - hd)
        pts = xy0[:, None] + (v[:, None] * t)[..., None] * np.stack([np.cos(yaw), np.sin(yaw)], -1)[:, None]
        guess = np.clip(sn[:, None] + v_al0[:, None] * t, w["cs"][0], w["cs"][-1])
        s_c, lat, hd = project_near(pts, w["cxy"], w["cs"], guess, 8.0)  # (N, U)
        phi = yaw[:, None] - hd
        c, s = np.abs(np.cos(phi)), np.abs(np.sin(phi))
        ext_s = hl[:, None] * c + hw[:, None] * s
        ext_l = hl[:, None] * s + hw[:, None] * c
        offs = np.asarray(cfg.lateral_offsets_m, float)[:, None, None]
        inside = (s_c > w["cs"][0] + 1e-6) & (s_c < w["cs"][-1] - 1e-6)
        inter = (np.abs(lat[None] - offs) < ext_l[None] + 0.5 * ego.width) & inside[None] \
            & (s_c[None] + ext_s[None] > s0) & (s_c[None] - ext_s[None] < w["end_c"])
        return dict(ks=ks, inter=inter, s_cen=self._to_path(s_c, w), s_rear=self._to_path(s_c - ext_s, w),
                    v=v[:, None] * np.cos(yaw[:, None] - hd))

    def _proposals(self, ego, s0: float, w: dict, ob: dict) -> dict:
        """IDM along each path toward each target speed: the reference trajectories (P, K + 1)."""
        cfg, dt = self.cfg, self.cfg.step_s
        P, K = self.path_of.size, cfg.trajectory_steps
        path = self.path_of
        hl = 0.5 * ego.length
        s = self._to_path(np.array(s0), w)[path]  # (P,) the ego projected onto each path
        # no leader: the route's end, when the window reaches it (PDM: its centreline path's end)
        s_end = w["s_o"][path, -1] if w["at_route_end"] else np.full(P, np.inf)
        v = np.full(P, max(float(ego.v), 0.0))
        S, V, A = np.empty((P, K + 1)), np.empty((P, K + 1)), np.zeros((P, K + 1))
        S[:, 0], V[:, 0] = s, v
        a_max, b, s_min, T_h = cfg.idm_accel_mps2, cfg.idm_decel_mps2, cfg.idm_min_gap_m, cfg.idm_headway_s
        root = 2.0 * math.sqrt(a_max * b)
        lead_s, lead_v = s_end.copy(), np.zeros(P)
        rows = np.arange(P)
        tab = self._centre_table(w)
        lo, hi, shift = tab["lo"][path], tab["hi"][path], tab["big"] * path
        u = 0
        for k in range(1, K + 1):
            if u < ob["ks"].size and k == ob["ks"][u]:  # search the leaders (forecast at step k)
                lead_s, lead_v = s_end.copy(), np.zeros(P)
                if ob["v"].shape[0]:
                    m = ob["inter"][path, :, u] & (ob["s_cen"][path, :, u] > s[:, None])
                    rear = np.where(m, ob["s_rear"][path, :, u], np.inf)
                    j = np.argmin(rear, axis=1)
                    r = rear[rows, j]
                    closer = r < lead_s
                    lead_s = np.where(closer, r, lead_s)
                    lead_v = np.where(closer, ob["v"][j, u], 0.0)
                u += 1
            q = np.minimum(np.maximum(s, lo), hi) + shift
            v0 = np.maximum(self.fraction * np.interp(q, tab["xs"], tab["env"]), 0.1)
            s_star = s_min + np.maximum(0.0, v * T_h + v * (v - lead_v) / root)
            gap = np.maximum(lead_s - s - hl, s_min)
            acc = a_max * (1.0 - (v / v0) ** cfg.idm_exponent - (s_star / gap) ** 2)
            acc = np.minimum(np.maximum(acc, -b), a_max)
            s = s + dt * v
            v_new = np.maximum(v + dt * acc, 0.0)
            A[:, k - 1] = (v_new - v) / dt
            v = v_new
            S[:, k], V[:, k] = s, v
        A[:, K] = A[:, K - 1]
        s_c = np.interp(self._stacked(S, path, tab), tab["xs"], tab["s"])
        x = np.interp(s_c, w["s"], w["xy"][:, 0])
        y = np.interp(s_c, w["s"], w["xy"][:, 1])
        h = np.interp(s_c, w["s"], w["h"])
        off = self.offset[:, None]
        xy = np.stack([x - off * np.sin(h), y + off * np.cos(h)], -1)
        # the rear axle's reference: the path half a wheelbase behind (the harness's l_r = L / 2)
        s_r = np.maximum(s_c - 0.5 * self.tracker.wheelbase_m, w["s"][0])
        hr = np.interp(s_r, w["s"], w["h"])
        rear = np.stack([np.interp(s_r, w["s"], w["xy"][:, 0]) - off * np.sin(hr),
                         np.interp(s_r, w["s"], w["xy"][:, 1]) + off * np.cos(hr)], -1)
        kap = np.interp(s_r, w["s"], w["kappa"])
        kap = kap / np.maximum(1.0 - off * kap, 0.2)
        return dict(xy=xy, yaw=h, v=V, a=A, rear_xy=rear, rear_yaw=hr, kappa=kap, s_c=s_c)

    def _frenet(self, sim, guess: np.ndarray, ego, w: dict) -> EgoFrenet:
        """The simulated ego's position relative to the route corridor."""
        s, lat, _ = project_near(sim.xy, w["xy"], w["s"], guess, 8.0)
        corners = box_corners(sim.xy, sim.yaw, ego.length, ego.width)  # (P, T1, 4, 2)
        cs, cl, _ = project_near(corners, w["xy"], w["s"], np.repeat(s[..., None], 4, -1), 4.0)
        left, right = np.interp(cs, w["s"], w["left"]), np.interp(cs, w["s"], w["right"])
        out = np.maximum(np.maximum(cl - left, -right - cl), 0.0).max(-1)
        half = np.interp(cs, w["s"], w["half"])
        junction = np.interp(s, w["s"], w["junction"].astype(float)) > 0.5
        centre_out = (lat > np.interp(s, w["s"], w["left"])) | (lat < -np.interp(s, w["s"], w["right"]))
        return EgoFrenet(s=s, outside_m=out, centre_out=centre_out, multi=(np.abs(cl) > half).any(-1),
                         junction=junction, limit=np.interp(s, w["s"], w["limit"]))

    def _brake(self, ego, s0: float, lat0: float, w: dict, t_abs: np.ndarray) -> Trajectory:
        """Stop at brake_decel_mps2 along the centreline's parallel through the ego."""
        d = self.cfg.brake_decel_mps2
        t = t_abs - t_abs[0]
        v0 = max(float(ego.v), 0.0)
        ts = np.minimum(t, v0 / d)
        s = s0 + v0 * ts - 0.5 * d * ts ** 2
        x = np.interp(s, w["s"], w["xy"][:, 0])
        y = np.interp(s, w["s"], w["xy"][:, 1])
        h = np.interp(s, w["s"], w["h"])
        v = np.maximum(v0 - d * t, 0.0)
        return Trajectory(t=t_abs, x=x - lat0 * np.sin(h), y=y + lat0 * np.cos(h), yaw=wrap_angle(h), v=v,
                          a=np.where(v > 0.0, -d, 0.0))
