"""Scripted adversities, each a small state machine driven once per step by the runner.

Actors are SUMO vehicles of type ``actor``; outside their scripted phase they are ordinary
reactive SUMO drivers. All other traffic stays reactive throughout. Times are relative to the
ego's entry. Each event keeps a ``record`` (what happened, when, at which gap) for the run's
metrics.json.
"""
from __future__ import annotations

import math

import numpy as np

from cosim.scenario import CutIn, GapTrigger, HardBrake, TimeTrigger
from cosim.sumo.backend import EGO_ID, SumoSim
from driveirl.api import EgoState

DEFAULT_LC_MODE = 1621


def _gap_ahead(tc, actor: str, ego: EgoState) -> float:
    """Bumper gap [m] from the ego's front to the actor's rear, along the ego heading."""
    fx, fy = tc.vehicle.getPosition(actor)
    ang = math.radians(90.0 - tc.vehicle.getAngle(actor))
    length = tc.vehicle.getLength(actor)
    rear = np.array([fx - math.cos(ang) * length, fy - math.sin(ang) * length])
    h = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    ego_front = np.array([ego.x, ego.y]) + h * ego.length / 2.0
    return float((rear - ego_front) @ h)


class _Event:
    def __init__(self, spec, index: int, sim: SumoSim):
        self.spec, self.sim, self.tc = spec, sim, sim.tc
        self.actor = f"actor{index}_{spec.type}"
        self.phase = "waiting"
        self.record: dict = {"type": spec.type, "actor": self.actor, "phase": self.phase}

    def _set_phase(self, phase: str, t: float, **extra) -> None:
        self.phase = phase
        self.record["phase"] = phase
        self.record[f"t_{phase}_s"] = round(t, 3)
        self.record.update({k: (round(v, 3) if isinstance(v, float) else v) for k, v in extra.items()})

    def update(self, t: float, ego: EgoState) -> None:
        """Advance the event by one step at time t [s] after ego entry."""
        if self.phase in ("done", "failed"):
            return
        if self.phase != "waiting" and not self._alive():
            self._set_phase("failed", t, reason="actor left the simulation")
            return
        self._step(t, ego)

    def _step(self, t: float, ego: EgoState) -> None:
        raise NotImplementedError

    def _alive(self) -> bool:
        return self.actor in self.tc.vehicle.getIDList()

    def _spawn(self, lane_index: int, ahead_m: float, speed: float) -> bool:
        """Insert the actor on the ego's edge, ``ahead_m`` front-to-front ahead of the ego."""
        tc = self.tc
        edge = tc.vehicle.getRoadID(EGO_ID)
        if edge.startswith(":"):
            return False  # the ego is inside a junction: try again next step
        pos = tc.vehicle.getLanePosition(EGO_ID) + ahead_m
        lane_id = f"{edge}_{lane_index}"
        if lane_index < 0 or lane_index >= tc.edge.getLaneNumber(edge) or not (5.0 < pos < tc.lane.getLength(lane_id) - 1.0):
            self._set_phase("failed", tc.simulation.getTime(), reason=f"no room on {lane_id} at {pos:.1f} m")
            return False
        for vid in tc.lane.getLastStepVehicleIDs(lane_id):
            if vid != EGO_ID and abs(tc.vehicle.getLanePosition(vid) - pos) < 12.0:
                tc.vehicle.remove(vid)
        route = list(tc.vehicle.getRoute(EGO_ID))[tc.vehicle.getRouteIndex(EGO_ID):]
        rid = f"{self.actor}_route"
        tc.route.add(rid, route)
        tc.vehicle.add(self.actor, rid, typeID="actor", departLane=str(lane_index),
                       departPos=f"{pos:.2f}", departSpeed=f"{max(speed, 0.0):.2f}")
        tc.vehicle.moveTo(self.actor, lane_id, pos)
        tc.vehicle.setLaneChangeMode(self.actor, 0)
        tc.vehicle.setSpeed(self.actor, max(speed, 0.0))
        return True

    def _release(self) -> None:
        tc = self.tc
        tc.vehicle.setSpeed(self.actor, -1)
        tc.vehicle.setSpeedMode(self.actor, 31)
        tc.vehicle.setLaneChangeMode(self.actor, DEFAULT_LC_MODE)


