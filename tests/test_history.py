"""How much past a planner's inputs carry (issue 23: a longer history as a config switch):
a feature config says what it reads, the planner declares it, the harness keeps that much."""
import numpy as np

from driveirl.api import DEFAULT_HISTORY_S, history_of
from driveirl.baselines.idm import IDMPlanner
from driveirl.evaluation.carfollow import replay_pair
from driveirl.learning.data.demos import ngsim_log, windows, ngsim_map
from driveirl.planning.features import FeatureConfig
from driveirl.planning.planner import DriveIRLPlanner
from tests.test_carfollow import steady_pair

LONG = FeatureConfig(history_s=3.0, past_times=tuple(np.round(np.arange(-3.0, -0.1, 0.2), 6)))


def test_feature_configs_say_how_much_past_they_read():
    assert FeatureConfig().history_needed_s == DEFAULT_HISTORY_S == 1.0
    assert LONG.history_needed_s == 3.0
    assert FeatureConfig(past_times=(-2.0, -1.0)).history_needed_s == 2.0  # PastCoupling's oldest time
    assert LONG.shapes()["past_coupling"][0] == 15 + 1 + len(LONG.coupling_times)


def test_planners_declare_it_and_the_default_is_one_second():
    assert history_of(None) == history_of(IDMPlanner()) == 1.0
    def zeros(feats, proposals):
        return np.zeros(proposals.n)

    assert history_of(DriveIRLPlanner(feature_cfg=LONG, scorer=zeros)) == 3.0
    assert history_of(DriveIRLPlanner(scorer=zeros)) == 1.0


class Recorder(IDMPlanner):
    """IDM that remembers how many past states each input held."""

    def __init__(self, history_s: float):
        super().__init__()
        self.history_s, self.lengths = history_s, []

    def plan(self, inp):
        self.lengths.append((len(inp.ego_history), len(inp.agents_history)))
        return super().plan(inp)


def test_eval_cf_keeps_the_declared_history():
    for h, n in ((1.0, 10), (3.0, 30)):
        rec = Recorder(h)
        replay_pair(steady_pair(seconds=8.0), rec)
        assert max(rec.lengths) == (n, n) and rec.lengths[5] == (5, 5)


def test_demonstration_scenes_with_a_longer_history():
    log, ctx = ngsim_log(steady_pair(seconds=20.0)), ngsim_map()
    short = windows(log, ctx, 1.0, source="ngsim")
    long = windows(log, ctx, 1.0, source="ngsim", history_s=3.0)
    assert {len(d.scene.ego_history) for d in short} == {10}
    assert {len(d.scene.ego_history) for d in long} == {30}
    assert min(d.t0 for d in long) >= min(d.t0 for d in short) + 2.0 - 1e-9
    by_t0 = {d.t0: d for d in short}
    for d in long:  # the same windows' tags (the paper's 11 s) and the same last second
        assert d.tags == by_t0[d.t0].tags
        assert d.scene.ego_history[-10:] == by_t0[d.t0].scene.ego_history
