"""Hand-computed cases for the six DriveIRL features (driveirl/planning/features.py)."""
import math

import numpy as np
import pytest

from driveirl.api import Agents, EgoState, MapContext, PlannerInput, Route
from driveirl.planning.features import FEATURE_NAMES, FeatureConfig, compute_features
from driveirl.planning.model import collate_features
from driveirl.geometry import box_separation
from driveirl.geometry import box_corners, boxes_overlap, wrap_angle
from driveirl.planning.proposals import PredictedAgents, ProposalSet

EGO_L, EGO_W = 4.8, 1.9


# ----------------------------------------------------------------------------- builders


def make_proposals(xy, yaw, v, a, dt=0.1) -> ProposalSet:
    xy = np.asarray(xy, float)
    P, T = xy.shape[:2]
    seg = np.linalg.norm(np.diff(xy, axis=1), axis=2)
    s = np.concatenate([np.zeros((P, 1)), np.cumsum(seg, axis=1)], axis=1)
    return ProposalSet(t=np.arange(T) * dt, xy=xy, yaw=np.asarray(yaw, float),
                       v=np.asarray(v, float), a=np.asarray(a, float), s=s,
                       accel=np.zeros(P), radius=np.full(P, np.inf))


def straight(speeds, T=81, dt=0.1, x0=0.0, y0=0.0, yaw0=0.0, accel=0.0):
    """Proposals driving straight from (x0, y0) along yaw0 at speeds (P,) + accel*t."""
    speeds = np.asarray(speeds, float)
    t = np.arange(T) * dt
    v = speeds[:, None] + accel * t[None, :]
    d = speeds[:, None] * t + 0.5 * accel * t ** 2
    xy = np.stack([x0 + d * math.cos(yaw0), y0 + d * math.sin(yaw0)], axis=-1)
    return make_proposals(xy, np.full(v.shape, yaw0), v, np.full(v.shape, accel), dt)


def make_predicted(xy, T=81, dt=0.1, yaw=None, v=None, length=None, width=None, valid=None):
    """Road users moving at constant velocity along their yaw from xy (N, 2)."""
    xy = np.asarray(xy, float).reshape(-1, 2)
    n = len(xy)
    yaw = np.zeros(n) if yaw is None else np.asarray(yaw, float)
    v = np.zeros(n) if v is None else np.asarray(v, float)
    t = np.arange(T) * dt
    pos = xy[:, None, :] + (v[:, None] * t)[..., None] * np.stack(
        [np.cos(yaw), np.sin(yaw)], -1)[:, None, :]
    return PredictedAgents(
        t=t, xy=pos, yaw=np.repeat(yaw[:, None], T, 1), v=np.repeat(v[:, None], T, 1),
        length=np.full(n, EGO_L) if length is None else np.asarray(length, float),
        width=np.full(n, EGO_W) if width is None else np.asarray(width, float),
        kind=np.zeros(n, np.int8), valid=np.ones(n, bool) if valid is None else np.asarray(valid))


def no_agents(T=81, dt=0.1):
    return make_predicted(np.zeros((0, 2)), T=T, dt=dt)


def make_input(x=0.0, y=0.0, yaw=0.0, v=10.0, a=0.0, history=(), route=None,
               speed_limit=13.89) -> PlannerInput:
    ego = EgoState(t=100.0, x=x, y=y, yaw=yaw, v=v, a=a, steering=0.0, length=EGO_L, width=EGO_W)
    if route is None:  # straight along the ego heading, from 10 m behind, 1 m spacing
        s = np.arange(0.0, 301.0)
        c = np.stack([x + (s - 10) * math.cos(yaw), y + (s - 10) * math.sin(yaw)], -1)
        route = Route(lane_ids=("l0",), centerline=c, s=s, speed_limit=np.full(len(s), speed_limit))
    return PlannerInput(step=0, t=100.0, ego=ego, agents=Agents.empty(0),
                        map=MapContext(lanes=()), route=route, ego_history=tuple(history))


