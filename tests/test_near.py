"""The shared geometry pass (driveirl/planning/near.py): its pruning never changes a result."""
import numpy as np
import pytest

from driveirl.geometry import wrap_angle
from driveirl.planning.ahead import ahead_gaps
from driveirl.planning.near import near
from driveirl.planning.proposals import PredictedAgents
from driveirl.planning.safety import overlapping

EGO_L, EGO_W = 4.8, 1.9
BIG = 1e9  # a window that keeps every triple: the unpruned reference


def _scene(rng, P=23, T=9, N=17):
    """Proposals fanning out along a random heading, road users around them (some turned)."""
    base = rng.uniform(-np.pi, np.pi)
    yaw = base + np.cumsum(rng.normal(0, 0.08, (P, T)), axis=1) + rng.normal(0, 0.2, (P, 1))
    step = rng.uniform(0.0, 1.5, (P, 1)) * np.ones((1, T))
    xy = np.cumsum(np.stack([step * np.cos(yaw), step * np.sin(yaw)], -1), axis=1)
    xy += rng.uniform(-1e3, 1e3, 2)  # far from the origin
    a_xy = xy[rng.integers(0, P, N), :1] + rng.normal(0, 6, (N, 1, 2)) + rng.normal(0, 0.5, (N, T, 2))
    ag = PredictedAgents(t=np.arange(T) * 0.1, xy=a_xy,
                         yaw=rng.uniform(-np.pi, np.pi, (N, 1)) + rng.normal(0, 0.1, (N, T)),
                         v=rng.uniform(0, 10, (N, T)), length=rng.uniform(0.5, 5, N),
                         width=rng.uniform(0.5, 2.5, N), kind=np.zeros(N, np.int8),
                         valid=rng.uniform(size=N) < 0.9)
    return xy, wrap_angle(yaw), ag


def _per_step_min(nr, vals, P, T, fill):
    out = np.full(P * T, fill)
    np.minimum.at(out, nr.p * T + nr.t, vals)
    return out.reshape(P, T)


@pytest.mark.parametrize("seed", range(6))
def test_pruning_keeps_every_triple_that_matters(seed):
    rng = np.random.default_rng(seed)
    xy, yaw, ag = _scene(rng)
    P, T = yaw.shape
    c = EGO_W / 2 + 0.3
    ref = near(xy, yaw, ag, -BIG, BIG, BIG)
    assert ref.p.size == P * T * int(ag.valid.sum())  # nothing pruned
    for gap_range in (5.0, 100.0):
        nr = near(xy, yaw, ag, -EGO_L / 2, EGO_L / 2 + gap_range, c)
        assert nr.p.size < ref.p.size
        g, g_ref = ahead_gaps(nr, EGO_L, c, gap_range), ahead_gaps(ref, EGO_L, c, gap_range)
        assert np.isfinite(g_ref).sum() > 0
        np.testing.assert_array_equal(_per_step_min(nr, g, P, T, np.inf), _per_step_min(ref, g_ref, P, T, np.inf))
        hit, hit_ref = overlapping(nr, EGO_L, EGO_W), overlapping(ref, EGO_L, EGO_W)
        np.testing.assert_array_equal(_per_step_min(nr, ~hit, P, T, True), _per_step_min(ref, ~hit_ref, P, T, True))


def test_the_triples_carry_the_road_user_in_the_ego_frame():
    rng = np.random.default_rng(7)
    xy, yaw, ag = _scene(rng, P=4, T=3, N=5)
    nr = near(xy, yaw, ag, -BIG, BIG, BIG)
    n = nr.idx_valid[nr.n]
    d = ag.xy[n, nr.t] - xy[nr.p, nr.t]
    e = yaw[nr.p, nr.t]
    np.testing.assert_allclose(nr.cx, d[:, 0] * np.cos(e) + d[:, 1] * np.sin(e), atol=1e-9)
    np.testing.assert_allclose(nr.cy, d[:, 1] * np.cos(e) - d[:, 0] * np.sin(e), atol=1e-9)
    rel = ag.yaw[n, nr.t] - e
    np.testing.assert_allclose(nr.cr, np.cos(rel), atol=1e-12)
    np.testing.assert_allclose(nr.sr, np.sin(rel), atol=1e-12)


def test_no_valid_road_user_or_no_proposal():
    rng = np.random.default_rng(1)
    xy, yaw, ag = _scene(rng, N=3)
    none = PredictedAgents(t=ag.t, xy=ag.xy, yaw=ag.yaw, v=ag.v, length=ag.length, width=ag.width,
                           kind=ag.kind, valid=np.zeros(3, bool))
    assert near(xy, yaw, none, -BIG, BIG, BIG).p.size == 0
    assert near(xy[:0], yaw[:0], ag, -BIG, BIG, BIG).p.size == 0
