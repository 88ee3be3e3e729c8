"""Yielding at crosswalks: polygon geometry, which crosswalks are in use, and the planner's rule
on a synthetic straight road with a crosswalk 4 m wide at x = 80..84."""
import numpy as np
import pytest

from driveirl.api import AgentKind, Agents, EgoState, Lane, MapContext, PlannerInput, Route
from driveirl.planning.crosswalk import blocked_crosswalks, enters_blocked, points_in_polygon
from driveirl.geometry import arc_length, resample
from driveirl.planning.planner import DriveIRLPlanner

CW = np.array([[80.0, -8.0], [84.0, -8.0], [84.0, 8.0], [80.0, 8.0]])


def _road():
    c = resample(np.array([[0.0, 0.0], [300.0, 0.0]]), 1.0)
    m = MapContext(lanes=(Lane("L", c, 3.5, 15.6),), crosswalks=(CW,), lane_index={"L": 0})
    return m, Route(("L",), c, arc_length(c), np.full(len(c), 15.6))


def _peds(rows):
    """rows: (x, y, yaw, v) per pedestrian."""
    n = len(rows)
    a = np.array(rows, float).reshape(n, 4)
    return Agents(ids=tuple(f"p{i}" for i in range(n)), kind=np.full(n, AgentKind.PEDESTRIAN, np.int8),
                  xy=a[:, :2], yaw=a[:, 2], v=a[:, 3], a=np.zeros(n), length=np.full(n, 0.5),
                  width=np.full(n, 0.5), lane=np.full(n, -1, np.int32), lane_s=np.zeros(n),
                  valid=np.ones(n, bool))


def test_points_in_polygon():
    pts = np.array([[82.0, 0.0], [79.9, 0.0], [84.1, 0.0], [82.0, 7.9], [82.0, -8.1]])
    assert points_in_polygon(pts, CW).tolist() == [True, False, False, True, False]


@pytest.mark.parametrize("row, blocked", [
    ((82.0, -6.0, np.pi / 2, 1.3), True),    # 6 m right of the route, walking toward it
    ((82.0, 1.5, np.pi / 2, 1.3), True),     # just past the route (within 0.95 + 1 m), walking away
    ((82.0, 3.0, np.pi / 2, 1.3), False),    # 3 m past it, walking away: cleared
    ((82.0, -12.0, np.pi / 2, 1.3), False),  # not on the crosswalk yet (4 m from it)
    ((82.0, 1.0, np.pi / 2, 0.0), False),    # standing: left to the box checks
    ((82.0, 8.4, -np.pi / 2, 1.3), True),    # 0.4 m off the polygon's end, walking toward the route
    ((82.0, -6.0, 0.0, 1.3), False),         # walking along the road, not toward the route
])
def test_which_crosswalks_are_in_use(row, blocked):
    m, r = _road()
    out = blocked_crosswalks(m.crosswalks, r, _peds([row]), ego_width=1.9)
    assert (len(out) == 1) is blocked


def test_a_crosswalk_the_route_does_not_cross_is_ignored():
    m, r = _road()
    far = CW + np.array([0.0, 30.0])  # beside the road, not across the route
    assert blocked_crosswalks((far,), r, _peds([(82.0, 25.0, np.pi / 2, 1.3)]), 1.9) == []


def test_enters_blocked_front_corners_while_moving():
    T = 5
    xs = np.array([[70.0, 72.0, 74.0, 76.0, 77.5],    # front bumper at 79.9: stops before it
                   [70.0, 73.0, 76.0, 79.0, 82.0],    # drives in
                   [70.0, 73.0, 76.0, 77.5, 77.7]])   # front at 80.1 at the end: enters
    xy = np.stack([xs, np.zeros_like(xs)], -1)
    v = np.ones((3, T))
    a = np.zeros((3, T))
    yaw = np.zeros((3, T))
    out = enters_blocked([CW], xy, yaw, v, a, ego_length=4.8, ego_width=1.9)
    assert out.tolist() == [False, True, True]
    v_stopped = v.copy()
    v_stopped[2, -1] = 0.0  # standing when it touches: not entering while moving
    assert enters_blocked([CW], xy, yaw, v_stopped, a, 4.8, 1.9).tolist() == [False, True, False]
    # touching it at 0.04 m/s: braking there is stopping, holding that speed is creeping in
    v_slow = v.copy()
    v_slow[2, -1] = 0.04
    a_brake = a.copy()
    a_brake[2, -1] = -1.0
    assert enters_blocked([CW], xy, yaw, v_slow, a_brake, 4.8, 1.9).tolist() == [False, True, False]
    assert enters_blocked([CW], xy, yaw, v_slow, a, 4.8, 1.9).tolist() == [False, True, True]
    # 1.5 m deep in the crosswalk at t = 0: it is cleared, not yielded to; a nose 0.5 m in
    # after a stop still yields
    # (the rows start with the front bumper at 72.4)
    assert not enters_blocked([CW], xy + np.array([81.5 - 72.4, 0.0]), yaw, v, a, 4.8, 1.9).any()
    assert enters_blocked([CW], xy + np.array([80.5 - 72.4, 0.0]), yaw, v, a, 4.8, 1.9).all()


