"""The per-run report: ``report.md`` and one self-contained ``report.html`` (metrics, takeovers,
events, plots over time, a top-down figure and an animated replay), drawn from the run folder's
files so any old run can be re-rendered (:func:`regenerate`).

Figures use the paper's colours (module constants below): ego red, expert blue, other agents
yellow, route orange, the chosen plan purple, the other proposals faint. Drawing goes through
``matplotlib.figure.Figure`` with the Agg canvas (no pyplot, no global backend switch), so it
runs headless and leaves the caller's matplotlib state alone. Every image of the HTML page is
embedded as a base64 data URI: the page can be mailed or archived alone.
"""
from __future__ import annotations

import io
import json
import math
import zipfile
from functools import lru_cache
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Polygon
from PIL import Image

from cosim.reports.document import fmt, html_page, markdown, png
from cosim.metrics import COMFORT_BOUNDS, TAILGATE_GAP_M, TTC_BOUND_S, TTC_HORIZON_S, comfort_signals, lead_gap, min_ttc
from cosim.sumo.networks import network_files
from cosim.sumo.mapping import lane_polygon, load_net_map
from driveirl.api import AgentKind
from driveirl.geometry import box_corners, interpolate_polyline
from driveirl.runlog import MODE_EXPERT, RunLog

# ---- colours (the paper's) ----------------------------------------------------------------
EGO = "red"
EXPERT = "blue"
AGENTS = "gold"
AGENTS_EDGE = "darkgoldenrod"
ROUTE = "orange"
PLAN = "purple"
PROPOSALS = "purple"  # drawn at PROPOSALS_ALPHA
PROPOSALS_UNSAFE = "grey"  # proposals the safety filter rejected, also at PROPOSALS_ALPHA
PROPOSALS_ALPHA = 0.25
LANES = "#e8e8e8"
LANE_LINES = "#c8c8c8"
SIGNAL = {"r": "#d62728", "y": "#e6a800", "g": "#2ca02c"}  # stop line colour by state
RECOVERY = "#9ecae1"  # time-plot shading where the SUMO expert drives (takeover recovery)

# ---- layout -------------------------------------------------------------------------------
WINDOW_M = 80.0  # [m] side of the square ego-centred view of the top-down figure and the replay
STOP_LINE_HALF_M = 1.75  # [m] half length of a drawn stop line (about half a lane)
REPLAY_FPS = 4.0  # frames per simulated second, at most (fewer when MAX_REPLAY_FRAMES binds)
MAX_REPLAY_FRAMES = 120  # a long run is sub-sampled so the replay stays cheap
REPLAY_COLOURS = 64  # GIF palette size per frame
TTC_PLOT_TOP_S = TTC_HORIZON_S + 0.5  # [s] inf TTC (no event within the horizon) is drawn here

FILES = {"markdown": "report.md", "html": "report.html", "timeseries": "timeseries.png",
         "topdown": "topdown.png", "replay": "replay.gif"}

METRIC_KEYS = ("safety", "comfort", "progress", "l2_yaw_m", "collision", "recovery_collision", "tailgate", "min_ttc_s", "nuplan_score",
               "distance_m", "autonomous_distance_m", "autonomous_fraction", "takeover_count", "end_reason")


