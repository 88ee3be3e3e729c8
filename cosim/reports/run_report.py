"""The per-run report: ``report.md`` and one self-contained ``report.html`` (an interactive replay
with linked plots, the criteria behind each verdict, metrics, takeovers, collisions, events),
drawn from the run folder's files so any old run can be re-rendered (:func:`regenerate`).

report.html holds everything it shows: the replay's data as JSON (:mod:`replay_data`), its
script and style (``viewer/replay.js``, ``viewer/replay.css``, inlined), images as base64 data
URIs; no network at view time, so it can be mailed or archived alone. report.md cannot run a
script: it links two still figures instead (``timeseries.png``, ``topdown.png``,
:mod:`run_figures`, matplotlib loaded only to draw them). Colours are the paper's
(``replay_data.COLOURS``): ego red, expert blue, other agents yellow, route orange, the chosen
plan purple, the other proposals faint.
"""
from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np

from cosim.metrics import comfort_signals, lead_gap, min_ttc
from cosim.reports import criteria, replay_data
from cosim.reports.document import fmt, html_page, inline_app, markdown
from driveirl.runlog import RunLog

FILES = {"markdown": "report.md", "html": "report.html", "timeseries": "timeseries.png", "topdown": "topdown.png"}

METRIC_KEYS = ("safety", "comfort", "progress", "l2_yaw_m", "collision", "recovery_collision", "tailgate", "min_ttc_s", "nuplan_score",
               "distance_m", "autonomous_distance_m", "autonomous_fraction", "takeover_count", "end_reason")
VIEWER_SLOT = "@@replay-viewer@@"  # a paragraph of the page that the viewer replaces


# ---- entry points -------------------------------------------------------------------------
def write_report(out_dir: Path, record: dict, log: RunLog, expert: RunLog | None,
                 replay: bool = True, figures: bool = True) -> dict[str, Path]:
    """Write report.md, report.html and the two figures into ``out_dir``; returns their paths by
    kind (the keys of FILES; without the figures when ``figures`` is False).

    ``record`` is the metrics.json content (missing keys are shown as '-'), ``log`` the run,
    ``expert`` the expert reference drive (drawn in blue; None leaves it out). ``replay=False``
    leaves the interactive replay (and its data) out of report.html, which then embeds the
    figures instead. ``figures=False`` draws no figure (no matplotlib, most of a report's cost):
    the report is its tables, and the replay when on (suites: the worst runs get full reports).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ttc, gap, sig = min_ttc(log)[0], lead_gap(log), comfort_signals(log)
    focus, why = focus_step(record, log, ttc)
    images = {}
    if figures:
        from cosim.reports import run_figures  # matplotlib: loaded only to draw

        top, shown = run_figures.topdown(log, expert, focus, why)
        images = {"timeseries": run_figures.time_plot(record, log, expert, ttc, gap, sig), "topdown": top}
        if shown is not None and shown != focus:
            why += f"; proposals of t = {float(log.t[shown]):.1f} s"
    rows = criteria.criteria_rows(record, log, ttc, gap)
    paths = {}
    for kind, data in images.items():
        paths[kind] = out_dir / FILES[kind]
        paths[kind].write_bytes(data)
    paths["markdown"] = out_dir / FILES["markdown"]
    paths["markdown"].write_text(markdown(_blocks(record, log, rows, focus, why, False, replay, figures), FILES))
    page = html_page(_blocks(record, log, rows, focus, why, True, replay, figures), images, FILES)
    if replay:
        data = replay_data.build(record, log, expert, replay_data.net_shapes(log.network), ttc, gap, sig)
        page = page.replace(f"<p>{VIEWER_SLOT}</p>", viewer_html(data), 1)
    paths["html"] = out_dir / FILES["html"]
    paths["html"].write_text(page)
    return paths


class ReportInputError(ValueError):
    """A run folder's metrics.json or log.npz is not what ``cosim run`` writes (one line)."""


