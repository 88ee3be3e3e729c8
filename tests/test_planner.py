import json
import subprocess
import sys
import warnings

import numpy as np
import pytest

from driveirl.api import AgentKind, Agents, EgoState, Lane, MapContext, Planner, PlannerInput, PlanStatus, Route
from driveirl.evaluation.bench import bench_config, run_bench, synthetic_scene
from driveirl.geometry import arc_length, resample
from driveirl.planning.planner import DriveIRLPlanner
from driveirl.planning.proposals import ProposalSet

STAGES = {"generate", "predict", "filter", "features", "score", "total"}


def scene(agents_rows=(), ego_v=10.0, ego_y=0.0):
    c = resample(np.array([[0.0, 0.0], [300.0, 0.0]]), 1.0)
    lane = Lane("L", c, 3.5, 15.6)
    m = MapContext(lanes=(lane,), lane_index={"L": 0})
    r = Route(("L",), c, arc_length(c), np.full(len(c), 15.6))
    n = len(agents_rows)
    rows = list(zip(*agents_rows)) if n else [()] * 3
    ag = Agents(ids=tuple(f"a{i}" for i in range(n)), kind=np.zeros(n, np.int8),
                xy=np.stack([rows[0], rows[1]], 1).astype(float) if n else np.zeros((0, 2)),
                yaw=np.zeros(n), v=np.array(rows[2], float) if n else np.zeros(0), a=np.zeros(n),
                length=np.full(n, 4.5), width=np.full(n, 1.9),
                lane=np.where(np.abs(np.array(rows[1] if n else [], float)) < 1.0, 0, -1).astype(np.int32),
                lane_s=np.array(rows[0], float) if n else np.zeros(0), valid=np.ones(n, bool))
    e = EgoState(t=5.0, x=50.0, y=ego_y, yaw=0.0, v=ego_v, a=0.0, steering=0.0)
    hist = tuple(EgoState(t=5.0 - 0.1 * k, x=50.0 - ego_v * 0.1 * k, y=ego_y, yaw=0.0, v=ego_v,
                          a=0.0, steering=0.0) for k in range(10, 0, -1))
    return PlannerInput(step=50, t=5.0, ego=e, agents=ag, map=m, route=r, ego_history=hist), m, r


def fastest(features, proposals: ProposalSet):
    """Stand-in scorer: prefers the highest commanded acceleration."""
    return proposals.accel.copy()


def test_protocol_and_stand_in_scorer_picks_best_safe():
    inp, m, r = scene([(75.0, 0.0, 0.0)])  # a stopped car 25 m ahead
    pl = DriveIRLPlanner(scorer=fastest)
    assert isinstance(pl, Planner) and pl.name == "driveirl"
    pl.reset(m, r)
    res = pl.plan(inp)
    assert res.status == PlanStatus.NOMINAL
    P = res.proposals_xy.shape[0]
    assert res.safe_mask.shape == (P,) and res.scores.shape == (P,)
    assert np.all(np.isneginf(res.scores[~res.safe_mask]))
    assert np.all(np.isfinite(res.scores[res.safe_mask]))
    assert 0 < res.safe_mask.sum() < P  # the fast ones are filtered out
    assert res.chosen == int(np.argmax(res.scores))
    assert res.safe_mask[res.chosen]
    assert STAGES <= set(res.timing_ms)
    assert res.info["untrained"] is False
    tr = res.trajectory
    assert tr.t[0] == pytest.approx(5.0) and tr.dt == pytest.approx(0.1)
    assert tr.x[0] == pytest.approx(50.0) and len(tr.x) == 81
    # the chosen plan, followed for 1 s and then braked (the filter's recursive check), stops at
    # least 1.5 m behind the car; beyond that second it is replanned
    assert 1.5 - 1e-9 <= res.info["min_gap"] < 3.0


def test_safety_filter_off_makes_all_eligible():
    inp, m, r = scene([(75.0, 0.0, 0.0)])
    pl = DriveIRLPlanner(scorer=fastest, safety_filter=False)
    pl.reset(m, r)
    res = pl.plan(inp)
    assert res.safe_mask.all() and np.all(np.isfinite(res.scores))
    assert res.info["chosen_accel"] == 1.5


def test_fallback_when_nothing_is_safe():
    inp, m, r = scene([(50.0 + 2.4 + 3.0 + 2.25, 0.0, 0.0)], ego_v=10.0)  # 3 m ahead at 10 m/s
    pl = DriveIRLPlanner(scorer=fastest)
    pl.reset(m, r)
    res = pl.plan(inp)
    assert res.status == PlanStatus.SAFETY_FALLBACK
    assert not res.safe_mask.any() and np.all(np.isneginf(res.scores))
    assert res.info["chosen_accel"] == -5.0  # the least violation: the hardest braking
    assert res.trajectory.v[-1] == 0.0 and np.all(np.diff(res.trajectory.v) <= 0.0)


