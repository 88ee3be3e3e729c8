"""The suite report's interactive part, for report.html: a sortable, filterable table of every run
(each row linked to its own report.html where that file exists) and, for each variant run by
several planners, their ego paths and speed profiles overlaid, one colour per planner, takeovers
marked. Drawn by ``viewer/suite.js`` and ``viewer/suite.css`` (package data, inlined as the
replay's are), so the page stays one self-contained file without network at view time.

The data is one compact JSON object (:func:`build`), pure given two callables (does a run folder
hold a report, what is its log), so it is unit-tested without files:

* ``runs``: one array per run, its fields in COLUMNS order (null where missing), by run id;
* ``overlays``: per variant, per planner the path and speed decimated to one point per
  OVERLAY_DT_S (positions in POS_M ints, speeds in SPEED_MPS ints, a '0'/'1' string saying
  whether SUMO's expert drove: takeover recovery) and its takeovers. Variants are ordered worst
  first (most takeovers over their planners, then collisions, then the lowest nuPlan score) and
  cut once the overlays' JSON would pass MAX_OVERLAY_BYTES; ``note`` says how many went in.

Colours follow the suite's planner order (``summary.totals.planners``) through matplotlib's
tab10, as the figures' bars do. report.md cannot run a script: it gets one line pointing here.
"""
from __future__ import annotations

import math
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from cosim.reports.document import inline_app
from cosim.reports.replay_data import quantize, step_at, to_json
from cosim.reports.suite_summary import _reasons_of, _takeover_count, _takeovers_of
from driveirl.runlog import MODE_PLANNER, RunLog

COLUMNS = ("run_id", "family", "variant", "planner", "status", "error", "takeovers", "reasons", "collision",
           "safety", "comfort", "progress", "nuplan", "l2_yaw_m", "min_ttc_s", "autonomous_km", "wall_s", "report")
OVERLAY_DT_S = 0.5  # [s] one overlay point per this much simulated time
POS_M = 0.1  # [m] overlay positions
SPEED_MPS = 0.1  # [m/s] overlay speeds
MAX_OVERLAY_BYTES = 20_000_000  # overlays' JSON at most (the page stays below ~25 MB)
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf")  # matplotlib tab10: C0..C9 of the figures
SLOT = "@@suite-page@@"  # the paragraph of the page that the interactive part replaces
HEADING = "All runs (sortable, filterable), and the planners of each variant side by side"
MARKDOWN_LINE = ("The sortable, filterable table of every run, and each variant's planners side by side "
                 "(paths and speed profiles), are in report.html.")
VERSION = 1


# ---- the runs table -------------------------------------------------------------------------------
def _finite(x, nd: int) -> float | None:
    """A float rounded to ``nd`` decimals; None when missing or not finite."""
    if x is None or isinstance(x, bool):
        return None
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return round(x, nd) if math.isfinite(x) else None


def run_row(rec: dict, has_report: Callable[[str], bool]) -> list:
    """One run as a list in COLUMNS order: scores to 4 decimals, km to 3, wall time [s] to 1; None
    where missing (an error run without metrics has none); ``report`` is
    ``run_dir/report.html`` (relative to the suite folder) where ``has_report`` says it exists."""
    m = rec.get("metrics") if isinstance(rec.get("metrics"), dict) else None
    g = (lambda k, nd=4: _finite(m.get(k), nd)) if m else (lambda k, nd=4: None)  # noqa: E731
    k = _takeover_count(rec) if m else None
    auto = g("autonomous_distance_m", 1)
    run_dir = str(rec.get("run_dir") or "").rstrip("/")
    report = f"{run_dir}/report.html" if run_dir else None
    collision = m.get("collision") if m else None
    return [rec.get("run_id"), rec.get("family"), rec.get("variant"), rec.get("planner"), rec.get("status"),
            rec.get("error") or None, k, ", ".join(f"{r} {n}" for r, n in _reasons_of(rec).items()) if m else None,
            None if collision is None else bool(collision), g("safety"), g("comfort"), g("progress"),
            g("nuplan_score"), g("l2_yaw_m"), g("min_ttc_s", 2), None if auto is None else round(auto / 1000, 3),
            _finite(rec.get("wall_s"), 1), report if report and has_report(report) else None]