def straight_history(x, y, yaw, v, a=0.0, dt=0.1, n=10, t_now=100.0):
    """Past states (oldest first) of a straight constant-speed drive ending at (x, y) now."""
    out = []
    for k in range(n, 0, -1):
        tt = -k * dt
        d = v * tt
        out.append(EgoState(t=t_now + tt, x=x + d * math.cos(yaw), y=y + d * math.sin(yaw),
                            yaw=yaw, v=v, a=a, steering=0.0, length=EGO_L, width=EGO_W))
    return out


def feats(props, pred, inp, **cfg):
    return {k: v.astype(float)
            for k, v in compute_features(props, pred, inp, FeatureConfig(**cfg)).items()}


# ----------------------------------------------------------------------------- shapes


def test_shapes_dtypes_and_defaults():
    cfg = FeatureConfig()
    assert cfg.ttc_times == (0.2, 0.4, 0.6, 1.0, 2.0, 4.0) and cfg.ttc_saturation == 4.0
    assert len(cfg.jerk_thresholds) == 21 and cfg.jerk_thresholds[-1] == 10.0
    assert len(cfg.lat_accel_thresholds) == 26 and cfg.lat_accel_thresholds[-1] == 5.0
    props = straight([5.0, 10.0, 15.0])
    out = compute_features(props, make_predicted([[30.0, 0.0]]), make_input())
    assert tuple(out) == FEATURE_NAMES
    for name, (L, D) in cfg.shapes().items():
        assert out[name].shape == (3, L, D), name
        assert out[name].dtype == np.float32
        assert np.isfinite(out[name]).all(), name
    assert cfg.shapes() == {"ttc": (6, 1), "acc_info": (6, 5), "max_jerk": (1, 22),
                            "max_lat_accel": (1, 27), "past_coupling": (16, 5),
                            "speed_limit": (6, 2)}


@pytest.mark.parametrize("name", FEATURE_NAMES)
def test_disabling_a_feature_removes_its_key(name):
    cfg = FeatureConfig().without(name)
    out = compute_features(straight([10.0]), make_predicted([[30.0, 0.0]]), make_input(), cfg)
    assert name not in out and len(out) == 5
    assert name not in cfg.shapes()


def test_unknown_feature_rejected_and_order_canonical():
    with pytest.raises(ValueError):
        FeatureConfig(enabled=("ttc", "bogus"))
    assert FeatureConfig(enabled=("speed_limit", "ttc")).enabled == ("ttc", "speed_limit")
    d = FeatureConfig().without("ttc").to_dict()
    assert FeatureConfig.from_dict(d) == FeatureConfig().without("ttc")


# ----------------------------------------------------------------------------- TTC


def test_ttc_head_on_stationary_box_20m():
    # ego centre 0 -> 10 t, front bumper 10 t + 2.4; box centre 20, rear bumper 17.6:
    # contact at t = 15.2 / 10 = 1.52 s. At t_k = 2.0 the boxes overlap (TTC 0); at 4.0 the
    # ego has driven through and away (no contact ahead: saturated 4.0).
    out = feats(straight([10.0]), make_predicted([[20.0, 0.0]]), make_input())
    expected = [1.32, 1.12, 0.92, 0.52, 0.0, 4.0]
    np.testing.assert_allclose(out["ttc"][0, :, 0], expected, atol=1e-9)


def test_ttc_far_box_saturates_and_uses_extrapolation():
    # box at 50 m: contact at 45.2 / 10 = 4.52 s. A 6 s proposal: the search from t_k = 4.0
    # needs the constant-velocity extension past the horizon.
    props = straight([10.0], T=61)
    out = feats(props, make_predicted([[50.0, 0.0]], T=61), make_input())
    expected = [4.0, 4.0, 3.92, 3.52, 2.52, 0.52]
    np.testing.assert_allclose(out["ttc"][0, :, 0], expected, atol=1e-9)


