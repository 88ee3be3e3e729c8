"""Array bundles shared by the planning stages: ego proposals and predicted road users.

Both live on the same relative time grid ``t`` (T,) [s], t[0] = 0 = now, fixed step.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ProposalSet:
    """P candidate ego trajectories, box centre, on a common time grid."""

    t: np.ndarray  # (T,) [s] relative, t[0] = 0
    xy: np.ndarray  # (P, T, 2) [m]
    yaw: np.ndarray  # (P, T) [rad]
    v: np.ndarray  # (P, T) [m/s]
    a: np.ndarray  # (P, T) [m/s^2] longitudinal
    s: np.ndarray  # (P, T) [m] distance travelled along the proposal's own path
    accel: np.ndarray  # (P,) [m/s^2] the profile's commanded constant acceleration
    radius: np.ndarray  # (P,) [m] Dubins turning radius used to rejoin the route (inf: already on it)

    @property
    def n(self) -> int:
        return int(self.xy.shape[0])


@dataclass(frozen=True)
class PredictedAgents:
    """Forecast of N road users (padded, ``valid`` mask) on the proposals' time grid."""

    t: np.ndarray  # (T,) [s] relative
    xy: np.ndarray  # (N, T, 2) [m] box centre
    yaw: np.ndarray  # (N, T) [rad]
    v: np.ndarray  # (N, T) [m/s]
    length: np.ndarray  # (N,) [m]
    width: np.ndarray  # (N,) [m]
    kind: np.ndarray  # (N,) int8 AgentKind
    valid: np.ndarray  # (N,) bool
