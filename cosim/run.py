"""`cosim run`: one scenario, its expert reference, metrics, and the files a user reads.

Writes into the run folder:
  metrics.json   the paper's metrics and the resolved scenario and versions (deterministic)
  timing.json    planner wall times and run wall time (not deterministic, kept apart)
  log.npz        the per-step RunLog (ego, plan, nearby agents); expert_log.npz beside it
  segments.json  with ``segments``: the segment L2 and each segment's figures (cosim/segments.py;
                 deterministic; their runs' SUMO files under segments/)
  report.md, report.html, timeseries.png, topdown.png   the per-run report (cosim/reports/run_report.py)
  INCOMPLETE     present only while the run is being made: a folder that still has it was
                 interrupted or failed, and its files are not a finished run
"""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import platform
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

from cosim.reports.document import fmt
from cosim.attribution import safety_events
from cosim.metrics import compute_metrics
from cosim.closed_loop.runner import EXPERT, RunOutput, expert_reference, simulate
from cosim.scenarios.schema import Scenario
from cosim.segments import SegmentOptions, segment_l2, segment_starts
from driveirl.registry import make_planner

INCOMPLETE = "INCOMPLETE"
SUMMARY_KEYS = ("safety", "comfort", "progress", "l2_yaw_m", "collision", "tailgate", "min_ttc_s",
                "nuplan_score", "distance_m", "autonomous_distance_m", "takeover_count")
SEGMENT_KEYS = ("segment_l2_yaw_m", "segment_l2_m", "segments", "scored_segments", "segment_takeovers")