def test_no_route_gives_emergency_stop():
    inp, m, _ = scene()
    bad = Route((), np.zeros((1, 2)), np.zeros(1), np.full(1, 15.6))
    inp = PlannerInput(step=0, t=0.0, ego=inp.ego, agents=inp.agents, map=m, route=bad)
    res = DriveIRLPlanner(scorer=fastest).plan(inp)
    assert res.status == PlanStatus.NO_SAFE_PROPOSAL
    assert res.trajectory.v[-1] == 0.0


def test_untrained_default_model_warns_and_is_deterministic():
    from driveirl.planning.checkpoint import default_checkpoint_path

    inp, m, r = scene([(80.0, 0.0, 8.0), (30.0, 3.5, 10.0)], ego_y=0.5)
    if default_checkpoint_path() is None:
        with pytest.warns(UserWarning, match="UNTRAINED"):
            pl = DriveIRLPlanner()
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            pl = DriveIRLPlanner()
    pl.reset(m, r)
    a = pl.plan(inp)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pl2 = DriveIRLPlanner()
    pl2.reset(m, r)
    b = pl2.plan(inp)
    assert a.info["untrained"] == pl.untrained
    assert np.array_equal(a.scores, b.scores) and a.chosen == b.chosen
    assert np.all(np.isfinite(a.scores[a.safe_mask]))
    assert a.safe_mask[a.chosen]


