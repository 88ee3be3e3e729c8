import numpy as np
import pytest

from driveirl.planning.ahead import track_ahead
from driveirl.planning.proposals import PredictedAgents

EGO_L, EGO_W = 4.8, 1.9


def _agents(xy, yaw=None, v=None, length=None, width=None, T=1, valid=None):
    xy = np.asarray(xy, float).reshape(-1, 2)
    n = len(xy)
    yaw = np.zeros(n) if yaw is None else np.asarray(yaw, float)
    v = np.zeros(n) if v is None else np.asarray(v, float)
    return PredictedAgents(
        t=np.arange(T) * 0.1,
        xy=np.repeat(xy[:, None, :], T, axis=1),
        yaw=np.repeat(yaw[:, None], T, axis=1),
        v=np.repeat(v[:, None], T, axis=1),
        length=np.full(n, 4.0) if length is None else np.asarray(length, float),
        width=np.full(n, 2.0) if width is None else np.asarray(width, float),
        kind=np.zeros(n, np.int8),
        valid=np.ones(n, bool) if valid is None else np.asarray(valid, bool),
    )


def _ego(T=1, yaw=0.0, xy=(0.0, 0.0)):
    return np.tile(np.asarray(xy, float), (1, T, 1)), np.full((1, T), yaw)


def test_box_exactly_ahead():
    # ego front at x = 2.4; agent (length 4) centre at 2.4 + 1.5 + 2 = 5.9 -> gap 1.5
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[5.9, 0.0]], v=[7.0]))
    assert ah.gap[0, 0] == pytest.approx(1.5)
    assert ah.v[0, 0] == pytest.approx(7.0)
    assert ah.index[0, 0] == 0


def test_rotated_ego_frame():
    # same scene rotated by 90 degrees: ego heading +y
    xy, yaw = _ego(yaw=np.pi / 2)
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[0.0, 5.9]], yaw=[np.pi / 2], v=[3.0]))
    assert ah.gap[0, 0] == pytest.approx(1.5)
    assert ah.v[0, 0] == pytest.approx(3.0)


def test_adjacent_lane_is_not_ahead():
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[6.0, 3.5]]))
    assert np.isinf(ah.gap[0, 0]) and ah.index[0, 0] == -1 and ah.v[0, 0] == 0.0


def test_corridor_edge():
    # corridor half width 0.95 + 0.3 = 1.25; agent half width 1: centre at 2.2 overlaps,
    # centre at 2.3 does not
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[6.0, 2.2], [6.0, 2.3]]))
    assert ah.index[0, 0] == 0
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[6.0, 2.3]]))
    assert np.isinf(ah.gap[0, 0])


def test_behind_is_not_ahead():
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[-6.0, 0.0]]))
    assert np.isinf(ah.gap[0, 0])


def test_overlapping_gives_nonpositive_gap():
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[3.0, 0.0]]))  # rear at 1.0 < 2.4
    assert ah.gap[0, 0] == pytest.approx(-1.4)


def test_nearest_of_several_and_invalid_ignored():
    xy, yaw = _ego()
    ag = _agents([[20.0, 0.0], [10.0, 0.0], [8.0, 0.0]], valid=[True, True, False])
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, ag)
    assert ah.index[0, 0] == 1
    assert ah.gap[0, 0] == pytest.approx(10.0 - 2.0 - 2.4)


def test_max_range():
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[150.0, 0.0]]))
    assert np.isinf(ah.gap[0, 0])
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[150.0, 0.0]]), max_range=200.0)
    assert ah.gap[0, 0] == pytest.approx(150.0 - 4.4)


def test_rotated_agent_clipped_to_corridor():
    # A car crossing at 90 degrees: 4 m long along y, 2 m wide along x, centre x = 10.
    # Its near face is at x = 9 everywhere inside the corridor.
    xy, yaw = _ego()
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, _agents([[10.0, 0.0]], yaw=[np.pi / 2], v=[5.0]))
    assert ah.gap[0, 0] == pytest.approx(9.0 - 2.4)
    assert ah.v[0, 0] == pytest.approx(0.0, abs=1e-9)
    # A 45-degree box whose nearest corner lies outside the corridor: the clip matters.
    d = 0.5 * np.hypot(4.0, 2.0)
    ag = _agents([[10.0, 2.0]], yaw=[np.pi / 4])
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, ag)
    assert np.isfinite(ah.gap[0, 0])
    assert ah.gap[0, 0] > 10.0 - d - 2.4


