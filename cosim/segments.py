"""Segment L2 (issue 23 item 4): nuPlan's closed-loop L2, which drift cannot dominate.

A run's ``l2_yaw_m`` averages the whole run, so once the ego falls behind the expert it stays
behind. Here the run is cut into closed-loop *segments*: segment i re-runs the same scenario and
seed with SUMO's expert driving the ego until t0 = i * spacing (the world is then exactly the
expert run's at t0: everything is deterministic), engages the planner at t0 as after a takeover's
recovery (with the planner's 1 s of history filled from the expert's states) and stops at
t0 + length. Starts t0 = 0, spacing, 2 spacing, ... while t0 + length <= the scenario's duration
(and the expert run's: one that reached its route's end earlier has fewer, perhaps none); with
``max_segments``, that many of them evenly spread (suites: SUITE_SEGMENTS).

segment's L2 = the mean of l2_with_yaw (and l2) over the segment's steps t0 < t < t0 + length
that the planner drove (:func:`cosim.metrics.own_steps`, the rule of the whole-run L2: a
takeover's recovery is not the planner's), against the expert run at the same times;
segment L2 = the mean over the segments that have such a step, each segment weighing the same.

Cost: segment i simulates the warm-up and t0 + length seconds, all but the last length of them
SUMO alone: cut_in (30 s, 40 s warm-up) is 2 segments, 125 s of simulation against its run's 70 s.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from cosim.metrics import l2, l2_with_yaw, own_steps
from cosim.scenarios.schema import Scenario
from driveirl.runlog import RunLog

SEGMENT_S = 15.0  # [s] nuPlan's closed-loop segment length
SEGMENT_SPACING_S = 15.0  # [s] between segment starts (back to back)
_EPS_S = 1e-6  # [s]


class SegmentError(ValueError):
    """Segment options the scenario cannot meet; ``str(e)`` is one line."""


@dataclass(frozen=True)
class SegmentOptions:
    length_s: float = SEGMENT_S  # [s] a segment's closed-loop length
    spacing_s: float = SEGMENT_SPACING_S  # [s] between consecutive starts
    # the expert as the planner: False scores the expert run's own steps (0 by definition, as its
    # whole-run L2) instead of re-running every segment (a determinism check, not a figure)
    simulate_expert: bool = True
    # at most this many segments, evenly spread over the starts (first and last kept); None: all.
    # Segment i costs the warm-up + t0 + length of simulation, so a long run's full set grows
    # with the square of its length (the 550 s strip_route: 36 segments)
    max_segments: int | None = None


@dataclass(frozen=True)
class SegmentScore:
    t0_s: float  # [s] the planner engaged here
    scored_steps: int  # steps in the segment the planner drove (the L2's steps)
    l2_yaw_m: float | None  # [m + 2.5 m/rad] mean over those steps; None without one
    l2_m: float | None  # [m]
    takeovers: int = 0
    end_reason: str = "duration"


# a suite with segments: true: at most 4 segments a run (bounds a long run's cost); its expert
# row scores its own run instead of re-running every segment
SUITE_SEGMENTS = SegmentOptions(simulate_expert=False, max_segments=4)


def segment_starts(duration_s: float, opts: SegmentOptions) -> list[float]:
    """t0 = 0, spacing, ... while t0 + length <= duration_s [s]; SegmentError when none fits."""
    if not (opts.length_s > 0 and opts.spacing_s > 0):
        raise SegmentError(f"segment length and spacing must be > 0 s (got {opts.length_s} and {opts.spacing_s})")
    if opts.length_s > duration_s + _EPS_S:
        raise SegmentError(f"segment length {opts.length_s:g} s is longer than the run ({duration_s:g} s)")
    if opts.max_segments is not None and opts.max_segments < 1:
        raise SegmentError(f"max_segments must be >= 1 (got {opts.max_segments})")
    n = int(math.floor((duration_s - opts.length_s) / opts.spacing_s + _EPS_S)) + 1
    idx = range(n)
    if opts.max_segments is not None and n > opts.max_segments:
        idx = sorted({int(round(j)) for j in np.linspace(0, n - 1, opts.max_segments)})
    return [round(i * opts.spacing_s, 9) for i in idx]


def score_segment(log: RunLog, expert: RunLog, t0_s: float, length_s: float,
                  expert_run: bool = False) -> tuple[int, float | None, float | None]:
    """(scored steps, L2 with yaw [m], L2 [m]) of ``log``'s steps t0 < t < t0 + length that the
    driver under test drove, against ``expert`` at the same times (pure: no SUMO). The step at t0
    is the expert's state, handed to the planner, so it is not scored."""
    t = np.asarray(log.t, float)
    mask = (t > t0_s + _EPS_S) & (t < t0_s + length_s - _EPS_S) & own_steps(log, expert_run)
    y, m = l2_with_yaw(log, expert, steps=mask), l2(log, expert, steps=mask)
    n = 0 if y is None else int(mask.sum())
    return n, y, m


