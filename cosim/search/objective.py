"""What a search minimizes, and what counts as a failure, from one run's record.

A **failure** is a run with a takeover (any reason, the takeover monitor's: docs/takeover.md) or
an at-fault collision of the planner (metrics ``collision``; with the monitor on, a collision is
also a takeover). Its reason is the first takeover's reason, else ``collision``.

The objective is a continuous **robustness margin** (small = close to failing), so the sampler
has a slope to follow before the first failure is found. Each margin is clipped to its range
[lo, hi] (``MARGINS``):

- ``min_ttc``: the run's min TTC [s] (metrics ``min_ttc_s``, the planner's steps; no event
  within the horizon -> the 3 s TTC horizon);
- ``min_gap``: the min bumper gap to the lead [m] (``min_gap_m``; no lead -> 100 m, the closed
  loop's sensing radius);
- ``max_decel``: minus the peak deceleration [m/s^2] (``-comfort_min_lon_accel``'s negation:
  the harder the planner brakes, the lower), in [-20, 0];
- ``nuplan``: the nuPlan closed-loop score in [0, 1];
- ``takeover``: 0 for a failure, else the min TTC [s] as ``min_ttc``.

A failure's value is its margin minus (hi - lo + 1): below lo, so below every non-failure's
value, with the failures still ordered by their margin. A record without metrics (the run
raised, or its worker died) has no value: it is told to the sampler as a failed trial and is
not a failure of the planner.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.metrics import TTC_HORIZON_S

GAP_CAP_M = 100.0  # [m] cosim.sumo.backend.SENSE_RADIUS_M: a lead farther away is not seen
DECEL_CAP_MPS2 = 20.0  # [m/s^2] far beyond any vehicle's braking
MARGINS = {  # objective -> (lo, hi) of its margin
    "min_ttc": (0.0, TTC_HORIZON_S),
    "min_gap": (0.0, GAP_CAP_M),
    "max_decel": (-DECEL_CAP_MPS2, 0.0),
    "nuplan": (0.0, 1.0),
    "takeover": (0.0, TTC_HORIZON_S),
}
OBJECTIVES = tuple(MARGINS)


@dataclass(frozen=True)
class Outcome:
    """One trial's result for the sampler: ``value`` (None: nothing to tell), its margin, and
    whether (and why) the planner failed."""

    value: float | None
    margin: float | None
    failed: bool
    reason: str | None


def failure(metrics: dict, takeovers: list[dict]) -> str | None:
    """The failure reason of a run (first takeover's reason, else ``collision`` for an at-fault
    collision), or None when it did not fail."""
    if takeovers:
        return str(takeovers[0].get("reason", "takeover"))
    if metrics.get("collision"):
        return "collision"
    return None


def _clip(x, lo: float, hi: float, missing: float) -> float:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        x = missing
    return float(min(max(float(x), lo), hi))


def margin(objective: str, metrics: dict, failed: bool) -> float:
    """The objective's margin of a run's metrics, clipped to ``MARGINS[objective]``."""
    lo, hi = MARGINS[objective]
    if objective == "min_ttc":
        return _clip(metrics.get("min_ttc_s"), lo, hi, hi)
    if objective == "min_gap":
        return _clip(metrics.get("min_gap_m"), lo, hi, hi)
    if objective == "max_decel":
        peak = -_clip(metrics.get("comfort_min_lon_accel"), -DECEL_CAP_MPS2, DECEL_CAP_MPS2, 0.0)
        return _clip(-max(peak, 0.0), lo, hi, hi)
    if objective == "nuplan":
        return _clip(metrics.get("nuplan_score"), lo, hi, lo)
    if objective == "takeover":
        return lo if failed else _clip(metrics.get("min_ttc_s"), lo, hi, hi)
    raise ValueError(f"unknown objective {objective!r} (expected one of {', '.join(OBJECTIVES)})")


def evaluate(objective: str, record: dict) -> Outcome:
    """The outcome of a suite-style run record (``metrics``, ``takeovers``)."""
    metrics = record.get("metrics")
    if not isinstance(metrics, dict):
        return Outcome(None, None, False, None)
    reason = failure(metrics, record.get("takeovers") or [])
    failed = reason is not None
    m = margin(objective, metrics, failed)
    lo, hi = MARGINS[objective]
    value = m - (hi - lo + 1.0) if failed else m
    return Outcome(round(value, 6), round(m, 6), failed, reason)