class CutInEvent(_Event):
    spec: CutIn

    def _step(self, t: float, ego: EgoState) -> None:
        sp, tc = self.spec, self.tc
        v_target = max(0.0, ego.v + sp.rel_speed_mps)
        arrival_gap = sp.gap_m - sp.rel_speed_mps * sp.lateral_duration_s  # gap when the change starts
        if self.phase == "waiting" and t >= sp.start_s:
            ego_lane = tc.vehicle.getLaneIndex(EGO_ID)
            self.lane = ego_lane
            side = ego_lane + (1 if sp.side == "left" else -1)
            g0 = arrival_gap - sp.rel_speed_mps * sp.approach_s
            if self._spawn(side, g0 + 4.8, v_target):
                self._set_phase("approach", t, from_lane=side)
            return
        if self.phase == "approach":
            tc.vehicle.setSpeed(self.actor, v_target)
            gap = _gap_ahead(tc, self.actor, ego)
            rel = sp.rel_speed_mps
            due = (gap <= arrival_gap) if rel < 0 else (gap >= arrival_gap) if rel > 0 else True
            if due and t >= sp.start_s + (0.0 if rel != 0 else sp.approach_s) or t > sp.start_s + 4 * sp.approach_s + 5:
                lane_w = tc.lane.getWidth(tc.vehicle.getLaneID(self.actor))
                tc.vehicle.setMaxSpeedLat(self.actor, lane_w / sp.lateral_duration_s)
                tc.vehicle.changeLane(self.actor, self.lane, sp.lateral_duration_s + sp.hold_s)
                self._set_phase("cutting", t, gap_at_start_m=gap)
        elif self.phase == "cutting":
            tc.vehicle.setSpeed(self.actor, v_target)
            lat = abs(tc.vehicle.getLateralLanePosition(self.actor))
            if tc.vehicle.getLaneIndex(self.actor) == self.lane and lat < 0.2:
                self._set_phase("holding", t, gap_in_lane_m=_gap_ahead(tc, self.actor, ego))
        elif self.phase == "holding":
            tc.vehicle.setSpeed(self.actor, v_target)
            if t >= self.record["t_holding_s"] + sp.hold_s:
                self._release()
                self._set_phase("done", t)


class HardBrakeEvent(_Event):
    spec: HardBrake

    def _step(self, t: float, ego: EgoState) -> None:
        sp, tc = self.spec, self.tc
        if self.phase == "waiting":
            self.cruise = sp.lead_speed_mps if sp.lead_speed_mps is not None else ego.v
            if self._spawn(tc.vehicle.getLaneIndex(EGO_ID), sp.lead_gap_m + 4.8, self.cruise):
                self._set_phase("cruise", t)
            return
        if self.phase == "cruise":
            gap = _gap_ahead(tc, self.actor, ego)
            trig = sp.trigger
            fire = (isinstance(trig, TimeTrigger) and t >= trig.at_s) or (
                isinstance(trig, GapTrigger) and gap <= trig.gap_m)
            if not fire:
                tc.vehicle.setSpeed(self.actor, self.cruise)
                return
            v = tc.vehicle.getSpeed(self.actor)
            tc.vehicle.setDecel(self.actor, max(sp.decel_mps2, 4.5))
            tc.vehicle.setEmergencyDecel(self.actor, max(sp.decel_mps2, 9.0))
            tc.vehicle.setSpeedMode(self.actor, 0)
            self.v_brake = v
            self._set_phase("braking", t, gap_at_brake_m=gap, speed_at_brake_mps=v)
        if self.phase == "braking":
            v = tc.vehicle.getSpeed(self.actor)
            new_v = max(sp.target_speed_mps, v - sp.decel_mps2 * self.sim.sc.step_s)
            tc.vehicle.setSpeed(self.actor, new_v)
            if new_v <= sp.target_speed_mps + 1e-9:
                self._set_phase("holding", t)
        elif self.phase == "holding":
            tc.vehicle.setSpeed(self.actor, sp.target_speed_mps)
            if t >= self.record["t_holding_s"] + sp.hold_s:
                self._release()
                self._set_phase("done", t)


def make_events(specs, sim: SumoSim) -> list[_Event]:
    kinds = {"cut_in": CutInEvent, "hard_brake": HardBrakeEvent}
    return [kinds[s.type](s, i, sim) for i, s in enumerate(specs)]
