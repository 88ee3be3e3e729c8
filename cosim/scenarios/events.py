"""Scripted adversities as trigger x action (scenario ``events``), driven once per step.

Each event waits for its trigger, then runs its action, a small state machine, until the action
is done. Actors (vehicles an action puts on the road) are SUMO vehicles of type ``actor``; an
action holds a vehicle only while it scripts it, before and after it is an ordinary reactive
SUMO driver, and all other traffic stays reactive throughout. Every event keeps a ``record``
(what happened, when, at which gap) that goes into the run's metrics.json.
"""
from __future__ import annotations

import math

import numpy as np

from cosim.scenarios.schema import (AfterTrigger, CutIn, GapTrigger, PositionTrigger, PullOut, Scenario, SpawnPedestrian,
                            SpawnVehicle, Stop, SwitchSignal, TimeTrigger)
from cosim.sumo.backend import EGO_ID, SumoSim, actor_id, walk_ends
from driveirl.api import EgoState

DEFAULT_LC_MODE = 1621
DEFAULT_SPEED_MODE = 31
LEAD_LOOKAHEAD_M = 150.0  # [m] how far ahead "lead" is searched
ACTOR_LENGTH_M = 4.8  # [m] vType "actor" (backend.write_demand)
STATE_CHARS = {"red": "r", "yellow": "y", "green": "G"}
MERGE_TIMEOUT_S = 60.0  # [s] a vehicle leaving a bay must be back in its lane by then


def gap_ahead(tc, vid: str, ego: EgoState) -> float:
    """Bumper gap [m] from the ego's front to vehicle ``vid``'s rear, along the ego heading."""
    fx, fy = tc.vehicle.getPosition(vid)
    ang = math.radians(90.0 - tc.vehicle.getAngle(vid))
    length = tc.vehicle.getLength(vid)
    rear = np.array([fx - math.cos(ang) * length, fy - math.sin(ang) * length])
    h = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    ego_front = np.array([ego.x, ego.y]) + h * ego.length / 2.0
    return float((rear - ego_front) @ h)


class EventEngine:
    """All events of a run: ``update`` once per step after reading SUMO, before planning."""

    def __init__(self, sc: Scenario, sim: SumoSim, meta: dict, net):
        self.sim, self.tc, self.dt, self.meta, self.net = sim, sim.tc, sc.step_s, meta, net
        self.actors: dict[str, str] = {}  # event id -> SUMO vehicle id
        self.controller: dict[str, _Action] = {}  # SUMO vehicle id -> the action scripting it
        self.events = [_Event(eid, ev, self) for eid, ev in zip(sc.event_ids(), sc.events)]
        for e in self.events:
            e.action.prepare()

    @property
    def records(self) -> list[dict]:
        return [dict(e.record) for e in self.events]

    def update(self, t: float, ego: EgoState, route_s: float) -> None:
        for e in self.events:
            e.update(t, ego, route_s)

    # --- shared services of triggers and actions ---------------------------------------------
    def alive(self, vid: str | None) -> bool:
        return bool(vid) and vid in self.tc.vehicle.getIDList()

    def target(self, name: str) -> str | None:
        """SUMO id of a target: the ego's current lead, or an event's actor (None if gone)."""
        if name == "lead":
            lead = self.tc.vehicle.getLeader(EGO_ID, LEAD_LOOKAHEAD_M)
            return lead[0] if lead and lead[0] else None
        vid = self.actors.get(name)
        return vid if self.alive(vid) else None

    def take(self, vid: str, action: "_Action", t: float) -> None:
        """``action`` scripts ``vid`` from time t on; the one that did hands it over."""
        prev = self.controller.get(vid)
        if prev is not None and prev is not action:
            prev.handed_over(t)
        self.controller[vid] = action

    def release(self, vid: str) -> None:
        """Back to an ordinary reactive SUMO driver."""
        self.controller.pop(vid, None)
        if self.alive(vid):
            tc = self.tc
            tc.vehicle.setSpeed(vid, -1)
            tc.vehicle.setSpeedMode(vid, DEFAULT_SPEED_MODE)
            tc.vehicle.setLaneChangeMode(vid, DEFAULT_LC_MODE)