def regenerate(run_dir: Path, replay: bool = True) -> dict[str, Path]:
    """Re-render the report of a run folder from its metrics.json, log.npz and (when present)
    expert_log.npz, e.g. after the report code changed; returns :func:`write_report`'s paths."""
    run_dir = Path(run_dir)
    for name in ("metrics.json", "log.npz"):
        if not (run_dir / name).is_file():
            raise FileNotFoundError(f"{run_dir / name} is missing: the report needs the run's metrics and log")
    expert_path = run_dir / "expert_log.npz"
    path = run_dir / "metrics.json"
    try:
        record = json.loads(path.read_text())
        for key in ("scenario", "planner"):
            if key not in record:
                raise KeyError(f"no {key!r}")
        path = run_dir / "log.npz"
        log = RunLog.load(path)
        path = expert_path
        expert = RunLog.load(expert_path) if expert_path.is_file() else None
    except (OSError, ValueError, KeyError, AttributeError, TypeError, zipfile.BadZipFile) as err:
        raise ReportInputError(f"{path}: not what cosim run writes ({str(err).splitlines()[0]})") from None
    return write_report(run_dir, record, log, expert, replay=replay)  # figures included


# ---- the viewer ---------------------------------------------------------------------------
def viewer_html(data: dict) -> str:
    """The replay as a piece of the page: its mount point, style, data and script, all inline."""
    return inline_app("rv", "replay", replay_data.to_json(data), "The replay needs JavaScript.")


# ---- helpers ------------------------------------------------------------------------------
def focus_step(record: dict, log: RunLog, ttc: np.ndarray) -> tuple[int, str]:
    """The moment the top-down figure shows, with the reason in words: the first takeover, else
    the first collision, else the minimum TTC, else the middle of the run. Times are the
    record's (takeovers in log time, collision and TTC events from the log's start), else the
    log's own (its first overlap, its TTC minimum)."""
    t0 = float(log.t[0])
    takeovers = [tk for tk in record.get("takeovers") or [] if tk.get("t_s") is not None]
    if takeovers:
        return replay_data.step_at(log, float(takeovers[0]["t_s"])), "first takeover"
    hits = [e for e in record.get("collision_events") or [] if e.get("t_s") is not None]
    if hits:
        return replay_data.step_at(log, float(hits[0]["t_s"]) + t0), "first collision"
    if record.get("first_collision_t_s") is not None:
        return replay_data.step_at(log, float(record["first_collision_t_s"]) + t0), "first collision"
    ev = record.get("min_ttc_event") or {}
    if ev.get("t_s") is not None:
        return replay_data.step_at(log, float(ev["t_s"]) + t0), "min TTC"
    if np.isfinite(ttc).any():
        return int(np.argmin(ttc)), "min TTC"
    return log.n_steps // 2, "middle of the run"


def _xy(tk: dict) -> str:
    if tk.get("x_m") is None or tk.get("y_m") is None:
        return "-"
    return f"({tk['x_m']:.1f}, {tk['y_m']:.1f})"


def _event_times(e: dict) -> str:
    return ", ".join(f"{k[2:-2]} {fmt(v)} s" for k, v in e.items() if k.startswith("t_") and k.endswith("_s"))


EVENT_COLUMNS = ("id", "action", "trigger", "actor", "phase")  # the keys of a scripted event's record (cosim/scenarios/events.py)


def _event_other(e: dict) -> str:
    return ", ".join(f"{k}={fmt(v)}" for k, v in e.items()
                     if k not in EVENT_COLUMNS and not (k.startswith("t_") and k.endswith("_s")))


def _time(t, link: bool):
    """A time cell [s]: on the page, a link that jumps the replay there."""
    if t is None:
        return "-"
    return ("link", f"{float(t):.1f}", f"#t={float(t):.2f}") if link else fmt(float(t))


