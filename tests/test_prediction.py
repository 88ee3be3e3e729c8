import numpy as np
import pytest

from driveirl.api import AgentKind, Agents, EgoState, Lane, MapContext
from driveirl.geometry import arc_length, project_to_polyline, resample
from driveirl.planning.prediction import LanePathCache, PredictionConfig, predict

T = np.arange(81) * 0.1


def make_map():
    """Lane A: straight 0..100 m along +x at y = 0, successor B turns left (R = 20 m) and
    continues north; lane C: parallel to A at y = 3.5, no successor."""
    a = resample(np.array([[0.0, 0.0], [100.0, 0.0]]), 1.0)
    ang = np.linspace(0, np.pi / 2, 60)
    b = np.concatenate([np.stack([100 + 20 * np.sin(ang), 20 * (1 - np.cos(ang))], 1),
                        [[120.0, 120.0]]])
    b = resample(b, 1.0)
    c = resample(np.array([[0.0, 3.5], [100.0, 3.5]]), 1.0)
    lanes = (Lane("A", a, 3.5, 15.0, successors=("B",)), Lane("B", b, 3.5, 15.0),
             Lane("C", c, 3.5, 15.0))
    return MapContext(lanes=lanes, lane_index={"A": 0, "B": 1, "C": 2})


def agents(rows):
    """rows: (kind, x, y, yaw, v, lane, lane_s, length)"""
    n = len(rows)
    r = list(zip(*rows))
    return Agents(ids=tuple(f"a{i}" for i in range(n)), kind=np.array(r[0], np.int8),
                  xy=np.stack([r[1], r[2]], 1).astype(float), yaw=np.array(r[3], float),
                  v=np.array(r[4], float), a=np.zeros(n), length=np.array(r[7], float),
                  width=np.full(n, 1.8), lane=np.array(r[5], np.int32),
                  lane_s=np.array(r[6], float), valid=np.ones(n, bool))


V, P, C = AgentKind.VEHICLE, AgentKind.PEDESTRIAN, AgentKind.CYCLIST


def test_pedestrian_cyclist_and_off_lane_vehicle_constant_velocity():
    m = make_map()
    ag = agents([(P, 5.0, -5.0, np.pi / 2, 1.2, -1, 0.0, 0.5),
                 (C, 0.0, 10.0, 0.3, 4.0, 0, 0.0, 1.8),  # a cyclist on a lane: still CV
                 (V, 50.0, 20.0, np.pi, 6.0, -1, 0.0, 4.5)])
    pr = predict(ag, m, T)
    for i in range(3):
        d = np.array([np.cos(ag.yaw[i]), np.sin(ag.yaw[i])])
        np.testing.assert_allclose(pr.xy[i], ag.xy[i] + ag.v[i] * T[:, None] * d, atol=1e-12)
        np.testing.assert_allclose(pr.yaw[i], ag.yaw[i])
        np.testing.assert_allclose(pr.v[i], ag.v[i])
    assert pr.valid.all() and pr.xy.shape == (3, 81, 2)


def test_free_vehicle_follows_lane_with_conservative_accel():
    m = make_map()
    ag = agents([(V, 10.0, 0.0, 0.0, 8.0, 0, 10.0, 4.5)])
    pr = predict(ag, m, T)
    np.testing.assert_allclose(pr.xy[0, :, 1], 0.0, atol=1e-9)
    v = pr.v[0]
    assert np.all(np.diff(v) >= -1e-9) and np.all(np.diff(v) <= 0.5 * 0.1 + 1e-9)
    assert v[-1] > 8.0 and v[-1] <= 8.0 + 0.5 * 8.0 + 1e-9


def test_stopped_vehicle_never_speeds_up():
    m = make_map()
    ag = agents([(V, 30.0, 0.0, 0.0, 0.3, 0, 30.0, 4.5), (V, 60.0, 3.5, 0.0, 0.0, 2, 60.0, 4.5)])
    pr = predict(ag, m, T)
    assert np.all(np.diff(pr.v, axis=1) <= 1e-12)
    assert pr.v.max() <= 0.3 + 1e-12