class _Event:
    def __init__(self, eid: str, spec, engine: EventEngine):
        self.id, self.spec, self.engine = eid, spec, engine
        self.action = ACTIONS[spec.action.type](spec.action, eid, engine)
        self.record = self.action.record
        self.record.update(id=eid, trigger=spec.trigger.type)
        self.t_start: float | None = None

    def update(self, t: float, ego: EgoState, route_s: float) -> None:
        a = self.action
        if a.phase in ("done", "failed"):
            return
        if self.t_start is None:
            if not self._fires(t, ego, route_s) or not a.start(t, ego):
                return
            self.t_start = t
            self.record["t_fired_s"] = round(t, 3)
            return
        if a.actor and a.phase not in a.may_vanish and not self.engine.alive(a.actor):
            a.set_phase("failed", t, reason="actor left the simulation")
            return
        a.step(t, ego)

    def _fires(self, t: float, ego: EgoState, route_s: float) -> bool:
        tr, eng = self.spec.trigger, self.engine
        if isinstance(tr, TimeTrigger):
            return t >= tr.at_s - 1e-9
        if isinstance(tr, PositionTrigger):
            if tr.route_s_m is not None:
                return route_s >= tr.route_s_m
            return math.hypot(ego.x - tr.xy[0], ego.y - tr.xy[1]) <= tr.radius_m
        if isinstance(tr, AfterTrigger):
            other = next(e for e in eng.events if e.id == tr.event)
            t0 = other.t_start if tr.when == "start" else other.record.get("t_done_s")
            return t0 is not None and t >= t0 + tr.delay_s - 1e-9
        vid = eng.target(tr.target)
        if vid is None:
            return False
        gap = gap_ahead(eng.tc, vid, ego)
        if gap < -ACTOR_LENGTH_M:  # behind the ego
            return False
        if isinstance(tr, GapTrigger):
            return gap <= tr.gap_m
        closing = ego.v - eng.tc.vehicle.getSpeed(vid)
        return closing > 0.1 and max(gap, 0.0) / closing <= tr.ttc_s  # TTCTrigger


class _Action:
    """One action's state machine. ``start`` returns False to retry on the next step."""

    def __init__(self, spec, eid: str, engine: EventEngine):
        self.spec, self.engine, self.tc, self.record_id = spec, engine, engine.tc, eid
        self.actor: str | None = None
        self.phase = "waiting"
        self.may_vanish: tuple[str, ...] = ()  # phases in which the actor may be off SUMO's vehicle list
        self.record: dict = {"action": spec.type, "actor": None, "phase": self.phase}

    def set_phase(self, phase: str, t: float, **extra) -> None:
        self.phase = phase
        self.record["phase"] = phase
        self.record[f"t_{phase}_s"] = round(t, 3)
        self.record.update({k: (round(v, 3) if isinstance(v, float) else v) for k, v in extra.items()})

    def prepare(self) -> None:
        """At ego entry, before any trigger (e.g. park a vehicle in its bay)."""

    def start(self, t: float, ego: EgoState) -> bool:
        raise NotImplementedError

    def step(self, t: float, ego: EgoState) -> None:
        raise NotImplementedError

    def handed_over(self, t: float) -> None:
        """Another action took this one's vehicle at time t."""
        self.set_phase("done", t, handed_over=True)

    def _own(self, vid: str, t: float, eid: str | None = None) -> None:
        self.actor = vid
        self.record["actor"] = vid
        if eid is not None:
            self.engine.actors[eid] = vid
        self.engine.take(vid, self, t)

    def _finish(self, t: float) -> None:
        self.engine.release(self.actor)
        self.set_phase("done", t)

    def _spawn(self, vid: str, lane_index: int, ahead_m: float, speed: float, t: float) -> bool:
        """Insert ``vid`` on the ego's edge, ``ahead_m`` front-to-front ahead of the ego,
        clearing vehicles in the way; False (retry) while the ego is inside a junction."""
        tc = self.tc
        edge = tc.vehicle.getRoadID(EGO_ID)
        if edge.startswith(":"):
            return False
        pos = tc.vehicle.getLanePosition(EGO_ID) + ahead_m
        lane_id = f"{edge}_{lane_index}"
        if lane_index < 0 or lane_index >= tc.edge.getLaneNumber(edge) or not _drivable(tc, lane_id) \
                or not (5.0 < pos < tc.lane.getLength(lane_id) - 1.0):
            self.set_phase("failed", t, reason=f"no room on {lane_id} at {pos:.1f} m")
            return True
        for other in tc.lane.getLastStepVehicleIDs(lane_id):
            if other != EGO_ID and abs(tc.vehicle.getLanePosition(other) - pos) < 12.0:
                tc.vehicle.remove(other)
        route = list(tc.vehicle.getRoute(EGO_ID))[tc.vehicle.getRouteIndex(EGO_ID):]
        tc.route.add(f"{vid}_route", route)
        tc.vehicle.add(vid, f"{vid}_route", typeID="actor", departLane=str(lane_index),
                       departPos=f"{pos:.2f}", departSpeed=f"{max(speed, 0.0):.2f}")
        tc.vehicle.moveTo(vid, lane_id, pos)
        tc.vehicle.setLaneChangeMode(vid, 0)
        tc.vehicle.setSpeed(vid, max(speed, 0.0))
        return True


