"""Yielding at crosswalks (cosim/closed_loop/yielding.py): synthetic cases with known answers,
the log-wide count and the clearance metric, then a real SUMO run: IDM drives through the occupied
mid-block crosswalk of scenarios/pedestrian_crossing.yaml and is taken over, the expert is not."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cosim import metrics as M
from cosim.closed_loop.yielding import (CrosswalkYield, YieldRule, crossing_axes, crosswalk_yield_record,
                                        pad_polygons, polygon_distance)
from driveirl.api import AgentKind
from driveirl.geometry import box_point_distance
from driveirl.runlog import MODE_EXPERT
from tests.test_metrics import make_log

L, W = 4.8, 1.9
# a 4 m deep crosswalk across a road along +x: x in [10, 14], y in [-10, 10]
CW = (np.array([[10.0, -10.0], [14.0, -10.0], [14.0, 10.0], [10.0, 10.0]]),)
NORTH, SOUTH = np.pi / 2, -np.pi / 2


def step(judge, front_x, v, peds=(), yaw=0.0, y=0.0):
    """One step of the judge: the ego (heading ``yaw``) with its front bumper centre at
    (front_x, y); pedestrians (x, y, heading, speed)."""
    c = np.array([front_x - L / 2 * np.cos(yaw), y - L / 2 * np.sin(yaw)])
    p = np.array(peds, float).reshape(-1, 4)
    n = len(p)
    return judge.step(c, yaw, v, L, W, np.full(n, AgentKind.PEDESTRIAN, np.int8), p[:, :2], p[:, 2], p[:, 3],
                      np.ones(n, bool), CW)


def drive(steps, rule=YieldRule()):
    """Feed (front_x, v, peds) per step; the first violation as (step index, Violation) or None."""
    judge = CrosswalkYield(rule)
    for k, s in enumerate(steps):
        r = step(judge, *s)
        if r is not None:
            return k, r
    return None


WALKER = (12.0, -3.0, NORTH, 1.3)  # on the crosswalk, 3 m right of the ego's path, walking toward it


def test_entering_at_speed_in_front_of_an_approaching_walker_is_a_failure_to_yield():
    k, v = drive([(8.6, 13.9, [WALKER]), (10.0 + 1.39, 13.9, [WALKER])])
    assert k == 1 and v.crosswalk == 0 and v.pedestrians == 1 and v.speed_mps == 13.9
    assert abs(v.along_m) == pytest.approx(3.0)  # 3 m along the crossing from the conflict point
    # ego box: front x = 11.39, so the walker is 0.61 m ahead of it and 3 - 0.95 = 2.05 m beside it
    assert v.clearance_m == pytest.approx(float(np.hypot(0.61, 2.05)))


@pytest.mark.parametrize("walker", [
    (12.0, 1.0, NORTH, 1.3),  # in the conflict zone (|s| < 0.95 + 1 m), walking away: still in the way
    (12.0, 1.5, NORTH, 0.0),  # standing in the zone
    (12.0, 9.5, SOUTH, 1.3),  # 9.5 m left, walking toward the path (< jmCrossingGap 10 m)
    (12.0, -3.0, NORTH, 1.3),
    (9.7, -3.0, NORTH, 1.3),  # 0.3 m before the stripes, stepping on toward the path
])
def test_who_has_priority(walker):
    assert drive([(8.6, 13.9, [walker]), (11.0, 13.9, [walker])]) is not None


@pytest.mark.parametrize("walker", [
    (12.0, 3.0, NORTH, 1.3),  # past the ego's path, walking away on the far side
    (12.0, -3.0, SOUTH, 1.3),  # walking away on its own side
    (12.0, -5.0, NORTH, 0.0),  # standing outside the zone (waiting)
    (12.0, 10.5, SOUTH, 1.3),  # approaching, but farther than 10 m
    (12.0, -3.0, 0.0, 1.3),  # walking along the road (across the crossing), not toward the path
    (9.7, -1.0, 0.0, 1.3),  # on the kerb in line with the lane, not on the stripes: no zone
    (30.0, -3.0, NORTH, 1.3),  # on no crosswalk the ego is on
])
def test_who_has_no_priority(walker):
    assert drive([(8.6, 13.9, [walker]), (11.0, 13.9, [walker])]) is None


def test_stopping_before_or_creeping_onto_it_is_yielding_and_driving_on_is_judged():
    stop = [(8.0, 5.0, [WALKER]), (8.8, 4.0, [WALKER]), (9.3, 2.0, [WALKER]), (9.5, 0.5, [WALKER])]
    stop += [(9.5, 0.0, [WALKER])] * 20
    assert drive(stop) is None  # stops 0.5 m before the stripes
    creep = [(9.0, 0.8, [WALKER]), (10.2, 0.8, [WALKER]), (10.3, 0.5, [WALKER]), (10.3, 0.0, [WALKER])]
    assert drive(creep) is None  # nose 0.3 m on the stripes at <= 1 m/s
    k, _ = drive(creep + [(10.5, 2.0, [WALKER])])  # then drives on while the walker is still coming
    assert k == 4
    gone = (12.0, 4.0, NORTH, 1.3)  # ... or waits until the walker is past its path
    assert drive(creep + [(10.5, 2.0, [gone]), (11.0, 3.0, [gone])]) is None


def test_each_entry_is_judged_once_and_a_walker_stepping_on_later_is_not_a_failure():
    clear = (12.0, -11.0, NORTH, 1.3)  # 11 m away: the ego may go
    assert drive([(9.0, 10.0, [clear]), (10.5, 10.0, [clear]), (11.5, 10.0, [WALKER]), (12.5, 10.0, [WALKER])]) is None
    j = CrosswalkYield()
    hits = [step(j, x, 10.0, [WALKER]) is not None for x in (9.0, 10.5, 11.5, 12.5, 15.0)]
    assert hits == [False, True, False, False, False]  # one entry, one failure


def test_a_crosswalk_the_ego_is_already_on_when_checking_starts_counts_as_entered():
    assert drive([(11.0, 10.0, [WALKER]), (12.0, 10.0, [WALKER])]) is None  # moving through: entered before
    assert drive([(10.3, 0.0, [WALKER]), (10.5, 2.0, [WALKER])])[0] == 1  # standing on it: judged when it goes


def test_a_turning_ego_is_measured_along_the_crossing():
    # the ego turns right onto a road along -y: its crosswalk spans x in [-10, 10] at y in [-14, -10]
    cw = (np.array([[-10.0, -14.0], [10.0, -14.0], [10.0, -10.0], [-10.0, -10.0]]),)
    yaw = np.radians(-66.0)
    axes = crossing_axes(pad_polygons(cw), yaw)
    assert abs(axes[0, 0]) == pytest.approx(1.0)  # walking along x, not along the 4 m edge
    judge = CrosswalkYield()
    args = dict(kind=np.full(1, AgentKind.PEDESTRIAN, np.int8), valid=np.ones(1, bool), crosswalks=cw)
    front = lambda y: np.array([0.0, y]) - L / 2 * np.array([np.cos(yaw), np.sin(yaw)])
    walker_along_kerb = dict(xy=np.array([[-1.3, -14.3]]), yaw=np.array([NORTH]), v=np.array([1.25]))
    for y in (-9.0, -10.5):  # a walker on the kerb beside it, walking along the road: no priority
        assert judge.step(front(y), yaw, 5.0, L, W, **walker_along_kerb, **args) is None
    judge.reset()
    crossing = dict(xy=np.array([[-3.0, -12.0]]), yaw=np.array([0.0]), v=np.array([1.25]))
    for y, hit in ((-9.0, False), (-10.5, True)):  # one on the stripes walking toward its path
        assert (judge.step(front(y), yaw, 5.0, L, W, **crossing, **args) is not None) == hit


def test_polygon_distance_and_clearance_by_hand():
    poly = pad_polygons(CW)
    d = polygon_distance(np.array([[12.0, 0.0], [9.0, 0.0], [15.0, 11.0]]), poly)[:, 0]
    assert d == pytest.approx([0.0, 1.0, np.hypot(1.0, 1.0)])
    # ego centre (0, 0) heading +x, 4.8 x 1.9: half extents 2.4, 0.95
    pts = np.array([[5.4, 3.95], [1.0, 2.95], [0.0, 0.0], [-2.4, 0.0]])
    assert box_point_distance((0.0, 0.0), 0.0, L, W, pts) == pytest.approx([np.hypot(3.0, 3.0), 2.0, 0.0, 0.0])
    # rotated 90 degrees: the box spans y in [-2.4, 2.4]
    assert box_point_distance((0.0, 0.0), np.pi / 2, L, W, np.array([[0.0, 5.4]])) == pytest.approx([3.0])


def _pedestrian_log(walker_y=-3.0, walker_vy=1.3):
    """The ego at 10 m/s along +x through CW; one walker at x = 12 (on it), walking along y."""
    T = 30
    ego = np.stack([np.arange(T) * 1.0, np.zeros(T)], axis=1)  # centre x 0 .. 29: front 2.4 .. 31.4
    ped = np.stack([np.full(T, 12.0), walker_y + walker_vy * 0.1 * np.arange(T)], axis=1)[:, None]
    return make_log(ego, ego_v=10.0, agents_xy=ped, agents_yaw=NORTH if walker_vy >= 0 else SOUTH,
                    agents_v=abs(walker_vy), agents_kind=AgentKind.PEDESTRIAN, agents_length=0.215, agents_width=0.478)


def test_the_log_count_and_the_clearance_metric():
    log = _pedestrian_log()
    rec = crosswalk_yield_record(log, CW)
    # the front (x = centre + 2.4) is first on the stripes at x = 10.4, step 8 (t = 0.8 s)
    assert rec == {"crosswalk_yield_violations": 1, "crosswalk_yield_planner_violations": 1, "crosswalk_yield_first_t_s": 0.8}
    expert = dataclasses.replace(log, ego_mode=np.full(log.n_steps, MODE_EXPERT, np.int8))
    assert crosswalk_yield_record(expert, CW)["crosswalk_yield_planner_violations"] == 0
    assert crosswalk_yield_record(_pedestrian_log(walker_y=3.0), CW)["crosswalk_yield_violations"] == 0  # walking away
    assert crosswalk_yield_record(log, ())["crosswalk_yield_violations"] == 0  # no crosswalks
    # clearance: per step hypot(max(|12 - x_c| - 2.4, 0), max(|y_p| - 0.95, 0)); the smallest at
    # step 14 (x_c = 14, y_p = -1.18), the walker beside the box: 1.18 - 0.95 = 0.23 m
    m = M.compute_metrics(log)
    k = np.arange(log.n_steps)
    by_hand = np.hypot(np.maximum(np.abs(12.0 - k) - 2.4, 0.0), np.maximum(np.abs(-3.0 + 0.13 * k) - 0.95, 0.0))
    assert int(np.argmin(by_hand)) == 14 and m["min_pedestrian_clearance_m"] == pytest.approx(0.23)
    assert m["min_pedestrian_clearance_m"] == pytest.approx(float(box_point_distance(log.ego_xy[:, None], log.ego_yaw[:, None], L, W,
                                                                            log.agents_xy).min()))
    # not part of Safety: still the paper's mean of four checks (docs/metrics.md)
    assert m["safety"] == np.mean([not m["collision"], not m["offroad"], m["ttc_within_bound"], not m["tailgate"]])
    standing = dataclasses.replace(log, ego_v=np.full(log.n_steps, 0.5))  # creeping: no near miss
    assert M.compute_metrics(standing)["min_pedestrian_clearance_m"] is None
    assert M.compute_metrics(dataclasses.replace(log, agents_kind=np.zeros_like(log.agents_kind)))["min_pedestrian_clearance_m"] is None


# ---- closed loop (real SUMO) ------------------------------------------------------------------
def test_idm_is_taken_over_at_the_occupied_crosswalk_and_the_expert_is_not():
    from cosim.closed_loop.runner import simulate
    from cosim.scenarios.schema import load_scenario

    sc = load_scenario("scenarios/pedestrian_crossing.yaml", overrides={"duration_s": 14.0})
    idm = simulate(sc, "idm", {})
    first = idm.takeovers[0]
    assert first["reason"] == "crosswalk_yield" and 11.0 < first["t_s"] < 13.5, idm.takeovers
    assert idm.crosswalk_yield["crosswalk_yield_planner_violations"] == 1
    # the expert stops for the walkers and enters the crosswalk after they have passed its path (t ~ 23 s)
    expert = simulate(load_scenario("scenarios/pedestrian_crossing.yaml", overrides={"duration_s": 26.0}), "expert")
    assert expert.crosswalk_yield["crosswalk_yield_violations"] == 0
    assert expert.log.ego_xy[-1, 1] > idm.log.ego_xy[int(round(first["t_s"] / 0.1)), 1]  # it did get over it