def test_follower_brakes_behind_stopped_leader():
    m = make_map()
    ag = agents([(V, 40.0, 0.0, 0.0, 0.0, 0, 40.0, 4.5),  # stopped leader
                 (V, 10.0, 0.0, 0.0, 12.0, 0, 10.0, 4.5)])  # follower, 30 m behind, 12 m/s
    pr = predict(ag, m, T)
    gap = pr.xy[0, :, 0] - pr.xy[1, :, 0] - 4.5
    assert gap.min() > 0.5  # no collision
    assert pr.v[1, -1] < 1.0  # it has (nearly) stopped
    np.testing.assert_allclose(pr.xy[0, :, 0], 40.0)


def test_leader_on_successor_lane_counts():
    m = make_map()
    # leader stopped 5 m into lane B, follower on A 20 m before A's end
    b = m.lanes[1].centerline
    sb = arc_length(b)
    lead_xy = np.array([np.interp(5.0, sb, b[:, 0]), np.interp(5.0, sb, b[:, 1])])
    ag = agents([(V, lead_xy[0], lead_xy[1], 0.25, 0.0, 1, 5.0, 4.5),
                 (V, 80.0, 0.0, 0.0, 10.0, 0, 80.0, 4.5)])
    pr = predict(ag, m, T)
    assert pr.v[1, -1] < 1.0  # braked for the leader beyond the lane end


def test_vehicle_continues_onto_successor():
    m = make_map()
    ag = agents([(V, 95.0, 0.0, 0.0, 10.0, 0, 95.0, 4.5)])
    pr = predict(ag, m, T)
    b = m.lanes[1].centerline
    _, lat, _ = project_to_polyline(pr.xy[0, 20:], b)  # after 2 s it is on B
    # both box ends on the path: the centre lies inside the R = 20 m arc by the sagitta
    # L^2 / (8 R) = 0.127 m of the 4.5 m chord, and on the path again where B runs straight
    assert np.max(np.abs(lat)) < 4.5 ** 2 / (8 * 20.0) + 0.02
    assert pr.xy[0, -1, 1] > 20.0  # it turned north
    assert abs(pr.yaw[0, -1] - np.pi / 2) < 0.05


@pytest.mark.parametrize("y0, yaw0", [(0.8, -0.1), (0.8, 0.02), (0.1, 0.1)])
def test_lateral_offset_blends_out(y0, yaw0):
    """Drifting back, nearly parallel, or barely off the centreline: not a lane change."""
    m = make_map()
    ag = agents([(V, 10.0, y0, yaw0, 8.0, 0, 10.0, 4.5)])
    pr = predict(ag, m, T)
    np.testing.assert_allclose(pr.xy[0, 0], [10.0, y0], atol=1e-9)
    assert pr.yaw[0, 0] == pytest.approx(yaw0)
    cfg = PredictionConfig()
    after = T >= cfg.offset_blend_s
    np.testing.assert_allclose(pr.xy[0, after, 1], 0.0, atol=1e-9)


def test_lane_changer_keeps_its_lateral_speed_into_the_next_lane():
    """0.8 m left of A's centre heading 0.1 rad left at 8 m/s: lateral speed 8 sin(0.1) =
    0.799 m/s, so it reaches C's centreline (3.5 m) after (3.5 - 0.8) / 0.799 = 3.38 s and
    runs straight on there."""
    m = make_map()
    ag = agents([(V, 10.0, 0.8, 0.1, 8.0, 0, 10.0, 4.5)])
    pr = predict(ag, m, T)
    vlat = 8.0 * np.sin(0.1)
    t_in = (3.5 - 0.8) / vlat
    y_exp = np.minimum(0.8 + vlat * T, 3.5)
    np.testing.assert_allclose(pr.xy[0, :, 1], y_exp, atol=1e-9)
    np.testing.assert_allclose(pr.yaw[0, T < t_in], 0.1, atol=1e-12)
    np.testing.assert_allclose(pr.yaw[0, T > t_in], 0.0, atol=1e-12)
    off = predict(ag, m, T, PredictionConfig(lane_change_vlat_mps=0.0))
    np.testing.assert_allclose(off.xy[0, T >= 2.0, 1], 0.0, atol=1e-9)  # the fade-out alone