def test_ttc_box_beside_saturates():
    out = feats(straight([10.0]), make_predicted([[20.0, 3.5]]), make_input())
    np.testing.assert_allclose(out["ttc"][0, :, 0], 4.0)


def test_ttc_oncoming_and_rotated_scene():
    # oncoming box at 40 m driving at 5 m/s towards the ego: closing at 15 m/s,
    # contact at 35.2 / 15 s. The same scene rotated by 30 degrees gives the same TTC.
    tc = 35.2 / 15.0
    times = np.array(FeatureConfig().ttc_times)
    t_out = tc + 9.6 / 15.0  # the boxes have passed through each other
    expected = np.where(times < tc, np.minimum(tc - times, 4.0),
                        np.where(times <= t_out, 0.0, 4.0))
    assert expected.tolist()[-2:] == [pytest.approx(tc - 2.0), 4.0]
    out = feats(straight([10.0]), make_predicted([[40.0, 0.0]], yaw=[np.pi], v=[5.0]),
                make_input())
    np.testing.assert_allclose(out["ttc"][0, :, 0], expected, atol=1e-9)
    th = math.radians(30.0)
    c, s = math.cos(th), math.sin(th)
    props = straight([10.0], x0=3.0, y0=-2.0, yaw0=th)
    pred = make_predicted([[3.0 + 40 * c, -2.0 + 40 * s]], yaw=[th + np.pi], v=[5.0])
    out = feats(props, pred, make_input(x=3.0, y=-2.0, yaw=th))
    np.testing.assert_allclose(out["ttc"][0, :, 0], expected, atol=1e-7)


def test_ttc_stopping_proposal_never_collides():
    # brakes at 5 m/s^2 from 10 m/s: stops after 10 m, front bumper at 12.4 < 17.6
    t = np.arange(81) * 0.1
    v = np.maximum(10.0 - 5.0 * t, 0.0)
    x = np.where(t < 2.0, 10 * t - 2.5 * t ** 2, 10.0)
    xy = np.stack([x, np.zeros_like(x)], -1)[None]
    props = make_proposals(xy, np.zeros((1, 81)), v[None], np.where(t < 2.0, -5.0, 0.0)[None])
    out = feats(props, make_predicted([[20.0, 0.0]]), make_input())
    np.testing.assert_allclose(out["ttc"][0, :, 0], 4.0)


def test_invalid_agents_ignored():
    out = feats(straight([10.0]), make_predicted([[20.0, 0.0]], valid=[False]), make_input())
    np.testing.assert_allclose(out["ttc"][0, :, 0], 4.0)
    np.testing.assert_allclose(out["acc_info"][0, :, 1], 0.0)


def test_box_separation_sign_matches_overlap_test():
    rng = np.random.default_rng(0)
    n = 4000
    xa, xb = rng.uniform(-4, 4, (n, 2)), rng.uniform(-4, 4, (n, 2))
    ya, yb = rng.uniform(-np.pi, np.pi, n), rng.uniform(-np.pi, np.pi, n)
    la, wa = rng.uniform(0.5, 5, n), rng.uniform(0.5, 2.5, n)
    lb, wb = rng.uniform(0.5, 5, n), rng.uniform(0.5, 2.5, n)
    sep = box_separation(xb[:, 0] - xa[:, 0], xb[:, 1] - xa[:, 1], ya, la / 2, wa / 2,
                          yb, lb / 2, wb / 2)
    ov = boxes_overlap(box_corners(xa, ya, la, wa), box_corners(xb, yb, lb, wb))
    keep = np.abs(sep) > 1e-9
    assert np.array_equal(sep[keep] <= 0, ov[keep])
    # a positive separation is a lower bound of the centre distance minus the radii? no:
    # it is a lower bound of the true distance, hence of the distance between corners
    ca, cb = box_corners(xa, ya, la, wa), box_corners(xb, yb, lb, wb)
    corner_d = np.linalg.norm(ca[:, :, None] - cb[:, None, :], axis=-1).min(axis=(1, 2))
    assert np.all(sep[~ov] <= corner_d[~ov] + 1e-9)