# ---- the overlays ---------------------------------------------------------------------------------
def _variant_key(rec: dict) -> str:
    v = rec.get("variant")
    return f"{rec.get('family')}/{v:03d}" if isinstance(v, int) else f"{rec.get('family')}/{v}"


def variants_worst_first(records: list[dict]) -> list[tuple[str, list[dict]]]:
    """(variant key, its records by planner) of every variant run by more than one planner, worst
    first: most takeovers summed over its planners, then most collisions, then the lowest nuPlan
    score of any of them (none counts lowest), then the key."""
    by: dict[str, dict[str, dict]] = {}
    for r in records:
        if r.get("run_dir") and r.get("planner") is not None:
            by.setdefault(_variant_key(r), {})[str(r["planner"])] = r
    out = []
    for key, recs in by.items():
        if len(recs) < 2:
            continue
        ms = [r.get("metrics") or {} for r in recs.values()]
        takeovers = sum(int(m.get("takeover_count") or 0) for m in ms)
        collisions = sum(bool(m.get("collision")) for m in ms)
        nup = [float(m["nuplan_score"]) for m in ms if m.get("nuplan_score") is not None]
        out.append(((-takeovers, -collisions, min(nup) if len(nup) == len(ms) else -1.0, key),
                    key, [recs[p] for p in sorted(recs)]))
    return [(key, recs) for _, key, recs in sorted(out, key=lambda o: o[0])]


def planner_trace(rec: dict, log: RunLog | EgoTrack) -> dict:
    """One planner's drive of a variant, decimated: time of the first point ``t0`` and spacing
    ``dt`` [s], x, y [POS_M], v [SPEED_MPS], ``m`` ('1' where SUMO's expert drove), and its
    takeovers as [t [s], x, y [POS_M], v [SPEED_MPS], reason] (place and time from the record, the
    speed from the log at that time)."""
    stride = max(1, int(round(OVERLAY_DT_S / float(log.dt))))
    idx = np.arange(0, log.n_steps, stride)
    xy = np.asarray(log.ego_xy, float)
    mode = np.asarray(log.ego_mode)[idx] != MODE_PLANNER
    tks = []
    for tk in _takeovers_of(rec):
        if tk.get("t_s") is None or log.n_steps == 0:
            continue
        i = step_at(log, float(tk["t_s"]))
        px, py = (tk["x_m"], tk["y_m"]) if tk.get("x_m") is not None and tk.get("y_m") is not None else xy[i]
        x, y, v = quantize([px, py], POS_M) + quantize([log.ego_v[i]], SPEED_MPS)
        tks.append([round(float(tk["t_s"]), 1), x, y, v, str(tk.get("reason", "?"))])
    m = rec.get("metrics") or {}
    return {"planner": rec.get("planner"), "status": rec.get("status"), "run_id": rec.get("run_id"),
            "takeovers": m.get("takeover_count", len(tks)), "nuplan": _finite(m.get("nuplan_score"), 3),
            "t0": round(float(log.t[0]), 3) if log.n_steps else 0.0, "dt": round(stride * float(log.dt), 6),
            "x": quantize(xy[idx, 0], POS_M), "y": quantize(xy[idx, 1], POS_M),
            "v": quantize(np.asarray(log.ego_v, float)[idx], SPEED_MPS),
            "m": "".join("1" if b else "0" for b in mode.tolist()), "tk": tks}


def overlays(records: list[dict], load: Callable[[str], RunLog | EgoTrack | None],
             max_bytes: int = MAX_OVERLAY_BYTES) -> tuple[list[dict], dict]:
    """(overlays, counts): for each variant of :func:`variants_worst_first` with logs of at least
    two planners (``load(run_dir)``: its RunLog, None when there is none), ``{key, family,
    variant, traces}``, worst first, until their JSON would pass ``max_bytes``; no log is read
    past that point. counts: ``variants`` (run by several planners), ``shown``, ``capped``
    (True when some were left out for size), ``max_bytes``."""
    cands = variants_worst_first(records)
    out, size, capped = [], 0, False
    for key, recs in cands:
        traces = []
        for r in recs:
            log = load(str(r["run_dir"]).rstrip("/"))
            if log is not None and log.n_steps:
                traces.append(planner_trace(r, log))
        if len(traces) < 2:
            continue
        ov = {"key": key, "family": recs[0].get("family"), "variant": recs[0].get("variant"), "traces": traces}
        n = len(to_json(ov)) + 1
        if size + n > max_bytes:
            capped = True
            break
        out.append(ov)
        size += n
    return out, {"variants": len(cands), "shown": len(out), "capped": capped, "max_bytes": max_bytes}