def test_shapes_and_vectorised_over_time_and_proposals():
    P, T = 3, 5
    xy = np.zeros((P, T, 2))
    xy[..., 0] = np.arange(P)[:, None]  # proposal p is p metres further forward
    yaw = np.zeros((P, T))
    ag = _agents([[10.0, 0.0]], T=T)
    ah = track_ahead(xy, yaw, EGO_L, EGO_W, ag)
    assert ah.gap.shape == (P, T) and ah.index.dtype.kind == "i"
    np.testing.assert_allclose(ah.gap[:, 0], 10.0 - 2.0 - 2.4 - np.arange(P))


def _reference(ego_xy, ego_yaw, L, W, ag, margin, rng_max):
    """Brute force over every (p, t, n): corners in the ego frame, dense sampling of the box
    inside the corridor (no pruning)."""

    P, T = ego_yaw.shape
    c = W / 2 + margin
    gap = np.full((P, T), np.inf)
    idx = np.full((P, T), -1)
    u = np.linspace(-0.5, 0.5, 61)
    gu, gv = np.meshgrid(u, u)
    for n in range(ag.xy.shape[0]):
        if not ag.valid[n]:
            continue
        for t in range(T):
            cyaw, syaw = np.cos(ag.yaw[n, t]), np.sin(ag.yaw[n, t])
            px = ag.xy[n, t, 0] + gu * ag.length[n] * cyaw - gv * ag.width[n] * syaw
            py = ag.xy[n, t, 1] + gu * ag.length[n] * syaw + gv * ag.width[n] * cyaw
            for p in range(P):
                ce, se = np.cos(ego_yaw[p, t]), np.sin(ego_yaw[p, t])
                dx, dy = px - ego_xy[p, t, 0], py - ego_xy[p, t, 1]
                lx, ly = ce * dx + se * dy, -se * dx + ce * dy
                m = np.abs(ly) < c
                if not m.any() or lx[m].max() <= L / 2:
                    continue
                g = lx[m].min() - L / 2
                if g <= rng_max and g < gap[p, t]:
                    gap[p, t], idx[p, t] = g, n
    return gap, idx


def test_matches_brute_force_random_scenes():
    rng = np.random.default_rng(3)
    P, T, N = 6, 5, 12
    for _ in range(3):
        base_yaw = rng.uniform(-np.pi, np.pi)
        ego_yaw = base_yaw + rng.normal(0, 0.15, (P, T))  # yaw spread across proposals
        s = np.cumsum(rng.uniform(0, 2, (P, T)), axis=1)
        ego_xy = np.stack([s * np.cos(base_yaw), s * np.sin(base_yaw)], -1) + rng.normal(0, 0.3, (P, T, 2))
        a_xy = np.stack([rng.uniform(-5, 25, N), rng.uniform(-4, 4, N)], -1)[:, None, :]
        a_xy = a_xy + rng.normal(0, 0.5, (N, T, 2))
        a_xy = np.einsum("ij,ntj->nti", [[np.cos(base_yaw), -np.sin(base_yaw)],
                                         [np.sin(base_yaw), np.cos(base_yaw)]], a_xy)
        ag = PredictedAgents(t=np.arange(T) * 0.1, xy=a_xy,
                             yaw=rng.uniform(-np.pi, np.pi, (N, 1)) + np.zeros((N, T)),
                             v=rng.uniform(0, 10, (N, T)), length=rng.uniform(0.5, 5, N),
                             width=rng.uniform(0.5, 2.5, N), kind=np.zeros(N, np.int8),
                             valid=rng.uniform(size=N) < 0.9)
        for rng_max in (5.0, 100.0):
            ah = track_ahead(ego_xy, ego_yaw, EGO_L, EGO_W, ag, 0.3, rng_max)
            g_ref, i_ref = _reference(ego_xy, ego_yaw, EGO_L, EGO_W, ag, 0.3, rng_max)
            fin = np.isfinite(g_ref)
            assert fin.sum() >= 10  # the scene has road users ahead
            # the sampled reference can miss slivers at the corridor edge: rare
            assert np.mean(np.isfinite(ah.gap) != fin) <= 0.03
            both = fin & np.isfinite(ah.gap)
            same = both & (ah.index == i_ref)
            assert same.sum() >= 0.9 * both.sum()  # others: slivers the sampling missed
            # sampling resolution of the reference: 1/60 of the box size
            np.testing.assert_allclose(ah.gap[same], g_ref[same], atol=0.1)
            # never farther than the reference's nearest (the exact clip sees every sliver)
            assert np.all(ah.gap[both] <= g_ref[both] + 0.1)
