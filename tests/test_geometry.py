import numpy as np
import pytest

from driveirl.geometry import (
    arc_length,
    box_corners,
    box_separation,
    boxes_overlap,
    dubins_shortest,
    guess_segment_distance,
    project_near,
    project_to_polyline,
    project_to_polylines,
    resample,
    sample_dubins,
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


def _curve():
    t = np.linspace(0, 3 * np.pi, 200)
    return resample(np.stack([20 * t, 10 * np.sin(t)], axis=1), 0.5)


def _u_turn(r=4.0):
    """Two parallel legs 2 r apart joined by a half circle: x from 0 to 40 at y = 0 and back at y = 2 r."""
    th = np.linspace(-np.pi / 2, np.pi / 2, 60)
    return resample(np.concatenate([np.stack([np.linspace(0, 40, 80), np.zeros(80)], 1),
                                    np.stack([40 + r * np.cos(th), r + r * np.sin(th)], 1),
                                    np.stack([np.linspace(40, 0, 80), np.full(80, 2 * r)], 1)]), 0.5)


@pytest.mark.parametrize("poly", [_curve(), _u_turn()], ids=["curve", "u_turn"])
def test_project_near_with_a_window_over_everything_is_the_full_projection(poly):
    s = arc_length(poly)
    rng = np.random.default_rng(3)
    pts = rng.uniform(poly.min(0) - 5, poly.max(0) + 5, (40, 30, 2))
    pts[0, :5] = poly[:5]  # on vertices: equally near segments, the first wins in both
    full = project_to_polyline(pts, poly, s)
    near = project_near(pts, poly, s, rng.uniform(0, s[-1], (40, 30)), 2 * s[-1])
    for a, b in zip(full, near):
        assert a.shape == b.shape == (40, 30)
        np.testing.assert_array_equal(a, b)


def test_project_near_stays_on_the_leg_of_its_guess_in_a_u_turn():
    poly = _u_turn(r=4.0)
    s = arc_length(poly)
    p = np.array([20.0, 3.0])  # 3 m left of the outbound leg, 5 m right of the return leg
    s_out, lat_out, hd_out = project_near(p, poly, s, np.asarray(20.0), 8.0)
    assert float(s_out) == pytest.approx(20.0) and float(lat_out) == pytest.approx(3.0)
    assert float(hd_out) == pytest.approx(0.0)
    s_back, lat_back, _ = project_near(p, poly, s, np.asarray(s[-1] - 20.0), 8.0)
    assert float(s_back) == pytest.approx(s[-1] - 20.0, abs=1e-6) and float(lat_back) == pytest.approx(5.0)
    s_full, lat_full, _ = project_to_polyline(p, poly, s)  # the nearer leg
    assert float(s_full) == pytest.approx(20.0) and float(lat_full) == pytest.approx(3.0)


@pytest.mark.parametrize("poly", [_curve(), _u_turn()], ids=["curve", "u_turn"])
def test_project_near_agrees_with_the_full_projection_near_the_guess(poly):
    s = arc_length(poly)
    rng = np.random.default_rng(4)
    idx = rng.integers(0, len(poly), 500)
    pts = poly[idx] + rng.normal(0, 0.7, (500, 2))  # nearer its own stretch than any other
    s_near, lat_near, hd_near = project_near(pts, poly, s, s[idx] + rng.uniform(-3, 3, 500), 8.0)
    s_full, lat_full, hd_full = project_to_polyline(pts, poly, s)
    np.testing.assert_array_equal(s_near, s_full)
    np.testing.assert_array_equal(lat_near, lat_full)
    np.testing.assert_array_equal(hd_near, hd_full)


def test_guess_segment_distance_bounds_the_windowed_lateral():
    rng = np.random.default_rng(5)
    for poly in (_curve(), _u_turn()):
        s = arc_length(poly)
        pts = rng.uniform(poly.min(0) - 5, poly.max(0) + 5, (3000, 2))
        guess = rng.uniform(-10, s[-1] + 10, 3000)  # also beyond both ends
        bound = guess_segment_distance(pts, poly, s, guess)
        for window in (0.1, 3.0, 8.0, 30.0):
            _, lat, _ = project_near(pts, poly, s, guess, window)
            assert np.all(np.abs(lat) <= bound + 1e-9)
    # straight line: the distance to the segment at the guess, clamped to its ends
    line = resample(np.array([[0.0, 0.0], [10.0, 0.0]]), 1.0)
    d = guess_segment_distance(np.array([[2.5, 3.0], [2.5, 3.0], [12.0, 0.0]]), line, arc_length(line),
                               np.array([2.2, 6.5, 50.0]))
    np.testing.assert_allclose(d, [3.0, np.hypot(3.5, 3.0), 2.0])


def test_project_to_polylines_is_project_to_polyline_per_polyline():
    rng = np.random.default_rng(6)
    polys = [_curve(), _u_turn(), np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[5.0, 5.0], [5.0, 5.0], [6.0, 7.0]])]
    arcs = [arc_length(c) for c in polys]
    for _ in range(50):
        p = rng.uniform(-10, 60, 2)
        got = project_to_polylines(p, polys, arcs)
        for i, (c, s) in enumerate(zip(polys, arcs)):
            want = project_to_polyline(p, c, s)
            assert [float(g[i]) for g in got] == [float(w) for w in want]