# ---- entry points -------------------------------------------------------------------------
def write_report(out_dir: Path, record: dict, log: RunLog, expert: RunLog | None,
                 replay: bool = True) -> dict[str, Path]:
    """Write report.md, report.html and the figures into ``out_dir``; returns their paths by
    kind (keys of FILES; "replay" only when ``replay``).

    ``record`` is the metrics.json content (missing keys are shown as '-'), ``log`` the run,
    ``expert`` the expert reference drive (drawn in blue; None leaves it out).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ttc, _ = min_ttc(log)
    focus, why = _focus_step(record, log, ttc)
    images = {"timeseries": _time_plot(record, log, expert, ttc),
              "topdown": _topdown(log, expert, focus, why)}
    if replay:
        images["replay"] = _replay(log, expert)
    paths = {}
    for kind, data in images.items():
        paths[kind] = out_dir / FILES[kind]
        paths[kind].write_bytes(data)
    blocks = _blocks(record, log, focus, why, replay)
    paths["markdown"] = out_dir / FILES["markdown"]
    paths["markdown"].write_text(markdown(blocks, FILES))
    paths["html"] = out_dir / FILES["html"]
    paths["html"].write_text(html_page(blocks, images, FILES))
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
    return write_report(run_dir, record, log, expert, replay=replay)


def replay_steps(log: RunLog) -> np.ndarray:
    """Log step indices the replay shows: every ceil(1 / (REPLAY_FPS * dt)) steps, sub-sampled
    further so there are at most MAX_REPLAY_FRAMES frames."""
    stride = max(math.ceil(1.0 / (REPLAY_FPS * log.dt) - 1e-9), math.ceil(log.n_steps / MAX_REPLAY_FRAMES), 1)
    return np.arange(0, log.n_steps, stride)


# ---- helpers ------------------------------------------------------------------------------
def _title(record: dict) -> str:
    return f"{record.get('scenario', '?')} - {record.get('planner', '?')} - seed {record.get('seed', '?')}"


def _step_at(log: RunLog, t: float) -> int:
    return int(np.argmin(np.abs(np.asarray(log.t) - t)))


def _focus_step(record: dict, log: RunLog, ttc: np.ndarray) -> tuple[int, str]:
    """The moment the top-down figure shows: the first takeover, else the min-TTC step, else
    the middle of the run; with the reason in words. Moved back to the last step whose
    proposals were logged, when that is under 1 s earlier, so that they show."""
    takeovers = record.get("takeovers") or []
    if takeovers and takeovers[0].get("t_s") is not None:
        i, why = _step_at(log, float(takeovers[0]["t_s"])), "first takeover"
    elif np.isfinite(ttc).any():
        i, why = int(np.argmin(ttc)), "min TTC"
    else:
        i, why = log.n_steps // 2, "middle of the run"
    logged = np.asarray(log.proposal_step)
    earlier = logged[logged <= i]
    if earlier.size and (i - int(earlier[-1])) * log.dt < 1.0:
        i = int(earlier[-1])
    return i, why


def _mode_name(mode: int) -> str:
    return "expert drives (takeover recovery)" if mode == MODE_EXPERT else "planner drives"


def _expert_intervals(log: RunLog) -> list[tuple[float, float]]:
    """[t_start, t_end) of every run of steps where the SUMO expert drives."""
    m = (np.asarray(log.ego_mode) == MODE_EXPERT).astype(np.int8)
    d = np.diff(np.concatenate([[0], m, [0]]))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    return [(float(log.t[a]), float(log.t[b - 1] + log.dt)) for a, b in zip(starts, ends)]


@lru_cache(maxsize=8)
def _lane_shapes(network: str) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...], np.ndarray]:
    """(lane polygons, lane centrelines, bounding boxes (L, 4) x0 y0 x1 y1) of a network, cached
    per process; empty when the network is unknown (e.g. a synthetic log)."""
    try:
        lanes = load_net_map(str(network_files(network).net)).context.lanes
    except FileNotFoundError:
        return (), (), np.zeros((0, 4))
    polys = tuple(lane_polygon(np.asarray(ln.centerline, float), ln.width) for ln in lanes)
    boxes = np.array([np.concatenate([p.min(0), p.max(0)]) for p in polys]).reshape(-1, 4)
    return polys, tuple(np.asarray(ln.centerline, float) for ln in lanes), boxes


# ---- time plots ---------------------------------------------------------------------------
def _time_plot(record: dict, log: RunLog, expert: RunLog | None, ttc: np.ndarray) -> bytes:
    """Speed, longitudinal acceleration, jerk, lead gap and TTC over time (one PNG), with the
    takeover-recovery intervals shaded and a line at each takeover."""
    t = np.asarray(log.t, float)
    sig = comfort_signals(log)
    gap = lead_gap(log)
    fig = Figure(figsize=(9, 11), layout="constrained")
    axes = fig.subplots(5, 1, sharex=True)
    ax = axes[0]
    ax.plot(t, log.ego_v, color=EGO, label="ego")
    if expert is not None:
        ax.plot(expert.t, expert.ego_v, color=EXPERT, ls="--", label="expert")
    ax.plot(t, log.speed_limit, color="grey", ls=":", drawstyle="steps-post", label="speed limit")
    ax.set_ylabel("speed [m/s]")
    ax = axes[1]
    ax.plot(t, sig["lon_accel"], color=EGO)
    for b in COMFORT_BOUNDS["lon_accel"]:
        ax.axhline(b, color="grey", ls=":", lw=1)
    ax.set_ylabel("lon. accel. [m/s²]")
    ax = axes[2]
    ax.plot(t, sig["jerk_lon"], color=EGO, label="longitudinal")
    ax.plot(t, sig["jerk"], color="darkred", lw=0.8, alpha=0.6, label="magnitude")
    for b in (*COMFORT_BOUNDS["jerk_lon"], COMFORT_BOUNDS["jerk"][1]):
        ax.axhline(b, color="grey", ls=":", lw=1)
    ax.set_ylabel("jerk [m/s³]")
    ax.legend(loc="upper right", fontsize=8)
    ax = axes[3]
    ax.plot(t, np.where(np.isfinite(gap), gap, np.nan), color=EGO)
    ax.axhline(TAILGATE_GAP_M, color="grey", ls=":", lw=1)
    ax.set_ylabel("lead gap [m]\n(blank: no lead)")
    ax.set_ylim(bottom=0)
    ax = axes[4]
    ax.plot(t, np.minimum(ttc, TTC_PLOT_TOP_S), color=EGO)
    ax.axhline(TTC_BOUND_S, color="grey", ls=":", lw=1)
    ax.set_ylim(0, TTC_PLOT_TOP_S * 1.03)
    ax.set_ylabel(f"TTC [s]\n(top: none in {TTC_HORIZON_S:g} s)")
    ax.set_xlabel("t [s]")
    for k, (a, b) in enumerate(_expert_intervals(log)):
        for ax in axes:
            ax.axvspan(a, b, color=RECOVERY, alpha=0.5, lw=0,
                       label="expert drives" if k == 0 and ax is axes[0] else None)
    for tk in record.get("takeovers") or []:
        if tk.get("t_s") is None:
            continue
        for ax in axes:
            ax.axvline(tk["t_s"], color="black", ls="--", lw=1)
        axes[0].annotate(f"takeover: {tk.get('reason', '?')}", (tk["t_s"], 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -3), textcoords="offset points", rotation=90, va="top", fontsize=8)
    axes[0].legend(loc="lower right", fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(_title(record))
    return png(fig, dpi=80)


# ---- top-down scene -----------------------------------------------------------------------
class _Scene:
    """Every top-down artist on one axes; :meth:`show` moves them to one log step. Shared by the
    still figure and the replay so both draw the same thing."""

    def __init__(self, ax, log: RunLog, expert: RunLog | None):
        self.ax, self.log, self.expert = ax, log, expert
        polys, lines, boxes = _lane_shapes(log.network)
        lo, hi = np.asarray(log.ego_xy).min(0) - WINDOW_M, np.asarray(log.ego_xy).max(0) + WINDOW_M
        near = np.flatnonzero((boxes[:, 2] >= lo[0]) & (boxes[:, 0] <= hi[0])
                              & (boxes[:, 3] >= lo[1]) & (boxes[:, 1] <= hi[1]))
        ax.add_collection(PolyCollection([polys[i] for i in near], facecolors=LANES, edgecolors="none", zorder=0))
        ax.add_collection(LineCollection([lines[i] for i in near], colors=LANE_LINES, linewidths=0.6, zorder=0.5))
        ax.plot(*np.asarray(log.route_xy).T, color=ROUTE, lw=2, zorder=1)
        self.unsafe = ax.add_collection(LineCollection([], colors=PROPOSALS_UNSAFE, alpha=PROPOSALS_ALPHA,
                                                       linewidths=1, zorder=2))
        self.safe = ax.add_collection(LineCollection([], colors=PROPOSALS, alpha=PROPOSALS_ALPHA, linewidths=1,
                                                     zorder=2.1))
        (self.plan,) = ax.plot([], [], color=PLAN, lw=2, zorder=7)  # above the boxes: it starts under the ego
        self.signals = ax.add_collection(LineCollection([], linewidths=4, zorder=3.5))
        self.agents = ax.add_collection(PolyCollection([], facecolors=AGENTS, edgecolors=AGENTS_EDGE, linewidths=0.8,
                                                       zorder=4))
        self.peds = ax.scatter([], [], s=18, color=AGENTS, edgecolors=AGENTS_EDGE, linewidths=0.8, zorder=4)
        self.expert_box = ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, facecolor=EXPERT, alpha=0.35,
                                               edgecolor=EXPERT, lw=1.5, zorder=5, visible=False))
        self.ego_box = ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, facecolor=EGO, edgecolor="darkred", lw=1,
                                            zorder=6))
        ax.set_aspect("equal", adjustable="box")
        ax.tick_params(labelsize=7)
        # plan rows: the last planning step at or before each step, and its proposals if logged
        self.plan_steps = np.flatnonzero(np.isfinite(log.plan_xy).all(-1).any(-1))
        self.proposal_of = {int(s): k for k, s in enumerate(np.asarray(log.proposal_step))}
        if expert is not None:
            self.expert_keys = np.round(np.asarray(expert.t) / expert.dt).astype(np.int64)

    def show(self, i: int, title: str) -> None:
        log, ax = self.log, self.ax
        cx, cy = log.ego_xy[i]
        half = WINDOW_M / 2
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
        ax.set_title(title, fontsize=9)
        self.ego_box.set_xy(box_corners(log.ego_xy[i], log.ego_yaw[i], log.ego_length, log.ego_width))
        self._show_expert(i)
        self._show_plan(i)
        valid = log.agents_valid[i]
        ped = valid & (log.agents_kind[i] == AgentKind.PEDESTRIAN)
        box = valid & ~ped
        self.agents.set_verts(list(box_corners(log.agents_xy[i, box], log.agents_yaw[i, box],
                                               log.agents_length[i, box], log.agents_width[i, box])))
        self.peds.set_offsets(log.agents_xy[i, ped].reshape(-1, 2))
        s = np.asarray(log.signal_route_s[i], float)
        on = np.isfinite(s)
        segs, colours = [], []
        if on.any():
            xy, hd = interpolate_polyline(np.asarray(log.route_xy, float), np.asarray(log.route_s, float), s[on])
            n = np.stack([-np.sin(hd), np.cos(hd)], -1) * STOP_LINE_HALF_M
            segs = list(np.stack([xy - n, xy + n], 1))
            colours = [SIGNAL.get(str(c), "black") for c in log.signal_state[i][on]]
        self.signals.set_segments(segs)
        self.signals.set_colors(colours)

    def _show_expert(self, i: int) -> None:
        if self.expert is None:
            return
        key = int(round(float(self.log.t[i]) / self.log.dt))
        j = int(np.searchsorted(self.expert_keys, key))
        hit = j < len(self.expert_keys) and self.expert_keys[j] == key
        self.expert_box.set_visible(hit)
        if hit:
            e = self.expert
            self.expert_box.set_xy(box_corners(e.ego_xy[j], e.ego_yaw[j], e.ego_length, e.ego_width))

    def _show_plan(self, i: int) -> None:
        """The plan in force at step i (made at the last planning step <= i) and, when that
        step's proposals were logged, the others beside it."""
        n = int(np.searchsorted(self.plan_steps, i, side="right"))
        if n == 0:
            self.plan.set_data([], [])
            self.safe.set_segments([])
            self.unsafe.set_segments([])
            return
        step = int(self.plan_steps[n - 1])
        plan = self.log.plan_xy[step]
        plan = plan[np.isfinite(plan).all(-1)]
        self.plan.set_data(plan[:, 0], plan[:, 1])
        k = self.proposal_of.get(step)
        if k is None:
            self.safe.set_segments([])
            self.unsafe.set_segments([])
            return
        props = np.asarray(self.log.proposals_xy[k], float)
        logged = np.isfinite(props).all(-1).any(-1)
        others = logged & (np.arange(len(props)) != int(self.log.proposals_chosen[k]))
        safe = np.asarray(self.log.proposals_safe[k], bool)
        self.safe.set_segments(list(props[others & safe]))
        self.unsafe.set_segments(list(props[others & ~safe]))