@pytest.mark.parametrize("search_dt", [0.1, 0.2])
def test_ttc_matches_brute_force_on_random_scenes(search_dt):
    """Vectorised + pruned TTC vs a brute-force search with geometry.boxes_overlap on the
    same search grid: the interpolated onset lies in the search step before the first
    overlapping grid time."""
    rng = np.random.default_rng(1)
    dt, T = 0.1, 81
    st = int(round(search_dt / dt))
    t = np.arange(T) * dt
    for trial in range(5):
        P, N = 12, 15
        v0 = rng.uniform(0, 15, P)
        acc = rng.uniform(-3, 1.5, P)
        yr = rng.uniform(-0.15, 0.15, P)  # yaw rates
        v = np.maximum(v0[:, None] + acc[:, None] * t, 0)
        yaw = yr[:, None] * t
        xy = np.cumsum(np.stack([v * np.cos(yaw), v * np.sin(yaw)], -1) * dt, axis=1)
        xy = np.concatenate([np.zeros((P, 1, 2)), xy[:, :-1]], axis=1)
        props = make_proposals(xy, yaw, v, np.broadcast_to(acc[:, None], (P, T)))
        pred = make_predicted(rng.uniform([-10, -15], [80, 15], (N, 2)), yaw=rng.uniform(-3, 3, N),
                              v=rng.uniform(0, 10, N), length=rng.uniform(0.6, 6, N),
                              width=rng.uniform(0.6, 2.5, N))
        yaw0 = 0.3 * trial  # the search runs in the ego frame: any heading must give the same
        out = feats(props, pred, make_input(yaw=yaw0), ttc_search_dt=search_dt)["ttc"][..., 0]
        ov = np.zeros((P, T), bool)
        for n in range(N):
            cb = box_corners(pred.xy[n], pred.yaw[n], pred.length[n], pred.width[n])  # (T,4,2)
            ca = box_corners(xy, yaw, EGO_L, EGO_W)  # (P,T,4,2)
            ov |= boxes_overlap(ca, np.broadcast_to(cb[None], ca.shape))
        n_hits = 0
        for k, tk in enumerate(FeatureConfig().ttc_times):
            j0 = int(round(tk / dt))
            for p in range(P):
                if ov[p, j0]:
                    assert out[p, k] == pytest.approx(0.0, abs=1e-9)
                    continue
                hits = np.flatnonzero(ov[p, j0:j0 + 41:st])
                brute = hits[0] * search_dt if hits.size else np.inf
                if brute <= 4.0:
                    n_hits += 1
                    assert brute - search_dt - 1e-6 <= out[p, k] <= brute + 1e-6, (trial, p, k)
                else:  # onset after the window, or only between the last search steps
                    assert out[p, k] >= 4.0 - search_dt - 1e-6
        assert n_hits > 0


# ----------------------------------------------------------------------------- ACCInfo


@pytest.mark.parametrize("gap,b_ahead", [(15.0, 1.0), (25.0, 0.0)])
def test_acc_info_box_ahead(gap, b_ahead):
    # ego and box both drive at 10 m/s: the gap stays constant
    x_box = gap + EGO_L  # centre distance = gap + half lengths (4.8 / 2 + 4.8 / 2)
    out = feats(straight([10.0]), make_predicted([[x_box, 0.0]], v=[10.0]), make_input())
    acc = out["acc_info"][0]
    np.testing.assert_allclose(acc[:, 0], gap, atol=1e-9)  # d_ahead
    np.testing.assert_allclose(acc[:, 1], b_ahead)
    np.testing.assert_allclose(acc[:, 2], 10.0)  # v_ego
    np.testing.assert_allclose(acc[:, 3], 10.0, atol=1e-9)  # v_ahead
    np.testing.assert_allclose(acc[:, 4], 0.0, atol=1e-9)


