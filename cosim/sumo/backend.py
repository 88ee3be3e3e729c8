"""One SUMO simulation: start (embedded libsumo, or sumo-gui over socket TraCI), demand files,
the ego vehicle, per-step reads of the surroundings, and moving the externally driven ego.

SUMO positions are front bumpers with compass angles; everything leaving this module is in
the planner frame (box centre, yaw CCW from +x), see ``convert``.
"""
from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from cosim.scenarios.schema import Scenario
from cosim.sumo.convert import angle_to_yaw, centre_to_front, front_to_centre, yaw_to_angle
from driveirl.api import AgentKind, Agents, EgoState
from driveirl.geometry import box_corners, boxes_overlap

EGO_ID = "ego"
SENSE_RADIUS_M = 100.0  # [m] vehicles read around the ego
LANECHANGE_DURATION_S = 2.0  # [s] continuous lane changes (vehicles straddle lanes meanwhile)

# The human-like expert driver type (EIDM). Sensible defaults for an urban boulevard; the
# training issue fits its car-following parameters to the NGSIM pairs.
EXPERT_VTYPE_DEFAULTS = dict(
    carFollowModel="EIDM", accel="1.6", decel="2.5", emergencyDecel="8.0", tau="1.2",
    minGap="2.4", sigma="0.0", speedFactor="1.0", speedDev="0.0", actionStepLength="0.1",
    lcStrategic="1.0", lcSpeedGain="0.0", lcKeepRight="0.0", color="0,0,255",
)
# The car-following attributes fitted to the NGSIM I-80 training pairs by `cosim calibrate-expert`
# (cosim/calibration.py) live in cosim/expert_params.json ("vtype"); when that file is present
# they replace the defaults above, every other attribute stays as it is.
EXPERT_PARAMS_FILE = Path(__file__).resolve().parents[1] / "expert_params.json"
EXPERT_VTYPE = dict(EXPERT_VTYPE_DEFAULTS)
if EXPERT_PARAMS_FILE.exists():
    EXPERT_VTYPE.update({k: str(v) for k, v in json.loads(EXPERT_PARAMS_FILE.read_text())["vtype"].items()})


def sumo_binary(gui: bool) -> str:
    import sumo  # the eclipse-sumo wheel

    name = "sumo-gui" if gui else "sumo"
    path = Path(sumo.SUMO_HOME) / "bin" / name
    if path.exists():
        return str(path)
    found = shutil.which(name)
    if not found:
        raise RuntimeError(f"{name} not found (install eclipse-sumo)")
    return found


def _attrs(d: dict) -> str:
    return " ".join(f"{k}={quoteattr(str(v))}" for k, v in d.items() if v is not None)


def walk_ends(net, edges: list[str], near: float = 15.0) -> tuple[float, float]:
    """Depart/arrival positions [m] ``near`` the junction where a two-edge walk crosses, so that
    pedestrians appear shortly before the crosswalk instead of walking a whole block first."""
    a, b = net.getEdge(edges[0]), net.getEdge(edges[-1])
    shared = {a.getFromNode().getID(), a.getToNode().getID()} & {b.getFromNode().getID(), b.getToNode().getID()}
    depart = a.getLength() - near if a.getToNode().getID() in shared else near
    arrive = near if b.getFromNode().getID() in shared else b.getLength() - near
    return max(0.0, min(depart, a.getLength())), max(0.0, min(arrive, b.getLength()))