def _drivable(tc, lane_id: str) -> bool:
    """Cars may use the lane (not a sidewalk)."""
    allowed, disallowed = tc.lane.getAllowed(lane_id), tc.lane.getDisallowed(lane_id)
    return "passenger" not in disallowed and (not allowed or "passenger" in allowed)


def _side_lane(tc, side: str) -> int:
    lane = tc.vehicle.getLaneIndex(EGO_ID)
    return lane + {"ego": 0, "left": 1, "right": -1}[side]


def _ego_lane_on(tc, edge: str) -> int | None:
    """Index on ``edge`` of the ego's lane or of its straight successor ahead (lane indices
    shift where a lane is added on the right, e.g. an acceleration lane); None when the ego's
    lane does not lead onto ``edge`` within a few lanes."""
    lane = tc.vehicle.getLaneID(EGO_ID)
    for _ in range(4):
        if not lane:
            return None
        if tc.lane.getEdgeID(lane) == edge:
            return int(lane.rsplit("_", 1)[1])
        links = tc.lane.getLinks(lane)
        ahead = [lk for lk in links if lk[6] == "s"] or links
        if not ahead:
            return None
        lane = ahead[0][0]
    return None


class CutInAction(_Action):
    spec: CutIn

    def start(self, t: float, ego: EgoState) -> bool:
        sp, tc = self.spec, self.tc
        self.lane = tc.vehicle.getLaneIndex(EGO_ID)
        self.arrival_gap = sp.gap_m - sp.rel_speed_mps * sp.lateral_duration_s  # gap when the change starts
        g0 = self.arrival_gap - sp.rel_speed_mps * sp.approach_s
        vid = actor_id(self.record_id)
        if not self._spawn(vid, _side_lane(tc, sp.side), g0 + ACTOR_LENGTH_M, self._v(ego), t):
            return False
        if self.phase != "failed":
            self._own(vid, t, self.record_id)
            self.t0 = t
            self.set_phase("approach", t, from_lane=_side_lane(tc, sp.side))
        return True

    def _v(self, ego: EgoState) -> float:
        return max(0.0, ego.v + self.spec.rel_speed_mps)

    def _follow_ego_lane(self) -> bool:
        """Aim at the ego's lane as indexed on the cutter's edge; True when the index changed."""
        edge = self.tc.vehicle.getRoadID(self.actor)
        lane = None if edge.startswith(":") else _ego_lane_on(self.tc, edge)
        if lane is None or lane == self.lane:
            return False
        self.lane = lane
        return True

    def step(self, t: float, ego: EgoState) -> None:
        sp, tc = self.spec, self.tc
        tc.vehicle.setSpeed(self.actor, self._v(ego))
        if self.phase == "approach":
            gap = gap_ahead(tc, self.actor, ego)
            rel = sp.rel_speed_mps
            due = (gap <= self.arrival_gap) if rel < 0 else (gap >= self.arrival_gap) if rel > 0 else t >= self.t0 + sp.approach_s
            if due or t > self.t0 + 4 * sp.approach_s + 5:
                lane_w = tc.lane.getWidth(tc.vehicle.getLaneID(self.actor))
                tc.vehicle.setMaxSpeedLat(self.actor, lane_w / sp.lateral_duration_s)
                self._follow_ego_lane()
                tc.vehicle.changeLane(self.actor, self.lane, sp.lateral_duration_s + sp.hold_s)
                self.set_phase("cutting", t, gap_at_start_m=gap)
        elif self.phase == "cutting":
            if self._follow_ego_lane():  # the indices shifted on a new edge: aim at the ego's lane there
                tc.vehicle.changeLane(self.actor, self.lane, sp.lateral_duration_s + sp.hold_s)
            lat = abs(tc.vehicle.getLateralLanePosition(self.actor))
            if tc.vehicle.getLaneIndex(self.actor) == self.lane and lat < 0.2:
                self.set_phase("holding", t, gap_in_lane_m=gap_ahead(tc, self.actor, ego))
        elif self.phase == "holding" and t >= self.record["t_holding_s"] + sp.hold_s:
            self._finish(t)