def _legend(fig: Figure, with_expert: bool) -> None:
    handles = [Patch(facecolor=EGO, label="ego")]
    if with_expert:
        handles.append(Patch(facecolor=EXPERT, alpha=0.35, edgecolor=EXPERT, label="expert"))
    handles += [Patch(facecolor=AGENTS, edgecolor=AGENTS_EDGE, label="other agents"),
                Line2D([], [], color=ROUTE, lw=2, label="route"),
                Line2D([], [], color=PLAN, lw=2, label="chosen plan"),
                Line2D([], [], color=PROPOSALS, alpha=0.4, label="other proposals"),
                Line2D([], [], color=PROPOSALS_UNSAFE, alpha=0.4, label="unsafe proposals"),
                Line2D([], [], color=SIGNAL["r"], lw=3, label="stop line (r/y/g)")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7, frameon=False)


def _scene_figure(log: RunLog, expert: RunLog | None, size_in: float) -> tuple[Figure, _Scene]:
    fig = Figure(figsize=(size_in, size_in * 1.12))
    ax = fig.add_axes((0.08, 0.1, 0.88, 0.84))
    _legend(fig, expert is not None)
    return fig, _Scene(ax, log, expert)


def _frame_title(log: RunLog, i: int) -> str:
    return f"t = {float(log.t[i]):.1f} s, {_mode_name(int(log.ego_mode[i]))}"


