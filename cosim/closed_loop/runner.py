"""One closed-loop run (DESIGN.md, "One closed-loop step"):

1. read the SUMO state around the ego and convert it to a PlannerInput;
2. fire the scripted events whose triggers hold;
3. on a planning step, call the planner and time it;
4. track the plan with the bicycle model under actuator limits and place the ego in SUMO
   (moveToXY + speed, so traffic behind and beside reacts);
5. step SUMO and append the step to the run log.

The takeover monitor (cosim/closed_loop/takeover.py) watches every planner-driven step; when it fires, the
SUMO expert drives the ego for the recovery period, then the planner is re-engaged.

With ``planner == "expert"`` SUMO itself drives the ego as the human-like expert type; that
run is also the reference for the L2 metric of every other planner on the same scenario/seed.
"""
from __future__ import annotations

import collections
import dataclasses
import hashlib
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from cosim.closed_loop.drivable import network_drivable_area, outside_distance
from cosim.closed_loop.ego import step as vehicle_step
from cosim.closed_loop.ego import track
from cosim.scenarios.events import EventEngine
from cosim.sumo.networks import network_files
from cosim.scenarios.schema import Scenario
from cosim.sumo.backend import EGO_ID, SumoSim, write_demand
from cosim.sumo.convert import front_to_centre
from cosim.sumo.mapping import build_route, load_net_map, route_edges
from cosim.closed_loop.takeover import StepSnapshot, TakeoverMonitor
from cosim.closed_loop.yielding import crosswalk_yield_record
from driveirl.api import EgoState, Planner, PlannerInput, PlanResult, Signal, history_of
from driveirl.geometry import box_corners, interpolate_polyline
from driveirl.registry import make_planner
from driveirl.geometry import RouteProjector
from driveirl.runlog import LOG_VERSION, MODE_EXPERT, MODE_PLANNER, PLAN_T_S, PROPOSAL_T_S, RunLog

EXPERT = "expert"
PLAN_LOG_H = 81  # plan samples kept per planning step (8 s at 0.1 s)
MAX_SIGNALS = 4  # stop lines ahead kept per step
PROPOSAL_LOG_S = 0.5  # [s] every proposal is logged at planning steps this far apart
ROUTE_END_M = 8.0  # [m] the run ends this close to the route's end


@dataclass
class RunOutput:
    log: RunLog
    end_reason: str  # 'duration' | 'route_end' | 'ego_left'
    events: list[dict]
    plan_ms: list[float] = field(default_factory=list)
    planner_info: dict = field(default_factory=dict)
    teleports: int = 0  # SUMO teleports during the run (must stay 0: --time-to-teleport -1)
    wall_s: float = 0.0
    takeovers: list[dict] = field(default_factory=list)  # t_s, x_m, y_m, route_s_m, reason, detail, distance_since_last_m
    crosswalk_yield: dict = field(default_factory=dict)  # failures to yield over the log (yielding.crosswalk_yield_record)


def _signal_state(c: str) -> str:
    if c in "Gg" or c in "oO":
        return "g"
    if c in "yY":
        return "y"
    return "r"  # r, R, u (red-yellow), s (stop then go)


