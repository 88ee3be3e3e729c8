"""Typed schema of scenario and suite YAML files (pydantic at the file boundary, unknown keys rejected).

``load_scenario(path)`` returns a validated ``Scenario`` or raises ``ScenarioError`` whose
message is one line naming the file, the field and what was expected.
"""
from __future__ import annotations

import difflib
import types
from pathlib import Path
from typing import Annotated, Any, Literal, Union, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cosim.scenarios.variation import VariationError, resolve, variant_rng
from driveirl.yamlfile import read_yaml


class ScenarioError(ValueError):
    """Bad scenario input; ``str(e)`` is a one-line message for the user."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class EgoSpec(_Model):
    route: Union[str, list[str]] = Field(description="named route of the network or a list of edge ids")
    start_lane: int = Field(1, ge=0, description="lane index on the first route edge (0 = rightmost)")
    start_pos_m: float = Field(60.0, ge=0.0, description="[m] front-bumper position along the first edge")
    speed_mps: float = Field(10.0, ge=0.0, le=40.0, description="[m/s] initial speed")
    length_m: float = Field(4.8, gt=0.0)
    width_m: float = Field(1.9, gt=0.0)


class CarFollowing(_Model):
    """SUMO car-following parameters of a vehicle type (names as in SUMO's vType)."""

    model: Literal["Krauss", "IDM", "EIDM"] = "Krauss"
    accel: float = Field(2.6, gt=0.0, description="[m/s^2]")
    decel: float = Field(4.5, gt=0.0, description="[m/s^2] comfortable deceleration")
    emergencyDecel: float = Field(9.0, gt=0.0, description="[m/s^2]")
    sigma: float = Field(0.5, ge=0.0, le=1.0, description="driver imperfection")
    tau: float = Field(1.0, gt=0.0, description="[s] desired time headway")
    minGap: float = Field(2.5, ge=0.0, description="[m] standstill gap")
    speedFactor: float = Field(1.0, gt=0.0, description="multiplier of the lane speed limit")
    speedDev: float = Field(0.1, ge=0.0)
    actionStepLength: float | None = Field(None, gt=0.0, description="[s] reaction interval (EIDM)")


class LaneChange(_Model):
    """SUMO LC2013 lane-change parameters."""

    lcStrategic: float = 1.0
    lcCooperative: float = 1.0
    lcSpeedGain: float = 1.0
    lcKeepRight: float = 1.0
    lcAssertive: float = 1.0


class VehicleType(_Model):
    id: str
    probability: float = Field(1.0, gt=0.0, description="share in the mix (normalised)")
    length_m: float = Field(4.8, gt=0.0)
    width_m: float = Field(1.9, gt=0.0)
    vclass: Literal["passenger", "taxi", "bus", "delivery", "truck", "motorcycle"] = "passenger"
    car_following: CarFollowing = CarFollowing()
    lane_change: LaneChange = LaneChange()


class Flow(_Model):
    route: Union[str, list[str]] = Field(description="named route or list of edge ids")
    vehs_per_hour: float = Field(gt=0.0, le=4000.0)
    depart_lane: str = Field("best", description="SUMO departLane: best, random, free, or an index")
    depart_speed: str = Field("desired", description="SUMO departSpeed")
    stop_at: str | None = Field(None, description="parkingArea id (a hotel bay of the network) where each vehicle stops, then merges back")
    stop_duration_s: float = Field(30.0, gt=0.0, description="[s] dwell time at stop_at")


class Pedestrians(_Model):
    enabled: bool = True
    persons_per_hour: float = Field(200.0, ge=0.0, description="per pedestrian route of the network")


class Traffic(_Model):
    flows: list[Flow] = []
    vehicle_types: list[VehicleType] = [VehicleType(id="car")]
    pedestrians: Pedestrians = Pedestrians(enabled=False)


# ---- events: trigger x action ---------------------------------------------------------------
# An event fires its action once, the first step its trigger holds. Targets name the vehicle an
# action or trigger refers to: "lead" (the vehicle ahead of the ego in its lane at that moment)
# or the id of an earlier event whose action put an actor on the road (cut_in, spawn_vehicle,
# pull_out). Times are seconds after the ego enters.

class TimeTrigger(_Model):
    type: Literal["time"] = "time"
    at_s: float = Field(0.0, ge=0.0, description="[s] after the ego enters")


class GapTrigger(_Model):
    type: Literal["gap"] = "gap"
    gap_m: float = Field(gt=0.0, description="[m] ego front bumper to the target's rear, along the ego heading")
    target: str = Field("lead", description="lead or an event id")


class TTCTrigger(_Model):
    type: Literal["ttc"] = "ttc"
    ttc_s: float = Field(gt=0.0, description="[s] gap / closing speed to the target, while closing")
    target: str = Field("lead", description="lead or an event id")


class PositionTrigger(_Model):
    """The ego reaches a route position, or comes within ``radius_m`` of a point."""

    type: Literal["position"] = "position"
    route_s_m: float | None = Field(None, ge=0.0, description="[m] ego centre's arc length along its route")
    xy: tuple[float, float] | None = Field(None, description="[m] map point (network frame)")
    radius_m: float = Field(10.0, gt=0.0, description="[m] with xy")

    @model_validator(mode="after")
    def _one(self):
        if (self.route_s_m is None) == (self.xy is None):
            raise ValueError("give exactly one of route_s_m or xy")
        return self


class AfterTrigger(_Model):
    """Chains events: fires ``delay_s`` after another event's action started (or finished)."""

    type: Literal["after"] = "after"
    event: str = Field(description="id of an earlier event")
    when: Literal["start", "done"] = Field("start", description="the other action's start or its end")
    delay_s: float = Field(0.0, ge=0.0, description="[s]")


Trigger = Annotated[Union[TimeTrigger, GapTrigger, TTCTrigger, PositionTrigger, AfterTrigger],
                    Field(discriminator="type")]


class CutIn(_Model):
    """A vehicle appears in the adjacent lane and cuts in ahead of the ego.

    It holds ego speed + ``rel_speed_mps`` and starts its lane change when the gap it will have
    on arrival in the ego lane equals ``gap_m``.
    """

    type: Literal["cut_in"]
    side: Literal["left", "right"] = "left"
    gap_m: float = Field(8.0, gt=0.0, le=60.0, description="[m] gap ahead of the ego when the cutter is in the ego lane")
    rel_speed_mps: float = Field(-2.0, ge=-10.0, le=10.0, description="[m/s] cutter speed minus ego speed")
    lateral_duration_s: float = Field(2.0, ge=0.5, le=6.0, description="[s] time to cross into the ego lane")
    approach_s: float = Field(3.0, ge=0.0, description="[s] nominal time between appearing and starting the change")
    hold_s: float = Field(3.0, ge=0.0, description="[s] the cutter keeps its speed after the change, then drives freely")


class SpawnVehicle(_Model):
    """Put a vehicle on the ego's edge; it holds ``speed_mps`` until another action takes it
    (or ``hold_s`` ends), then drives as a reactive SUMO driver."""

    type: Literal["spawn_vehicle"]
    lane: Literal["ego", "left", "right"] = "ego"
    gap_m: float = Field(25.0, gt=0.0, description="[m] ahead of the ego front bumper to the vehicle's rear")
    speed_mps: float | None = Field(None, ge=0.0, description="[m/s] (default: the ego's speed)")
    hold_s: float | None = Field(None, ge=0.0, description="[s] (default: until another action takes it)")


class Brake(_Model):
    """The target brakes at ``decel_mps2`` to ``target_speed_mps``, holds ``hold_s``, then drives freely."""

    type: Literal["brake"]
    target: str = Field("lead", description="lead or an event id")
    decel_mps2: float = Field(6.0, gt=0.0, le=9.0, description="[m/s^2]")
    target_speed_mps: float = Field(0.0, ge=0.0)
    hold_s: float = Field(4.0, ge=0.0, description="[s] at the target speed")


class Stop(_Model):
    """The target stops in its lane (a double-parked vehicle, a breakdown) for ``duration_s``
    (default: for the rest of the run)."""

    type: Literal["stop"]
    target: str = Field("lead", description="lead or an event id")
    decel_mps2: float = Field(3.0, gt=0.0, le=9.0, description="[m/s^2]")
    duration_s: float | None = Field(None, ge=0.0, description="[s] stopped (default: for good)")


class PullOut(_Model):
    """A vehicle parked in a bay (placed there when the ego enters) pulls out into traffic."""

    type: Literal["pull_out"]
    bay: str = Field(description="parkingArea id of the network (network.yaml bays)")


class SpawnPedestrian(_Model):
    """A pedestrian starts walking a pedestrian route of the network (over a crosswalk)."""

    type: Literal["spawn_pedestrian"]
    route: str = Field(description="pedestrian route of network.yaml (pedestrian_routes)")
    speed_mps: float = Field(1.3, gt=0.0, le=4.0, description="[m/s] walking speed")
    count: int = Field(1, ge=1, le=20, description="pedestrians, 1 s apart")
    start_m: float = Field(5.0, ge=0.0, description="[m] before the crosswalk where they appear on the sidewalk")


class SwitchSignal(_Model):
    """Force the ego's approach of a signal to a state for ``duration_s``, then resume its program."""

    type: Literal["switch_signal"]
    tls: str = Field("next", description="traffic light id, or next (the next one on the ego's route)")
    state: Literal["red", "yellow", "green"] = "red"
    duration_s: float = Field(10.0, gt=0.0, description="[s] including the yellow")
    yellow_s: float = Field(3.0, ge=0.0, description="[s] of yellow first when switching green to red")


Action = Annotated[Union[CutIn, SpawnVehicle, Brake, Stop, PullOut, SpawnPedestrian, SwitchSignal],
                   Field(discriminator="type")]
ACTOR_ACTIONS = ("cut_in", "spawn_vehicle", "pull_out")  # actions that put an actor on the road


class Event(_Model):
    id: str | None = Field(None, description="name for targets and after-triggers (default e<index>)")
    trigger: Trigger = TimeTrigger()
    action: Action


class Takeover(_Model):
    """The safety-driver model (cosim/closed_loop/takeover.py, docs/takeover.md): each rule, its threshold.

    A threshold of 0 (or false) switches its rule off. On a takeover the expert drives the ego for
    ``recovery_s``, then the planner is re-engaged.
    """

    enabled: bool = True
    collision: bool = Field(True, description="the ego hits a road user ahead of it (at fault)")
    ttc_s: float = Field(1.0, ge=0.0, description="[s] constant-velocity TTC below this (the metrics' TTC)")
    min_gap_m: float = Field(1.0, ge=0.0, description="[m] bumper gap to the road user ahead below this while moving")
    max_offroad_m: float = Field(0.3, ge=0.0, description="[m] the ego box leaves the drivable area by more")
    max_route_deviation_m: float = Field(4.0, ge=0.0, description="[m] the ego centre strays this far from its route")
    red_light: bool = Field(True, description="the ego's front crosses a red stop line")
    crosswalk_yield: bool = Field(True, description="the ego enters a crosswalk where a pedestrian has priority (cosim/closed_loop/yielding.py)")
    crosswalk_gap_m: float = Field(10.0, gt=0.0, description="[m] a pedestrian walking toward the ego's conflict point from this close has priority (SUMO's jmCrossingGap)")
    crosswalk_margin_m: float = Field(1.0, ge=0.0, description="[m] conflict zone: the front bumper's extent along the crossing widened by this; a pedestrian in it has priority")
    crosswalk_creep_mps: float = Field(1.0, ge=0.0, description="[m/s] entering a crosswalk this slowly or slower is yielding")
    stall_s: float = Field(10.0, ge=0.0, description="[s] stopped this long while the way ahead is clear")
    stall_clear_m: float = Field(30.0, gt=0.0, description="[m] clear = no road user and no red/yellow stop line this close ahead")
    max_decel_mps2: float = Field(5.0, ge=0.0, description="[m/s^2] braking harder than this ...")
    hard_brake_s: float = Field(0.3, ge=0.0, description="[s] ... for at least this long")
    planner_timeout_ms: float = Field(1000.0, ge=0.0, description="[ms] a plan call slower than this (wall time: machine-dependent)")
    no_safe_proposal: bool = Field(True, description="the planner found no safe proposal (status safety_fallback)")
    planner_error: bool = Field(True, description="the planner raised or returned no plan")
    recovery_s: float = Field(5.0, gt=0.0, description="[s] the expert drives after a takeover")


class PlannerSpec(_Model):
    name: str = Field("idm", description="driveirl | idm | constant_speed | expert | module:Class")
    options: dict = {}
    replan_s: float = Field(0.1, gt=0.0, description="[s] planning period")


class Outputs(_Model):
    dir: str | None = None
    log: bool = True
    report: bool = Field(True, description="report.md and the self-contained report.html")
    replay: bool = Field(True, description="the interactive replay in report.html (the run's data embedded, a few hundred kB for a 30 s run)")
    figures: bool = Field(True, description="report.md's still figures (timeseries.png, topdown.png; matplotlib, most of "
                                            "a report's time): off, the report is its tables and the replay")
    expert_reference: bool = Field(True, description="also run the expert on the same seed for L2")


class Scenario(_Model):
    name: str
    network: str = Field(description="folder under networks/")
    duration_s: float = Field(gt=0.0, le=3600.0)
    step_s: float = Field(0.1, gt=0.0, le=1.0)
    seed: int = Field(0, ge=0, le=2**31 - 1, description="SUMO's --seed (a C int); variant v runs seed + v")
    warmup_s: float = Field(20.0, ge=0.0, description="[s] background traffic runs before the ego enters")
    ego: EgoSpec
    traffic: Traffic = Traffic()
    events: list[Event] = []
    takeover: Takeover = Takeover()
    planner: PlannerSpec = PlannerSpec()
    outputs: Outputs = Outputs()

    @field_validator("network")
    @classmethod
    def _shipped_network(cls, name: str) -> str:
        """One of the folders under networks/ by name (never a path that could leave it)."""
        from cosim.sumo.networks import list_networks

        known = list_networks()
        if name not in known:
            raise ValueError(f"unknown network {name!r} (expected one of {', '.join(known)}: a folder under networks/)")
        return name

    @model_validator(mode="after")
    def _replan_multiple(self):
        ratio = self.planner.replan_s / self.step_s
        if abs(ratio - round(ratio)) > 1e-6:
            raise ValueError("planner.replan_s must be a multiple of step_s")
        return self

    def event_ids(self) -> list[str]:
        return [e.id or f"e{i}" for i, e in enumerate(self.events)]

    @model_validator(mode="after")
    def _event_references(self):
        ids = self.event_ids()
        for i, (eid, ev) in enumerate(zip(ids, self.events)):
            if eid in ids[:i]:
                raise ValueError(f"events.{i}.id: '{eid}' is used twice")
            earlier = dict(zip(ids[:i], self.events[:i]))
            if isinstance(ev.trigger, AfterTrigger) and ev.trigger.event not in earlier:
                raise ValueError(f"events.{i}.trigger.event: '{ev.trigger.event}' is not an earlier event id")
            for where, obj in (("trigger", ev.trigger), ("action", ev.action)):
                target = getattr(obj, "target", "lead")
                if target != "lead" and (target not in earlier or earlier[target].action.type not in ACTOR_ACTIONS):
                    raise ValueError(f"events.{i}.{where}.target: expected lead or the id of an earlier "
                                     f"{'/'.join(ACTOR_ACTIONS)} event, got '{target}'")
        return self


# ---- suites (cosim/suite.py) --------------------------------------------------------------------
class SuitePlanner(_Model):
    name: str = Field(description="driveirl | idm | constant_speed | expert | module:Class")
    label: str | None = Field(None, description="name in the report (default: name); unique in the suite")
    options: dict = {}

    @property
    def key(self) -> str:
        return self.label or self.name


class SuiteFamily(_Model):
    scenario: str = Field(description="scenario file (relative to the suite file's folder or the working directory)")
    variants: int = Field(ge=1, le=100_000)
    overrides: dict = Field({}, description="merged into each variant (e.g. duration_s)")

    @property
    def family(self) -> str:
        return Path(self.scenario).stem


class Suite(_Model):
    name: str
    seed: int = Field(0, ge=0)
    planners: list[SuitePlanner] = Field(min_length=1)
    families: list[SuiteFamily] = Field(min_length=1)
    overrides: dict = Field({}, description="merged into every scenario, before the family's overrides")
    workers: int = Field(2, ge=1, le=512)
    run_timeout_s: float = Field(900.0, gt=0.0, description="[s] wall time of one run")
    keep_logs: bool = Field(True, description="keep each run's log.npz (the worst runs' reports are drawn from them)")
    worst_reports: int = Field(5, ge=0, description="full reports (with replay) for this many worst runs per planner")
    segments: bool = Field(False, description="also each run's segment L2 (cosim/segments.py: 15 s closed-loop "
                                              "segments every 15 s, each from the expert's state; at most 4 a run); costs more runs")

    @model_validator(mode="after")
    def _unique(self):
        keys = [p.key for p in self.planners]
        if len(set(keys)) != len(keys):
            raise ValueError("planners: labels must be unique (give 'label' to planners that share a name)")
        fams = [f.family for f in self.families]
        if len(set(fams)) != len(fams):
            raise ValueError("families: each scenario file once")
        return self


_DISCRIMINATOR_TAGS = {"time", "gap", "ttc", "position", "after", "cut_in", "spawn_vehicle", "brake", "stop",
                       "pull_out", "spawn_pedestrian", "switch_signal"}


# ---- recording configs (cosim/record.py) ---------------------------------------------------------
# The top level and the families are checked here; each run's merged scenario is validated as a
# Scenario when the run is built. Values that may be distributions (cosim/scenarios/variation.py) are Any.
class RecordFamily(_Model):
    name: str
    runs: int = Field(1, ge=0, le=100_000)
    density: Any = Field(None, description="multiplies every flow (default: the config's)")
    duration_s: Any = None
    ego: dict = {}
    events: list = []
    extra_flows: list[dict] = []
    pedestrians_per_hour: Any = None


class RecordConfig(_Model):
    seed: int = Field(0, ge=0)
    stride_s: float = Field(0.5, gt=0.0, description="[s] window stride of the index's counts")
    workers: int = Field(2, ge=1, le=512)
    out: str | None = None
    density: Any = 1.0
    bay_stop_s: tuple[float, float] = Field((20.0, 60.0), description="[s] uniform dwell range at the hotel bays")
    base: dict
    families: list[RecordFamily] = Field(min_length=1)

    @model_validator(mode="after")
    def _bay_range(self):
        lo, hi = self.bay_stop_s
        if not 0.0 <= lo <= hi:
            raise ValueError(f"bay_stop_s: expected [lo, hi] with 0 <= lo <= hi, got [{lo}, {hi}]")
        return self


def format_validation_error(path: Path, err: ValidationError) -> str:
    """One line: the file, the field and what was expected. An unknown key comes first (a
    misspelt required key is also a missing one: the misspelling is the news), with the closest
    known key of that mapping when there is one."""
    errors = err.errors()
    extras = [e for e in errors if e["type"] == "extra_forbidden"]
    e = extras[0] if extras else errors[0]
    model = _root_models().get(err.title)
    shown, _ = _walk(model, e["loc"])
    loc = ".".join(shown)
    msg = e["msg"]
    explained = 0  # errors the unknown key accounts for (its correct spelling is missing)
    if e["type"] == "value_error" and msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
        head, sep, rest = msg.partition(": ")
        if sep and " " not in head:  # a model validator's "path: problem"
            loc = ".".join(p for p in (loc, head) if p)
            msg = rest
    if e["type"] == "extra_forbidden":
        _, known = _walk(model, e["loc"][:-1])
        close = difflib.get_close_matches(str(e["loc"][-1]), known, n=1)
        if close:
            msg = f"unknown key, did you mean '{close[0]}'?"
            explained = sum(o["type"] == "missing" and tuple(o["loc"]) == (*e["loc"][:-1], close[0]) for o in errors)
        else:
            msg = f"unknown key (expected one of {', '.join(known)})" if known else "unknown key"
    elif e["type"] == "missing":
        msg = "required field is missing"
    more = len(errors) - 1 - explained
    extra = f" (and {more} more)" if more else ""
    return f"{path}: field '{loc or '<root>'}': {msg}{extra}"


def _root_models() -> dict[str, type[BaseModel]]:
    """The file-level models by name (a ValidationError's ``title``)."""
    return {m.__name__: m for m in (Scenario, Suite, RecordConfig)}


def _walk(model: type[BaseModel] | None, loc: tuple) -> tuple[list[str], list[str]]:
    """Follow an error location through ``model``'s field types: (the location as the user
    wrote it, without discriminator tags and validator names; the keys the mapping at its end
    may hold, [] where that cannot be told)."""
    if model is None:
        return [str(p) for p in loc if p not in _DISCRIMINATOR_TAGS], []
    cands: list = [model]
    shown = []
    for part in loc:
        if isinstance(part, str) and part.startswith("function-"):
            continue  # a validator's name, not a key
        nxt, is_key, members = [], False, [u for tp in cands for u in _members(tp)]
        for t in members:
            if isinstance(part, int) and get_origin(t) in (list, tuple):
                nxt += [a for a in get_args(t) if a is not Ellipsis][:1]
                is_key = True
            elif isinstance(t, type) and issubclass(t, BaseModel):
                if part in t.model_fields:
                    nxt.append(t.model_fields[part].annotation)
                    is_key = True
                elif "type" in t.model_fields and part in get_args(t.model_fields["type"].annotation):
                    nxt.append(t)  # a discriminated union's tag: the same mapping, this member
        if not nxt and isinstance(part, str) and len(members) > 1:
            continue  # the name of a plain union's member ('str' of str | list[str])
        if is_key or not nxt:  # not a tag (an unknown key, or a place the types do not say)
            shown.append(str(part))
        cands = nxt
    keys = {k for tp in cands for u in _members(tp) if isinstance(u, type) and issubclass(u, BaseModel)
            for k in u.model_fields}
    return shown, sorted(keys)


def _members(tp) -> list:
    """The alternatives of a Union / Optional / Annotated type, else [tp]."""
    if get_origin(tp) is Annotated:
        return _members(get_args(tp)[0])
    if get_origin(tp) in (Union, types.UnionType):
        return [m for a in get_args(tp) for m in _members(a)]
    return [tp]


def parse_scenario(data: dict, source: str | Path = "<scenario>") -> Scenario:
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a mapping at the top level, got {type(data).__name__}")
    try:
        return Scenario.model_validate(data)
    except ValidationError as err:
        raise ScenarioError(format_validation_error(Path(source), err)) from None


def load_scenario(path: str | Path, overrides: dict | None = None, variant: int | None = None,
                  suite_seed: int = 0) -> Scenario:
    """Read and validate a scenario YAML.

    Randomizable parameters (cosim/scenarios/variation.py) take their defaults, or with ``variant`` the
    draws of that variant (seeded by the scenario name, ``suite_seed`` and ``variant``; a
    constant ``seed`` becomes seed + variant so that SUMO's randomness varies too).
    ``overrides`` are merged into the top level last.
    """
    path = Path(path)
    data = read_yaml(path, ScenarioError)
    if isinstance(data, dict):
        try:
            if variant is None:
                data = resolve(data)
            else:
                data = resolve(data, variant_rng(str(data.get("name", path.stem)), variant, suite_seed))
                if isinstance(data.get("seed", 0), int):
                    data["seed"] = data.get("seed", 0) + int(variant)
        except VariationError as err:
            raise ScenarioError(f"{path}: {err}") from None
        if overrides:
            data = deep_merge(data, overrides)
    return parse_scenario(data, path)


def deep_merge(base: dict, over: dict) -> dict:
    """``base`` with ``over`` merged in, nested mappings key by key."""
    out = dict(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out
