"""cosim.reports.criteria: the why behind each verdict, on synthetic logs whose first failures
are known (found here the plain way, step by step, against the module's bisection)."""
import dataclasses

import numpy as np
import pytest

from cosim import metrics as M
from cosim.reports import criteria as K
from driveirl.runlog import MODE_EXPERT
from tests.test_metrics import EGO_L, make_log, straight

V = 10.0


def rows_of(log, **record):
    rec = {"scenario": "s", "planner": "test", **M.compute_metrics(log), **record}
    return {(r.group, r.check): r for r in K.criteria_rows(rec, log)}


def test_first_failure():
    assert K.first_failure(lambda m: m <= 5, 10) == 5  # holds over steps 0-4, fails once step 5 is in
    assert K.first_failure(lambda m: True, 10) is None
    assert K.first_failure(lambda m: m == 0, 10) == 0
    assert K.first_failure(lambda m: False, 0) is None
    for n in range(1, 12):  # every position, every length
        for at in range(n):
            assert K.first_failure(lambda m: m <= at, n) == at


def test_collision_and_ttc_name_the_road_user_and_the_first_failing_step():
    log = make_log(straight(60, V), ego_v=V, agents_xy=[[50.0, 0.0]], agents_v=0.0)  # a standing car ahead
    rows = rows_of(log)
    hit = int(np.flatnonzero(M.collision_matrix(log)[1].any(1))[0])
    assert hit == pytest.approx((48.0 - EGO_L / 2) / (V * 0.1), abs=1)  # the front bumper reaches x = 48
    r = rows[("Safety", "no at-fault collision")]
    assert (r.passed, r.first_fail_s, r.who) == (False, pytest.approx(log.t[hit]), "veh0 (vehicle, 0 m/s)")
    ttc = M.min_ttc(log)[0]
    first = int(np.flatnonzero(ttc <= M.TTC_BOUND_S)[0])
    r = rows[("Safety", "time to collision")]
    assert (r.passed, r.first_fail_s, r.who) == (False, pytest.approx(log.t[first]), "veh0 (vehicle, 0 m/s)")
    assert r.expected == "> 0.95 s" and r.verdict == "FAIL"
    assert rows[("nuPlan", "× no at-fault collision")].first_fail_s == pytest.approx(log.t[hit])
    assert rows[("Safety", "Safety score")].passed is False
    gap = M.lead_gap(log)
    r = rows[("Safety", "no tailgating")]
    assert r.first_fail_s == pytest.approx(log.t[np.flatnonzero(gap < M.TAILGATE_GAP_M)[0]])


def test_a_takeover_recovery_is_not_the_planners_failure():
    log = make_log(straight(60, V), ego_v=V, agents_xy=[[50.0, 0.0]], agents_v=0.0)
    mode = np.zeros(60, np.int8)
    mode[20:] = MODE_EXPERT  # the expert drives before the TTC gets short
    log = dataclasses.replace(log, ego_mode=mode)
    rows = rows_of(log)
    for check in ("no at-fault collision", "time to collision", "no tailgating"):
        r = rows[("Safety", check)]
        assert r.passed is True and r.first_fail_s is None and r.who == ""


def test_comfort_first_failure():
    v = np.where(np.arange(60) < 20, V, V - 6.0 * (np.arange(60) - 20) * 0.1).clip(0)  # brakes at 6 m/s^2
    xy = np.stack([np.cumsum(v) * 0.1, np.zeros(60)], -1)
    log = make_log(xy, ego_v=v)
    rows = rows_of(log)
    a = M.comfort_signals(log)["lon_accel"]
    r = rows[("Comfort", "lon. acceleration")]
    assert r.passed is False and r.first_fail_s == pytest.approx(log.t[np.flatnonzero(a <= -4.05)[0]])
    assert r.expected == "-4.05 < a < 2.4 m/s²"
    assert rows[("Comfort", "yaw rate")].passed is True and rows[("Comfort", "yaw rate")].first_fail_s is None
    first = min(x.first_fail_s for (g, _), x in rows.items() if g == "Comfort" and x.first_fail_s is not None)
    assert rows[("nuPlan", "comfortable (weight 2)")].first_fail_s == first