def simulate(sc: Scenario, planner_name: str, planner_options: dict | None = None,
             run_dir: Path | None = None, gui: bool = False, socket: bool = False,
             reference: RunLog | None = None, built: Planner | None = None,
             progress: Callable[[float, float, int], None] | None = None,
             engage_s: float = 0.0, stop_s: float | None = None) -> RunOutput:
    """Run ``sc`` once in closed loop and return its log. No files besides SUMO's own.
    ``reference``: the expert run, handed to planners that take one (``set_reference``: the
    expert-projection oracle). ``built``: the planner already made from ``planner_name`` and
    ``planner_options`` (``cosim run`` makes it before anything else, so a bad one fails first).
    ``progress(t_s, duration_s, takeovers)`` is called after every step (simulated time since
    the ego entered [s], the scenario's duration [s], takeovers so far). ``engage_s`` [s]: SUMO's
    expert drives the ego until then (the world is the expert run's), the planner from then on, as
    after a takeover's recovery; ``stop_s`` [s]: the run ends there (a closed-loop segment,
    cosim/segments.py)."""
    wall0 = time.perf_counter()
    files = network_files(sc.network)
    net_map = load_net_map(str(files.net))
    drivable = network_drivable_area(str(files.net))  # built once per network and process
    edges = route_edges(sc.ego.route, files.meta, "field 'ego.route'")
    route = build_route(net_map, edges, sc.ego.start_lane)
    run_dir = Path(run_dir) if run_dir else Path("results/cache/tmp")
    run_dir.mkdir(parents=True, exist_ok=True)
    demand = write_demand(sc, files.meta, run_dir / "demand.rou.xml", sc.ego.length_m, sc.ego.width_m,
                          net=net_map.net)
    external = planner_name != EXPERT
    planner = (built or make_planner(planner_name, planner_options if planner_options is not None else sc.planner.options)) \
        if external else None
    if reference is not None and hasattr(planner, "set_reference"):
        planner.set_reference(reference.t, reference.ego_xy)

    dt = sc.step_s
    n_steps = int(round(sc.duration_s / dt))
    if stop_s is not None:
        n_steps = min(n_steps, int(round(stop_s / dt)))
    engage_k = int(round(engage_s / dt)) if external else 0
    replan_every = int(round(sc.planner.replan_s / dt))
    ctx = net_map.context
    with SumoSim(sc, files.net, [files.additional] if files.additional else [], demand, run_dir, gui=gui,
                 lane_index=ctx.lane_index, socket=socket) as sim:
        while sim.time < sc.warmup_s - 1e-9:
            sim.step()
        sim.add_ego(edges, sc.ego.start_lane, sc.ego.start_pos_m, sc.ego.speed_mps, external and engage_k == 0)
        sur = sim.read()
        c = front_to_centre(sur.ego_front_xy, sur.ego_yaw, sc.ego.length_m)
        ego = EgoState(t=0.0, x=float(c[0]), y=float(c[1]), yaw=sur.ego_yaw, v=sur.ego_speed, a=0.0,
                       steering=0.0, length=sc.ego.length_m, width=sc.ego.width_m)
        if planner is not None:
            planner.reset(ctx, route)
        events = EventEngine(sc, sim, files.meta, net_map.net)
        monitor = TakeoverMonitor(sc.takeover, dt) if external else None
        projector = RouteProjector(route)
        hist = collections.deque(maxlen=int(round(history_of(planner) / sc.planner.replan_s)))
        rows = collections.defaultdict(list)
        plan: PlanResult | None = None
        plan_ms: list[float] = []
        end_reason = "duration"
        info: dict = {}
        teleports = 0
        takeovers: list[dict] = []
        # the expert drives (before engage_s, a takeover's recovery) up to this step, then the planner again
        expert_until_k = engage_k if engage_k > 0 else -1
        recovery_steps = int(round(sc.takeover.recovery_s / dt))
        next_plan_k = 0
        dist = dist_at_takeover = 0.0
        for k in range(n_steps):
            t = k * dt
            if k > 0:
                if EGO_ID not in sim.tc.vehicle.getIDList():
                    end_reason = "ego_left"
                    break
                sur = sim.read()
                if not external or k <= expert_until_k:  # SUMO drove the last step
                    c = front_to_centre(sur.ego_front_xy, sur.ego_yaw, ego.length)
                    moved = math.hypot(float(c[0]) - ego.x, float(c[1]) - ego.y)
                    ego = dataclasses.replace(ego, t=t, x=float(c[0]), y=float(c[1]), yaw=sur.ego_yaw,
                                              v=sur.ego_speed, a=sur.ego_accel, steering=0.0)
                    dist += moved
            s_ego, lat = projector.update(np.array([ego.x, ego.y]))
            if s_ego > route.s[-1] - ROUTE_END_M:
                end_reason = "route_end"
                break
            events.update(t, ego, s_ego)
            signals = _signals_ahead(sim, route, s_ego, ego.length)
            offroad = outside_distance(box_corners(np.array([ego.x, ego.y]), np.array(ego.yaw), ego.length, ego.width),
                                       drivable)
            driving = external and k >= expert_until_k
            if k < engage_k and (engage_k - k) % replan_every == 0:  # the planner's history, as if it had planned
                hist.append((ego, sur.agents))
            if external and k == expert_until_k:  # recovery over: re-engage
                sim.take_from_expert()
                monitor.reset()
                next_plan_k = k
            status, error, ms = "", None, math.nan
            if driving and k >= next_plan_k:
                next_plan_k = k + replan_every
                inp = PlannerInput(step=k, t=t, ego=ego, agents=sur.agents,
                                   map=dataclasses.replace(ctx, signals=tuple(signals)), route=route,
                                   ego_history=tuple(h[0] for h in hist), agents_history=tuple(h[1] for h in hist))
                tp = time.perf_counter()
                try:
                    plan = planner.plan(inp)
                    error = None if _valid_plan(plan) else "the planner returned no usable trajectory"
                except Exception as err:  # a takeover, unless the rule is off
                    if not (sc.takeover.enabled and sc.takeover.planner_error):
                        raise
                    plan, error = None, f"{type(err).__name__}: {err}"
                ms = (time.perf_counter() - tp) * 1e3
                plan_ms.append(ms)
                hist.append((ego, sur.agents))
                if error is None:
                    status = plan.status.value if hasattr(plan.status, "value") else str(plan.status)
                    if plan.info:
                        info = {key: v for key, v in plan.info.items()
                                if isinstance(v, (bool, str, int)) or (isinstance(v, float) and math.isfinite(v))}
                else:
                    status = "error"
            if driving:
                why = monitor.check(StepSnapshot(
                    t=t, ego=ego, agents=sur.agents, route_s=s_ego, route_deviation_m=abs(lat), offroad_m=offroad,
                    signals=tuple(signals), at_route_end=s_ego > route.s[-1] - ROUTE_END_M - 20.0,
                    plan_status=status or None, plan_ms=ms if status else None, planner_error=error,
                    crosswalks=ctx.crosswalks))
                if why is not None:
                    takeovers.append({"t_s": round(t, 3), "x_m": round(ego.x, 2), "y_m": round(ego.y, 2),
                                      "route_s_m": round(s_ego, 2), "reason": why[0], "detail": why[1],
                                      "distance_since_last_m": round(dist - dist_at_takeover, 2)})
                    dist_at_takeover = dist
                    expert_until_k = k + recovery_steps
                    sim.hand_to_expert()
                    driving = False
            if driving and error is not None:  # the planner_error rule is off: the run cannot go on
                raise RuntimeError(error)
            logged_plan = plan if status and error is None else None
            _append(rows, sim, ego, sur.agents, signals, offroad, route, s_ego, logged_plan, ms, status,
                    MODE_PLANNER if driving else MODE_EXPERT)
            if logged_plan is not None and logged_plan.proposals_xy is not None and k % max(1, int(round(PROPOSAL_LOG_S / dt))) == 0:
                _append_proposals(rows, k, logged_plan)
            if driving:
                a_cmd, steer = track(ego, plan.trajectory)
                new = vehicle_step(ego, a_cmd, steer, dt)
                dist += math.hypot(new.x - ego.x, new.y - ego.y)
                ego = new
                sim.move_ego(ego)
            sim.step()
            teleports += sim.tc.simulation.getStartingTeleportNumber()
            if progress is not None:
                progress(t + dt, sc.duration_s, len(takeovers))
        log = _to_log(rows, dt, ego, route, sim.names, sc.network)
    return RunOutput(log=log, end_reason=end_reason, events=events.records, plan_ms=plan_ms, planner_info=info,
                     teleports=teleports, wall_s=time.perf_counter() - wall0, takeovers=takeovers,
                     crosswalk_yield=crosswalk_yield_record(log, ctx.crosswalks))


