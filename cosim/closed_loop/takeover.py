"""The takeover monitor: a safety-driver model that decides, step by step, when to take the ego
from the planner. Pure logic over one step's state (no SUMO); the runner hands the ego to the
SUMO expert for ``recovery_s`` on a takeover, then re-engages the planner.

Rules, in the order they are checked (thresholds in ``cosim.scenarios.schema.Takeover``; docs/takeover.md):

planner_error     the planner raised, or returned no plan
collision         the ego box overlaps a road user whose centre is ahead of the ego centre
                  (the at-fault collision of cosim.metrics.collision_matrix)
red_light         the ego's front passes a stop line by more than RED_LIGHT_TOLERANCE_M while its
                  last state, seen at most RED_LIGHT_MEMORY_S before, was red
crosswalk_yield   the ego's front enters a crosswalk faster than crosswalk_creep_mps while a
                  pedestrian has priority there: in the conflict zone (the front bumper's extent
                  along the crossing, widened by crosswalk_margin_m) or walking toward the
                  conflict point from within crosswalk_gap_m (SUMO's jmCrossingGap convention;
                  cosim.closed_loop.yielding)
ttc               the metrics' constant-velocity TTC (cosim.metrics.min_ttc) is below ttc_s
gap               the bumper gap to the road user ahead in the ego's corridor
                  (cosim.metrics.lead_gap) is below min_gap_m while the ego moves (> 0.5 m/s)
offroad           the ego box is more than max_offroad_m outside the drivable area
off_route         the ego centre is more than max_route_deviation_m from its route
hard_brake        the ego decelerates harder than max_decel_mps2 for hard_brake_s
stall             the ego stands (< 0.3 m/s) for stall_s while the way ahead is clear: no road
                  user in its corridor and no red/yellow stop line within stall_clear_m, and it is
                  not at its route's end
no_safe_proposal  the planner's status says no proposal passed its safety filter
planner_timeout   a plan call took longer than planner_timeout_ms (wall time)

The TTC, gap and collision checks call the metric functions on a one-step view of the state, so a
takeover and the run's metrics use the same definitions; the view holds only the road users near
enough to matter (``near_slots``, an exact pre-filter), not every padded slot.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.closed_loop.yielding import CrosswalkYield, YieldRule
from cosim.metrics import TTC_HORIZON_S, collision_matrix, lead_gap, min_ttc, min_ttc_pair
from cosim.scenarios.schema import Takeover
from driveirl.api import AgentKind, Agents, EgoState, Signal

RED_LIGHT_TOLERANCE_M = 1.0  # [m] front over a red stop line before it counts (creeping over is not running it)
RED_LIGHT_MEMORY_S = 2.0  # [s] a red line passed this long after last being seen red still counts
STALL_SPEED_MPS = 0.3  # [m/s] standing
GAP_MOVING_SPEED_MPS = 0.5  # [m/s] the gap rule applies above this speed
FALLBACK_STATUSES = ("safety_fallback", "no_safe_proposal")


@dataclass(frozen=True)
class StepSnapshot:
    """What the monitor sees at one step."""

    t: float  # [s] since the ego entered
    ego: EgoState
    agents: Agents
    route_s: float  # [m] arc length of the ego centre along its route
    route_deviation_m: float  # [m] distance of the ego centre to the route centreline
    offroad_m: float  # [m] how far the ego box lies outside the drivable area
    signals: tuple[Signal, ...] = ()  # stop lines ahead (route_s along the same route)
    at_route_end: bool = False  # within the last metres of the route (stopping there is fine)
    plan_status: str | None = None  # on planning steps: the PlanStatus value
    plan_ms: float | None = None  # on planning steps: the plan call's wall time [ms]
    planner_error: str | None = None  # the planner's exception, or "no plan"
    crosswalks: tuple[np.ndarray, ...] = ()  # crosswalk polygons (K, 2) [m] (MapContext.crosswalks)


@dataclass(frozen=True)
class StepView:
    """One step in the shape of a RunLog (the fields the metric functions read)."""

    ego_xy: np.ndarray
    ego_yaw: np.ndarray
    ego_v: np.ndarray
    ego_length: float
    ego_width: float
    agents_xy: np.ndarray
    agents_yaw: np.ndarray
    agents_v: np.ndarray
    agents_length: np.ndarray
    agents_width: np.ndarray
    agents_valid: np.ndarray
    agents_kind: np.ndarray
    n_steps: int = 1

    @staticmethod
    def of(ego: EgoState, agents: Agents, slots: np.ndarray | None = None) -> "StepView":
        """The view of the agent ``slots`` (all when None), in that order."""
        k = slice(None) if slots is None else slots
        return StepView(
            ego_xy=np.array([[ego.x, ego.y]]), ego_yaw=np.array([ego.yaw]), ego_v=np.array([ego.v]),
            ego_length=ego.length, ego_width=ego.width, agents_xy=agents.xy[k][None], agents_yaw=agents.yaw[k][None],
            agents_v=agents.v[k][None], agents_length=agents.length[k][None], agents_width=agents.width[k][None],
            agents_valid=agents.valid[k][None], agents_kind=agents.kind[k][None])


def near_slots(ego: EgoState, agents: Agents, gap_m: float) -> np.ndarray:
    """Slots of the valid agents that can matter to the collision, TTC and gap rules: the others
    provably cannot touch the ego, meet it within the TTC horizon at constant speeds, or come
    within ``gap_m`` [m] of its front (centres farther apart than the reachable distance plus
    both half-diagonals). An exact pre-filter: the rules decide the same on these slots alone."""
    half_ego = 0.5 * np.hypot(ego.length, ego.width)
    reach = np.maximum((ego.v + np.abs(agents.v)) * TTC_HORIZON_S, gap_m) + half_ego \
        + 0.5 * np.hypot(agents.length, agents.width)
    d = np.hypot(agents.xy[:, 0] - ego.x, agents.xy[:, 1] - ego.y)
    return np.flatnonzero(np.asarray(agents.valid, bool) & (d <= reach))


def _who(agents: Agents, n: int) -> str:
    """The road user in slot n, named: SUMO id, kind and speed."""
    return f"{agents.ids[n]} ({AgentKind(int(agents.kind[n])).name.lower()}, {float(agents.v[n]):.1f} m/s)"


class TakeoverMonitor:
    """``check`` once per planner-driven step; returns (reason, detail) when the driver takes over."""

    def __init__(self, cfg: Takeover, dt: float):
        self.cfg, self.dt = cfg, dt
        self._yield = CrosswalkYield(YieldRule(gap_m=cfg.crosswalk_gap_m, margin_m=cfg.crosswalk_margin_m,
                                               creep_mps=cfg.crosswalk_creep_mps))
        self.reset()

    def reset(self) -> None:
        """Forget timers and signal memory (the planner is (re-)engaged)."""
        self._stall_s = 0.0
        self._brake_s = 0.0
        self._red: dict[str, tuple[float, float]] = {}  # tls id -> (stop line route_s, time last seen red)
        self._yield.reset()  # a crosswalk the ego is already crossing counts as entered

    def check(self, s: StepSnapshot) -> tuple[str, str] | None:
        c = self.cfg
        if not c.enabled:
            return None
        front_s = s.route_s + s.ego.length / 2.0
        red = self._red_light(s, front_s)
        cw = self._crosswalk(s) if c.crosswalk_yield else None
        slots = near_slots(s.ego, s.agents, max(c.stall_clear_m, c.min_gap_m))  # view index j is slot slots[j]
        view = StepView.of(s.ego, s.agents, slots)
        gap = float(lead_gap(view)[0])  # exact below stall_clear_m; inf (also "clear") beyond
        self._update_timers(s, front_s, gap)
        if c.planner_error and s.planner_error:
            return "planner_error", s.planner_error
        if c.collision:
            front = collision_matrix(view)[1][0]
            if front.any():
                return "collision", f"with {_who(s.agents, int(slots[np.argmax(front)]))}"
        if c.red_light and red:
            return "red_light", red
        if cw is not None:
            return "crosswalk_yield", cw
        if c.ttc_s > 0:
            ttc = min_ttc(view)[1]
            if ttc < c.ttc_s:
                pair = min_ttc_pair(view)
                who = f" with {_who(s.agents, int(slots[pair[1]]))}" if pair is not None else ""
                return "ttc", f"TTC {ttc:.1f} s < {c.ttc_s:g} s at {s.ego.v:.1f} m/s{who}"
        if c.min_gap_m > 0 and s.ego.v > GAP_MOVING_SPEED_MPS and gap < c.min_gap_m:
            return "gap", f"gap {gap:.2f} m < {c.min_gap_m:g} m at {s.ego.v:.1f} m/s"
        if c.max_offroad_m > 0 and s.offroad_m > c.max_offroad_m:
            return "offroad", f"{s.offroad_m:.2f} m outside the drivable area"
        if c.max_route_deviation_m > 0 and s.route_deviation_m > c.max_route_deviation_m:
            return "off_route", f"{s.route_deviation_m:.1f} m from the route"
        if c.max_decel_mps2 > 0 and self._brake_s >= max(c.hard_brake_s, self.dt) - 1e-9:
            return "hard_brake", f"{-s.ego.a:.1f} m/s^2 > {c.max_decel_mps2:g} m/s^2 for {self._brake_s:.1f} s"
        if c.stall_s > 0 and self._stall_s >= c.stall_s - 1e-9:
            return "stall", f"stopped {self._stall_s:.1f} s with the way clear for {c.stall_clear_m:g} m"
        if c.no_safe_proposal and s.plan_status in FALLBACK_STATUSES:
            return "no_safe_proposal", f"planner status {s.plan_status}"
        if c.planner_timeout_ms > 0 and s.plan_ms is not None and s.plan_ms > c.planner_timeout_ms:
            return "planner_timeout", f"plan took {s.plan_ms:.0f} ms > {c.planner_timeout_ms:g} ms"
        return None

    def _update_timers(self, s: StepSnapshot, front_s: float, gap: float) -> None:
        c = self.cfg
        self._brake_s = self._brake_s + self.dt if s.ego.a < -c.max_decel_mps2 else 0.0
        blocked = any(g.state in "ry" and -1.0 <= g.route_s - front_s <= c.stall_clear_m for g in s.signals)
        clear = gap > c.stall_clear_m and not blocked and not s.at_route_end
        self._stall_s = self._stall_s + self.dt if (s.ego.v < STALL_SPEED_MPS and clear) else 0.0

    def _crosswalk(self, s: StepSnapshot) -> str | None:
        """Detail of a failure to yield at a crosswalk this step, else None (updates the memory)."""
        a, e = s.agents, s.ego
        v = self._yield.step((e.x, e.y), e.yaw, e.v, e.length, e.width, a.kind, a.xy, a.yaw, a.v, a.valid,
                             s.crosswalks)
        if v is None:
            return None
        return (f"entered crosswalk {v.crosswalk} at {v.speed_mps:.1f} m/s with {v.pedestrians} pedestrian(s) "
                f"having priority, nearest {v.clearance_m:.1f} m from the ego, {abs(v.along_m):.1f} m from its path")

    def _red_light(self, s: StepSnapshot, front_s: float) -> str | None:
        """Detail of a red stop line the front has just passed, else None (updates the memory)."""
        for g in s.signals:
            if g.state == "r" and g.route_s >= front_s - RED_LIGHT_TOLERANCE_M:
                self._red[g.tls_id] = (g.route_s, s.t)
            elif g.state != "r":
                self._red.pop(g.tls_id, None)
        for tls, (line_s, seen) in list(self._red.items()):
            if s.t - seen > RED_LIGHT_MEMORY_S:
                del self._red[tls]
            elif front_s > line_s + RED_LIGHT_TOLERANCE_M:
                del self._red[tls]
                return f"passed the red stop line of {tls} at {s.ego.v:.1f} m/s"
        return None