def versions() -> dict:
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for pkg in ("driveirl-cosim", "eclipse-sumo", "libsumo", "numpy", "torch"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = None
    return out


def default_out_dir(sc: Scenario, planner: str) -> Path:
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    safe = planner.replace(":", "_").replace("/", "_")
    return Path("results/runs") / sc.name / f"{stamp}_{safe}_seed{sc.seed}"


def _checkpoint_info(info: dict) -> dict:
    path = info.get("checkpoint")
    if isinstance(path, str) and Path(path).exists():
        return {"checkpoint": path, "checkpoint_sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest()}
    return {}


def run_scenario(sc: Scenario, planner: str, options: dict, out_dir: Path, gui: bool = False,
                 expert_cache: Path | None = Path("results/cache/expert"),
                 progress: Callable[[float, float, int], None] | None = None,
                 segments: SegmentOptions | None = None) -> dict:
    """Run, score against the expert, write the run folder; returns the metrics dict. The
    planner is made first, so a bad one fails before any file or simulation. ``progress``: see
    :func:`cosim.closed_loop.runner.simulate` (:class:`ProgressLine` prints it). ``segments``:
    also the segment L2 (segments.json; its headline figures, SEGMENT_KEYS, in the record)."""
    clock = _Phases()
    if segments is not None:
        segment_starts(sc.duration_s, segments)  # SegmentError before any work
    built = make_planner(planner, options) if planner != EXPERT else None
    clock.mark("ready")  # imports done and the planner built
    out_dir.mkdir(parents=True, exist_ok=True)
    marker = out_dir / INCOMPLETE
    marker.write_text("cosim run has not finished this folder (still running, interrupted or failed)\n")
    expert_log = None
    if planner != EXPERT and sc.outputs.expert_reference:
        expert_log = expert_reference(sc, expert_cache)
        if sc.outputs.log:
            expert_log.save(out_dir / "expert_log.npz")
    clock.mark("expert")
    out: RunOutput = simulate(sc, planner, options, run_dir=out_dir, gui=gui, reference=expert_log, built=built,
                              progress=progress)
    clock.mark("simulate")
    # the expert is its own reference: L2 0 and progress ratio 1, as in the paper's Table 3
    metrics = compute_metrics(out.log, out.log if planner == EXPERT else expert_log, expert_run=planner == EXPERT)
    record = {
        "scenario": sc.name, "planner": planner, "planner_options": options, "seed": sc.seed,
        **metrics, **safety_events(out.log, planner == EXPERT), **out.crosswalk_yield,
        **takeover_summary(out.takeovers, metrics),
        "end_reason": out.end_reason, "steps": out.log.n_steps, "sumo_teleports": out.teleports, "events": out.events,
        "planner_info": out.planner_info, **_checkpoint_info(out.planner_info),
        "resolved_scenario": sc.model_dump(mode="json"), "versions": versions(),
    }
    seg_wall = {}
    if segments is not None:
        seg = segment_l2(sc, planner, options, segments, expert=out.log if planner == EXPERT else expert_log,
                         run_dir=out_dir / "segments", expert_cache=expert_cache)
        seg_wall = {"segments_wall_s": seg.pop("wall_s"), "segment_wall_s": seg.pop("segment_wall_s")}
        (out_dir / "segments.json").write_text(json.dumps(seg, indent=2) + "\n")
        record.update({k: seg[k] for k in SEGMENT_KEYS})
        clock.mark("segments")
    (out_dir / "metrics.json").write_text(json.dumps(record, indent=2, sort_keys=False) + "\n")
    clock.mark("metrics")
    if sc.outputs.log:
        out.log.save(out_dir / "log.npz")
    clock.mark("log")
    if sc.outputs.report:
        from cosim.reports.run_report import write_report  # matplotlib: only when a report is written

        write_report(out_dir, record, out.log, expert_log, replay=sc.outputs.replay, figures=sc.outputs.figures)
    clock.mark("report")
    ms = np.asarray(out.plan_ms) if out.plan_ms else np.array([np.nan])
    (out_dir / "timing.json").write_text(json.dumps({
        "wall_s": round(out.wall_s, 3), "plan_calls": len(out.plan_ms),
        "plan_p50_ms": float(np.nanpercentile(ms, 50)), "plan_p99_ms": float(np.nanpercentile(ms, 99)),
        "plan_max_ms": float(np.nanmax(ms)), "sim_s": round(out.log.n_steps * sc.step_s, 3),
        "phases_s": clock.phases, **seg_wall,
    }, indent=2) + "\n")
    marker.unlink()
    return record


class _Phases:
    """Wall seconds of a run's phases; "ready" counts from the ``cosim`` package's import (the
    process's start, less the interpreter's own ~30 ms), so it is the start-up a user waits."""

    def __init__(self):
        import cosim

        self.last = cosim.IMPORTED_AT
        self.phases: dict[str, float] = {}

    def mark(self, name: str) -> None:
        now = time.perf_counter()
        self.phases[name] = round(now - self.last, 3)
        self.last = now


class ProgressLine:
    """Prints a long run's progress to stderr, at most every ``every_s`` of wall time: simulated
    time, real-time factor and takeovers so far (a short run prints nothing)."""

    def __init__(self, every_s: float = 5.0, stream=None):
        self.every_s, self.stream = every_s, stream if stream is not None else sys.stderr
        self.t0 = self.last = time.perf_counter()

    def __call__(self, t_s: float, duration_s: float, takeovers: int) -> None:
        now = time.perf_counter()
        if now - self.last < self.every_s:
            return
        self.last = now
        print(f"  t {t_s:.0f} / {duration_s:.0f} s simulated, {t_s / (now - self.t0):.1f}x real time, "
              f"{takeovers} takeover(s)", file=self.stream, flush=True)


def takeover_summary(takeovers: list[dict], metrics: dict) -> dict:
    """The run's takeovers and the distance the planner drove between them."""
    total, auto = metrics["distance_m"], metrics["autonomous_distance_m"]
    return {"takeover_count": len(takeovers), "takeovers": takeovers,
            "autonomous_fraction": auto / total if total > 0 else None,
            "takeover_reasons": {r: sum(t["reason"] == r for t in takeovers) for r in sorted({t["reason"] for t in takeovers})}}



def summary_table(record: dict) -> str:
    rows = [("scenario", record["scenario"]), ("planner", record["planner"]), ("seed", record["seed"])]
    rows += [(k, record.get(k)) for k in SUMMARY_KEYS + tuple(k for k in SEGMENT_KEYS if k in record)]
    rows += [("end", record.get("end_reason"))]
    w = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{w}}  {fmt(v)}" for k, v in rows)