def _valid_plan(plan) -> bool:
    tr = getattr(plan, "trajectory", None)
    return tr is not None and len(tr.t) >= 2 and bool(np.isfinite(tr.x).all() and np.isfinite(tr.y).all())


def _signals_ahead(sim: SumoSim, route, s_ego: float, ego_length: float) -> list[Signal]:
    """The next stop lines on the ego's route (SUMO's view from the ego's front bumper)."""
    ahead = sim.next_signals()[:MAX_SIGNALS]
    if not ahead:
        return []
    rs = [s_ego + ego_length / 2.0 + dist for _, dist, _ in ahead]
    xy, yaw = interpolate_polyline(route.centerline, route.s, np.array(rs))  # all stop lines at once
    return [Signal(tls_id=tls, stop_xy=xy[i], state=_signal_state(state), route_s=float(rs[i]), yaw=float(yaw[i]))
            for i, (tls, _, state) in enumerate(ahead)]


def _append(rows, sim: SumoSim, ego: EgoState, agents, signals, offroad, route, s_ego, plan, ms, status, mode):
    rows["t"].append(ego.t)
    rows["ego"].append((ego.x, ego.y, ego.yaw, ego.v, ego.a, ego.steering))
    rows["mode"].append(mode)
    rows["offroad"].append(offroad)
    rows["limit"].append(float(np.interp(s_ego, route.s, route.speed_limit)))
    rows["uid"].append([sim.uid(i) if v else -1 for i, v in zip(agents.ids, agents.valid)])
    for key in ("kind", "xy", "yaw", "v", "a", "length", "width", "valid", "lane", "lane_s"):
        rows["a_" + key].append(getattr(agents, key))
    pad = MAX_SIGNALS - len(signals)
    rows["sig_s"].append([g.route_s for g in signals] + [math.nan] * pad)
    rows["sig_state"].append([g.state for g in signals] + [""] * pad)
    rows["sig_tls"].append([g.tls_id for g in signals] + [""] * pad)
    if plan is not None:
        tr = plan.trajectory
        tq = tr.t[0] + PLAN_T_S * np.arange(PLAN_LOG_H)
        pxy = np.stack([np.interp(tq, tr.t, tr.x), np.interp(tq, tr.t, tr.y)], axis=1)
    else:
        pxy = np.full((PLAN_LOG_H, 2), np.nan)
    rows["plan_xy"].append(pxy)
    rows["plan_ms"].append(ms)
    rows["plan_status"].append(status)


