"""PDM-Closed (driveirl/baselines/pdm_*.py) on hand-made scenes with known answers, its tracker,
its scorer's pieces, and one closed-loop run on real SUMO."""
from __future__ import annotations

import math

import numpy as np
import pytest

from driveirl.api import AgentKind, Agents, EgoState, Lane, MapContext, PlannerInput, PlanStatus, Route, Signal
from driveirl.baselines.pdm_closed import PDMClosedPlanner
from driveirl.baselines.pdm_scorer import savgol
from driveirl.baselines.pdm_tracker import _lqr_weights, lateral_lqr, simulate, TrackerConfig
from driveirl.geometry import arc_length, resample
from driveirl.registry import make_planner

LANE_W, LIMIT = 3.5, 15.0


def _road(n_lanes: int = 3, length: float = 400.0, width: float = LANE_W):
    lanes = []
    for i in range(n_lanes):
        y = (i - (n_lanes - 1) / 2) * width
        c = resample(np.array([[0.0, y], [length, y]]), 1.0)
        lanes.append(Lane(id=f"L{i}", centerline=c, width=width, speed_limit=LIMIT,
                          left=f"L{i + 1}" if i < n_lanes - 1 else None, right=f"L{i - 1}" if i > 0 else None))
    m = MapContext(lanes=tuple(lanes), lane_index={ln.id: k for k, ln in enumerate(lanes)})
    mid = lanes[n_lanes // 2]
    c = resample(mid.centerline, 0.5)
    return m, Route(lane_ids=(mid.id,), centerline=c, s=arc_length(c), speed_limit=np.full(len(c), LIMIT))


def _agents(rows) -> Agents:
    """rows: (x, y, yaw, v[, kind, length, width])."""
    n = len(rows)
    if n == 0:
        return Agents.empty(2)
    r = [tuple(x) + (AgentKind.VEHICLE, 4.6, 1.9)[len(x) - 4:] for x in rows]
    a = np.array([x[:4] for x in r], float)
    return Agents(ids=tuple(f"a{i}" for i in range(n)), kind=np.array([x[4] for x in r], np.int8), xy=a[:, :2],
                  yaw=a[:, 2], v=a[:, 3], a=np.zeros(n), length=np.array([x[5] for x in r], float),
                  width=np.array([x[6] for x in r], float), lane=np.full(n, -1, np.int32), lane_s=np.zeros(n),
                  valid=np.ones(n, bool))


def _plan(rows=(), v=10.0, x=50.0, y=0.0, planner=None, map_route=None, signals=()):
    m, r = map_route or _road()
    pl = planner or PDMClosedPlanner()
    pl.reset(m, r)
    ego = EgoState(t=0.0, x=x, y=y, yaw=0.0, v=v, a=0.0, steering=0.0)
    mp = MapContext(lanes=m.lanes, crosswalks=m.crosswalks, lane_index=m.lane_index, signals=tuple(signals))
    return pl.plan(PlannerInput(step=0, t=0.0, ego=ego, agents=_agents(list(rows)), map=mp, route=r)), pl


def test_empty_road_the_full_speed_centre_proposal_wins():
    res, pl = _plan(v=12.0)
    assert res.status == PlanStatus.NOMINAL
    assert pl.offset[res.chosen] == 0.0 and pl.fraction[res.chosen] == 1.0
    assert res.scores[res.chosen] == pytest.approx(1.0)
    assert res.proposals_xy.shape == (15, 41, 2) and res.scores.shape == (15,) and res.safe_mask.all()
    tr = res.trajectory
    assert len(tr.t) == 81 and tr.dt == pytest.approx(0.1)
    assert np.all(np.diff(tr.v) >= -1e-9) and tr.v.max() <= LIMIT + 1e-6  # IDM toward the limit
    np.testing.assert_allclose(tr.y, 0.0, atol=1e-9)


def test_stopped_lead_ahead_the_chosen_stops_behind_it():
    lead_x = 85.0  # 35 m ahead, centre to centre, standing in the ego's lane
    res, pl = _plan([(lead_x, 0.0, 0.0, 0.0)], v=10.0)
    assert res.status == PlanStatus.NOMINAL
    tr = res.trajectory
    assert tr.v[-1] < 0.2  # it stops (IDM creeps up to s0 = 1 m) ...
    assert tr.x.max() + 2.4 < lead_x - 2.3  # ... behind the lead, bumpers apart
    sim = res.info["simulated_xy"][res.chosen]
    assert sim[:, 0].max() + 2.4 < lead_x - 2.3  # and so does the simulated ego
    assert res.info["score_terms"]["no_collision"][res.chosen] == 1.0


def test_stopped_lead_close_ahead_every_proposal_brakes_behind_it():
    """A standing car 15 m ahead at 8 m/s: whatever the target speed, IDM brakes behind it
    (at most 3 m/s^2) and the simulated ego does not touch it."""
    res, pl = _plan([(70.0, 0.0, 0.0, 0.0)], v=8.0)
    assert res.status == PlanStatus.NOMINAL and res.scores[res.chosen] > 0.0
    assert (res.info["score_terms"]["no_collision"][pl.offset == 0.0] == 1.0).all()
    assert res.trajectory.v[-1] < 0.1 and res.trajectory.x.max() + 2.4 < 70.0 - 2.3
    assert res.info["simulated_xy"][res.chosen][:, 0].max() + 2.4 < 70.0 - 2.3


def test_oncoming_box_in_the_left_offset_zeroes_those_proposals():
    # a car coming the other way, half in the +1 m path's corridor, clear of the centre's
    res, pl = _plan([(90.0, 2.2, math.pi, 10.0)], v=10.0)
    left = pl.offset == 1.0
    np.testing.assert_array_equal(res.scores[left], 0.0)
    assert (res.info["score_terms"]["no_collision"][left] == 0.0).all()
    assert (res.scores[~left] > 0.0).all()
    assert pl.offset[res.chosen] != 1.0


def test_offsets_off_the_road_break_drivable_area():
    """On a one-lane road (3 m) the +-1 m paths put a corner 0.4 m off the lane (beyond the 0.3 m
    margin): DAC 0 for them only."""
    res, pl = _plan(v=10.0, map_route=_road(n_lanes=1, width=3.0))
    off = pl.offset != 0.0
    assert (res.info["score_terms"]["drivable"][off] == 0.0).all()
    assert (res.info["score_terms"]["drivable"][~off] == 1.0).all()
    assert pl.offset[res.chosen] == 0.0


def test_red_stop_line_stops_the_ego():
    m, r = _road()
    sig = Signal(tls_id="j", stop_xy=np.array([100.0, 0.0]), state="r", route_s=100.0, yaw=0.0)
    res, _ = _plan(v=10.0, map_route=(m, r), signals=[sig])
    tr = res.trajectory
    assert tr.v[-1] < 0.5 and tr.x.max() + 2.4 < 100.0  # IDM creeps up to s0 = 1 m
    green = Signal(tls_id="j", stop_xy=np.array([100.0, 0.0]), state="g", route_s=100.0, yaw=0.0)
    res, _ = _plan(v=10.0, map_route=(m, r), signals=[green])
    assert res.trajectory.x.max() > 100.0


def test_pedestrian_on_a_crosswalk_ahead_the_ego_waits_before_it():
    m, r = _road()
    cw = np.array([[90.0, -6.0], [93.0, -6.0], [93.0, 6.0], [90.0, 6.0]])
    m = MapContext(lanes=m.lanes, lane_index=m.lane_index, crosswalks=(cw,))
    walker = [(91.5, 4.0, -math.pi / 2, 1.3, AgentKind.PEDESTRIAN, 0.5, 0.6)]
    res, pl = _plan(walker, v=10.0, map_route=(m, r))
    assert res.info["n_obstacles"] == 2  # the walker and the crosswalk's box
    assert res.trajectory.x.max() + 2.4 < 90.0 and res.trajectory.v[-1] < 0.5
    res, _ = _plan(walker, v=10.0, map_route=(m, r), planner=PDMClosedPlanner(crosswalk_yield=False))
    assert res.info["n_obstacles"] == 1


def test_a_follower_in_the_lane_is_not_the_egos_fault():
    """A faster car right behind: its constant-velocity forecast runs into every slow proposal;
    that is a rear collision (never at fault), and PDM's first-contact rule must not brake."""
    res, pl = _plan([(38.0, 0.0, 0.0, 14.0)], v=5.0)
    assert (res.info["score_terms"]["no_collision"] == 1.0).all() and not res.info["emergency_brake"]
    # the same car one lane over, where the +1 m proposals cut in front of it, is judged
    res, pl = _plan([(38.0, 3.5, 0.0, 14.0)], v=5.0)
    assert res.status == PlanStatus.NOMINAL


def test_imminent_collision_brakes():
    """A car cutting across right in front of the ego: every proposal hits it within 2 s."""
    res, _ = _plan([(58.0, -3.0, math.pi / 2, 6.0)], v=12.0)
    assert res.status == PlanStatus.SAFETY_FALLBACK and res.info["emergency_brake"]
    tr = res.trajectory
    assert tr.a[0] == pytest.approx(-4.05) and tr.v[-1] == 0.0


def test_determinism():
    rows = [(80.0, 0.0, 0.0, 5.0), (60.0, 3.5, 0.0, 12.0), (30.0, -3.5, 0.0, 9.0), (75.0, 6.0, -math.pi / 2, 1.2,
                                                                                   AgentKind.PEDESTRIAN, 0.5, 0.6)]
    a, _ = _plan(rows)
    b, _ = _plan(rows, planner=make_planner("pdm_closed"))
    assert a.chosen == b.chosen and np.array_equal(a.scores, b.scores)
    assert np.array_equal(a.proposals_xy, b.proposals_xy)
    for k in ("x", "y", "yaw", "v", "a"):
        assert np.array_equal(getattr(a.trajectory, k), getattr(b.trajectory, k))


# ------------------------------------------------------------------ tracker
def _ref_along(xy_of_s, yaw_of_s, kappa, v: float, n: int = 81, dt: float = 0.1):
    """The rear axle's reference along a path: half a wheelbase behind the box centre's."""
    s = v * dt * np.arange(n) - 0.5 * TrackerConfig().wheelbase_m
    return xy_of_s(s)[None], yaw_of_s(s)[None], np.full((1, n), v), np.full((1, n), kappa)


def test_lqr_tracks_a_straight_centreline():
    xy, yaw, v, k = _ref_along(lambda s: np.stack([s, np.zeros_like(s)], -1), np.zeros_like, 0.0, 10.0)
    sim = simulate(xy, yaw, v, k, (0.0, 0.0, 0.0, 10.0, 0.0, 0.0), 40, 0.1)
    assert np.abs(sim.xy[0, :, 1]).max() < 1e-9 and np.abs(sim.xy[0, :, 0] - 1.0 * np.arange(41)).max() < 1e-6
    # from 0.5 m off the line it converges, without overshoot
    sim = simulate(xy, yaw, v, k, (0.0, 0.5, 0.0, 10.0, 0.0, 0.0), 40, 0.1)
    # (nuPlan's LQR weights are underdamped: about 20 % overshoot)
    assert abs(sim.xy[0, -1, 1]) < 0.1 and sim.xy[0, :, 1].max() <= 0.5 + 1e-9 and sim.xy[0, :, 1].min() > -0.15


def test_lqr_tracks_a_curved_centreline():
    R, v = 40.0, 8.0  # a left curve, 1.6 m/s^2 lateral
    xy, yaw, vv, k = _ref_along(lambda s: np.stack([R * np.sin(s / R), R * (1 - np.cos(s / R))], -1),
                                lambda s: s / R, 1.0 / R, v)
    L = TrackerConfig().wheelbase_m
    y0 = float(yaw[0, 0])  # in the curve already: rear axle on it, steady-state steering
    c0 = xy[0, 0] + 0.5 * L * np.array([math.cos(y0), math.sin(y0)])
    sim = simulate(xy, yaw, vv, k, (c0[0], c0[1], y0, v, 0.0, math.atan(L / R)), 40, 0.1)
    r = np.hypot(sim.xy[0, :, 0], sim.xy[0, :, 1] - R)
    # the box centre stays on the curve (+ 2.6 cm: half a wheelbase ahead of a rear axle on it)
    assert np.abs(r - math.hypot(R, 0.5 * L)).max() < 0.01
    assert np.abs(sim.v[0] - v).max() < 1e-6


def test_closed_form_lqr_matches_the_matrix_product():
    cfg, dt, N = TrackerConfig(), 0.1, 10
    rng = np.random.default_rng(1)
    v, beta = rng.uniform(0, 15, 6), rng.uniform(-0.3, 0.3, 6)
    kap = rng.uniform(-0.1, 0.1, (6, N))
    e = rng.normal(size=(3, 6)) * 0.3
    vp = v[:, None] + beta[:, None] * np.arange(N)
    u = lateral_lqr(*e, vp, kap, dt, cfg)
    want = []
    for p in range(6):  # the composed Euler steps, as tuplan_garage builds them
        A, B, g = np.eye(3), np.zeros(3), np.zeros(3)
        for j in range(N):
            M = np.eye(3)
            M[0, 1], M[1, 2] = vp[p, j] * dt, vp[p, j] * dt / cfg.wheelbase_m
            A, B, g = M @ A, M @ B + [0, 0, dt], M @ g + [0, -vp[p, j] * kap[p, j] * dt, 0]
        z = A @ e[:, p] + g
        z[1:] = (z[1:] + np.pi) % (2 * np.pi) - np.pi
        Q = np.diag(cfg.q_lat)
        want.append(-(B @ Q @ z) / (B @ Q @ B + cfg.r_lat))
    np.testing.assert_allclose(u, want, atol=1e-12)
    W, _ = _lqr_weights(N)
    assert W.shape == (N, 5)


def test_savgol_matches_a_polynomial_fit():
    t = np.arange(41) * 0.1
    y = 1.0 + 2.0 * t - 0.5 * t ** 2
    np.testing.assert_allclose(savgol(y[None], 41, 2)[0], y, atol=1e-9)
    np.testing.assert_allclose(savgol(y[None], 5, 2, 1, 0.1)[0], 2.0 - t, atol=1e-9)
    np.testing.assert_allclose(savgol(y[None], 8, 2, 2, 0.1)[0], -1.0, atol=1e-8)


# ------------------------------------------------------------------ closed loop on SUMO
def test_closed_loop_on_sumo_without_collision():
    from cosim.closed_loop.runner import simulate as run
    from cosim.metrics import compute_metrics
    from cosim.scenarios.schema import parse_scenario

    d = dict(name="pdm_straight", network="straight", duration_s=10.0, step_s=0.1, seed=5, warmup_s=20.0,
             ego=dict(route="main", start_lane=1, start_pos_m=250.0, speed_mps=12.0),
             traffic=dict(flows=[dict(route="main", vehs_per_hour=1200, depart_lane="1")]),
             events=[dict(id="lead", action=dict(type="spawn_vehicle", gap_m=25.0)),
                     dict(trigger=dict(type="time", at_s=3.0), action=dict(type="brake", target="lead",
                                                                              decel_mps2=3.0))])
    out = run(parse_scenario(d), "pdm_closed", {})
    m = compute_metrics(out.log, None)
    assert not m["any_collision"]
    assert out.log.n_steps >= 99 and out.log.ego_v.max() > 1.0


def test_bench_times_pdm_closed(capsys):
    import json

    from driveirl.cli import main
    from driveirl.evaluation.bench import run_bench

    out = run_bench(n_agents=10, iters=3, warmup=1, planner="pdm_closed")
    assert out["planner"] == "pdm_closed" and out["n_proposals"] == 15 and out["n_agents"] == 10
    assert {"forecast", "proposals", "simulate", "score", "total"} <= set(out["stages_p50_ms"])
    assert main(["bench", "--planner", "pdm_closed", "--agents", "5", "--iters", "2", "--warmup", "0"]) == 0
    assert json.loads(capsys.readouterr().out)["n_proposals"] == 15
    assert main(["bench", "--planner", "no_such", "--iters", "1"]) == 2
    assert "unknown planner 'no_such'" in capsys.readouterr().err
