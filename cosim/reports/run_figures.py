"""The per-run report's still figures for report.md (Markdown cannot run the HTML page's replay):
``timeseries.png`` (signals over time) and ``topdown.png`` (the scene at the moment that
matters). Drawn with ``matplotlib.figure.Figure`` on the Agg canvas (no pyplot, no global
backend switch), so it runs headless and leaves the caller's matplotlib state alone; imported by
:mod:`cosim.reports.run_report` only when it draws, so matplotlib is loaded only then.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Polygon

from cosim.metrics import COMFORT_BOUNDS, TAILGATE_GAP_M, TTC_BOUND_S, TTC_HORIZON_S, comfort_signals, lead_gap
from cosim.reports.document import png
from cosim.reports.replay_data import COLOURS as C, PROPOSALS_ALPHA, TTC_PLOT_TOP_S, net_shapes, title
from driveirl.api import AgentKind
from driveirl.geometry import box_corners, interpolate_polyline
from driveirl.runlog import MODE_EXPERT, RunLog

WINDOW_M = 80.0  # [m] side of the square ego-centred view of the top-down figure
STOP_LINE_HALF_M = 1.75  # [m] half length of a drawn stop line (about half a lane)
PROPOSAL_HOLD_S = 1.0  # [s] the last logged proposals are shown this long after their planning step
SIGNAL = {"r": C["signal_r"], "y": C["signal_y"], "g": C["signal_g"]}


def expert_intervals(log: RunLog) -> list[tuple[float, float]]:
    """[t_start, t_end) of every run of steps where the SUMO expert drives."""
    m = (np.asarray(log.ego_mode) == MODE_EXPERT).astype(np.int8)
    d = np.diff(np.concatenate([[0], m, [0]]))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    return [(float(log.t[a]), float(log.t[b - 1] + log.dt)) for a, b in zip(starts, ends)]


@lru_cache(maxsize=8)
def lane_shapes(network: str) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...], np.ndarray]:
    """(lane polygons, lane centrelines, bounding boxes (L, 4) x0 y0 x1 y1) of a network, cached
    per process; empty when the network is unknown (e.g. a synthetic log)."""
    shapes = net_shapes(network)
    if not shapes.lanes:
        return (), (), np.zeros((0, 4))
    from cosim.sumo.mapping import lane_polygon

    polys = tuple(lane_polygon(c, w) for c, w in zip(shapes.lanes, shapes.lane_widths))
    boxes = np.array([np.concatenate([p.min(0), p.max(0)]) for p in polys]).reshape(-1, 4)
    return polys, shapes.lanes, boxes


# ---- time plots ---------------------------------------------------------------------------
def time_plot(record: dict, log: RunLog, expert: RunLog | None, ttc: np.ndarray,
              gap: np.ndarray | None = None, sig: dict | None = None) -> bytes:
    """:func:`time_figure` as a PNG."""
    return png(time_figure(record, log, expert, ttc, gap, sig), dpi=80)


def time_figure(record: dict, log: RunLog, expert: RunLog | None, ttc: np.ndarray,
                gap: np.ndarray | None = None, sig: dict | None = None) -> Figure:
    """Speed, longitudinal acceleration, jerk, lead gap and TTC over time, with the
    takeover-recovery intervals shaded and a line at each takeover. No TTC event within the
    horizon is drawn at TTC_PLOT_TOP_S, the tick labelled "none"."""
    t = np.asarray(log.t, float)
    sig = comfort_signals(log) if sig is None else sig
    gap = lead_gap(log) if gap is None else gap
    fig = Figure(figsize=(9, 11))  # a fixed layout: constrained layout would double the drawing time
    axes = fig.subplots(5, 1, sharex=True, gridspec_kw=dict(left=0.1, right=0.98, top=0.95, bottom=0.05, hspace=0.12))
    ax = axes[0]
    ax.plot(t, log.ego_v, color=C["ego"], label="ego")
    if expert is not None:
        ax.plot(expert.t, expert.ego_v, color=C["expert"], ls="--", label="expert")
    ax.plot(t, log.speed_limit, color="grey", ls=":", drawstyle="steps-post", label="speed limit")
    ax.set_ylabel("speed [m/s]")
    ax = axes[1]
    ax.plot(t, sig["lon_accel"], color=C["ego"])
    for b in COMFORT_BOUNDS["lon_accel"]:
        ax.axhline(b, color="grey", ls=":", lw=1)
    ax.set_ylabel("lon. accel. [m/s²]")
    ax = axes[2]
    ax.plot(t, sig["jerk_lon"], color=C["ego"], label="longitudinal")
    ax.plot(t, sig["jerk"], color="darkred", lw=0.8, alpha=0.6, label="magnitude")
    for b in (*COMFORT_BOUNDS["jerk_lon"], COMFORT_BOUNDS["jerk"][1]):
        ax.axhline(b, color="grey", ls=":", lw=1)
    ax.set_ylabel("jerk [m/s³]")
    ax.legend(loc="upper right", fontsize=8)
    ax = axes[3]
    ax.plot(t, np.where(np.isfinite(gap), gap, np.nan), color=C["ego"])
    ax.axhline(TAILGATE_GAP_M, color="grey", ls=":", lw=1)
    ax.set_ylabel("lead gap [m]\n(blank: no lead)")
    ax.set_ylim(bottom=0)
    ax = axes[4]
    ax.plot(t, np.minimum(ttc, TTC_PLOT_TOP_S), color=C["ego"])
    ax.axhline(TTC_BOUND_S, color="grey", ls=":", lw=1)
    ax.set_ylim(0, TTC_PLOT_TOP_S * 1.03)
    ticks = np.arange(0.0, TTC_HORIZON_S + 1e-9, 1.0)
    ax.set_yticks(list(ticks) + [TTC_PLOT_TOP_S], [f"{v:g}" for v in ticks] + ["none"])
    ax.set_ylabel(f"TTC [s]\n(none: no event in {TTC_HORIZON_S:g} s)")
    ax.set_xlabel("t [s]")
    for k, (a, b) in enumerate(expert_intervals(log)):
        for ax in axes:
            ax.axvspan(a, b, color=C["recovery"], alpha=0.5, lw=0,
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
    fig.suptitle(title(record))
    return fig


# ---- top-down scene -----------------------------------------------------------------------
class Scene:
    """Every top-down artist on one axes; :meth:`show` moves them to one log step."""

    def __init__(self, ax, log: RunLog, expert: RunLog | None):
        self.ax, self.log, self.expert = ax, log, expert
        polys, lines, boxes = lane_shapes(log.network)
        lo, hi = np.asarray(log.ego_xy).min(0) - WINDOW_M, np.asarray(log.ego_xy).max(0) + WINDOW_M
        near = np.flatnonzero((boxes[:, 2] >= lo[0]) & (boxes[:, 0] <= hi[0])
                              & (boxes[:, 3] >= lo[1]) & (boxes[:, 1] <= hi[1]))
        ax.add_collection(PolyCollection([polys[i] for i in near], facecolors=C["lanes"], edgecolors="none", zorder=0))
        ax.add_collection(LineCollection([lines[i] for i in near], colors=C["lane_lines"], linewidths=0.6, zorder=0.5))
        shapes = net_shapes(log.network)
        ax.add_collection(PolyCollection(list(shapes.crosswalks), facecolors=C["crosswalks"],
                                         edgecolors=C["crosswalk_edge"], linewidths=0.5, zorder=0.6))
        ax.add_collection(LineCollection(list(shapes.bays), colors=C["bays"], linewidths=3, zorder=0.55))
        ax.plot(*np.asarray(log.route_xy).T, color=C["route"], lw=2, zorder=1)
        self.unsafe = ax.add_collection(LineCollection([], colors=C["proposals_unsafe"], alpha=PROPOSALS_ALPHA,
                                                       linewidths=1, zorder=2))
        self.safe = ax.add_collection(LineCollection([], colors=C["proposals"], alpha=PROPOSALS_ALPHA, linewidths=1,
                                                     zorder=2.1))
        (self.plan,) = ax.plot([], [], color=C["plan"], lw=2, zorder=7)  # above the boxes: it starts under the ego
        self.signals = ax.add_collection(LineCollection([], linewidths=4, zorder=3.5))
        self.agents = ax.add_collection(PolyCollection([], facecolors=C["agents"], edgecolors=C["agents_edge"],
                                                       linewidths=0.8, zorder=4))
        self.peds = ax.scatter([], [], s=18, color=C["agents"], edgecolors=C["agents_edge"], linewidths=0.8, zorder=4)
        self.expert_box = ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, facecolor=C["expert"], alpha=0.35,
                                               edgecolor=C["expert"], lw=1.5, zorder=5, visible=False))
        self.ego_box = ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, facecolor=C["ego"],
                                            edgecolor=C["ego_edge"], lw=1, zorder=6))
        ax.set_aspect("equal", adjustable="box")
        ax.tick_params(labelsize=7)
        self.plan_steps = np.flatnonzero(np.isfinite(log.plan_xy).all(-1).any(-1))
        self.proposal_steps = np.asarray(log.proposal_step, int)
        self.proposals_from: int | None = None  # planning step of the proposals on show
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
        """The plan in force at step i (made at the last planning step <= i) and the proposals of
        the last logged planning step <= i, for PROPOSAL_HOLD_S after it (they are logged at a
        few planning steps only)."""
        n = int(np.searchsorted(self.plan_steps, i, side="right"))
        plan = self.log.plan_xy[int(self.plan_steps[n - 1])] if n else np.zeros((0, 2))
        plan = plan[np.isfinite(plan).all(-1)]
        self.plan.set_data(plan[:, 0], plan[:, 1])
        k = int(np.searchsorted(self.proposal_steps, i, side="right")) - 1
        self.proposals_from = None
        if k < 0 or (i - int(self.proposal_steps[k])) * self.log.dt >= PROPOSAL_HOLD_S - 1e-9:
            self.safe.set_segments([])
            self.unsafe.set_segments([])
            return
        self.proposals_from = int(self.proposal_steps[k])
        props = np.asarray(self.log.proposals_xy[k], float)
        logged = np.isfinite(props).all(-1).any(-1)
        others = logged & (np.arange(len(props)) != int(self.log.proposals_chosen[k]))
        safe = np.asarray(self.log.proposals_safe[k], bool)
        self.safe.set_segments(list(props[others & safe]))
        self.unsafe.set_segments(list(props[others & ~safe]))


def _legend(fig: Figure, with_expert: bool) -> None:
    handles = [Patch(facecolor=C["ego"], label="ego")]
    if with_expert:
        handles.append(Patch(facecolor=C["expert"], alpha=0.35, edgecolor=C["expert"], label="expert"))
    handles += [Patch(facecolor=C["agents"], edgecolor=C["agents_edge"], label="other agents"),
                Line2D([], [], color=C["route"], lw=2, label="route"),
                Line2D([], [], color=C["plan"], lw=2, label="chosen plan"),
                Line2D([], [], color=C["proposals"], alpha=0.4, label="other proposals"),
                Line2D([], [], color=C["proposals_unsafe"], alpha=0.4, label="unsafe proposals"),
                Line2D([], [], color=SIGNAL["r"], lw=3, label="stop line (r/y/g)")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7, frameon=False)


def frame_title(log: RunLog, i: int) -> str:
    who = "expert drives (takeover recovery)" if int(log.ego_mode[i]) == MODE_EXPERT else "planner drives"
    return f"t = {float(log.t[i]):.1f} s, {who}"


def topdown(log: RunLog, expert: RunLog | None, i: int, why: str) -> tuple[bytes, int | None]:
    """The ego-centred scene at step i as a PNG, and the planning step whose proposals it shows."""
    fig = Figure(figsize=(7.0, 7.0 * 1.12))
    ax = fig.add_axes((0.08, 0.1, 0.88, 0.84))
    _legend(fig, expert is not None)
    scene = Scene(ax, log, expert)
    scene.show(i, f"{frame_title(log, i)}; {why}")
    return png(fig, dpi=90), scene.proposals_from
