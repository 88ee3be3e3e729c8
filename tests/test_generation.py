import numpy as np
import pytest

from driveirl.api import EgoState, Route
from driveirl.planning.generation import (
    ProposalConfig,
    build_paths,
    generate,
    route_s_of_proposals,
    route_speed_limit_at,
    speed_limit_along,
    speed_profiles,
)
from driveirl.geometry import arc_length, project_to_polyline, resample, wrap_angle


def straight_route(length=300.0, limit=15.6):
    c = resample(np.array([[0.0, 0.0], [length, 0.0]]), 1.0)
    return Route(("r",), c, arc_length(c), np.full(len(c), limit))


def curved_route(radius=40.0, limit=15.6):
    # 30 m straight, then a left arc of the given radius (90 deg), then 200 m straight north
    a = np.linspace(0, np.pi / 2, 200)
    arc = np.stack([30 + radius * np.sin(a), radius * (1 - np.cos(a))], axis=1)
    tail = np.array([[30 + radius, radius + 200.0]])
    c = resample(np.concatenate([[[0.0, 0.0]], arc, tail]), 0.5)
    return Route(("r",), c, arc_length(c), np.full(len(c), limit))


def ego(x=10.0, y=0.0, yaw=0.0, v=10.0):
    return EgoState(t=0.0, x=x, y=y, yaw=yaw, v=v, a=0.0, steering=0.0)


CFG = ProposalConfig()


def test_default_grid_and_counts():
    acc = np.asarray(CFG.accelerations)
    assert acc[0] == -5.0 and acc[-1] == 1.5 and len(acc) == 27
    assert CFG.n_steps == 81 and CFG.t[-1] == pytest.approx(8.0)
    r = straight_route()
    on = generate(ego(y=0.05), r, CFG)
    # issue 4: 27 constant profiles + the 26 nonzero ones held after 1, 2, 4 s (was 66 constant)
    n_on = len(CFG.accelerations_on_route) + 26 * len(CFG.hold_times_on_route)
    assert on.n == n_on == 105 and np.all(np.isinf(on.radius))
    assert 50 <= on.n <= 150
    off = generate(ego(y=0.8), r, CFG)
    assert off.n == len(acc) * len(CFG.radii)
    assert 50 <= off.n <= 150
    assert off.xy.shape == (off.n, 81, 2) and off.yaw.shape == (off.n, 81)
    assert set(np.unique(off.radius)) == set(CFG.radii)


def test_speed_profiles_exact_and_clamped():
    t = CFG.t
    s, v, a = speed_profiles(10.0, np.array([-5.0, 0.0, 1.5]), t, 15.6)
    # hard brake: stops at t = 2 s after 10 m and stays
    assert v[0, t >= 2.0 - 1e-9].max() == 0.0
    assert s[0, -1] == pytest.approx(10.0)
    assert np.all(a[0, t >= 2.0 - 1e-9] == 0.0) and a[0, 0] == -5.0
    # constant speed
    np.testing.assert_allclose(s[1], 10.0 * t)
    # accelerate to the cap at t = 5.6 / 1.5 s, then hold
    tb = 5.6 / 1.5
    assert v[2].max() == pytest.approx(15.6)
    assert s[2, -1] == pytest.approx(10 * tb + 0.75 * tb ** 2 + 15.6 * (8.0 - tb))
    assert np.all(a[2, t > tb] == 0.0)


def test_never_reverses_and_respects_speed_cap():
    r = straight_route()
    for e in (ego(v=0.0), ego(v=3.0, y=0.6), ego(v=15.6, y=-0.5, yaw=0.1)):
        p = generate(e, r, CFG)
        assert np.all(p.v >= 0.0) and np.all(p.v <= 15.6 + 1e-9)
        assert np.all(np.diff(p.s, axis=1) >= -1e-12)
        step = np.linalg.norm(np.diff(p.xy, axis=1), axis=-1)
        # travelled distance matches the path distance (no jumps): chord <= arc
        assert np.all(step <= np.diff(p.s, axis=1) + 1e-6)


def test_starts_at_the_ego_pose():
    r = curved_route()
    e = ego(x=12.0, y=0.7, yaw=0.08, v=8.0)
    p = generate(e, r, CFG)
    np.testing.assert_allclose(p.xy[:, 0], [[12.0, 0.7]] * p.n, atol=1e-9)
    np.testing.assert_allclose(wrap_angle(p.yaw[:, 0] - 0.08), 0.0, atol=1e-9)
    np.testing.assert_allclose(p.v[:, 0], 8.0)


@pytest.mark.parametrize("y,yaw", [(0.8, 0.0), (-1.2, 0.0), (0.5, 0.15), (-0.4, -0.2), (2.5, -0.1)])
def test_every_path_ends_on_the_route_with_its_heading(y, yaw):
    r = curved_route()
    e = ego(x=10.0, y=y, yaw=yaw)
    paths = build_paths(e, r, CFG, s_needed=150.0)
    assert len(paths) == len(CFG.radii)
    for path in paths:
        # beyond the join point the path *is* the centreline
        beyond = path.s >= path.join_s - 1e-9
        _, lat, hd = project_to_polyline(path.xy[beyond], r.centerline, r.s)
        assert np.max(np.abs(lat)) < 1e-6
        # heading continuous at the join
        j = np.searchsorted(path.s, path.join_s)
        assert abs(wrap_angle(path.heading[j] - path.heading[j - 1])) < 0.05