def test_ego_is_a_leader_for_vehicles_behind_it():
    m = make_map()
    ag = agents([(V, 10.0, 0.0, 0.0, 14.0, 0, 10.0, 4.5)])
    ego = EgoState(t=0, x=30.0, y=0.0, yaw=0.0, v=0.0, a=0.0, steering=0.0, length=4.8)
    pr = predict(ag, m, T, ego=ego)
    gap = 30.0 - pr.xy[0, :, 0] - 0.5 * (4.5 + 4.8)
    assert gap.min() > 0.5 and pr.v[0, -1] < 1.0
    pr_no = predict(ag, m, T, PredictionConfig(ego_as_leader=False), ego=ego)
    assert pr_no.v[0, -1] > 14.0


def test_invalid_slots_and_cache():
    m = make_map()
    ag = agents([(V, 10.0, 0.0, 0.0, 8.0, 0, 10.0, 4.5), (V, 20.0, 3.5, 0.0, 8.0, 2, 20.0, 4.5)])
    ag = Agents(**{**ag.__dict__, "valid": np.array([True, False])})
    cache = LanePathCache()
    a = predict(ag, m, T, cache=cache)
    b = predict(ag, m, T, cache=cache)
    assert list(a.valid) == [True, False]
    assert np.array_equal(a.xy, b.xy)
    assert np.all(np.isfinite(a.xy))


def test_red_stop_line_becomes_a_stationary_box():
    from driveirl.api import Agents, EgoState, MapContext, Signal
    from driveirl.planning.prediction import PredictionConfig, predict

    ego = EgoState(t=0.0, x=0.0, y=0.0, yaw=0.0, v=10.0, a=0.0, steering=0.0)
    tgrid = np.arange(0, 8.01, 0.1)

    def run(state, x_line):
        sig = Signal(tls_id="j", stop_xy=np.array([x_line, 0.0]), state=state, route_s=x_line, yaw=0.0)
        return predict(Agents.empty(0), MapContext(lanes=(), signals=(sig,)), tgrid, PredictionConfig(), ego=ego)

    red = run("r", 30.0)
    assert red.valid.sum() == 1
    np.testing.assert_allclose(red.xy[0, :, 0], 30.5)  # box just past the line, never moving
    np.testing.assert_allclose(red.v[0], 0.0)
    assert run("g", 30.0).valid.sum() == 0
    # yellow: stopped for only when 3 m/s^2 suffices (10^2 / 6 = 16.7 m from the front bumper)
    assert run("y", 30.0).valid.sum() == 1
    assert run("y", 2.4 + 10.0).valid.sum() == 0
    assert run("r", -5.0).valid.sum() == 0  # already past it


def test_long_vehicle_entering_a_curve_keeps_its_rear_in_lane():
    """A 12 m bus, 2.5 m wide, whose front is 1 m into the left-turning lane B (its centre 5 m
    before B's start, lane_s = -5), at 7 m/s. Both box ends stay on the path, so its rear
    corners never swing right of the lane edge at y = -1.25 - 0.5 (B turns left, the rear
    cuts inside); the centre starts exactly where it is (no snap to the lane start)."""
    m = make_map()
    ag = agents([(V, 95.0, 0.0, 0.0, 7.0, 1, -5.0, 12.0)])
    ag = Agents(**{**ag.__dict__, "width": np.array([2.5])})
    pr = predict(ag, m, T)
    np.testing.assert_allclose(pr.xy[0, 0], [95.0, 0.0], atol=1e-6)
    from driveirl.geometry import box_corners
    corners = box_corners(pr.xy[0, :31], pr.yaw[0, :31], 12.0, 2.5)  # (31, 4, 2) FL FR RR RL
    rear_right = corners[:, 2]
    on_a = rear_right[:, 0] <= 100.0  # still beside lane A (y = 0 centre, 3.5 m wide)
    assert np.all(rear_right[on_a, 1] >= -1.25 - 1e-6)