_COLOUR_KEY = ("Ego red, expert blue, other agents yellow, route orange, chosen plan purple, other "
               "proposals faint (grey: rejected by the safety filter), stop lines by signal state.")


def _criteria_table(rows: list[criteria.Row], link: bool) -> tuple:
    return ("table", ("group", "check", "actual", "expected", "verdict", "first failed at t [s]", "road user"),
            [(r.group, r.check, r.actual, r.expected, r.verdict, _time(r.first_fail_s, link), r.who or "-")
             for r in rows])


def _blocks(record: dict, log: RunLog, rows: list[criteria.Row], focus: int, why: str, page: bool,
            replay: bool, figures: bool = True) -> list[tuple]:
    """The report's content as blocks (cosim.reports.document): for report.md (``page`` False:
    the figures, times as text) or report.html (the replay when ``replay``, else the figures;
    times link into the replay); no figures when ``figures`` is False."""
    link = page and replay
    t0 = float(log.t[0])
    out: list[tuple] = [("h1", replay_data.title(record)), ("links", [("HTML report", FILES["html"])])]
    if link:
        out += [("h2", "Replay"), ("p", VIEWER_SLOT)]
    out += [("h2", "Verdicts and their criteria"), _criteria_table(rows, link),
            ("h2", "Metrics"), ("table", ("metric", "value"), [(k, fmt(record.get(k))) for k in METRIC_KEYS])]
    out.append(("h2", "Takeovers"))
    takeovers = record.get("takeovers") or []
    if takeovers:
        header = ("#", "t [s]", "place (x, y) [m]", "route s [m]", "reason", "detail", "distance since last [m]")
        out.append(("table", header,
                    [(str(n + 1), _time(tk.get("t_s"), link), _xy(tk),
                      fmt(tk.get("route_s_m")), fmt(tk.get("reason")), fmt(tk.get("detail")),
                      fmt(tk.get("distance_since_last_m"))) for n, tk in enumerate(takeovers)]))
    else:
        out.append(("p", "none"))
    out.append(("h2", "Collisions and the closest TTC"))
    named = [dict(e, what="collision" + (" (front)" if e.get("front") else " (rear or side)"))
             for e in record.get("collision_events") or []]
    if record.get("min_ttc_event"):
        named.append(dict(record["min_ttc_event"], what=f"min TTC {fmt(record['min_ttc_event'].get('ttc_s'))} s"))
    if named:  # who drove: the planner, or SUMO's expert in a takeover recovery (kept apart)
        out.append(("table", ("t [s]", "event", "driver", "ego speed [m/s]", "road user", "kind", "its speed [m/s]"),
                    [(_time(e["t_s"] + t0, True) if link and e.get("t_s") is not None else fmt(e.get("t_s")),
                      e["what"], fmt(e.get("driver")), fmt(e.get("ego_speed_mps")),
                      fmt(e.get("agent")), fmt(e.get("kind")), fmt(e.get("agent_speed_mps"))) for e in named]))
    else:
        out.append(("p", "none"))
    out.append(("h2", "Events"))
    events = record.get("events") or []
    if events:
        out.append(("table", EVENT_COLUMNS + ("times", "other"),
                    [tuple(fmt(e.get(k)) for k in EVENT_COLUMNS) + (_event_times(e), _event_other(e)) for e in events]))
    else:
        out.append(("p", "none"))
    if not link and figures:
        out += [("h2", "Over time"),
                ("img", "timeseries", "Speed, acceleration, jerk, lead gap and TTC; shaded: the SUMO expert drives "
                                      "(takeover recovery); dashed lines: takeovers; dotted: bounds."),
                ("h2", "Top-down"),
                ("img", "topdown", f"At t = {float(log.t[focus]):.1f} s ({why}). " + _COLOUR_KEY)]
    if not page and replay:
        out.append(("p", "The interactive replay (map, linked plots, markers) is in report.html."))
    return out