def test_proposals_that_pass_the_join_end_on_the_route():
    r = curved_route()
    p = generate(ego(x=10.0, y=0.9, yaw=-0.05, v=10.0), r, CFG)
    _, lat, _ = project_to_polyline(p.xy[:, -1], r.centerline, r.s)
    moving_far = p.s[:, -1] > 25.0  # longer than every lookahead here
    assert moving_far.sum() > 0.5 * p.n
    assert np.max(np.abs(lat[moving_far])) < 1e-6


def test_curvature_bounded_by_min_radius():
    r = curved_route(radius=40.0)
    for e in (ego(y=1.5, yaw=0.2), ego(y=-2.0, yaw=-0.1), ego(y=0.3, yaw=0.3)):
        for path in build_paths(e, r, CFG, s_needed=150.0):
            ds = np.diff(path.s)
            k = np.abs(np.diff(path.heading)) / np.maximum(ds, 1e-9)
            ok = ds > 1e-3
            assert np.max(k[ok]) <= 1.0 / CFG.r_min + 1e-6
        p = generate(e, r, CFG)
        ds = np.diff(p.s, axis=1)
        k = np.abs(wrap_angle(np.diff(p.yaw, axis=1))) / np.maximum(ds, 1e-9)
        assert np.max(k[ds > 0.05]) <= 1.0 / CFG.r_min + 1e-6


def test_on_route_follows_centerline():
    r = curved_route()
    p = generate(ego(x=10.0, y=0.1, yaw=0.02, v=12.0), r, CFG)
    assert p.n == len(CFG.accelerations_on_route) + 26 * len(CFG.hold_times_on_route)
    _, lat, hd = project_to_polyline(p.xy.reshape(-1, 2), r.centerline, r.s)
    assert np.max(np.abs(lat)) < 0.11  # the ego's own 0.1 m offset at t = 0, then 0
    _, lat_end, _ = project_to_polyline(p.xy[:, -1], r.centerline, r.s)
    assert np.max(np.abs(lat_end[p.s[:, -1] > 1.0])) < 1e-6


def test_path_extends_beyond_route_end():
    r = straight_route(length=30.0)
    p = generate(ego(x=5.0, v=15.0), r, CFG)
    # 8 s at >= 15 m/s travels past the 30 m route: continues straight on
    assert p.xy[:, -1, 0].max() > 100.0
    np.testing.assert_allclose(p.xy[..., 1], 0.0, atol=1e-9)


def test_route_speed_limit_helpers():
    c = resample(np.array([[0.0, 0.0], [100.0, 0.0]]), 1.0)
    lim = np.where(np.arange(len(c)) < 50, 10.0, 20.0)
    r = Route(("r",), c, arc_length(c), lim)
    np.testing.assert_allclose(route_speed_limit_at(r, np.array([0.0, 49.5, 50.0, 99.0, 500.0])),
                               [10.0, 10.0, 20.0, 20.0, 20.0])
    p = generate(ego(x=20.0, y=0.0, v=10.0), r, ProposalConfig(accelerations=(0.0,), accelerations_on_route=(0.0,), hold_times_on_route=()))
    rs = route_s_of_proposals(p, r)
    np.testing.assert_allclose(rs[0], 20.0 + p.s[0], atol=1e-6)
    vl = speed_limit_along(p, r)
    assert vl[0, 0] == 10.0 and vl[0, -1] == 20.0


def test_deterministic():
    r = curved_route()
    a = generate(ego(y=0.7), r, CFG)
    b = generate(ego(y=0.7), r, CFG)
    assert np.array_equal(a.xy, b.xy) and np.array_equal(a.yaw, b.yaw)


def test_hold_profiles_accelerate_then_hold():
    t = np.arange(81) * 0.1
    s, v, a = speed_profiles(10.0, np.array([-2.0, 1.0, -2.0]), t, 15.6,
                             hold=np.array([2.0, 3.0, np.inf]))
    assert v[0, 20] == pytest.approx(6.0) and np.allclose(v[0, 21:], 6.0)  # braked 2 s, holds
    assert v[1, 30] == pytest.approx(13.0) and np.allclose(v[1, 31:], 13.0)
    assert v[2, -1] == 0.0  # constant profile: brakes to a stop
    assert np.allclose(a[0, 21:], 0.0) and np.allclose(a[0, :20], -2.0)
    # exact integration: distance = integral of v
    assert s[0, -1] == pytest.approx(10 * 2 - 0.5 * 2 * 4 + 6.0 * 6.0)
    assert s[1, -1] == pytest.approx(10 * 3 + 0.5 * 9 + 13.0 * 5.0)
    ids = np.flatnonzero((t >= 0))
    assert np.all(np.diff(s[:, ids], axis=1) >= -1e-12)


def test_linspace_helper_is_numpy_linspace():
    from driveirl.planning.generation import _linspace

    rng = np.random.default_rng(9)
    for stop, n in [(0.0, 1), (1.0, 1), (12.345, 50)] + [(float(rng.uniform(0, 200)), int(rng.integers(1, 900))) for _ in range(200)]:
        assert np.array_equal(_linspace(stop, n), np.linspace(0.0, stop, n + 1))
