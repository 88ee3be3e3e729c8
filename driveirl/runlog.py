"""The per-step record of one closed-loop drive: what metrics, reports and demonstrations are
computed from. Pure numpy (no SUMO), so the planner library can read what the harness wrote.

One row per simulation step (``dt``), arrays padded over agents with a validity mask. Stored as
one compressed ``log.npz``; ``RunLog.load`` reads it back exactly.
"""
from __future__ import annotations

from dataclasses import MISSING, dataclass, field, fields
from pathlib import Path

import numpy as np

LOG_VERSION = 2  # bump when fields change meaning: cached logs of other versions are not reused
# (fields added with a default are backward compatible: older files load with the default)
PLAN_T_S = 0.1  # [s] time resolution of the logged plan (plan_xy: 8 s, 81 points)
PROPOSAL_T_S = 1.0  # [s] time resolution of the logged proposals (0, 1, .. 8 s)

# ego_mode values
MODE_PLANNER = 0  # the planner under test drives
MODE_EXPERT = 1  # SUMO's expert driver drives (expert runs, takeover recovery)


@dataclass(frozen=True)
class RunLog:
    dt: float  # [s] simulation step
    t: np.ndarray  # (T,) [s]
    ego_xy: np.ndarray  # (T, 2) [m] box centre
    ego_yaw: np.ndarray  # (T,) [rad]
    ego_v: np.ndarray  # (T,) [m/s]
    ego_a: np.ndarray  # (T,) [m/s^2] longitudinal
    ego_steer: np.ndarray  # (T,) [rad]
    ego_mode: np.ndarray  # (T,) int8, MODE_*
    ego_length: float  # [m]
    ego_width: float  # [m]
    offroad_m: np.ndarray  # (T,) [m] how far the worst ego box corner lies outside the drivable area (0 inside)
    speed_limit: np.ndarray  # (T,) [m/s] of the lane under the ego
    agents_uid: np.ndarray  # (T, N) int32 index into agent_names, -1 invalid
    agents_kind: np.ndarray  # (T, N) int8 AgentKind
    agents_xy: np.ndarray  # (T, N, 2) [m] box centre
    agents_yaw: np.ndarray  # (T, N) [rad]
    agents_v: np.ndarray  # (T, N) [m/s]
    agents_length: np.ndarray  # (T, N) [m]
    agents_width: np.ndarray  # (T, N) [m]
    agents_valid: np.ndarray  # (T, N) bool
    agents_a: np.ndarray  # (T, N) [m/s^2] longitudinal acceleration
    agents_lane: np.ndarray  # (T, N) int32 index into the network's MapContext.lanes, -1 off lane
    agents_lane_s: np.ndarray  # (T, N) [m] box-centre arc position along that lane
    agent_names: np.ndarray  # (U,) str, SUMO ids
    signal_route_s: np.ndarray  # (T, S) [m] route arc position of the next stop lines, nan-padded
    signal_state: np.ndarray  # (T, S) str 'r' | 'y' | 'g', '' padding
    signal_tls: np.ndarray  # (T, S) str traffic-light ids, '' padding
    network: str  # network folder name (the map the lane indices refer to)
    route_xy: np.ndarray  # (M, 2) [m] route centerline
    route_s: np.ndarray  # (M,) [m]
    route_speed_limit: np.ndarray  # (M,) [m/s]
    route_lane_ids: np.ndarray  # (L,) str lane chain of the route
    plan_xy: np.ndarray  # (T, H, 2) [m] the plan made at this step (nan rows on non-planning steps)
    plan_ms: np.ndarray  # (T,) [ms] planner wall time, nan on non-planning steps
    plan_status: np.ndarray  # (T,) str, '' on non-planning steps
    # every proposal of some planning steps (for replays), planners that rank proposals only
    proposal_step: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))  # (K,) log step index
    proposals_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 0, 2), np.float32))  # (K, P, H1, 2) [m], nan-padded, PROPOSAL_T_S apart
    proposals_safe: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), bool))  # (K, P) passed the safety filter
    proposals_chosen: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))  # (K,) index of the chosen one, -1 none

    @property
    def n_steps(self) -> int:
        return int(self.t.shape[0])

    def save(self, path: str | Path) -> None:
        arrays = {f.name: np.asarray(getattr(self, f.name)) for f in fields(self)}
        np.savez_compressed(path, **arrays)

    @staticmethod
    def load(path: str | Path) -> "RunLog":
        with np.load(path, allow_pickle=False) as z:
            kw = {}
            for f in fields(RunLog):
                if f.name not in z.files and f.default_factory is not MISSING:
                    continue  # an optional field this older file lacks
                v = z[f.name]
                if f.name in ("dt", "ego_length", "ego_width"):
                    v = float(v)
                elif f.name == "network":
                    v = str(v)
                kw[f.name] = v
        return RunLog(**kw)
