"""The why next to each verdict: one row per sub-check of Safety, Comfort, Progress, the nuPlan
score and the takeover rules, with the actual value against the bound, pass or fail, the time
it first failed and the other road user of a collision or TTC failure.

Values come from metrics.json (the record); a first-failure time it does not hold is found in
the log with the metrics' own functions and bound constants, never a second copy of a formula:
a check over "every step so far" is monotone in the prefix of the run, so its first failure is
the shortest failing prefix (:func:`first_failure`, a bisection over the check itself). Pure:
numpy over (record, RunLog).
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cosim import metrics as M
from cosim.attribution import road_user
from cosim.scenarios.schema import Takeover
from driveirl.runlog import RunLog

# takeover rules in the monitor's order (cosim/closed_loop/takeover.py): reason, the setting that
# switches it, what holds while it does not fire (formatted with the scenario's settings)
TAKEOVER_RULES = (
    ("planner_error", "planner_error", "every plan call returns a usable plan"),
    ("collision", "collision", "no at-fault collision"),
    ("red_light", "red_light", "no red stop line passed"),
    ("crosswalk_yield", "crosswalk_yield", "yield to pedestrians with priority within {crosswalk_gap_m:g} m"),
    ("ttc", "ttc_s", "TTC >= {ttc_s:g} s"),
    ("gap", "min_gap_m", "gap >= {min_gap_m:g} m while moving"),
    ("offroad", "max_offroad_m", "<= {max_offroad_m:g} m outside the drivable area"),
    ("off_route", "max_route_deviation_m", "<= {max_route_deviation_m:g} m from the route"),
    ("hard_brake", "max_decel_mps2", "no braking harder than {max_decel_mps2:g} m/s² for {hard_brake_s:g} s"),
    ("stall", "stall_s", "not stopped {stall_s:g} s with the way clear for {stall_clear_m:g} m"),
    ("no_safe_proposal", "no_safe_proposal", "a safe proposal at every plan call"),
    ("planner_timeout", "planner_timeout_ms", "every plan call <= {planner_timeout_ms:g} ms"),
)
NAMING_RULES = ("collision", "ttc")  # their detail ends "with <road user>" (the monitor's wording)
COMFORT_NAMES = {"lon_accel": ("lon. acceleration", "m/s²"), "lat_accel": ("lat. acceleration", "m/s²"),
                 "yaw_rate": ("yaw rate", "rad/s"), "yaw_accel": ("yaw acceleration", "rad/s²"),
                 "jerk_lon": ("lon. jerk", "m/s³"), "jerk": ("jerk magnitude", "m/s³")}
_PER_STEP = ("t", "ego_xy", "ego_yaw", "ego_v", "ego_a", "ego_steer", "ego_mode", "offroad_m", "speed_limit",
             "agents_uid", "agents_kind", "agents_xy", "agents_yaw", "agents_v", "agents_length", "agents_width",
             "agents_valid", "agents_a", "agents_lane", "agents_lane_s", "signal_route_s", "signal_state",
             "signal_tls", "plan_xy", "plan_ms", "plan_status")


@dataclass(frozen=True)
class Row:
    group: str  # Safety | Comfort | Progress | nuPlan | takeover rules
    check: str
    actual: str
    expected: str
    passed: bool | None  # None: a score without a bound of its own, or a rule switched off
    first_fail_s: float | None = None  # [s] log time of the first failing step (None: passed, or a whole-run check)
    who: str = ""  # the other road user (collisions, TTC)

    @property
    def verdict(self) -> str:
        return "-" if self.passed is None else ("pass" if self.passed else "FAIL")


# ---- helpers ------------------------------------------------------------------------------
def first_failure(ok: Callable[[int], bool], n: int) -> int | None:
    """Index of the step at which a monotone check first fails: ``ok(m)`` says whether it holds
    over the first m steps (ok(0) holds, and once it fails it stays failed); None when ok(n)."""
    if n == 0 or ok(n):
        return None
    lo, hi = 0, n
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return hi - 1


def step_log(log: RunLog, k: int) -> RunLog:
    """Step k of a log as a one-step log (the metric functions on one step)."""
    return dataclasses.replace(log, **{f: np.asarray(getattr(log, f))[k:k + 1] for f in _PER_STEP})


def _num(v, unit: str = "", digits: int = 2) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)) and math.isfinite(v):
        text = f"{v:.{digits}f}"
        text = text[1:] if text.startswith("-") and float(text) == 0 else text  # no "-0.00"
        return text + (f" {unit}" if unit else "")
    return str(v)


def _user(log: RunLog, k: int, n: int) -> str:
    u = road_user(log, k, n)
    return f"{u['agent']} ({u['kind']}, {u['agent_speed_mps']:g} m/s)"


def _named(e: dict | None) -> str:
    return "" if not e else f"{e.get('agent', '?')} ({e.get('kind', '?')}, {e.get('agent_speed_mps', '?')} m/s)"


class _Run:
    """The per-step arrays of one run, computed once and only when a check needs them."""

    def __init__(self, record: dict, log: RunLog, ttc: np.ndarray | None, gap: np.ndarray | None):
        self.record, self.log = record, log
        self.own = M.own_steps(log, record.get("planner") == "expert")
        self._ttc, self._gap, self._front, self._s, self._sig = ttc, gap, None, None, None

    def t(self, k: int | None) -> float | None:
        return None if k is None else float(self.log.t[k])

    @property
    def ttc(self) -> np.ndarray:
        if self._ttc is None:
            self._ttc = M.min_ttc(self.log)[0]
        return self._ttc

    @property
    def gap(self) -> np.ndarray:
        if self._gap is None:
            self._gap = M.lead_gap(self.log)
        return self._gap

    @property
    def front(self) -> np.ndarray:
        if self._front is None:
            self._front = M.collision_matrix(self.log)[1]
        return self._front

    @property
    def s_route(self) -> np.ndarray:
        if self._s is None:
            self._s = M.route_arc_length(self.log)
        return self._s

    @property
    def comfort(self) -> dict[str, np.ndarray]:
        if self._sig is None:
            self._sig = M.comfort_signals(self.log, steps=self.own)
        return self._sig

    def first(self, ok: Callable[[int], bool]) -> int | None:
        return first_failure(ok, self.log.n_steps)

    def first_own(self, x: np.ndarray, holds: Callable[[float], bool], reduce=np.min, initial=math.inf) -> int | None:
        """First step at which ``holds(reduce over the own steps so far)`` fails (the metric's
        own reduction and comparison)."""
        own = self.own
        return self.first(lambda m: holds(float(reduce(x[:m][own[:m]], initial=initial))))

    def first_collision(self) -> int | None:
        hit = np.flatnonzero(self.front.any(1) & self.own)
        return int(hit[0]) if hit.size else None

    def first_offroad(self) -> int | None:
        off = np.asarray(self.log.offroad_m, float)
        return self.first_own(off, lambda v: v <= M.OFFROAD_THRESHOLD_M, np.max, 0.0) if off.size else None

    def first_ttc(self) -> int | None:
        return self.first_own(self.ttc, lambda v: v > M.TTC_BOUND_S)

    def first_comfort(self, name: str) -> int | None:
        x, own = self.comfort[name], self.own
        empty = {n: np.zeros(0) for n in M.COMFORT_BOUNDS}  # an empty signal holds its bound
        return self.first(lambda m: M.comfort_checks({**empty, name: x[:m][own[:m]]})[name])

    def first_overspeed(self) -> int | None:
        idx = np.arange(self.log.n_steps)
        return self.first(lambda m: M.max_overspeed(self.log, steps=self.own & (idx < m)) <= 0.0)


# ---- rows ---------------------------------------------------------------------------------
def criteria_rows(record: dict, log: RunLog, ttc: np.ndarray | None = None,
                  gap: np.ndarray | None = None) -> list[Row]:
    """Every row of the criteria table. ``ttc``, ``gap``: the log's :func:`~cosim.metrics.min_ttc`
    array and :func:`~cosim.metrics.lead_gap`, when the caller has them."""
    run = _Run(record, log, ttc, gap)
    return (_safety(run) + _comfort(run) + _progress(run) + _nuplan(run) + takeover_rows(record))


def _score(group: str, value, what: str) -> Row:
    return Row(group, f"{group} score", _num(value, digits=3), what,
               None if value is None else bool(value >= 1.0 - 1e-9))


def _failed(record: dict, key: str, bad) -> bool:
    """Whether metrics.json says check ``key`` failed (``bad`` its failing value); True when the
    key is missing, so the log decides."""
    return key not in record or record[key] == bad


def _safety(run: _Run) -> list[Row]:
    r, log = run.record, run.log
    rows = [_score("Safety", r.get("safety"), "mean of the 4 checks below (1 = all pass)")]
    k = run.first_collision() if _failed(r, "collision", True) else None
    who = _user(log, k, int(np.argmax(run.front[k]))) if k is not None else ""
    rows.append(Row("Safety", "no at-fault collision", _num(r.get("collision")), "none (front contact)",
                    None if "collision" not in r else not r["collision"], run.t(k), who))
    k = run.first_offroad() if _failed(r, "offroad", True) else None
    rows.append(Row("Safety", "drivable area", _num(r.get("offroad_max_m"), "m") + " max outside",
                    f"<= {M.OFFROAD_THRESHOLD_M:g} m", None if "offroad" not in r else not r["offroad"], run.t(k)))
    k = run.first_ttc() if _failed(r, "ttc_within_bound", False) else None
    who = ""
    if k is not None:
        pair = M.min_ttc_pair(step_log(log, k))
        who = _user(log, k, pair[1]) if pair is not None else ""
    ev = r.get("min_ttc_event")
    actual = "no TTC event" if r.get("min_ttc_s") is None else _num(r.get("min_ttc_s"), "s") + " min"
    if ev:
        actual += f" (with {_named(ev)} at {_num(ev.get('t_s'), 's', 1)})"
    rows.append(Row("Safety", "time to collision", actual, f"> {M.TTC_BOUND_S:g} s",
                    r.get("ttc_within_bound"), run.t(k), who))
    k = run.first_own(run.gap, lambda v: not v < M.TAILGATE_GAP_M) if _failed(r, "tailgate", True) else None
    rows.append(Row("Safety", "no tailgating", "no lead" if r.get("min_gap_m") is None and "min_gap_m" in r
                    else _num(r.get("min_gap_m"), "m") + " min gap", f">= {M.TAILGATE_GAP_M:g} m",
                    None if "tailgate" not in r else not r["tailgate"], run.t(k)))
    return rows


def _comfort(run: _Run) -> list[Row]:
    r = run.record
    rows = [_score("Comfort", r.get("comfort"), "mean of the 6 bounds below, each at every step")]
    for name, (lo, hi) in M.COMFORT_BOUNDS.items():
        label, unit = COMFORT_NAMES[name]
        if name == "lon_accel":
            actual = f"{_num(r.get('comfort_min_lon_accel'))} .. {_num(r.get('comfort_max_lon_accel'))} {unit}"
            expected = f"{lo:g} < a < {hi:g} {unit}"
        else:
            actual = f"{_num(r.get(f'comfort_max_abs_{name}'))} {unit} max |x|"
            expected = f"|x| < {hi:g} {unit}"
        ok = r.get(f"comfort_{name}_ok")
        k = run.first_comfort(name) if ok is not True else None
        rows.append(Row("Comfort", label, actual, expected, ok, run.t(k)))
    return rows


def _progress(run: _Run) -> list[Row]:
    r, log = run.record, run.log
    rows = [_score("Progress", r.get("progress"), "mean of the 2 checks below")]
    rows.append(Row("Progress", "route progress", _num(r.get("route_progress_m"), "m"),
                    f"> {M.MIN_ROUTE_PROGRESS_M:g} m (whole run)", r.get("progress_made")))
    k = None
    if _failed(r, "on_route", False):
        dist = M.route_distance(log, s=run.s_route)
        k = run.first_own(dist, lambda v: v <= M.MAX_ROUTE_DEVIATION_M, np.max, 0.0)
    rows.append(Row("Progress", "stays on the route", _num(r.get("max_route_deviation_m"), "m") + " max",
                    f"<= {M.MAX_ROUTE_DEVIATION_M:g} m", r.get("on_route"), run.t(k)))
    return rows


def _nuplan(run: _Run) -> list[Row]:
    r, log = run.record, run.log
    g, w = "nuPlan", M.NUPLAN_WEIGHTS

    def val(key: str):
        return r.get(f"nuplan_{key}")

    def ok(key: str, good: float = 1.0):
        v = val(key)
        return None if v is None else bool(v >= good)

    rows = [Row(g, "nuPlan score", _num(r.get("nuplan_score"), digits=3),
                "multipliers x weighted mean of the sub-scores", None)]
    rows.append(Row(g, "× no at-fault collision", _num(val("no_at_fault_collision"), digits=0), "1 (0 on a front collision)",
                    ok("no_at_fault_collision"), run.t(run.first_collision()) if ok("no_at_fault_collision") is False else None))
    rows.append(Row(g, "× drivable area", _num(val("drivable_area_compliance"), digits=0),
                    f"1 (0 beyond {M.OFFROAD_THRESHOLD_M:g} m)", ok("drivable_area_compliance"),
                    run.t(run.first_offroad()) if ok("drivable_area_compliance") is False else None))
    k = None
    if ok("driving_direction_compliance") is not True:
        own, s = run.own, run.s_route
        k = run.first(lambda m: M.direction_score(M.backward_progress(log, steps=own[:m], s=s[:m])) >= 1.0)
    rows.append(Row(g, "× driving direction", f"{_num(val('driving_direction_compliance'), digits=1)} "
                    f"({_num(val('backward_progress_m'), 'm')} backwards)",
                    f"1: < {M.DIRECTION_COMPLIANCE_M:g} m back in any {M.DIRECTION_WINDOW_S:g} s "
                    f"(0.5: < {M.DIRECTION_VIOLATION_M:g} m)", ok("driving_direction_compliance"), run.t(k)))
    rows.append(Row(g, "× making progress", f"ratio {_num(val('progress_ratio'))}",
                    f"ratio >= {M.MIN_PROGRESS_RATIO:g} (whole run)", ok("making_progress")))
    rows.append(Row(g, f"progress ratio (weight {w['progress']:g})", _num(val("progress_ratio")),
                    "1: as far along the route as the expert", None))
    rows.append(Row(g, f"TTC within bound (weight {w['ttc']:g})", _num(val("ttc_within_bound"), digits=0),
                    f"1: min TTC > {M.TTC_BOUND_S:g} s", ok("ttc_within_bound"),
                    run.t(run.first_ttc()) if ok("ttc_within_bound") is False else None))
    k = run.first_overspeed() if (r.get("max_overspeed_mps") or 0) > 0 or "max_overspeed_mps" not in r else None
    rows.append(Row(g, f"speed limit (weight {w['speed_limit']:g})", f"{_num(val('speed_limit_compliance'), digits=3)} "
                    f"({_num(r.get('max_overspeed_mps'), 'm/s')} max over)",
                    f"1: never over the limit (0 at {M.MAX_OVERSPEED_MPS:g} m/s over for the whole run)",
                    ok("speed_limit_compliance"), run.t(k)))
    k = None
    if ok("comfortable") is False:
        ks = [run.first_comfort(n) for n in M.COMFORT_BOUNDS if r.get(f"comfort_{n}_ok") is not True]
        k = min((x for x in ks if x is not None), default=None)
    rows.append(Row(g, f"comfortable (weight {w['comfort']:g})", _num(val("comfortable"), digits=0),
                    "1: all 6 comfort bounds hold", ok("comfortable"), run.t(k)))
    return rows


def takeover_rows(record: dict) -> list[Row]:
    """One row per takeover rule (the scenario's settings, defaults when metrics.json has none):
    how often it fired, the first time and its detail."""
    cfg = {**Takeover().model_dump(), **((record.get("resolved_scenario") or {}).get("takeover") or {})}
    takeovers = [tk for tk in record.get("takeovers") or [] if isinstance(tk, dict)]
    known = {reason for reason, _, _ in TAKEOVER_RULES}
    rules = list(TAKEOVER_RULES) + [(r, None, "-") for r in dict.fromkeys(tk.get("reason") for tk in takeovers)
                                    if r not in known]
    rows = []
    for reason, key, holds in rules:
        mine = [tk for tk in takeovers if tk.get("reason") == reason]
        on = bool(cfg.get("enabled", True)) and (key is None or bool(cfg.get(key)))
        actual = f"{len(mine)} takeover(s)" + (f"; first: {mine[0].get('detail', '')}" if mine else "")
        try:
            expected = holds.format(**cfg) if on else "rule off"
        except (KeyError, ValueError):
            expected = holds
        detail = str(mine[0].get("detail") or "") if mine else ""
        who = detail.split(" with ", 1)[1] if reason in NAMING_RULES and " with " in detail else ""
        rows.append(Row("takeover rules", reason, actual, expected, (not mine) if on or mine else None,
                        mine[0].get("t_s") if mine else None, who))
    return rows
