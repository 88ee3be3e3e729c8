"""The projected TTC check on synthetic scenes with hand-computed contacts."""
import dataclasses

import numpy as np
import pytest

from driveirl.api import AgentKind
from driveirl.planning.proposals import PredictedAgents, ProposalSet
from driveirl.planning.ttc_check import TTCCheckConfig, ttc_violations

T = np.round(np.arange(81) * 0.1, 10)
EGO_L, EGO_W = 4.8, 1.8
CARS = TTCCheckConfig(kinds=(int(AgentKind.VEHICLE),))  # the default checks walkers and cyclists only


def straight(v):
    """One proposal along +x from x = 0 at constant speed v [m/s]."""
    x = v * T
    z = np.zeros_like(T)
    return ProposalSet(t=T, xy=np.stack([x, z], -1)[None], yaw=z[None], v=np.full((1, T.size), v),
                       a=z[None], s=x[None], accel=np.zeros(1), radius=np.full(1, np.inf))


def agents(rows, kind=AgentKind.VEHICLE):
    """rows: (x, y, yaw, v, length, width), each moving at constant velocity."""
    r = np.asarray(rows, float)
    d = np.stack([np.cos(r[:, 2]), np.sin(r[:, 2])], -1)
    xy = r[:, None, :2] + (r[:, 3, None] * T)[..., None] * d[:, None, :]
    n = len(r)
    return PredictedAgents(t=T, xy=xy, yaw=np.repeat(r[:, 2:3], T.size, 1),
                           v=np.repeat(r[:, 3:4], T.size, 1), length=r[:, 4], width=r[:, 5],
                           kind=np.full(n, kind, np.int8), valid=np.ones(n, bool))


@pytest.mark.parametrize("x_lead, expected", [(34.6, True), (34.7, False), (20.0, True)])
def test_stopped_car_ahead_hand_computed(x_lead, expected):
    """Ego at 10 m/s; a stopped 4.5 m car. At the last checked state (t = 2 s) the ego front is
    at 20 + 2.4 = 22.4 m and covers 10 m within the 1 s bound: contact when the car's rear,
    x_lead - 2.25, is at most 32.4 m, i.e. x_lead <= 34.65 m (touching counts)."""
    car = agents([(x_lead, 0.0, 0.0, 0.0, 4.5, 1.8)])
    assert ttc_violations(straight(10.0), car, 1, EGO_L, EGO_W, CARS).tolist() == [expected]
    assert ttc_violations(straight(10.0), car, 1, EGO_L, EGO_W).tolist() == [False]  # not checked by default


def test_walker_crossing_the_straight_projection():
    """Ego at 3 m/s; a 0.5 m walker at (4.5, -2.0) walking left at 1.3 m/s. At t_k = 0.2 s the
    ego front (3.0 m) reaches the walker's near side 4.25 m after 0.42 s, and the walker's
    left side (-1.49 m) reaches the ego's right side (-0.9 m) after 0.45 s: contact within 1 s.
    Walking right (away) it never meets the ego."""
    toward = agents([(4.5, -2.0, np.pi / 2, 1.3, 0.5, 0.5)], AgentKind.PEDESTRIAN)
    away = agents([(4.5, -2.0, -np.pi / 2, 1.3, 0.5, 0.5)], AgentKind.PEDESTRIAN)
    assert ttc_violations(straight(3.0), toward, 1, EGO_L, EGO_W).tolist() == [True]
    assert ttc_violations(straight(3.0), away, 1, EGO_L, EGO_W).tolist() == [False]


def test_standing_ego_rows_behind_and_stop_lines_are_not_checked():
    close = (8.0, 0.0, 0.0, 0.0, 4.5, 1.8)  # 3.35 m ahead of the ego front
    # a standing ego never violates (the metric's TTC needs v > 0.1 m/s)
    assert ttc_violations(straight(0.05), agents([close]), 1, EGO_L, EGO_W, CARS).tolist() == [False]
    # a car behind the ego closing in (3 vs 1 m/s; 1.35 m apart at t = 2 s): its centre is not ahead
    behind = agents([(-10.0, 0.0, 0.0, 3.0, 4.5, 1.8)])
    assert ttc_violations(straight(1.0), behind, 1, EGO_L, EGO_W, CARS).tolist() == [False]
    # rows past n_agents are the prediction's stop-line boxes: not road users
    pred = agents([(-40.0, 0.0, 0.0, 0.0, 4.5, 1.8), close])
    assert ttc_violations(straight(5.0), pred, 1, EGO_L, EGO_W, CARS).tolist() == [False]
    assert ttc_violations(straight(5.0), pred, 2, EGO_L, EGO_W, CARS).tolist() == [True]


def test_bound_and_horizon_settings():
    pred = agents([(40.0, 0.0, 0.0, 0.0, 4.5, 1.8)])  # car rear at 37.75 m
    # 10 m/s: at t = 2 s the gap is 15.35 m; a 2 s bound covers 20 m
    assert ttc_violations(straight(10.0), pred, 1, EGO_L, EGO_W, CARS).tolist() == [False]
    longer = dataclasses.replace(CARS, bound_s=2.0)
    assert ttc_violations(straight(10.0), pred, 1, EGO_L, EGO_W, longer).tolist() == [True]
    # checking states up to 3 s: the gap at 3 s is 5.35 m
    later = dataclasses.replace(CARS, states_horizon_s=3.0)
    assert ttc_violations(straight(10.0), pred, 1, EGO_L, EGO_W, later).tolist() == [True]


def test_the_reach_pre_filter_changes_nothing_on_random_scenes(monkeypatch):
    import driveirl.planning.ttc_check as tc

    rng = np.random.default_rng(5)
    P, N = 12, 30
    walkers = dataclasses.replace(agents(np.column_stack([
        rng.uniform(-5, 60, N), rng.uniform(-12, 12, N), rng.uniform(-np.pi, np.pi, N),
        rng.uniform(0, 3, N), np.full(N, 0.6), np.full(N, 0.6)])), kind=np.full(N, int(AgentKind.PEDESTRIAN), np.int8))
    props = [straight(v) for v in rng.uniform(0, 15, P)]
    prop = ProposalSet(t=T, **{f: np.concatenate([getattr(p, f) for p in props]) for f in
                               ("xy", "yaw", "v", "a", "s", "accel", "radius")})
    fast = ttc_violations(prop, walkers, N, EGO_L, EGO_W)
    assert fast.any() and not fast.all()
    ks = np.arange(2, 21, 2)  # the checked states
    kept = tc._reachable(np.arange(N), prop.xy[:, ks], np.cos(prop.yaw[:, ks]), np.sin(prop.yaw[:, ks]),
                         prop.v[:, ks], walkers, ks, EGO_L, EGO_W, 1.0)
    assert 0 < kept.size < N
    monkeypatch.setattr(tc, "_reachable", lambda ai, *a, **k: ai)  # no pre-filter
    np.testing.assert_array_equal(ttc_violations(prop, walkers, N, EGO_L, EGO_W), fast)