def test_acc_info_closing_and_nobody_ahead():
    # stationary box, gap 15 m at t = 0; ego at 2 m/s closes 2 m per second
    out = feats(straight([2.0]), make_predicted([[15.0 + EGO_L, 0.0]]), make_input(v=2.0))
    acc = out["acc_info"][0]
    ts = np.array(FeatureConfig().sample_times)
    np.testing.assert_allclose(acc[:, 0], 15.0 - 2.0 * ts, atol=1e-9)
    np.testing.assert_allclose(acc[:, 1], 1.0)
    np.testing.assert_allclose(acc[:, 3], 0.0)
    np.testing.assert_allclose(acc[:, 4], 2.0)
    out = feats(straight([7.0]), no_agents(), make_input(v=7.0))
    acc = out["acc_info"][0]
    np.testing.assert_allclose(acc[:, 0], 100.0)  # capped at acc_max_range
    np.testing.assert_allclose(acc[:, 1], 0.0)
    np.testing.assert_allclose(acc[:, 3], 7.0)  # v_ahead := v_ego
    np.testing.assert_allclose(acc[:, 4], 0.0)


def test_acc_ahead_range_is_configurable():
    out = feats(straight([10.0]), make_predicted([[25.0 + EGO_L, 0.0]], v=[10.0]), make_input(),
                acc_ahead_range=30.0)
    np.testing.assert_allclose(out["acc_info"][0, :, 1], 1.0)


# ----------------------------------------------------------------------------- MaxJerk


def _ramp_case(jerk, dt=0.25, T=33):
    t = np.arange(T) * dt
    a = jerk * t
    v = 5.0 + 0.5 * jerk * t ** 2
    x = 5.0 * t + jerk * t ** 3 / 6.0
    props = make_proposals(np.stack([x, 0 * x], -1)[None], np.zeros((1, T)), v[None], a[None], dt)
    hist = [EgoState(t=100.0 + tt, x=5.0 * tt + jerk * tt ** 3 / 6, y=0.0, yaw=0.0,
                     v=5.0 + 0.5 * jerk * tt ** 2, a=jerk * tt, steering=0.0)
            for tt in (-1.0, -0.75, -0.5, -0.25)]
    return props, make_input(v=5.0, a=0.0, history=hist)


def test_max_jerk_acceleration_ramp():
    # a(t) = 2 t over the past second and the whole proposal: jerk 2.0 m/s^3 everywhere
    props, inp = _ramp_case(2.0)
    f = feats(props, no_agents(T=33, dt=0.25), inp)["max_jerk"][0, 0]
    thr = np.array(FeatureConfig().jerk_thresholds)
    assert f.shape == (22,)
    assert f[-1] == pytest.approx(2.0, abs=1e-12)
    np.testing.assert_array_equal(f[:-1], (thr > 2.0).astype(float))
    assert f[:-1].sum() == 16  # 2.5 .. 10 set; 0, 0.5, 1, 1.5, 2 clear


def test_max_jerk_sees_the_junction_with_history():
    # the past was coasting (a = 0); the proposal brakes at -3 m/s^2 from its second state
    dt, T = 0.1, 41
    t = np.arange(T) * dt
    a = np.where(t > 0, -3.0, 0.0)
    v = 10.0 - 3.0 * t
    props = make_proposals(np.stack([10 * t - 1.5 * t ** 2, 0 * t], -1)[None],
                           np.zeros((1, T)), v[None], a[None], dt)
    inp = make_input(history=straight_history(0.0, 0.0, 0.0, 10.0))
    f = feats(props, no_agents(T), inp)["max_jerk"][0, 0]
    assert f[-1] == pytest.approx(30.0)
    np.testing.assert_array_equal(f[:-1], 0.0)
    # constant speed everywhere: zero jerk, every flag with th > 0 set
    f = feats(straight([10.0], T=41), no_agents(T), inp)["max_jerk"][0, 0]
    assert f[-1] == 0.0 and f[0] == 0.0 and f[1:-1].sum() == 20