def test_sample_dubins_concatenates_the_paths_samples():
    rng = np.random.default_rng(7)
    paths = [dubins_shortest(rng.uniform(-10, 10, 3), rng.uniform(-10, 10, 3), r) for r in (3.0, 6.0, 12.0)]
    s = [np.linspace(-1.0, p.length + 1.0, 17 + 3 * i) for i, p in enumerate(paths)]
    xy, yaw = sample_dubins(paths, s)
    assert xy.shape == (sum(len(x) for x in s), 2) and yaw.shape == (len(xy),)
    i = 0
    for p, si in zip(paths, s):
        pxy, pyaw = p.sample(si)
        np.testing.assert_array_equal(xy[i:i + len(si)], pxy)
        np.testing.assert_array_equal(yaw[i:i + len(si)], pyaw)
        i += len(si)


def test_dubins_segments_start_poses():
    # LSL of radius 2: a quarter turn left, 3 m straight north, a quarter turn left
    p = dubins_shortest((0.0, 0.0, 0.0), (0.0, 7.0, np.pi), 2.0)
    assert p.word == "LSL"
    np.testing.assert_allclose(p.lengths, [np.pi, 3.0, np.pi], atol=1e-9)
    np.testing.assert_allclose(p.segments(), [[0.0, 0.0, 0.0, 0.5, 0.0],
                                             [2.0, 2.0, np.pi / 2, 0.0, np.pi],
                                             [2.0, 5.0, np.pi / 2, 0.5, np.pi + 3.0]], atol=1e-9)
    assert p.turning() == pytest.approx(np.pi)


def test_interpolate_polyline_headings_are_those_of_the_segment_it_lands_on():
    from driveirl.geometry import arc_length, interpolate_polyline, polyline_headings

    rng = np.random.default_rng(5)
    poly = np.cumsum(rng.normal(size=(120, 2)), axis=0)
    s = arc_length(poly)
    q = rng.uniform(-5.0, s[-1] + 5.0, 400)
    _, hd = interpolate_polyline(poly, s, q)
    k = np.clip(np.searchsorted(s, np.clip(q, s[0], s[-1]), side="right") - 1, 0, len(s) - 2)
    assert np.array_equal(hd, polyline_headings(poly)[k])  # bit for bit, the clamped ends included


def test_wrap_angle_is_the_modulo_formula_bit_for_bit():
    from driveirl.geometry import wrap_angle

    def modulo(a):
        return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi

    rng = np.random.default_rng(0)
    edges = [np.pi, -np.pi, 3 * np.pi, -3 * np.pi, np.nextafter(3 * np.pi, 0), 2 * np.pi, 0.0, -0.0,
             1e-300, -1e-300, np.inf, -np.inf, np.nan]
    for scale in (1.0, 3.0, 2 * np.pi, 3 * np.pi, 100.0):
        x = np.concatenate([rng.uniform(-scale, scale, 20000), edges])
        with np.errstate(invalid="ignore"):
            np.testing.assert_array_equal(wrap_angle(x), modulo(x))
    assert wrap_angle(np.array(3 * np.pi + 1.0)) == modulo(3 * np.pi + 1.0)