def summarise(scores: list[SegmentScore], opts: SegmentOptions) -> dict:
    """The segment L2s: the mean over the segments with a scored step, each weighing the same."""
    y = [s.l2_yaw_m for s in scores if s.l2_yaw_m is not None]
    m = [s.l2_m for s in scores if s.l2_m is not None]
    return {"segment_l2_yaw_m": float(np.mean(y)) if y else None,
            "segment_l2_m": float(np.mean(m)) if m else None,
            "segments": len(scores), "scored_segments": len(y),
            "segment_length_s": opts.length_s, "segment_spacing_s": opts.spacing_s,
            "segment_takeovers": sum(s.takeovers for s in scores),
            "per_segment": [asdict(s) for s in scores]}


def segment_l2(sc: Scenario, planner: str, options: dict, opts: SegmentOptions = SegmentOptions(),
               expert: RunLog | None = None, run_dir: Path | None = None,
               expert_cache: Path | None = Path("results/cache/expert")) -> dict:
    """Run every segment of ``sc`` with ``planner`` and return :func:`summarise`'s figures plus
    the wall times (``wall_s`` [s] in all, ``segment_wall_s`` [s] each: not deterministic, the
    rest is). ``expert``: the expert run of ``sc`` (default: :func:`expert_reference`)."""
    from cosim.closed_loop.runner import EXPERT, expert_reference, simulate  # SUMO: only here (the suite imports this)
    from driveirl.registry import make_planner

    wall0 = time.perf_counter()
    starts = segment_starts(sc.duration_s, opts)
    if expert is None:
        expert = expert_reference(sc, expert_cache)
    span = expert.n_steps * sc.step_s  # an expert run that reached its route's end is shorter
    starts = [t0 for t0 in starts if t0 + opts.length_s <= span + _EPS_S]
    run_dir = Path(run_dir) if run_dir else Path("results/cache/tmp_segments")
    scores, walls = [], []
    for i, t0 in enumerate(starts):
        tw = time.perf_counter()
        if planner == EXPERT and not opts.simulate_expert:
            n, y, m = score_segment(expert, expert, t0, opts.length_s, expert_run=True)
            scores.append(SegmentScore(t0_s=t0, scored_steps=n, l2_yaw_m=y, l2_m=m))
        else:
            built = make_planner(planner, options) if planner != EXPERT else None  # fresh for each segment
            out = simulate(sc, planner, options, run_dir=run_dir / f"{i:03d}", reference=expert, built=built,
                           engage_s=t0, stop_s=t0 + opts.length_s)
            n, y, m = score_segment(out.log, expert, t0, opts.length_s, expert_run=planner == EXPERT)
            scores.append(SegmentScore(t0_s=t0, scored_steps=n, l2_yaw_m=y, l2_m=m,
                                       takeovers=len(out.takeovers), end_reason=out.end_reason))
        walls.append(round(time.perf_counter() - tw, 3))
    return {**summarise(scores, opts), "expert_span_s": round(span, 6),
            "wall_s": round(time.perf_counter() - wall0, 3), "segment_wall_s": walls}