class SpawnVehicleAction(_Action):
    spec: SpawnVehicle

    def start(self, t: float, ego: EgoState) -> bool:
        sp = self.spec
        self.speed = sp.speed_mps if sp.speed_mps is not None else ego.v
        vid = actor_id(self.record_id)
        if not self._spawn(vid, _side_lane(self.tc, sp.lane), sp.gap_m + ACTOR_LENGTH_M, self.speed, t):
            return False
        if self.phase != "failed":
            self._own(vid, t, self.record_id)
            self.set_phase("holding", t, speed_mps=self.speed)
        return True

    def step(self, t: float, ego: EgoState) -> None:
        if self.spec.hold_s is not None and t >= self.record["t_holding_s"] + self.spec.hold_s:
            self._finish(t)
        else:
            self.tc.vehicle.setSpeed(self.actor, self.speed)


class BrakeAction(_Action):
    """Brake and Stop: decelerate at exactly ``decel`` (speed mode 0), hold, release."""

    def _params(self) -> tuple[float, float, float | None]:
        sp = self.spec
        if isinstance(sp, Stop):
            return sp.decel_mps2, 0.0, sp.duration_s
        return sp.decel_mps2, sp.target_speed_mps, sp.hold_s

    def start(self, t: float, ego: EgoState) -> bool:
        vid = self.engine.target(self.spec.target)
        if vid is None:
            self.set_phase("failed", t, reason=f"no {self.spec.target} vehicle ahead of the ego")
            return True
        decel, _, _ = self._params()
        tc = self.tc
        self._own(vid, t)
        tc.vehicle.setDecel(vid, max(decel, 4.5))
        tc.vehicle.setEmergencyDecel(vid, max(decel, 9.0))
        tc.vehicle.setSpeedMode(vid, 0)
        self.set_phase("braking", t, gap_at_brake_m=gap_ahead(tc, vid, ego), speed_at_brake_mps=tc.vehicle.getSpeed(vid))
        self.step(t, ego)
        return True

    def step(self, t: float, ego: EgoState) -> None:
        decel, target, hold = self._params()
        tc = self.tc
        if self.phase == "braking":
            new_v = max(target, tc.vehicle.getSpeed(self.actor) - decel * self.engine.dt)
            tc.vehicle.setSpeed(self.actor, new_v)
            if new_v <= target + 1e-9:
                self.set_phase("holding", t)
        elif self.phase == "holding":
            tc.vehicle.setSpeed(self.actor, target)
            if hold is not None and t >= self.record["t_holding_s"] + hold:
                self._finish(t)


class PullOutAction(_Action):
    spec: PullOut

    def prepare(self) -> None:
        """Its vehicle has been parked in the bay since the warmup began (backend.write_demand)."""
        vid = actor_id(self.record_id)
        if not self.engine.alive(vid):
            self.set_phase("failed", 0.0, reason=f"no vehicle parked in {self.spec.bay} (is warmup_s too short?)")
            return
        self._own(vid, 0.0, self.record_id)
        self.phase = self.record["phase"] = "parked"
        self.may_vanish = ("parked", "pulling_out")  # SUMO lists it again once it is back in its lane

    def start(self, t: float, ego: EgoState) -> bool:
        if self.phase == "failed":
            return True
        if not self.tc.vehicle.isStoppedParking(self.actor):
            return False  # still pulling into the bay (a short warmup): wait
        self.tc.vehicle.resume(self.actor)
        self.set_phase("pulling_out", t)
        return True

    def step(self, t: float, ego: EgoState) -> None:
        tc = self.tc
        if not self.engine.alive(self.actor):  # waiting for room to merge back into its lane
            if t > self.record["t_pulling_out_s"] + MERGE_TIMEOUT_S:
                self.set_phase("failed", t, reason=f"not back in traffic {MERGE_TIMEOUT_S:g} s after leaving the bay")
            return
        if not tc.vehicle.isStopped(self.actor) and tc.vehicle.getSpeed(self.actor) > 1.0:
            self.record["lane"] = tc.vehicle.getLaneID(self.actor)
            self._finish(t)


