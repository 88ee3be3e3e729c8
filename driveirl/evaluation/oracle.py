"""The "Expert projection" planner of the paper's appendix A.1, in closed loop.

DriveIRL's own pipeline (proposals, prediction, safety filter) with the learned score replaced
by an oracle: each replan picks the safe proposal with the least average L2 to the expert's
recorded future from the same time on (the expert run of the same scenario and seed). It bounds
what any scorer could reach with this trajectory set - the "ceiling" the paper compares its
model against. The harness hands over the reference through :meth:`set_reference` (planners
without it never see the expert run).
"""
from __future__ import annotations

import numpy as np

from driveirl.api import PlannerInput, PlanResult
from driveirl.planning.planner import DriveIRLPlanner
from driveirl.planning.proposals import ProposalSet


def reference_at(t_ref: np.ndarray, xy_ref: np.ndarray, times: np.ndarray) -> np.ndarray:
    """(T, 2) reference positions at ``times`` [s], linear in time, held at both ends."""
    return np.stack([np.interp(times, t_ref, xy_ref[:, 0]), np.interp(times, t_ref, xy_ref[:, 1])], -1)


class ExpertProjectionPlanner(DriveIRLPlanner):
    name = "expert_projection"

    def __init__(self, safety_filter: bool = True, **kw):
        from driveirl.planning.features import FeatureConfig

        # the oracle reads no feature: compute only the cheapest one
        kw.setdefault("feature_cfg", FeatureConfig(enabled=("speed_limit",)))
        super().__init__(safety_filter=safety_filter, scorer=self._oracle_score, **kw)
        self._ref: tuple[np.ndarray, np.ndarray] | None = None
        self._now = 0.0

    def set_reference(self, t: np.ndarray, xy: np.ndarray) -> None:
        """The expert's run: times [s] (the run's clock) and box-centre positions (T, 2) [m]."""
        t = np.asarray(t, float)
        if t.ndim != 1 or len(t) < 2 or np.any(np.diff(t) <= 0):
            raise ValueError("the reference needs increasing times")
        self._ref = (t, np.asarray(xy, float).reshape(len(t), 2))

    def _oracle_score(self, feats: dict, proposals: ProposalSet) -> np.ndarray:
        ref = reference_at(*self._ref, self._now + proposals.t)  # (T, 2)
        return -np.linalg.norm(proposals.xy - ref[None], axis=-1).mean(axis=1)

    def plan(self, inp: PlannerInput) -> PlanResult:
        if self._ref is None:
            raise RuntimeError("expert_projection needs the expert run of the scenario (set_reference); "
                               "the harness gives it when the run has an expert reference")
        self._now = float(inp.t)
        return super().plan(inp)