def _scene(ego_x, ego_v, peds):
    m, r = _road()
    e = EgoState(t=5.0, x=ego_x, y=0.0, yaw=0.0, v=ego_v, a=0.0, steering=0.0)
    hist = tuple(EgoState(t=5.0 - 0.1 * k, x=ego_x - ego_v * 0.1 * k, y=0.0, yaw=0.0, v=ego_v,
                          a=0.0, steering=0.0) for k in range(10, 0, -1))
    return PlannerInput(step=50, t=5.0, ego=e, agents=_peds(peds), map=m, route=r, ego_history=hist), m, r


def fastest(features, proposals):
    return proposals.accel.copy()


def _plan(inp, m, r, **kw):
    pl = DriveIRLPlanner(scorer=fastest, **kw)
    pl.reset(m, r)
    return pl.plan(inp)


def _drive(crosswalk_yield: bool, steps: int = 90):
    """Closed loop on the synthetic road: the ego follows each plan exactly for 0.1 s; the
    walker starts 6 m right of the route and walks across it at 1.3 m/s. Returns per step
    (t, ego front x, walker y)."""
    x, v, a = 50.0, 8.0, 0.0
    pl = DriveIRLPlanner(scorer=fastest, crosswalk_yield=crosswalk_yield)
    out, hist = [], []
    for k in range(steps):
        t = 5.0 + 0.1 * k
        py = -6.0 + 1.3 * 0.1 * k
        inp, m, r = _scene(x, v, [(82.0, py, np.pi / 2, 1.3)])
        e = EgoState(t=t, x=x, y=0.0, yaw=0.0, v=v, a=a, steering=0.0)
        inp = PlannerInput(step=k, t=t, ego=e, agents=inp.agents, map=m, route=r,
                           ego_history=tuple(hist[-10:]))
        if k == 0:
            pl.reset(m, r)
        tr = pl.plan(inp).trajectory
        hist.append(e)
        x, v, a = float(tr.x[1]), float(tr.v[1]), float(tr.a[1])
        out.append((0.1 * (k + 1), x + 2.4, py + 0.13))
    return np.array(out)


def test_planner_waits_for_a_walker_crossing_its_path():
    # the walker blocks the crosswalk until it is 0.95 + 1 m past the route: (6 + 1.95) / 1.3
    # = 6.1 s. With the rule the ego's front stays out of the crosswalk (x < 80) until then and
    # drives on after; without it the fastest safe plan enters while the walker is crossing
    run = _drive(True)
    blocking = run[:, 2] < 1.95
    # (up to a few cm: the stop's last step, and speeds <= 0.05 m/s count as standing)
    assert run[blocking, 1].max() < 80.1
    assert run[-1, 1] > 84.0  # it went on once the walker had cleared
    free = _drive(False)
    assert free[blocking, 1].max() > 80.0


def test_planner_goes_on_when_it_is_too_close_to_stop():
    # 10 m before the crosswalk at 12 m/s nothing can stop in time: the rule does not apply
    # (the filter's box checks still do), so the planner is not left without a safe proposal
    inp, m, r = _scene(67.6, 12.0, [(82.0, -7.0, np.pi / 2, 1.3)])
    res = _plan(inp, m, r)
    assert res.info["crosswalks_blocked"] == 1 and res.info["crosswalk_yield"] is False
    assert res.status.name == "NOMINAL"