def test_lane_path_cache_is_shared_by_maps_of_one_lane_graph():
    import dataclasses

    from driveirl.api import Signal

    m = make_map()
    cache = LanePathCache()
    a = cache.get(m, 0, 3)
    assert a.lanes == (0, 1)
    step = dataclasses.replace(m, signals=(Signal("s", np.array([50.0, 0.0]), "r"),))  # a new map per step
    assert cache.get(step, 0, 3) is a
    other = make_map()  # equal lanes, other objects: built anew
    assert cache.get(other, 0, 3) is not a


def test_idm_free_road_stopped_and_closing_on_the_ego():
    from driveirl.planning.prediction import _idm

    cfg = PredictionConfig()
    v0 = np.array([0.0, 0.0, 10.0])
    g0 = np.array([1e6, 1e6, 30.0])  # free road, free road, 30 m behind the ego
    lead = np.array([3, 3, 3])  # index M = 3: the ego
    a_hi = np.array([cfg.accel_max, 0.0, cfg.accel_max])  # the second may not speed up
    D, V = _idm(g0, lead, v0, np.full(3, 15.0), a_hi, 0.0, 0.2, 40, cfg)
    assert D.shape == V.shape == (41, 3)
    assert V[1, 0] == pytest.approx(cfg.accel_max * 0.2, rel=1e-6)  # from rest at accel_max
    assert np.all(np.diff(V[:, 0]) > 0) and V[-1, 0] < 15.0
    assert np.all(D[:, 1] == 0.0) and np.all(V[:, 1] == 0.0)
    assert V[-1, 2] < 0.5 and D[-1, 2] < 30.0 - cfg.min_gap + 0.5  # stops behind the ego
    np.testing.assert_allclose(np.diff(D, axis=0), 0.1 * (V[1:] + V[:-1]))  # trapezoidal distance


def numpy_idm(g0, lead, v0, v_des, a_hi, ego_v, dt, n, cfg):
    """The numpy loop the compiled IDM replaced (issue 19), vectorised over vehicles."""
    M = v0.size
    D, V = np.empty((n + 1, M + 1)), np.empty((n + 1, M + 1))  # column M: the ego
    D[:, M] = ego_v * dt * np.arange(n + 1)
    V[:, M] = ego_v
    D[0, :M] = 0.0
    V[0, :M] = v0
    inv_vdes = 1.0 / v_des
    inv_sqrt_ab = 1.0 / (2.0 * np.sqrt(cfg.accel_max * cfg.decel_comfort))
    for k in range(n):
        d, v = D[k, :M], V[k, :M]
        gap = np.maximum(D[k].take(lead) + g0 - d, 0.1)
        q = np.maximum(((v - V[k].take(lead)) * inv_sqrt_ab + cfg.time_headway) * v, 0.0)
        q = (q + cfg.min_gap) / gap
        acc = (v * inv_vdes) ** 2
        acc = acc * acc
        acc = np.minimum(np.maximum((1.0 - acc - q * q) * cfg.accel_max, -cfg.decel_max), a_hi)
        V[k + 1, :M] = np.maximum(acc * dt + v, 0.0)
        D[k + 1, :M] = (v + V[k + 1, :M]) * (0.5 * dt) + d
    return D[:, :M], V[:, :M]


@pytest.mark.parametrize("M", [1, 3, 8, 16, 40])
def test_compiled_idm_is_the_numpy_loop_bit_for_bit(M):
    from driveirl.planning.prediction import _idm

    cfg = PredictionConfig()
    rng = np.random.default_rng(M)
    v0 = rng.uniform(0.0, 20.0, M)
    g0 = np.where(rng.random(M) < 0.2, 1e6, rng.uniform(0.5, 60.0, M))
    lead = np.array([rng.choice([j for j in range(M + 1) if j != i]) for i in range(M)])
    a_hi = np.where(v0 < 0.5, 0.0, cfg.accel_max)
    args = (g0, lead, v0, rng.uniform(8.0, 20.0, M), a_hi, 7.5, 0.2, 40, cfg)
    for a, b in zip(_idm(*args), numpy_idm(*args)):
        assert a.shape == b.shape == (41, M)
        np.testing.assert_array_equal(a, b)
