"""Typed schema of scenario YAML files (pydantic at the file boundary, unknown keys rejected).

``load_scenario(path)`` returns a validated ``Scenario`` or raises ``ScenarioError`` whose
message is one line naming the file, the field and what was expected.
"""
from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal, Union

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator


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


class TimeTrigger(_Model):
    at_s: float = Field(ge=0.0, description="[s] after the ego enters")


class GapTrigger(_Model):
    gap_m: float = Field(gt=0.0, description="[m] ego front to the actor's rear, along the lane")


class CutIn(_Model):
    """A vehicle in the adjacent lane cuts in ahead of the ego.

    It is spawned beside/ahead of the ego, holds ego speed + ``rel_speed_mps`` and starts its
    lane change when the gap it will have on arrival in the ego lane equals ``gap_m``.
    """

    type: Literal["cut_in"]
    side: Literal["left", "right"] = "left"
    gap_m: float = Field(8.0, gt=0.0, le=60.0, description="[m] gap ahead of the ego when the cutter is in the ego lane")
    rel_speed_mps: float = Field(-2.0, ge=-10.0, le=10.0, description="[m/s] cutter speed minus ego speed")
    lateral_duration_s: float = Field(2.0, ge=0.5, le=6.0, description="[s] time to cross into the ego lane")
    start_s: float = Field(2.0, ge=0.0, description="[s] after ego entry the cutter appears")
    approach_s: float = Field(3.0, ge=0.0, description="[s] nominal time between appearing and starting the change")
    hold_s: float = Field(3.0, ge=0.0, description="[s] the cutter keeps its speed after the change, then drives freely")


class HardBrake(_Model):
    """The vehicle ahead of the ego brakes hard (to a stop, or to ``target_speed_mps``)."""

    type: Literal["hard_brake"]
    decel_mps2: float = Field(6.0, gt=0.0, le=9.0, description="[m/s^2]")
    trigger: Union[TimeTrigger, GapTrigger] = TimeTrigger(at_s=8.0)
    lead_gap_m: float = Field(25.0, gt=0.0, description="[m] a lead is spawned this far ahead of the ego at entry")
    lead_speed_mps: float | None = Field(None, ge=0.0, description="[m/s] lead cruise speed (default: ego's initial speed)")
    target_speed_mps: float = Field(0.0, ge=0.0)
    hold_s: float = Field(4.0, ge=0.0, description="[s] stays at the target speed, then drives freely")


Event = Annotated[Union[CutIn, HardBrake], Field(discriminator="type")]


class PlannerSpec(_Model):
    name: str = Field("idm", description="driveirl | idm | constant_speed | expert | module:Class")
    options: dict = {}
    replan_s: float = Field(0.1, gt=0.0, description="[s] planning period")


class Outputs(_Model):
    dir: str | None = None
    log: bool = True
    report: bool = True
    expert_reference: bool = Field(True, description="also run the expert on the same seed for L2")


class Scenario(_Model):
    name: str
    network: str = Field(description="folder under networks/")
    duration_s: float = Field(gt=0.0, le=3600.0)
    step_s: float = Field(0.1, gt=0.0, le=1.0)
    seed: int = Field(0, ge=0)
    warmup_s: float = Field(20.0, ge=0.0, description="[s] background traffic runs before the ego enters")
    ego: EgoSpec
    traffic: Traffic = Traffic()
    events: list[Event] = []
    planner: PlannerSpec = PlannerSpec()
    outputs: Outputs = Outputs()

    @model_validator(mode="after")
    def _replan_multiple(self):
        ratio = self.planner.replan_s / self.step_s
        if abs(ratio - round(ratio)) > 1e-6:
            raise ValueError("planner.replan_s must be a multiple of step_s")
        return self


def _format_error(path: Path, err: ValidationError) -> str:
    e = err.errors()[0]
    loc = ".".join(str(p) for p in e["loc"] if not isinstance(p, str) or p not in ("cut_in", "hard_brake"))
    msg = e["msg"]
    if e["type"] == "extra_forbidden":
        msg = "unknown key"
    elif e["type"] == "missing":
        msg = "required field is missing"
    extra = f" (and {len(err.errors()) - 1} more)" if len(err.errors()) > 1 else ""
    return f"{path}: field '{loc or '<root>'}': {msg}{extra}"


def parse_scenario(data: dict, source: str | Path = "<scenario>") -> Scenario:
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a mapping at the top level, got {type(data).__name__}")
    try:
        return Scenario.model_validate(data)
    except ValidationError as err:
        raise ScenarioError(_format_error(Path(source), err)) from None


def load_scenario(path: str | Path, overrides: dict | None = None) -> Scenario:
    """Read and validate a scenario YAML; ``overrides`` are merged into the top level first."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{path}: file not found") from None
    except yaml.YAMLError as err:
        raise ScenarioError(f"{path}: not valid YAML: {str(err).splitlines()[0]}") from None
    if isinstance(data, dict) and overrides:
        data = _deep_merge(data, overrides)
    return parse_scenario(data, path)


def _deep_merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out