def _append_proposals(rows, k: int, plan: PlanResult) -> None:
    """Every proposal of this planning step at PROPOSAL_T_S resolution (for replays)."""
    p = np.asarray(plan.proposals_xy, np.float32)
    stride = max(1, int(round(PROPOSAL_T_S / float(plan.trajectory.t[1] - plan.trajectory.t[0]))))
    rows["prop_step"].append(k)
    rows["prop_xy"].append(p[:, ::stride])
    safe = plan.safe_mask if plan.safe_mask is not None else np.ones(len(p), bool)
    rows["prop_safe"].append(np.asarray(safe, bool))
    rows["prop_chosen"].append(int(plan.chosen))


def _stack_padded(items: list[np.ndarray], fill) -> np.ndarray:
    """Stack arrays whose first dimension differs, padding it with ``fill``."""
    n = max(len(x) for x in items)
    out = np.full((len(items), n) + items[0].shape[1:], fill, dtype=items[0].dtype)
    for i, x in enumerate(items):
        out[i, :len(x)] = x
    return out


def _to_log(rows, dt, ego: EgoState, route, names, network: str) -> RunLog:
    e = np.asarray(rows["ego"], float).reshape(-1, 6)
    return RunLog(
        dt=dt, t=np.asarray(rows["t"], float), ego_xy=e[:, :2], ego_yaw=e[:, 2], ego_v=e[:, 3],
        ego_a=e[:, 4], ego_steer=e[:, 5], ego_mode=np.asarray(rows["mode"], np.int8),
        ego_length=ego.length, ego_width=ego.width, offroad_m=np.asarray(rows["offroad"], float),
        speed_limit=np.asarray(rows["limit"], float), agents_uid=np.asarray(rows["uid"], np.int32),
        agents_kind=np.asarray(rows["a_kind"], np.int8), agents_xy=np.asarray(rows["a_xy"], float),
        agents_yaw=np.asarray(rows["a_yaw"], float), agents_v=np.asarray(rows["a_v"], float),
        agents_length=np.asarray(rows["a_length"], float), agents_width=np.asarray(rows["a_width"], float),
        agents_valid=np.asarray(rows["a_valid"], bool), agents_a=np.asarray(rows["a_a"], float),
        agents_lane=np.asarray(rows["a_lane"], np.int32), agents_lane_s=np.asarray(rows["a_lane_s"], float),
        agent_names=np.asarray(names, dtype=str), signal_route_s=np.asarray(rows["sig_s"], float).reshape(-1, MAX_SIGNALS),
        signal_state=np.asarray(rows["sig_state"], dtype="<U1").reshape(-1, MAX_SIGNALS),
        signal_tls=np.asarray(rows["sig_tls"], dtype=str).reshape(-1, MAX_SIGNALS), network=network,
        route_xy=route.centerline, route_s=route.s, route_speed_limit=route.speed_limit,
        route_lane_ids=np.asarray(route.lane_ids, dtype=str), plan_xy=np.asarray(rows["plan_xy"], float),
        plan_ms=np.asarray(rows["plan_ms"], float), plan_status=np.asarray(rows["plan_status"], dtype=str),
        **_proposal_fields(rows),
    )


