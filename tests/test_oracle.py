"""The expert-projection oracle (paper appendix A.1): it picks the safe proposal nearest the
expert's future, from the same time on."""
from __future__ import annotations

import numpy as np
import pytest

from driveirl.evaluation.oracle import ExpertProjectionPlanner, reference_at
from driveirl.registry import make_planner
from tests.test_planner import scene


def test_reference_is_interpolated_in_time_and_held_at_the_ends():
    t = np.array([0.0, 1.0, 2.0])
    xy = np.array([[0.0, 0.0], [10.0, 0.0], [30.0, 2.0]])
    out = reference_at(t, xy, np.array([-1.0, 0.5, 1.5, 5.0]))
    np.testing.assert_allclose(out, [[0, 0], [5, 0], [20, 1], [30, 2]])


def _reference(t0, x0, v, a):
    """An expert run from time 0: at t0 it is at x0 with speed v, then constant acceleration a."""
    t = np.arange(0.0, 30.0, 0.1)
    tau = np.clip(t - t0, 0.0, None)
    x = x0 + v * tau + 0.5 * a * tau ** 2 + np.minimum(t - t0, 0.0) * v
    return t, np.stack([x, np.zeros_like(t)], -1)


@pytest.mark.parametrize("a", [-2.0, 0.0, 1.0])
def test_oracle_picks_the_profile_the_expert_drove(a):
    inp, m, r = scene(ego_v=10.0)  # ego at x = 50 m, 10 m/s, t = 5 s, empty road
    pl = make_planner("expert_projection")
    assert isinstance(pl, ExpertProjectionPlanner)
    pl.set_reference(*_reference(5.0, 50.0, 10.0, a))
    pl.reset(m, r)
    res = pl.plan(inp)
    P = res.proposals_xy.shape[0]
    # the chosen proposal is the one with the least average L2 to the reference
    ref = reference_at(*_reference(5.0, 50.0, 10.0, a), 5.0 + np.arange(81) * 0.1)
    assert res.proposals_xy.shape == (P, 81, 2)
    d = np.linalg.norm(res.proposals_xy - ref[None], axis=-1).mean(1)
    assert res.safe_mask[res.chosen]
    assert res.chosen == int(np.argmin(np.where(res.safe_mask, d, np.inf)))
    np.testing.assert_allclose(res.scores[res.chosen], -d[res.chosen])
    # and it is the constant-acceleration profile the expert drove, while it stays in [0, limit]
    tr = res.trajectory
    np.testing.assert_allclose(tr.a[:10], a, atol=1e-6)
    assert P > 50


def test_oracle_without_a_reference_is_a_clear_error():
    inp, m, r = scene()
    pl = make_planner("expert_projection")
    pl.reset(m, r)
    with pytest.raises(RuntimeError, match="expert run"):
        pl.plan(inp)
