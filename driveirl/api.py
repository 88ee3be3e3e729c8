"""The contract between the harness and any planner.

SI units throughout, a planar map frame (x east, y north) [m], yaw [rad] counter-clockwise
from +x, positions at the centre of the vehicle's bounding box. The harness converts SUMO's
front-bumper positions and compass angles before anything here sees them.

Arrays of road users are padded to a fixed capacity with a ``valid`` mask (Waymax style) so
that planners can vectorise over proposals x time x agents without ragged shapes.
"""
from __future__ import annotations

import enum
import dataclasses
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np


class AgentKind(enum.IntEnum):
    VEHICLE = 0
    PEDESTRIAN = 1
    CYCLIST = 2


@dataclass(frozen=True)
class EgoState:
    """The ego's dynamic state at time ``t``."""

    t: float  # [s] simulation time
    x: float  # [m] box centre
    y: float  # [m] box centre
    yaw: float  # [rad]
    v: float  # [m/s] longitudinal speed, >= 0
    a: float  # [m/s^2] longitudinal acceleration
    steering: float  # [rad] front-wheel steering angle
    length: float = 4.8  # [m]
    width: float = 1.9  # [m]


@dataclass(frozen=True)
class Agents:
    """Other road users at one instant, padded to a fixed capacity N."""

    ids: tuple[str, ...]  # (N,) '' where invalid
    kind: np.ndarray  # (N,) int8, AgentKind values
    xy: np.ndarray  # (N, 2) [m] box centre
    yaw: np.ndarray  # (N,) [rad]
    v: np.ndarray  # (N,) [m/s] speed along yaw
    a: np.ndarray  # (N,) [m/s^2] longitudinal acceleration
    length: np.ndarray  # (N,) [m]
    width: np.ndarray  # (N,) [m]
    lane: np.ndarray  # (N,) int32 index into MapContext.lanes, -1 when not on a mapped lane
    lane_s: np.ndarray  # (N,) [m] arc position of the box centre along that lane's centerline
    valid: np.ndarray  # (N,) bool

    @property
    def capacity(self) -> int:
        return int(self.valid.shape[0])

    @staticmethod
    def empty(capacity: int = 0) -> "Agents":
        n = capacity
        return Agents(
            ids=("",) * n,
            kind=np.zeros(n, np.int8),
            xy=np.zeros((n, 2)),
            yaw=np.zeros(n),
            v=np.zeros(n),
            a=np.zeros(n),
            length=np.zeros(n),
            width=np.zeros(n),
            lane=np.full(n, -1, np.int32),
            lane_s=np.zeros(n),
            valid=np.zeros(n, bool),
        )


@dataclass(frozen=True)
class Lane:
    """One drivable lane (junction-internal lanes included), as a centerline polyline."""

    id: str
    centerline: np.ndarray  # (K, 2) [m]
    width: float  # [m]
    speed_limit: float  # [m/s]
    left: str | None = None  # neighbouring lane to the left, same direction
    right: str | None = None
    successors: tuple[str, ...] = ()
    is_junction: bool = False


@dataclass(frozen=True)
class Signal:
    """A traffic-light controlled stop line ahead of the ego, with its current state."""

    tls_id: str  # traffic-light (controller) id
    stop_xy: np.ndarray  # (2,) [m] centre of the stop line
    state: str  # 'r' (also red-yellow and stop-then-go), 'y' or 'g' (also signal off)
    route_s: float = float("nan")  # [m] arc position on the ego route, nan when not on it
    yaw: float = float("nan")  # [rad] direction of travel across the stop line


@dataclass(frozen=True)
class MapContext:
    """The map around the ego: lanes, crosswalks and the current signal states."""

    lanes: tuple[Lane, ...]
    crosswalks: tuple[np.ndarray, ...] = ()  # polygons (K, 2) [m]
    signals: tuple[Signal, ...] = ()
    lane_index: dict[str, int] = field(default_factory=dict)  # lane id -> index in lanes

    def lane(self, lane_id: str) -> Lane:
        return self.lanes[self.lane_index[lane_id]]