def _proposal_fields(rows) -> dict:
    if not rows["prop_step"]:
        return {}
    return dict(proposal_step=np.asarray(rows["prop_step"], np.int32),
                proposals_xy=_stack_padded(rows["prop_xy"], np.nan),
                proposals_safe=_stack_padded(rows["prop_safe"], False),
                proposals_chosen=np.asarray(rows["prop_chosen"], np.int32))


def expert_cache_key(sc: Scenario) -> str:
    """Identifies the expert reference run: everything that shapes it, nothing that does not."""
    from cosim.sumo.backend import EXPERT_VTYPE
    import sumolib

    d = sc.model_dump(mode="json", exclude={"planner", "outputs"})
    d["_expert_vtype"] = EXPERT_VTYPE
    d["_log_version"] = LOG_VERSION
    d["_sumo"] = getattr(sumolib, "__version__", "")
    d["_net"] = hashlib.sha256(network_files(sc.network).net.read_bytes()).hexdigest()
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:20]


def expert_reference(sc: Scenario, cache_dir: Path | None = Path("results/cache/expert")) -> RunLog:
    """The expert run of the same scenario and seed (cached: it is deterministic).

    Each scenario variant runs in its own folder: a suite's workers compute references side by
    side, and a shared folder let one run load the demand file another had just written."""
    name = f"{sc.name}_{expert_cache_key(sc)}"
    if cache_dir is not None:
        path = Path(cache_dir) / f"{name}.npz"
        if path.exists():
            return RunLog.load(path)
    out = simulate(sc, EXPERT, run_dir=(Path(cache_dir) if cache_dir else Path("results/cache")) / "expert_run" / name)
    if cache_dir is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp.npz")
        out.log.save(tmp)
        tmp.replace(path)
    return out.log