def _note(counts: dict) -> str:
    c = counts
    if not c["variants"]:
        return "No variant was run by more than one planner: nothing to overlay."
    if not c["shown"] and not c["capped"]:
        return (f"{c['variants']} variants were run by several planners, but fewer than two of their runs kept a "
                "log.npz (the suite's keep_logs): nothing to overlay.")
    text = (f"Overlays of {c['shown']} of the {c['variants']} variants run by several planners (those with the "
            "logs of at least two), the worst first: most takeovers, then collisions, then the lowest nuPlan score.")
    if c["capped"]:
        text += (f" The rest were left out to keep the page small (at most {c['max_bytes'] / 1e6:.0f} MB of "
                 "overlay data); their runs' own reports and logs have them.")
    return text


# ---- the data and the piece of the page -----------------------------------------------------------
def build(records: list[dict], planners: list[str], has_report: Callable[[str], bool],
          load: Callable[[str], RunLog | EgoTrack | None], max_bytes: int = MAX_OVERLAY_BYTES) -> dict:
    """The page's data (module docstring): ``records`` as results.jsonl holds them, ``planners``
    the suite's planner labels in order (colours), ``has_report(rel_path)`` whether a run's
    report.html exists, ``load(run_dir)`` a run's RunLog, its EgoTrack, or None."""
    rows = [run_row(r, has_report) for r in sorted(records, key=lambda r: str(r.get("run_id")))]
    names = list(planners) + sorted({str(r[3]) for r in rows if r[3] is not None} - set(planners))
    ovs, counts = overlays(records, load, max_bytes)
    return {"version": VERSION, "columns": list(COLUMNS), "runs": rows,
            "colours": {p: PALETTE[i % len(PALETTE)] for i, p in enumerate(names)},
            "units": {"pos": POS_M, "speed": SPEED_MPS}, "overlays": ovs, "overlay_counts": counts,
            "note": _note(counts)}


@dataclass(frozen=True)
class EgoTrack:
    """What an overlay draws of a run: the ego's drive only (a suite page reads this much of each
    log.npz, not the road users' (T, N) arrays)."""

    t: np.ndarray  # (T,) [s]
    dt: float  # [s]
    ego_xy: np.ndarray  # (T, 2) [m]
    ego_v: np.ndarray  # (T,) [m/s]
    ego_mode: np.ndarray  # (T,) MODE_PLANNER / MODE_EXPERT

    @property
    def n_steps(self) -> int:
        return int(self.t.shape[0])

    @staticmethod
    def read(path: Path) -> "EgoTrack":
        with np.load(path, allow_pickle=False) as z:  # npz members are read one by one, on access
            return EgoTrack(t=z["t"], dt=float(z["dt"]), ego_xy=z["ego_xy"], ego_v=z["ego_v"], ego_mode=z["ego_mode"])


def log_loader(out_dir: Path) -> Callable[[str], EgoTrack | None]:
    """``load(run_dir)``: the ego's drive in ``out_dir/run_dir/log.npz``, None when it is missing
    or unreadable (a run of a suite without keep_logs, a file cut off by a kill)."""
    def load(run_dir: str) -> EgoTrack | None:
        path = Path(out_dir) / run_dir / "log.npz"
        if not path.is_file():
            return None
        try:
            return EgoTrack.read(path)
        except (OSError, ValueError, KeyError, TypeError, zipfile.BadZipFile):
            return None
    return load


def page_html(data: dict) -> str:
    """The interactive part as a piece of the page: mount point, style, data and script, inline."""
    return inline_app("sp", "suite", to_json(data), "The interactive table needs JavaScript; the tables "
                      "below hold the suite's numbers.")


def with_runs(blocks: list[tuple], page: bool) -> list[tuple]:
    """The report's blocks with the runs section put before the per-planner tables: on the page
    a heading and the SLOT paragraph (replaced by :func:`page_html`), in report.md one line."""
    at = next((i for i, b in enumerate(blocks) if b[0] == "h2" and b[1].startswith("Per planner")), len(blocks))
    extra = [("h2", HEADING), ("p", SLOT)] if page else [("p", MARKDOWN_LINE)]
    return blocks[:at] + extra + blocks[at:]