def write_demand(sc: Scenario, meta: dict, path: Path, ego_length: float, ego_width: float, net=None) -> Path:
    """Route file with the vehicle types, background flows and pedestrian flows of ``sc``."""
    from cosim.sumo.mapping import RouteError, route_edges

    end = sc.warmup_s + MAX_DURATION_S + 1.0  # not the run's duration: a short run is the start of a long one
    lines = ["<routes>"]
    types = sc.traffic.vehicle_types
    for vt in types:
        cf, lc = vt.car_following, vt.lane_change
        lines.append(f"  <vType {_attrs(dict(id=vt.id, vClass=vt.vclass, length=vt.length_m, width=vt.width_m, carFollowModel=cf.model, accel=cf.accel, decel=cf.decel, emergencyDecel=cf.emergencyDecel, sigma=cf.sigma, tau=cf.tau, minGap=cf.minGap, speedFactor=cf.speedFactor, speedDev=cf.speedDev, actionStepLength=cf.actionStepLength, **lc.model_dump()))}/>")
    lines.append(f"  <vTypeDistribution id=\"background\" vTypes=\"{' '.join(v.id for v in types)}\" "
                 f"probabilities=\"{' '.join(str(v.probability) for v in types)}\"/>")
    lines.append(f"  <vType {_attrs(dict(id='ego_expert', vClass='passenger', length=ego_length, width=ego_width, **EXPERT_VTYPE))}/>")
    lines.append(f"  <vType {_attrs(dict(id='actor', vClass='passenger', length=4.8, width=1.9, carFollowModel='Krauss', accel=2.6, decel=4.5, emergencyDecel=9.0, sigma=0.0, tau=1.0, minGap=2.0, color='255,0,255'))}/>")
    for i, fl in enumerate(sc.traffic.flows):
        edges = route_edges(fl.route, meta, f"field 'traffic.flows.{i}.route'")
        lines.append(f"  <route id=\"flow_route_{i}\" edges=\"{' '.join(edges)}\"/>")
        flow = _attrs(dict(id=f'bg{i}', type='background', route=f'flow_route_{i}', begin=0, end=end, vehsPerHour=fl.vehs_per_hour, departLane=fl.depart_lane, departSpeed=fl.depart_speed, departPos='base'))
        if fl.stop_at is None:
            lines.append(f"  <flow {flow}/>")
            continue
        bays = {b["id"] for b in meta.get("bays", [])}
        if fl.stop_at not in bays:
            raise RouteError(f"field 'traffic.flows.{i}.stop_at': unknown bay '{fl.stop_at}' (known: {', '.join(sorted(bays))})")
        lines.append(f"  <flow {flow}><stop {_attrs(dict(parkingArea=fl.stop_at, duration=fl.stop_duration_s))}/></flow>")
    lines += _parked_actors(sc, meta)
    ped = sc.traffic.pedestrians
    if ped.enabled and ped.persons_per_hour > 0:
        for name, spec in sorted(meta.get("pedestrian_routes", {}).items()):
            edges = spec["edges"] if isinstance(spec, dict) else spec
            depart, arrive = walk_ends(net, edges) if net is not None and len(edges) == 2 else (None, None)
            lines.append(f"  <personFlow {_attrs(dict(id=name, begin=0, end=end, personsPerHour=ped.persons_per_hour, departPos=depart))}>")
            lines.append(f"    <walk {_attrs(dict(edges=' '.join(edges), arrivalPos=arrive))}/>")
            lines.append("  </personFlow>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path


PARKED_S = 1e6  # [s] "until a pull_out event resumes it"


def actor_id(event_id: str) -> str:
    """SUMO id of the vehicle an event puts on the road."""
    return f"actor_{event_id}"


def _parked_actors(sc: Scenario, meta: dict) -> list[str]:
    """The vehicles of pull_out events, parked in their bays from the start of the warmup
    (a pull_out event resumes its vehicle)."""
    from cosim.sumo.mapping import RouteError

    bays = {b["id"]: b for b in meta.get("bays", [])}
    lines = []
    for i, (eid, ev) in enumerate(zip(sc.event_ids(), sc.events)):
        if ev.action.type != "pull_out":
            continue
        bay = bays.get(ev.action.bay)
        if bay is None:
            raise RouteError(f"field 'events.{i}.action.bay': unknown bay '{ev.action.bay}' (known: {', '.join(sorted(bays))})")
        route = next((r for r in meta.get("routes", {}).values() if bay["edge"] in r), [bay["edge"]])
        route = route[route.index(bay["edge"]):]
        vid = actor_id(eid)
        lines.append(f"  <vehicle {_attrs(dict(id=vid, type='actor', depart=0, departLane=bay['lane'], departPos='stop'))}>")
        lines.append(f"    <route edges=\"{' '.join(route)}\"/><stop {_attrs(dict(parkingArea=bay['id'], duration=PARKED_S))}/>")
        lines.append("  </vehicle>")
    return lines


INSERT_ATTEMPTS = 30  # steps the ego's insertion is retried (clearing more road each time)
MAX_DURATION_S = 3600.0  # [s] the longest scenario (cosim.scenarios.schema.Scenario.duration_s)


class SimulatorStartError(RuntimeError):
    """SUMO (or sumo-gui) could not be started; the message is one line."""


@dataclass(frozen=True)
class Surroundings:
    """Raw reads of one step: the ego (as SUMO sees it) and the road users around it."""

    ego_front_xy: np.ndarray  # (2,)
    ego_yaw: float
    ego_speed: float
    ego_accel: float
    ego_lane: str
    agents: Agents


class SumoSim:
    """A running simulation. Use as a context manager so SUMO is always closed."""

    def __init__(self, sc: Scenario, net_file: Path, additional: list[Path], demand: Path,
                 run_dir: Path, gui: bool = False, lane_index: dict | None = None, capacity: int = 64,
                 socket: bool = False):
        """``gui`` runs sumo-gui over socket TraCI; ``socket`` uses socket TraCI with plain
        sumo (the GUI's code path without a display); otherwise embedded libsumo."""
        self.sc, self.gui, self.capacity = sc, gui, capacity
        self.lane_index = lane_index or {}
        if gui or socket:
            import traci as tc
        else:
            import libsumo as tc
        self.tc = tc
        from libsumo import constants as K
        self.K = K
        cmd = [sumo_binary(gui), "-n", str(net_file), "-r", str(demand),
               "--step-length", str(sc.step_s), "--seed", str(sc.seed), "--begin", "0",
               "--collision.action", "warn", "--collision.mingap-factor", "0",
               "--time-to-teleport", "-1", "--lanechange.duration", str(LANECHANGE_DURATION_S),
               "--no-step-log", "true", "--duration-log.disable", "true",
               "--log", str(run_dir / "sumo.log"), "--no-warnings", "false"]
        if additional:
            cmd += ["-a", ",".join(str(p) for p in additional)]
        if gui:
            cmd += ["--start", "--quit-on-end", "--delay", "50"]
        try:
            if gui or socket:
                tc.start(cmd, numRetries=10)  # socket TraCI: fail in ~10 s, not retry for a minute
            else:
                tc.start(cmd)
        except Exception as err:  # traci raises FatalTraCIError / OSError; libsumo TraCIException
            hint = " (sumo-gui needs a display: is DISPLAY set and reachable?)" if gui else ""
            raise SimulatorStartError(f"{Path(cmd[0]).name} did not start{hint}: {err}") from None
        self._uid: dict[str, int] = {}
        self.names: list[str] = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        try:
            self.tc.close()
        except Exception:
            pass

    @property
    def time(self) -> float:
        return float(self.tc.simulation.getTime())

    def step(self) -> None:
        self.tc.simulationStep()

    def uid(self, name: str) -> int:
        if name not in self._uid:
            self._uid[name] = len(self.names)
            self.names.append(name)
        return self._uid[name]

    # --- the ego -------------------------------------------------------------------------
    def add_ego(self, edges: list[str], lane: int, pos_m: float, speed_mps: float, external: bool) -> None:
        """Insert the ego on ``lane`` of the first edge at front-bumper position ``pos_m``,
        clearing vehicles that would block insertion (a wider stretch on each retry: a fast
        follower needs room to brake). The ego gets its full route."""
        tc = self.tc
        lane_id = f"{edges[0]}_{lane}"
        tc.route.add("ego_route", edges)
        start = np.array(tc.simulation.convert2D(edges[0], pos_m, lane))
        back = start - np.array(tc.simulation.convert2D(edges[0], max(pos_m - 1.0, 0.0), lane))
        back = back / max(np.hypot(*back), 1e-9)  # unit heading of the lane at the start
        self._clear_footprint(start, back)
        for attempt in range(INSERT_ATTEMPTS):
            grow = 1.0 + min(attempt, 4)
            behind = 30.0 * grow + 3.0 * speed_mps * (grow - 1.0)
            for vid in tc.lane.getLastStepVehicleIDs(lane_id):
                if pos_m - behind < tc.vehicle.getLanePosition(vid) < pos_m + 15.0 * grow:
                    tc.vehicle.remove(vid)
            if attempt >= 2:  # followers on the lanes that lead into it block insertion too
                for vid in tc.vehicle.getIDList():
                    rel = np.asarray(tc.vehicle.getPosition(vid)) - start
                    if vid != EGO_ID and np.hypot(*rel) < behind and rel @ back < 5.0:
                        tc.vehicle.remove(vid)
            tc.vehicle.add(EGO_ID, "ego_route", typeID="ego_expert", departLane=str(lane),
                           departPos=str(pos_m), departSpeed=str(speed_mps))
            tc.vehicle.setLaneChangeMode(EGO_ID, 0)  # the ego keeps its lane chain
            if external:
                tc.vehicle.setSpeedMode(EGO_ID, 0)
                tc.vehicle.setColor(EGO_ID, (255, 0, 0, 255))
            tc.vehicle.subscribeContext(EGO_ID, self.K.CMD_GET_VEHICLE_VARIABLE, SENSE_RADIUS_M, [
                self.K.VAR_POSITION, self.K.VAR_ANGLE, self.K.VAR_SPEED, self.K.VAR_ACCELERATION,
                self.K.VAR_LENGTH, self.K.VAR_WIDTH, self.K.VAR_LANE_ID, self.K.VAR_LANEPOSITION,
                self.K.VAR_VEHICLECLASS])
            self.step()
            if EGO_ID in tc.vehicle.getIDList():
                return
            tc.vehicle.remove(EGO_ID)  # still waiting to be inserted: withdraw, clear more, retry
        raise RuntimeError(f"SUMO could not insert the ego on lane {lane_id} at {pos_m} m ({INSERT_ATTEMPTS} attempts)")

    def _clear_footprint(self, front: np.ndarray, heading: np.ndarray, margin_m: float = 1.0) -> None:
        """Remove the vehicles of any lane (a junction's crossing lanes, a driveway) whose box
        comes within ``margin_m`` of the ego's box at its start: SUMO checks only the ego's own
        lane, and an ego inserted into another car is a collision at t = 0 that no planner made."""
        tc, ego = self.tc, self.sc.ego
        centre = front - heading * ego.length_m / 2.0
        ego_yaw = float(np.arctan2(heading[1], heading[0]))
        for vid in tc.vehicle.getIDList():
            if vid == EGO_ID:
                continue
            length, width = tc.vehicle.getLength(vid), tc.vehicle.getWidth(vid)
            yaw = angle_to_yaw(tc.vehicle.getAngle(vid))
            c = front_to_centre(np.asarray(tc.vehicle.getPosition(vid)), yaw, length)
            mine = box_corners(centre, ego_yaw, ego.length_m + 2 * margin_m, ego.width_m + 2 * margin_m)
            if bool(boxes_overlap(mine, box_corners(c, yaw, length, width))):
                tc.vehicle.remove(vid)

    def move_ego(self, state: EgoState) -> None:
        """Place the externally driven ego for the next step (moveToXY + its speed, so that
        followers and neighbours react to it)."""
        fx, fy = centre_to_front(state.x, state.y, state.yaw, state.length)
        self.tc.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, yaw_to_angle(state.yaw), 3)
        self.tc.vehicle.setPreviousSpeed(EGO_ID, max(state.v, 0.0), state.a)

    def hand_to_expert(self) -> None:
        """SUMO's expert driver model drives the ego from the next step (takeover recovery).

        moveToXY(keepRoute=3) leaves the ego wherever the planner put it, off its lane's centre;
        SUMO's drivers (no sublane model) would keep that offset for good, so the expert takes
        the wheel on the centre of the lane it is on (a sideways snap of the offset, at speed)."""
        tc = self.tc
        v = tc.vehicle.getSpeed(EGO_ID)
        lane = tc.vehicle.getLaneID(EGO_ID)
        if not lane:  # off every lane (the planner left the road): onto the nearest point of its route
            x, y = tc.vehicle.getPosition(EGO_ID)
            tc.vehicle.moveToXY(EGO_ID, "", -1, x, y, self.K.INVALID_DOUBLE_VALUE, 1)
            tc.vehicle.setPreviousSpeed(EGO_ID, v)
        elif abs(tc.vehicle.getLateralLanePosition(EGO_ID)) > 0.01:
            edge, idx = lane.rsplit("_", 1)
            x, y = tc.simulation.convert2D(edge, tc.vehicle.getLanePosition(EGO_ID), int(idx))
            tc.vehicle.moveToXY(EGO_ID, edge, int(idx), x, y, self.K.INVALID_DOUBLE_VALUE, 1)
            tc.vehicle.setPreviousSpeed(EGO_ID, v)
        self.tc.vehicle.setSpeedMode(EGO_ID, 31)
        self.tc.vehicle.setSpeed(EGO_ID, -1)
        self.tc.vehicle.setColor(EGO_ID, (0, 0, 255, 255))

    def take_from_expert(self) -> None:
        """The planner drives the ego again (placed by move_ego each step)."""
        self.tc.vehicle.setSpeedMode(EGO_ID, 0)
        self.tc.vehicle.setColor(EGO_ID, (255, 0, 0, 255))

    def next_signals(self) -> list[tuple[str, float, str]]:
        """(tls id, distance from the ego's front [m], state char) of the signals ahead on its route."""
        return [(tls, float(dist), state) for tls, _, dist, state in self.tc.vehicle.getNextTLS(EGO_ID)]

    # --- surroundings ---------------------------------------------------------------------
    def read(self) -> Surroundings:
        K, tc = self.K, self.tc
        res = tc.vehicle.getContextSubscriptionResults(EGO_ID)
        me = res.get(EGO_ID) or {  # off every lane (placed there by moveToXY), SUMO omits the ego itself
            K.VAR_ANGLE: tc.vehicle.getAngle(EGO_ID), K.VAR_POSITION: tc.vehicle.getPosition(EGO_ID),
            K.VAR_SPEED: tc.vehicle.getSpeed(EGO_ID), K.VAR_ACCELERATION: tc.vehicle.getAcceleration(EGO_ID),
            K.VAR_LANE_ID: tc.vehicle.getLaneID(EGO_ID)}
        ego_yaw = float(angle_to_yaw(me[K.VAR_ANGLE]))
        ego_front = np.asarray(me[K.VAR_POSITION], float)
        # columns, not one tuple per road user: the conversions below run once on each column
        ids, kind, front, angle, v, a, length, width, lane, lane_pos = ([] for _ in range(10))
        for vid, r in res.items():
            if vid == EGO_ID:
                continue
            ids.append(vid)
            kind.append(AgentKind.CYCLIST if r[K.VAR_VEHICLECLASS] == "bicycle" else AgentKind.VEHICLE)
            front.append(r[K.VAR_POSITION]); angle.append(r[K.VAR_ANGLE]); v.append(r[K.VAR_SPEED])
            a.append(r[K.VAR_ACCELERATION]); length.append(r[K.VAR_LENGTH]); width.append(r[K.VAR_WIDTH])
            lane.append(self.lane_index.get(r[K.VAR_LANE_ID], -1)); lane_pos.append(r[K.VAR_LANEPOSITION])
        n_veh = len(ids)
        pids = tc.person.getIDList()
        pos = np.array([tc.person.getPosition(pid) for pid in pids], float).reshape(-1, 2)
        near = np.hypot(pos[:, 0] - ego_front[0], pos[:, 1] - ego_front[1]) <= SENSE_RADIUS_M
        for pid, xy in zip((p for p, ok in zip(pids, near) if ok), pos[near]):
            ids.append(pid); kind.append(AgentKind.PEDESTRIAN); front.append(xy)
            angle.append(tc.person.getAngle(pid)); v.append(tc.person.getSpeed(pid)); a.append(0.0)
            length.append(tc.person.getLength(pid)); width.append(tc.person.getWidth(pid))
            lane.append(-1); lane_pos.append(0.0)
        agents = self._pack(ids, kind, front, angle, v, a, length, width, lane, lane_pos, n_veh, ego_front)
        return Surroundings(ego_front_xy=ego_front, ego_yaw=ego_yaw, ego_speed=float(me[K.VAR_SPEED]),
                            ego_accel=float(me[K.VAR_ACCELERATION]), ego_lane=me[K.VAR_LANE_ID], agents=agents)

    def _pack(self, ids, kind, front, angle, v, a, length, width, lane, lane_pos, n_veh: int, ego_front) -> Agents:
        """The road users as ``Agents`` of the sim's capacity, nearest first (box centres; the
        first ``n_veh`` are vehicles, placed by their front bumper, the rest pedestrians)."""
        n = self.capacity
        out = Agents.empty(n)
        if not ids:
            return out
        front = np.array(front, float).reshape(-1, 2)
        yaw = angle_to_yaw(np.array(angle, float))
        length = np.array(length, float)
        centre = front.copy()
        centre[:n_veh] = front_to_centre(front[:n_veh], yaw[:n_veh], length[:n_veh])
        lane_s = np.array(lane_pos, float)
        lane_s[:n_veh] -= length[:n_veh] / 2.0
        order = np.argsort(np.hypot(*(centre - ego_front).T), kind="stable")[:n]
        m = len(order)

        def col(values, template):
            x = template.copy()
            x[:m] = np.asarray(values)[order]
            return x

        valid = out.valid.copy(); valid[:m] = True
        return Agents(ids=tuple(ids[i] for i in order) + ("",) * (n - m), kind=col(kind, out.kind),
                      xy=col(centre, out.xy), yaw=col(yaw, out.yaw), v=col(np.array(v, float), out.v),
                      a=col(np.array(a, float), out.a), length=col(length, out.length),
                      width=col(np.array(width, float), out.width), lane=col(lane, out.lane),
                      lane_s=col(lane_s, out.lane_s), valid=valid)