@dataclass(frozen=True)
class Route:
    """The lanes the ego must follow and their joined centerline."""

    lane_ids: tuple[str, ...]
    centerline: np.ndarray  # (M, 2) [m], densely resampled (<= 1 m spacing)
    s: np.ndarray  # (M,) [m] arc length along the centerline, s[0] = 0
    speed_limit: np.ndarray  # (M,) [m/s] at each vertex


@dataclass(frozen=True)
class PlannerInput:
    """Everything a planner sees at one planning step."""

    step: int
    t: float  # [s]
    ego: EgoState
    agents: Agents
    map: MapContext
    route: Route
    ego_history: tuple[EgoState, ...] = ()  # past ego states, oldest first, history_of(planner) s, excl. current
    agents_history: tuple[Agents, ...] = ()  # matching past agents


@dataclass(frozen=True)
class Trajectory:
    """Planned ego states at a fixed step; index 0 is the current state."""

    t: np.ndarray  # (T,) [s] absolute simulation time
    x: np.ndarray  # (T,) [m]
    y: np.ndarray  # (T,) [m]
    yaw: np.ndarray  # (T,) [rad]
    v: np.ndarray  # (T,) [m/s]
    a: np.ndarray  # (T,) [m/s^2]

    @property
    def dt(self) -> float:
        return float(self.t[1] - self.t[0]) if len(self.t) > 1 else 0.0


class PlanStatus(str, enum.Enum):
    NOMINAL = "nominal"
    SAFETY_FALLBACK = "safety_fallback"  # no proposal passed the filter; a fallback was chosen
    NO_SAFE_PROPOSAL = "no_safe_proposal"  # nothing safe and no fallback possible


@dataclass(frozen=True)
class PlanResult:
    """A plan and, for planners that rank proposals, what they ranked (for plots)."""

    trajectory: Trajectory
    status: PlanStatus = PlanStatus.NOMINAL
    proposals_xy: np.ndarray | None = None  # (P, T, 2) [m]
    safe_mask: np.ndarray | None = None  # (P,) bool
    scores: np.ndarray | None = None  # (P,) reward, -inf for filtered proposals
    chosen: int = -1  # index into proposals, -1 when not applicable
    timing_ms: dict[str, float] = field(default_factory=dict)  # stage -> wall time [ms]
    info: dict[str, object] = field(default_factory=dict)


class PlannerConfigError(ValueError):
    """A planner cannot be built from its options or files (e.g. a checkpoint that is not one);
    the message is one line naming the option or file. Raised by constructors, so the harness
    reports it before any simulation."""


def as_config(cls, value, name: str):
    """``value`` as a ``cls`` config: None (the defaults), an instance, or a mapping of its fields
    (planner options read from JSON / YAML, e.g. ``{"safety_cfg": {"brake_decel": 3.5}}``);
    ``TypeError`` naming the option and the unknown fields otherwise."""
    if value is None:
        return cls()
    if isinstance(value, cls):
        return value
    if not isinstance(value, dict):
        raise TypeError(f"{name} must be a mapping of {cls.__name__} fields, got {type(value).__name__}")
    unknown = sorted(set(value) - {f.name for f in dataclasses.fields(cls)})
    if unknown:
        raise TypeError(f"{name}: unknown {cls.__name__} fields {unknown}")
    return cls(**value)


DEFAULT_HISTORY_S = 1.0  # [s] of past ego states and agents a planner gets unless it asks for more


def history_of(planner) -> float:
    """[s] of past a planner's inputs carry: its optional ``history_s`` attribute, at least
    ``DEFAULT_HISTORY_S`` (None, the expert driving: the default)."""
    return max(float(getattr(planner, "history_s", DEFAULT_HISTORY_S)), DEFAULT_HISTORY_S)


@runtime_checkable
class Planner(Protocol):
    """What the harness calls. ``reset`` once per run, ``plan`` at every planning step. A planner
    that reads more than ``DEFAULT_HISTORY_S`` of the past says so in a ``history_s`` attribute."""

    name: str

    def reset(self, map: MapContext, route: Route) -> None: ...

    def plan(self, inp: PlannerInput) -> PlanResult: ...