# ----------------------------------------------------------------------------- MaxLateralAccel


def _circle(R, v, T=81, dt=0.1, left=True):
    t = np.arange(T) * dt
    ang = v * t / R
    sgn = 1.0 if left else -1.0
    xy = np.stack([R * np.sin(ang), sgn * R * (1 - np.cos(ang))], -1)
    yaw = wrap_angle(sgn * ang)
    return make_proposals(xy[None], yaw[None], np.full((1, T), v), np.zeros((1, T)), dt)


def test_max_lateral_accel_circle():
    # R = 40 m at 10 m/s: v^2 / R = 2.5 m/s^2 -> flags for th > 2.5 set (2.6 .. 5.0)
    f = feats(_circle(40.0, 10.0), no_agents(), make_input())["max_lat_accel"][0, 0]
    thr = np.array(FeatureConfig().lat_accel_thresholds)
    assert f.shape == (27,)
    assert f[-1] == pytest.approx(2.5, rel=1e-9)
    np.testing.assert_array_equal(f[:-1], (thr > 2.5).astype(float))
    assert f[:-1].sum() == 13
    # a right-hand circle and one that wraps past +-pi (R = 10 m: 8 rad in 8 s) read the same
    f = feats(_circle(40.0, 10.0, left=False), no_agents(), make_input())["max_lat_accel"][0, 0]
    assert f[-1] == pytest.approx(2.5, rel=1e-9)
    f = feats(_circle(10.0, 10.0), no_agents(), make_input())["max_lat_accel"][0, 0]
    assert f[-1] == pytest.approx(10.0, rel=1e-9)
    np.testing.assert_array_equal(f[:-1], 0.0)
    f = feats(straight([10.0]), no_agents(), make_input())["max_lat_accel"][0, 0]
    assert f[-1] == 0.0 and f[1:-1].sum() == 25


# ----------------------------------------------------------------------------- PastCoupling


def test_past_coupling_straight_drive_in_ego_frame():
    # a straight 10 m/s drive at an arbitrary map pose: in the ego frame x = 10 t, the rest 0
    x0, y0, yaw0 = 120.0, -45.0, 2.5
    cfg = FeatureConfig()
    props = straight([10.0, 10.0], x0=x0, y0=y0, yaw0=yaw0)
    inp = make_input(x=x0, y=y0, yaw=yaw0, v=10.0, history=straight_history(x0, y0, yaw0, 10.0))
    f = feats(props, no_agents(), inp)["past_coupling"]
    times = np.array(cfg.past_times + (0.0,) + cfg.coupling_times)
    assert f.shape == (2, 16, 5)
    assert times[0] == -1.0 and times[5] == 0.0 and times[-1] == 6.0
    exp = np.stack([10 * times, 0 * times, 0 * times, 10 + 0 * times, 0 * times], -1)
    np.testing.assert_allclose(f[0], exp, atol=1e-9)
    np.testing.assert_allclose(f[1], exp, atol=1e-9)
    # without history (first step of a run) the past is extrapolated at constant velocity
    f2 = feats(props, no_agents(), make_input(x=x0, y=y0, yaw=yaw0, v=10.0))["past_coupling"]
    np.testing.assert_allclose(f2, f, atol=1e-9)