def _topdown(log: RunLog, expert: RunLog | None, i: int, why: str) -> bytes:
    """The ego-centred scene at step i, as a PNG."""
    fig, scene = _scene_figure(log, expert, 7.0)
    scene.show(i, f"{_frame_title(log, i)}; {why}")
    return png(fig, dpi=90)


def _replay(log: RunLog, expert: RunLog | None) -> bytes:
    """Animated GIF of the ego-centred scene at :func:`replay_steps`, played in real time.

    The static part of the figure (legend) is rendered once; each frame redraws only the axes
    (no ticks: their text layout would dominate the cost), about 15 ms a frame."""
    fig, scene = _scene_figure(log, expert, 5.0)
    scene.ax.set_xticks([])
    scene.ax.set_yticks([])
    canvas = FigureCanvasAgg(fig)
    scene.ax.set_visible(False)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    scene.ax.set_visible(True)
    steps = replay_steps(log)
    frames = []
    for i in steps:
        scene.show(int(i), _frame_title(log, int(i)))
        canvas.restore_region(background)
        fig.draw_artist(scene.ax)
        rgb = Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3])
        frames.append(rgb.quantize(REPLAY_COLOURS, method=Image.Quantize.FASTOCTREE))
    frame_ms = int(round(1000 * log.dt * (steps[1] - steps[0]))) if len(steps) > 1 else 1000
    buf = io.BytesIO()
    frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:], duration=frame_ms, loop=0)
    return buf.getvalue()


