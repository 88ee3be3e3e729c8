import numpy as np
import pytest

from driveirl.geometry import (
    arc_length,
    box_corners,
    box_separation,
    boxes_overlap,
    dubins_shortest,
    project_near,
    project_to_polyline,
    resample,
    wrap_angle,
)


def test_dubins_reaches_goal_pose_random():
    rng = np.random.default_rng(0)
    for _ in range(500):
        s = rng.uniform(-10, 10, 3)
        g = rng.uniform(-10, 10, 3)
        r = rng.uniform(1.0, 8.0)
        p = dubins_shortest(s, g, r)
        e = p.end_pose()
        assert np.hypot(*(e[:2] - g[:2])) < 1e-6
        assert abs(wrap_angle(e[2] - g[2])) < 1e-6
        assert np.all(p.lengths >= -1e-12)


def test_dubins_straight_and_known_lengths():
    p = dubins_shortest((0, 0, 0), (10, 0, 0), 5.0)
    assert p.length == pytest.approx(10.0)
    assert p.turning() == pytest.approx(0.0, abs=1e-9)
    # U-turn to the parallel lane 2r to the left: a half circle, length pi r
    p = dubins_shortest((0, 0, 0), (0, 10, np.pi), 5.0)
    assert p.length == pytest.approx(np.pi * 5.0)
    assert p.word in ("LSL", "LRL")


def test_dubins_sampled_curvature_bounded():
    r = 6.0
    p = dubins_shortest((0, 0, 0.3), (15, 2.0, 0.0), r)
    s = np.linspace(0, p.length, 400)
    xy, yaw = p.sample(s)
    dyaw = np.diff(np.unwrap(yaw))
    ds = np.diff(s)
    assert np.max(np.abs(dyaw / ds)) <= 1.0 / r + 1e-9
    # positions are consistent with the headings (chord directions)
    chord = np.arctan2(np.diff(xy[:, 1]), np.diff(xy[:, 0]))
    mid = 0.5 * (yaw[1:] + yaw[:-1])
    assert np.max(np.abs(wrap_angle(chord - mid))) < 1e-3


def test_project_near_matches_full_projection():
    t = np.linspace(0, 3 * np.pi, 200)
    poly = resample(np.stack([20 * t, 10 * np.sin(t)], axis=1), 1.0)
    s = arc_length(poly)
    rng = np.random.default_rng(1)
    idx = rng.integers(5, len(poly) - 5, 50)
    pts = poly[idx] + rng.normal(0, 0.5, (50, 2))
    s_full, lat_full, _ = project_to_polyline(pts, poly, s)
    s_near, lat_near, _ = project_near(pts, poly, s, s[idx] + rng.uniform(-3, 3, 50), 8.0)
    np.testing.assert_allclose(s_near, s_full, atol=1e-9)
    np.testing.assert_allclose(lat_near, lat_full, atol=1e-9)


def test_box_separation_agrees_with_sat():
    rng = np.random.default_rng(2)
    n = 5000
    xa, xb = rng.uniform(-5, 5, (n, 2)), rng.uniform(-5, 5, (n, 2))
    ya, yb = rng.uniform(-4, 4, n), rng.uniform(-4, 4, n)
    la, wa, lb, wb = (rng.uniform(0.5, 5, n) for _ in range(4))
    o = boxes_overlap(box_corners(xa, ya, la, wa), box_corners(xb, yb, lb, wb))
    sep = box_separation(xb[:, 0] - xa[:, 0], xb[:, 1] - xa[:, 1], ya, la / 2, wa / 2,
                         yb, lb / 2, wb / 2)
    assert np.array_equal(o, sep <= 0.0)
    # axis-aligned: separation is the exact gap
    assert box_separation(10.0, 0.0, 0.0, 2.0, 1.0, 0.0, 2.0, 1.0) == pytest.approx(6.0)
