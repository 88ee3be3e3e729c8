"""Paired planner comparisons (cosim/reports/paired.py) on synthetic counts with known answers."""
import math

import numpy as np
import pytest

from cosim.reports.paired import (bootstrap_difference, compare_all, compare_pair, outcome_table,
                                  paired_runs, rate_ratio)


def rec(family, variant, planner, takeovers=0, km=1.0, nuplan=0.9, collision=False, status="ok"):
    return {"family": family, "variant": variant, "planner": planner, "status": status,
            "run_id": f"{family}/{variant:03d}/{planner}",
            "metrics": {"takeover_count": takeovers, "autonomous_distance_m": km * 1000.0,
                        "nuplan_score": nuplan, "safety": 1.0, "comfort": 1.0, "progress": 1.0,
                        "collision": collision}}


def test_equal_rates_give_ratio_one_and_p_one():
    r = rate_ratio(10, 100.0, 10, 100.0)
    assert r["ratio"] == pytest.approx(1.0) and r["p"] == pytest.approx(1.0)
    assert r["lo"] < 1.0 < r["hi"]


def test_none_against_ten_on_equal_exposure():
    """0 of 10 at p = 1/2: two-sided p = 2 / 2^10; the upper bound from Clopper-Pearson's
    1 - 0.025^(1/10) as odds."""
    r = rate_ratio(0, 50.0, 10, 50.0)
    assert r["p"] == pytest.approx(2 / 2 ** 10)
    q = 1 - 0.025 ** (1 / 10)
    assert r["ratio"] == 0.0 and r["lo"] == 0.0 and r["hi"] == pytest.approx(q / (1 - q))


def test_exposure_enters_the_null():
    """Same counts, four times the km for B: A's rate is 4x B's; the null share of A is 1/5."""
    r = rate_ratio(4, 1.0, 4, 4.0)
    assert r["ratio"] == pytest.approx(4.0)
    from scipy import stats
    assert r["p"] == pytest.approx(stats.binomtest(4, 8, 0.2).pvalue)


def test_untestable_cases():
    assert rate_ratio(0, 10.0, 0, 10.0)["p"] is None
    assert rate_ratio(3, 0.0, 1, 10.0)["ratio"] is None
    assert rate_ratio(5, 10.0, 0, 10.0)["hi"] is None  # infinite: B had no takeover


def test_outcome_table_and_mcnemar():
    recs = []
    for v in range(10):  # B fails on the first 6 variants, A on variant 0 only
        recs += [rec("cut_in", v, "a", takeovers=int(v == 0)), rec("cut_in", v, "b", takeovers=int(v < 6))]
    t = outcome_table(paired_runs(recs, "a", "b"))
    assert t == {"both_fail": 1, "only_a": 0, "only_b": 5, "neither": 4, "p_mcnemar": pytest.approx(2 / 2 ** 5)}


def test_a_collision_is_a_failure_and_errors_are_not_paired():
    recs = [rec("f", 0, "a", collision=True), rec("f", 0, "b"),
            rec("f", 1, "a"), rec("f", 1, "b", status="error"), rec("f", 2, "a")]
    pairs = paired_runs(recs, "a", "b")
    assert [k for k, _, _ in pairs] == [("f", 0)]
    assert outcome_table(pairs)["only_a"] == 1


def test_bootstrap_of_a_constant_difference_and_determinism():
    b = bootstrap_difference(np.full(12, 0.25))
    assert b["mean"] == pytest.approx(0.25) and b["lo"] == pytest.approx(0.25) and b["hi"] == pytest.approx(0.25)
    d = np.random.default_rng(1).normal(0.1, 0.05, 40)
    assert bootstrap_difference(d) == bootstrap_difference(d)
    x = bootstrap_difference(d)
    assert x["lo"] < d.mean() < x["hi"] and x["hi"] - x["lo"] < 0.05


def test_sentences():
    recs = []
    for v in range(20):
        recs += [rec("hard_brake", v, "driveirl", takeovers=0, nuplan=0.95),
                 rec("hard_brake", v, "idm", takeovers=2, nuplan=0.80)]
    c = compare_pair(recs, "idm", "driveirl")
    assert c["variants"] == 20 and c["takeover_rate_ratio"]["p"] < 1e-6
    assert c["sentence"].startswith("driveirl is safer than idm at 95% confidence on 20 paired variants")
    assert "no takeover against 40" in c["sentence"]
    assert "nuPlan score difference idm - driveirl -0.150" in c["sentence"]
    half = [rec("f", v, p, takeovers=k) for v in range(30) for p, k in (("a", 1), ("b", 3))]
    assert compare_pair(half, "b", "a")["sentence"].startswith("a is safer than b at 95% confidence on 30 "
                                                               "paired variants: 3x fewer takeovers per km")
    even = [rec("f", v, p, takeovers=1) for v in range(3) for p in ("a", "b")]
    assert "no significant difference" in compare_pair(even, "a", "b")["sentence"]
    assert "neither had a takeover" in compare_pair([rec("f", 0, "a"), rec("f", 0, "b")], "a", "b")["sentence"]
    assert "share no finished variant" in compare_pair([rec("f", 0, "a")], "a", "b")["sentence"]


def test_compare_all_orders_pairs_and_does_not_depend_on_record_order():
    recs = [rec("f", v, p, takeovers=(v + i) % 3) for v in range(6) for i, p in enumerate(("x", "y", "z"))]
    out = compare_all(recs, ["x", "y", "z"])
    assert [(c["a"], c["b"]) for c in out] == [("x", "y"), ("x", "z"), ("y", "z")]
    assert compare_all(recs[::-1], ["x", "y", "z"]) == out
    assert all(math.isfinite(c["score_difference"]["nuplan_score"]["mean"]) for c in out)