# ---- tables and documents -----------------------------------------------------------------
_COLOUR_KEY = ("Ego red, expert blue, other agents yellow, route orange, chosen plan purple, other "
               "proposals faint (grey: rejected by the safety filter), stop lines by signal state.")



def _xy(tk: dict) -> str:
    if tk.get("x_m") is None or tk.get("y_m") is None:
        return "-"
    return f"({tk['x_m']:.1f}, {tk['y_m']:.1f})"


def _event_times(e: dict) -> str:
    return ", ".join(f"{k[2:-2]} {fmt(v)} s" for k, v in e.items() if k.startswith("t_") and k.endswith("_s"))


def _event_other(e: dict) -> str:
    skip = {"type", "actor", "phase"}
    return ", ".join(f"{k}={fmt(v)}" for k, v in e.items()
                     if k not in skip and not (k.startswith("t_") and k.endswith("_s")))


def _blocks(record: dict, log: RunLog, focus: int, why: str, replay: bool) -> list[tuple]:
    """The report's content as blocks, rendered to both Markdown and HTML: ("h1"|"h2"|"p", text),
    ("table", header, rows), ("img", kind, caption), ("links", [(text, href)])."""
    links = [("HTML report", FILES["html"])] + ([("replay", FILES["replay"])] if replay else [])
    out: list[tuple] = [("h1", _title(record)), ("links", links), ("h2", "Metrics"),
                        ("table", ("metric", "value"), [(k, fmt(record.get(k))) for k in METRIC_KEYS])]
    out.append(("h2", "Takeovers"))
    takeovers = record.get("takeovers") or []
    if takeovers:
        header = ("#", "t [s]", "place (x, y) [m]", "route s [m]", "reason", "detail", "distance since last [m]")
        out.append(("table", header,
                    [(str(n + 1), fmt(tk.get("t_s")), _xy(tk), fmt(tk.get("route_s_m")), fmt(tk.get("reason")),
                      fmt(tk.get("detail")), fmt(tk.get("distance_since_last_m"))) for n, tk in enumerate(takeovers)]))
    else:
        out.append(("p", "none"))
    out.append(("h2", "Collisions and the closest TTC"))
    named = [dict(e, what="collision" + (" (front)" if e.get("front") else " (rear or side)"))
             for e in record.get("collision_events") or []]
    if record.get("min_ttc_event"):
        named.append(dict(record["min_ttc_event"], what=f"min TTC {fmt(record['min_ttc_event'].get('ttc_s'))} s"))
    if named:  # who drove: the planner, or SUMO's expert in a takeover recovery (kept apart)
        out.append(("table", ("t [s]", "event", "driver", "ego speed [m/s]", "road user", "kind", "its speed [m/s]"),
                    [(fmt(e.get("t_s")), e["what"], fmt(e.get("driver")), fmt(e.get("ego_speed_mps")),
                      fmt(e.get("agent")), fmt(e.get("kind")), fmt(e.get("agent_speed_mps"))) for e in named]))
    else:
        out.append(("p", "none"))
    out.append(("h2", "Events"))
    events = record.get("events") or []
    if events:
        out.append(("table", ("type", "actor", "phase", "times", "other"),
                    [(fmt(e.get("type")), fmt(e.get("actor")), fmt(e.get("phase")), _event_times(e), _event_other(e))
                     for e in events]))
    else:
        out.append(("p", "none"))
    out += [("h2", "Over time"),
            ("img", "timeseries", "Speed, acceleration, jerk, lead gap and TTC; shaded: the SUMO expert drives "
                                  "(takeover recovery); dashed lines: takeovers; dotted: bounds."),
            ("h2", "Top-down"),
            ("img", "topdown", f"At t = {float(log.t[focus]):.1f} s ({why}). " + _COLOUR_KEY)]
    if replay:
        out += [("h2", "Replay"), ("img", "replay", "Ego-centred, real time. " + _COLOUR_KEY)]
    return out