def test_past_coupling_lateral_and_heading():
    # proposal drifting left at 1 m/s lateral while keeping yaw: y grows, yaw relative 0
    T, dt = 81, 0.1
    t = np.arange(T) * dt
    xy = np.stack([10 * t, 1.0 * t], -1)[None]
    props = make_proposals(xy, np.full((1, T), 0.3), np.full((1, T), 10.0), np.zeros((1, T)))
    f = feats(props, no_agents(), make_input(yaw=0.3))["past_coupling"][0]
    ts = np.array(FeatureConfig().coupling_times)
    c, s = math.cos(0.3), math.sin(0.3)
    np.testing.assert_allclose(f[6:, 0], c * 10 * ts + s * ts, atol=1e-9)
    np.testing.assert_allclose(f[6:, 1], -s * 10 * ts + c * ts, atol=1e-9)
    np.testing.assert_allclose(f[:, 2], 0.0, atol=1e-12)


# ----------------------------------------------------------------------------- SpeedLimit


def test_speed_limit_over_by_20_percent():
    f = feats(straight([12.0]), no_agents(), make_input(v=12.0, speed_limit=10.0))["speed_limit"]
    np.testing.assert_allclose(f[0, :, 0], 0.2, atol=1e-12)
    np.testing.assert_allclose(f[0, :, 1], 1.0)
    f = feats(straight([8.0]), no_agents(), make_input(v=8.0, speed_limit=10.0))["speed_limit"]
    np.testing.assert_allclose(f[0, :, 0], -0.2, atol=1e-12)
    np.testing.assert_allclose(f[0, :, 1], 0.0)


def test_speed_limit_changes_along_the_route():
    # the route starts 10 m behind the ego; limit 15 m/s up to route s = 40 (30 m ahead of the
    # ego), 10 m/s beyond. At 12 m/s the proposal passes s = 40 at t = 2.5 s.
    s = np.arange(0.0, 301.0)
    route = Route(("a", "b"), np.stack([s - 10.0, 0 * s], -1), s, np.where(s < 40, 15.0, 10.0))
    f = feats(straight([12.0]), no_agents(), make_input(v=12.0, route=route))["speed_limit"][0]
    ts = np.array(FeatureConfig().sample_times)
    lim = np.where(12 * ts < 30.0, 15.0, 10.0)
    np.testing.assert_allclose(f[:, 0], (12.0 - lim) / lim, atol=1e-12)
    np.testing.assert_allclose(f[:, 1], (12.0 > lim).astype(float))


# ----------------------------------------------------------------------------- misc


def test_collate_features_stacks_scenes():
    a = compute_features(straight([5.0, 6.0]), no_agents(), make_input())
    b = compute_features(straight([7.0, 8.0, 9.0]), no_agents(), make_input())
    out, idx = collate_features([a, b])
    assert out["ttc"].shape[0] == 5 and idx.tolist() == [0, 0, 1, 1, 1]


def test_off_grid_sample_times_interpolate():
    # a 0.3 s grid: 0.2, 0.4, 1.0 ... fall between grid points; head-on case as above
    props = straight([10.0], T=21, dt=0.3)
    out = feats(props, make_predicted([[20.0, 0.0]], T=21, dt=0.3), make_input())
    np.testing.assert_allclose(out["ttc"][0, :, 0], [1.32, 1.12, 0.92, 0.52, 0.0, 4.0], atol=1e-9)


def test_on_grid_sampling_helpers():
    from driveirl.planning.timegrid import interp_weights, sample

    t = np.arange(81) * 0.1
    arr = np.random.default_rng(1).normal(size=(4, 81))
    for times in ((1.0, 2.0, 6.0), (0.25, 1.0)):  # on the grid (no interpolation) and off it
        i0, w = interp_weights(t, np.asarray(times))
        ref = arr[:, i0] + w[None] * (arr[:, i0 + 1] - arr[:, i0])
        np.testing.assert_array_equal(sample(arr, i0, w), ref)


def test_config_from_an_older_checkpoint_drops_retired_keys():
    d = FeatureConfig().to_dict()
    d["ttc_group_size"] = 16  # what checkpoints saved before the TTC search was compiled
    assert FeatureConfig.from_dict(d) == FeatureConfig()