def test_route_direction_and_speed_limit():
    x = np.r_[np.arange(30) * 1.0, 29.0 - np.arange(1, 31) * 0.5]  # forward, then back at 5 m/s
    y = np.r_[np.zeros(40), np.arange(1, 21) * 0.5]  # then drifting off the route
    log = make_log(np.stack([x, y], -1), speed_limit=np.r_[np.full(10, 15.0), np.full(50, 8.0)])
    rows = rows_of(log)
    s = M.route_arc_length(log)
    brute = next(m - 1 for m in range(1, log.n_steps + 1)
                 if M.direction_score(M.backward_progress(log, steps=np.ones(m, bool), s=s[:m])) < 1)
    assert rows[("nuPlan", "× driving direction")].first_fail_s == pytest.approx(log.t[brute])
    dist = M.route_distance(log)
    r = rows[("Progress", "stays on the route")]
    assert r.passed is False and r.first_fail_s == pytest.approx(log.t[np.flatnonzero(dist > 4.0)[0]])
    over = np.flatnonzero(np.asarray(log.ego_v) > log.speed_limit)[0]
    r = rows[("nuPlan", "speed limit (weight 4)")]
    assert over == 10 and r.passed is False and r.first_fail_s == pytest.approx(log.t[over])
    assert 30 < brute < 40  # a second after it turned back


def test_takeover_rules():
    settings = {"takeover": {"ttc_s": 0.0, "stall_s": 8.0}}
    takeovers = [{"t_s": 3.0, "reason": "gap", "detail": "gap 0.8 m < 1 m"}, {"t_s": 9.0, "reason": "gap"},
                 {"t_s": 5.0, "reason": "custom", "detail": "?"}]
    rows = {r.check: r for r in K.takeover_rows({"resolved_scenario": settings, "takeovers": takeovers})}
    assert [r.check for r in rows.values()][:12] == [rule for rule, _, _ in K.TAKEOVER_RULES]
    assert (rows["ttc"].expected, rows["ttc"].verdict) == ("rule off", "-")
    assert rows["stall"].expected == "not stopped 8 s with the way clear for 30 m" and rows["stall"].passed
    g = rows["gap"]
    assert (g.passed, g.first_fail_s, g.actual) == (False, 3.0, "2 takeover(s); first: gap 0.8 m < 1 m")
    ttc = K.takeover_rows({"takeovers": [{"t_s": 1.0, "reason": "ttc", "detail": "TTC 0.8 s < 1 s with veh3 (vehicle, 2.0 m/s)"}]})
    assert next(r for r in ttc if r.check == "ttc").who == "veh3 (vehicle, 2.0 m/s)"  # the road user named
    assert rows["custom"].passed is False and rows["custom"].first_fail_s == 5.0  # a reason the table does not know
    assert all(r.passed for r in K.takeover_rows({})) and len(K.takeover_rows({})) == len(K.TAKEOVER_RULES)


def test_a_record_without_metrics_still_gives_every_row():
    log = make_log(straight(20, V), ego_v=V)
    rows = K.criteria_rows({"scenario": "bare"}, log)
    groups = [r.group for r in rows]
    assert groups == sorted(groups, key=["Safety", "Comfort", "Progress", "nuPlan", "takeover rules"].index)
    assert len([g for g in groups if g == "Comfort"]) == 7 and len([g for g in groups if g == "nuPlan"]) == 9
    assert all(r.first_fail_s is None for r in rows if r.group != "takeover rules")
    assert K.step_log(log, 3).ego_xy.tolist() == [log.ego_xy[3].tolist()]