class SpawnPedestrianAction(_Action):
    spec: SpawnPedestrian

    def start(self, t: float, ego: EgoState) -> bool:
        routes = self.engine.meta.get("pedestrian_routes", {})
        if self.spec.route not in routes:
            self.set_phase("failed", t, reason=f"unknown pedestrian route '{self.spec.route}' (known: {', '.join(sorted(routes))})")
            return True
        spec = routes[self.spec.route]
        self.edges = list(spec["edges"] if isinstance(spec, dict) else spec)
        self.ends = walk_ends(self.engine.net, self.edges, self.spec.start_m) if len(self.edges) == 2 else (0.0, -1.0)
        self.persons: list[str] = []
        self.set_phase("spawning", t)
        self.step(t, ego)
        return True

    def step(self, t: float, ego: EgoState) -> None:
        n = len(self.persons)
        if n < self.spec.count and t >= self.record["t_spawning_s"] + n * 1.0 - 1e-9:
            pid = f"ped_{self.record_id}_{n}"
            self.tc.person.add(pid, self.edges[0], self.ends[0])
            self.tc.person.appendWalkingStage(pid, self.edges, self.ends[1], speed=self.spec.speed_mps)
            self.persons.append(pid)
            self.record["persons"] = list(self.persons)
        if len(self.persons) == self.spec.count:
            self.set_phase("done", t)


class SwitchSignalAction(_Action):
    spec: SwitchSignal

    def start(self, t: float, ego: EgoState) -> bool:
        tc, sp = self.tc, self.spec
        nxt = tc.vehicle.getNextTLS(EGO_ID)
        mine = [x for x in nxt if sp.tls in ("next", x[0])]
        tls = mine[0][0] if mine else sp.tls
        if not mine and sp.tls not in tc.trafficlight.getIDList():
            self.set_phase("failed", t, reason=f"no traffic light '{sp.tls}' ahead of the ego")
            return True
        links = tc.trafficlight.getControlledLinks(tls)
        if mine:  # every link from the ego's approach edge
            approach = links[mine[0][1]][0][0].rsplit("_", 1)[0]
            self.idx = [i for i, ls in enumerate(links) if ls and ls[0][0].rsplit("_", 1)[0] == approach]
        else:
            self.idx = list(range(len(links)))
        self.tls, self.program = tls, tc.trafficlight.getProgram(tls)
        self.phase0, self.next_switch0 = tc.trafficlight.getPhase(tls), tc.trafficlight.getNextSwitch(tls)
        self.sim_t0 = tc.simulation.getTime()
        was_green = any(tc.trafficlight.getRedYellowGreenState(tls)[i] in "Gg" for i in self.idx)
        self.yellow_s = sp.yellow_s if sp.state == "red" and was_green else 0.0
        self.record.update(tls=tls, links=self.idx)
        self.set_phase("switched", t)
        self.step(t, ego)
        return True

    def step(self, t: float, ego: EgoState) -> None:
        tc, sp = self.tc, self.spec
        elapsed = t - self.record["t_switched_s"]
        if elapsed >= sp.duration_s - 1e-9:
            self._restore()
            self.set_phase("done", t)
            return
        char = "y" if elapsed < self.yellow_s else STATE_CHARS[sp.state]
        state = list(tc.trafficlight.getRedYellowGreenState(self.tls))
        for i in self.idx:
            state[i] = char
        tc.trafficlight.setRedYellowGreenState(self.tls, "".join(state))

    def _restore(self) -> None:
        """Back to the program, in the phase its schedule has reached by now."""
        tc = self.tc
        logic = next(lg for lg in tc.trafficlight.getAllProgramLogics(self.tls) if lg.programID == self.program)
        durations = [p.duration for p in logic.phases]
        phase, left = self.phase0, self.next_switch0 - self.sim_t0
        elapsed = tc.simulation.getTime() - self.sim_t0
        while elapsed >= left:
            elapsed -= left
            phase = (phase + 1) % len(durations)
            left = durations[phase]
        tc.trafficlight.setProgram(self.tls, self.program)
        tc.trafficlight.setPhase(self.tls, phase)
        tc.trafficlight.setPhaseDuration(self.tls, left - elapsed)


ACTIONS = {"cut_in": CutInAction, "spawn_vehicle": SpawnVehicleAction, "brake": BrakeAction, "stop": BrakeAction,
           "pull_out": PullOutAction, "spawn_pedestrian": SpawnPedestrianAction, "switch_signal": SwitchSignalAction}