def test_planner_imports_no_simulator():
    code = ("import sys, driveirl.planning.planner, driveirl.evaluation.bench, driveirl.cli, driveirl.planning.safety, "
            "driveirl.planning.prediction, driveirl.planning.generation, driveirl.planning.ahead\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in "
            "('traci', 'libsumo', 'sumolib', 'cosim')]\n"
            "assert not bad, bad\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_bench_runs_and_reports():
    out = run_bench(n_proposals=60, n_agents=10, iters=3, warmup=1)
    for k in ("p50_ms", "p99_ms", "mean_ms", "n_proposals", "n_agents", "stages_p50_ms"):
        assert k in out
    assert out["n_proposals"] == 60 and out["n_agents"] == 10
    assert STAGES <= set(out["stages_p50_ms"])
    json.dumps(out)
    assert bench_config(150).accelerations[0] == -5.0 and len(bench_config(150).radii) == 5


def test_cli_bench(capsys):
    from driveirl.cli import main

    assert main(["bench", "--proposals", "20", "--agents", "5", "--iters", "2", "--warmup", "1"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["n_agents"] == 5 and out["n_proposals"] == 20


def test_synthetic_scene_has_no_overlaps():
    inp, m, r = synthetic_scene(40, 0)
    veh = inp.agents.kind == AgentKind.VEHICLE
    assert (inp.agents.kind == AgentKind.PEDESTRIAN).sum() == 5
    for lane in range(3):
        xs = np.sort(inp.agents.xy[veh & (inp.agents.lane == lane), 0])
        assert np.all(np.diff(xs) > 8.0)


def test_closed_loop_follows_curved_route():
    a = np.linspace(0, np.pi / 2, 120)
    c = np.concatenate([[[0.0, 0.0]], np.stack([40 + 50 * np.sin(a), 50 * (1 - np.cos(a))], 1),
                        [[90.0, 250.0]]])
    c = resample(c, 1.0)
    lane = Lane("L", c, 3.5, 12.0)
    m = MapContext(lanes=(lane,), lane_index={"L": 0})
    r = Route(("L",), c, arc_length(c), np.full(len(c), 12.0))
    pl = DriveIRLPlanner(scorer=fastest)
    pl.reset(m, r)
    e = EgoState(t=0.0, x=10.0, y=1.0, yaw=0.1, v=8.0, a=0.0, steering=0.0)
    empty = Agents.empty(4)
    from driveirl.geometry import project_to_polyline

    for step in range(30):
        res = pl.plan(PlannerInput(step=step, t=e.t, ego=e, agents=empty, map=m, route=r))
        assert res.status == PlanStatus.NOMINAL and res.safe_mask.all()
        tr = res.trajectory
        e = EgoState(t=float(tr.t[5]), x=float(tr.x[5]), y=float(tr.y[5]), yaw=float(tr.yaw[5]),
                     v=float(tr.v[5]), a=float(tr.a[5]), steering=0.0)
    _, lat, _ = project_to_polyline(np.array([e.x, e.y]), c)
    assert abs(float(lat)) < 0.2 and e.v == pytest.approx(12.0) and e.y > 10.0


def _u_turn_route(R: float = 6.0):
    """North 50 m, a half circle of radius R, then south 150 m (the strip's turnarounds)."""
    th = np.linspace(0.0, np.pi, 40)
    pts = np.concatenate([np.stack([np.zeros(50), np.linspace(0, 49, 50)], 1),
                          np.stack([R - R * np.cos(th), 50 + R * np.sin(th)], 1),
                          np.stack([np.full(150, 2 * R), np.linspace(49, -100, 150)], 1)])
    c = resample(pts, 1.0)
    return MapContext(lanes=(Lane("L", c, 3.2, 13.0),), lane_index={"L": 0}), Route(("L",), c, arc_length(c), np.full(len(c), 13.0))


def test_route_keeping_drops_rejoin_paths_that_leave_a_tight_turn():
    # 0.3 m off the centreline just before a U-turn, Dubins rejoin paths with large radii run
    # far outside it; a scorer that prefers them gets one only without route keeping
    m, r = _u_turn_route()
    ego = EgoState(t=0.0, x=0.3, y=50.0, yaw=np.pi / 2, v=5.0, a=0.0, steering=0.0)
    inp = PlannerInput(step=0, t=0.0, ego=ego, agents=scene()[0].agents, map=m, route=r, ego_history=())

    def stray(xy):  # (P, T, 2) -> (P,) [m] farthest distance from the route's vertices
        return np.hypot(xy[:, :, None, 0] - r.centerline[None, None, :, 0],
                        xy[:, :, None, 1] - r.centerline[None, None, :, 1]).min(-1).max(-1)

    far = lambda feats, proposals: stray(proposals.xy)  # noqa: E731
    for margin, ok in ((1.0, True), (None, False)):
        pl = DriveIRLPlanner(scorer=far, route_margin_m=margin)
        pl.reset(m, r)
        res = pl.plan(inp)
        tr = res.trajectory
        d = float(stray(np.stack([tr.x, tr.y], -1)[None])[0])
        assert (d < 0.3 + 1.0 + 0.6) is ok  # (+0.6: vertex spacing and the 0.5 s sampling)
        assert (res.info["route_strays_dropped"] > 0) is ok
    assert d > 2.0


def test_config_options_may_be_mappings_as_read_from_json():
    from driveirl.planning.planner import DriveIRLPlanner
    from driveirl.planning.safety import SafetyConfig

    p = DriveIRLPlanner(safety_cfg={"brake_decel": 3.5}, ttc_check_cfg=None)
    assert p.safety_cfg == SafetyConfig(brake_decel=3.5)
    with pytest.raises(TypeError, match="safety_cfg: unknown SafetyConfig fields \\['brake'\\]"):
        DriveIRLPlanner(safety_cfg={"brake": 3.5})
    with pytest.raises(TypeError, match="safety_cfg must be a mapping"):
        DriveIRLPlanner(safety_cfg=3.5)


@pytest.mark.parametrize("margin", [1.0, 0.3, 0.0, -0.2])
def test_route_keeping_is_the_rule_on_every_sampled_point(margin):
    # _keep_to_route projects only the points its distance bound does not clear: the same
    # verdicts as projecting every 0.5 s point, on stray-heavy rejoin paths around a U-turn
    from driveirl.geometry import project_near
    from driveirl.planning.generation import generate
    from driveirl.planning.planner import _narrow

    m, r = _u_turn_route()
    rng = np.random.default_rng(8)
    pl = DriveIRLPlanner(scorer=fastest, route_margin_m=margin)
    dropped = 0
    for y, yaw in ((40.0, 1.2), (49.0, 2.2), (20.0, 1.0), (45.0, np.pi / 2)):
        ego = EgoState(t=0.0, x=float(rng.uniform(-2, 2)), y=y, yaw=yaw, v=6.0, a=0.0, steering=0.0)
        s_hint = pl._track_route(r, ego)
        props = generate(ego, r, pl.proposal_cfg, s_hint=s_hint)
        safe = rng.random(props.n) < 0.9
        _, lat, _ = project_near(props.xy[:, ::5], r.centerline, r.s, s_hint + props.s[:, ::5], 8.0)
        lat = np.abs(lat)
        want = safe.copy()
        n_want = _narrow(want, lat.max(axis=1) <= lat[:, 0] + margin)
        got = safe.copy()
        assert pl._keep_to_route(r, props, s_hint, got) == n_want
        assert np.array_equal(got, want)
        dropped += n_want
    assert (dropped > 0) == (margin >= 0)  # a negative margin keeps none: nothing is dropped
