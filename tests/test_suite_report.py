"""Tests of cosim.reports.suite_summary and suite_report on synthetic run records (no SUMO)."""
import base64
import json
import math
import random
import re

import pytest

from cosim.reports import suite_report as R
from cosim.reports import suite_summary as S


def rec(planner="idm", family="cut_in", variant=0, km=10.0, auto_km=8.0, takeovers=(), collision=False,
        tailgate=False, safety=1.0, comfort=1.0, progress=1.0, nuplan=0.9, l2=0.5, status="ok", error=None):
    """One results.jsonl record; ``takeovers`` is a list of reasons."""
    rid = f"{family}/{variant:03d}/{planner}"
    base = {"run_id": rid, "family": family, "variant": variant, "planner": planner, "run_dir": f"runs/{rid}",
            "status": status, "error": error, "wall_s": random.random()}
    if status != "ok":
        return base
    reasons = {}
    for r in takeovers:
        reasons[r] = reasons.get(r, 0) + 1
    return dict(base, seed=10 + variant, sim_s=30.0, metrics={
        "safety": safety, "comfort": comfort, "progress": progress, "l2_yaw_m": l2, "collision": collision,
        "tailgate": tailgate, "min_ttc_s": None, "nuplan_score": nuplan, "distance_m": 1000.0 * km,
        "autonomous_distance_m": 1000.0 * auto_km, "autonomous_fraction": auto_km / km if km else None,
        "takeover_count": len(takeovers), "takeover_reasons": reasons},
        takeovers=[{"t_s": 1.0 + i, "x_m": 0.0, "y_m": 0.0, "route_s_m": 10.0 * i, "reason": r, "detail": "",
                    "distance_since_last_m": 5.0} for i, r in enumerate(takeovers)])


@pytest.fixture(scope="module")
def records():
    return [
        rec("idm", "cut_in", 0, takeovers=["ttc", "ttc"], collision=True, safety=0.75, nuplan=0.0, l2=None),
        rec("idm", "cut_in", 1, takeovers=["gap"], nuplan=0.5, l2=1.0),
        rec("idm", "red_light", 0, takeovers=[], tailgate=True, nuplan=0.8, l2=2.0),
        rec("idm", "red_light", 1, status="error", error="RuntimeError: boom"),
        rec("driveirl", "cut_in", 0, takeovers=[], nuplan=0.95),
        rec("driveirl", "cut_in", 1, takeovers=["stall"], nuplan=0.7),
        rec("driveirl", "red_light", 0, takeovers=[], nuplan=0.9),
        rec("driveirl", "red_light", 1, takeovers=[], nuplan=0.85),
    ]


# ---- intervals ----------------------------------------------------------------------------------
def test_poisson_ci_known_values():
    assert S.poisson_ci(0, 1.0) == pytest.approx((0.0, 0.0, -math.log(0.025)), abs=1e-9)
    assert S.poisson_ci(0, 1.0)[2] == pytest.approx(3.689, abs=1e-3)
    rate, lo, hi = S.poisson_ci(10, 1.0)
    assert (rate, lo, hi) == pytest.approx((10.0, 4.795, 18.39), abs=2e-3)
    assert S.poisson_ci(10, 2.0) == pytest.approx((5.0, lo / 2, hi / 2))  # per unit exposure
    assert S.poisson_ci(1, 1.0, level=0.90)[1:] == pytest.approx((0.05129, 4.7439), abs=1e-4)
    with pytest.raises(ValueError):
        S.poisson_ci(1, 0.0)
    with pytest.raises(ValueError):
        S.poisson_ci(-1, 1.0)


def test_planners_rank_by_takeover_rate_first_and_one_that_never_drove_last(tmp_path):
    never = rec("sleepy", "cut_in", 0, auto_km=0.0, takeovers=["planner_timeout"] * 6, nuplan=0.0)
    calm = rec("calm", "cut_in", 0, takeovers=["ttc"], nuplan=0.5)   # 1 per 8 km
    bold = rec("bold", "cut_in", 0, takeovers=[], collision=True, nuplan=0.99)  # no takeover, a collision
    safe = rec("safe", "cut_in", 0, takeovers=[], nuplan=0.6)
    s = S.summarize([never, calm, bold, safe])
    assert s["ranking"] == ["safe", "bold", "calm", "sleepy"]
    md = R.write_suite_report(tmp_path, [never, calm, bold, safe], s)["markdown"].read_text()
    table = md.split("Per planner: takeovers")[1].split("Per planner: safety")[0]
    rows = [line.split("|")[1].strip() for line in table.splitlines() if line.startswith("| ") and "planner" not in line]
    assert rows == ["safe", "bold", "calm", "sleepy"]


def test_recovery_collisions_are_counted_and_shown_apart_from_the_planners():
    crash = rec("idm", "cut_in", 0, takeovers=["ttc"])
    crash["metrics"]["recovery_collision"] = True  # SUMO's expert, after the takeover
    own = rec("idm", "cut_in", 1, collision=True)
    s = S.summarize([crash, own, rec("idm", "cut_in", 2)])
    g = s["planners"]["idm"]
    assert g["collisions"] == 1 and g["recovery_collisions"] == 1
    assert g["collision_rate"]["value"] == pytest.approx(1 / 3) and g["recovery_collision_rate"]["value"] == pytest.approx(1 / 3)
    cells = R._score_cells(g)
    assert cells[0].startswith("33.3% [") and cells[1].startswith("33.3% [")
    assert S.summarize([own])["planners"]["idm"]["recovery_collisions"] == 0


def test_binomial_ci_known_values():
    assert S.binomial_ci(0, 10) == pytest.approx((0.0, 0.0, 1 - 0.025 ** 0.1))
    assert S.binomial_ci(10, 10) == pytest.approx((1.0, 0.025 ** 0.1, 1.0))
    assert S.binomial_ci(5, 10) == pytest.approx((0.5, 0.18709, 0.81291), abs=1e-5)


# ---- summary ------------------------------------------------------------------------------------
def test_known_counts_give_known_rates(records):
    s = S.summarize(records)
    g = s["planners"]["idm"]
    assert (g["runs"], g["ok_runs"], g["error_runs"]) == (4, 3, 1)
    assert g["distance_km"] == 30.0 and g["autonomous_km"] == 24.0
    assert g["autonomous_fraction"] == pytest.approx(0.8)
    assert g["takeovers"] == 3 and g["takeover_reasons"] == {"gap": 1, "ttc": 2}
    assert g["runs_with_takeover"] == 2
    rate, lo, hi = S.poisson_ci(3, 0.24)  # 24 km = 0.24 x 100 km
    assert g["takeovers_per_100km"] == pytest.approx({"value": rate, "lo": lo, "hi": hi}, rel=1e-5)
    assert g["takeovers_per_100km"]["value"] == 12.5
    km = g["km_per_takeover"]
    assert km["value"] == 8.0
    assert km["lo"] == pytest.approx(100 / hi, rel=1e-5) and km["hi"] == pytest.approx(100 / lo, rel=1e-5)
    assert g["miles_per_takeover"]["value"] == pytest.approx(8.0 / 1.609344, rel=1e-5)
    assert g["collisions"] == 1 and g["collision_rate"]["value"] == pytest.approx(1 / 3)
    assert g["collision_rate"]["lo"] == pytest.approx(S.binomial_ci(1, 3)[1], rel=1e-5)
    assert g["tailgate_rate"]["value"] == pytest.approx(1 / 3)
    assert g["mean_safety"] == pytest.approx(2.75 / 3, rel=1e-5)
    assert g["mean_nuplan_score"] == pytest.approx(1.3 / 3, rel=1e-5)
    assert g["mean_l2_yaw_m"] == 1.5 and g["l2_yaw_runs"] == 2  # None is left out
    assert g["sim_h"] == pytest.approx(90 / 3600, rel=1e-5)
    f = s["families"]["idm"]["cut_in"]
    assert (f["runs"], f["takeovers"], f["autonomous_km"]) == (2, 3, 16.0)
    assert f["takeovers_per_100km"]["value"] == pytest.approx(18.75)
    assert s["families"]["idm"]["red_light"]["error_runs"] == 1
    r = s["reasons"]["idm"]["ttc"]
    assert r["takeovers"] == 2 and r["share_of_takeovers"] == pytest.approx(2 / 3, rel=1e-5)
    assert r["takeovers_per_100km"]["value"] == pytest.approx(2 / 0.24, rel=1e-5)
    assert s["totals"]["reasons"] == ["ttc", "gap", "stall"]  # docs/takeover.md's rule order
    assert s["reasons"]["driveirl"]["ttc"]["takeovers"] == 0  # every seen reason, for every planner


def test_no_takeovers_has_no_finite_upper_bound():
    s = S.summarize([rec("a", takeovers=[], auto_km=7.378), rec("a", variant=1, takeovers=[], auto_km=0.0)])
    g = s["planners"]["a"]
    assert g["takeovers_per_100km"] == pytest.approx({"value": 0.0, "lo": 0.0, "hi": 3.68888 / 0.07378}, rel=1e-5)
    assert g["km_per_takeover"]["value"] is None and g["km_per_takeover"]["hi"] is None  # infinite
    assert g["km_per_takeover"]["lo"] == pytest.approx(2.0, rel=1e-4)
    assert json.loads(S.dumps(s)) == s  # JSON-safe: null, not inf
    z = S.summarize([rec("a", takeovers=[], km=0.0, auto_km=0.0)])["planners"]["a"]
    assert z["takeovers_per_100km"]["value"] is None and z["km_per_takeover"]["value"] is None
    assert z["autonomous_fraction"] is None


def test_summary_independent_of_order_and_duplicates(records):
    suite = {"name": "stress", "worst_reports": 2}
    ref = S.dumps(S.summarize(records, suite))
    shuffled = list(records)
    for seed in range(3):
        random.Random(seed).shuffle(shuffled)
        assert S.dumps(S.summarize(shuffled, suite)) == ref
    assert S.dumps(S.summarize(records + records[:3], suite)) == ref  # re-appended lines
    assert "wall_s" not in ref
    s = json.loads(ref)
    assert len(s["worst_runs"]["idm"]) == 2  # the suite's worst_reports
    # a run id given twice: the later record counts
    fixed = rec("idm", "red_light", 1, takeovers=["red_light"])
    s2 = S.summarize(records + [fixed])
    assert s2["planners"]["idm"]["error_runs"] == 0 and s2["planners"]["idm"]["takeovers"] == 4


def test_errors_counted_and_listed(records):
    extra = rec("driveirl", "cut_in", 7, status="error", error="TimeoutError: run over 600 s")
    s = S.summarize(records + [extra])
    assert s["totals"]["error_runs"] == 2 and s["totals"]["ok_runs"] == 7
    assert [e["run_id"] for e in s["errors"]] == ["cut_in/007/driveirl", "red_light/001/idm"]
    assert s["errors"][1] == {"run_id": "red_light/001/idm", "planner": "idm", "family": "red_light",
                              "variant": 1, "error": "RuntimeError: boom"}
    assert s["planners"]["driveirl"]["error_runs"] == 1 and s["planners"]["driveirl"]["ok_runs"] == 4


def test_worst_runs_order_and_links(records):
    w = S.summarize(records)["worst_runs"]
    assert [x["run_id"] for x in w["idm"]] == ["cut_in/000/idm", "cut_in/001/idm", "red_light/000/idm"]
    assert w["idm"][0]["reasons"] == {"ttc": 2} and w["idm"][0]["report"] == "runs/cut_in/000/idm/report.html"
    # same takeover count: lower nuPlan score first
    assert [x["run_id"] for x in w["driveirl"]][:2] == ["cut_in/001/driveirl", "red_light/001/driveirl"]


def test_floats_rounded():
    a = S.summarize([rec("p", km=1.0, auto_km=1 / 3, takeovers=["ttc"])])
    b = S.summarize([rec("p", km=1.0, auto_km=1 / 3 + 1e-13, takeovers=["ttc"])])
    assert S.dumps(a) == S.dumps(b)
    assert a["planners"]["p"]["autonomous_km"] == 0.333333


# ---- results.jsonl ------------------------------------------------------------------------------
def test_load_records_truncated_and_duplicates(tmp_path, records):
    path = tmp_path / "results.jsonl"
    lines = [json.dumps(r, sort_keys=True) for r in records]
    old = json.dumps(rec("idm", "cut_in", 0, takeovers=[]), sort_keys=True)  # superseded by a later line
    path.write_text(old + "\n" + "\n".join(lines) + "\n" + lines[2][: len(lines[2]) // 2])  # killed mid-write
    got = S.load_records(path)
    assert len(got) == len(records)
    assert S.dumps(S.summarize(got)) == S.dumps(S.summarize(records))
    assert S.load_records(tmp_path / "missing.jsonl") == []


def test_kill_and_resume_gives_same_summary(tmp_path, records):
    """A kill leaves a cut-off line; the resumed suite appends after it (even onto the same line)."""
    full = tmp_path / "full.jsonl"
    full.write_text("".join(json.dumps(r) + "\n" for r in records))
    resumed = tmp_path / "resumed.jsonl"
    first = "".join(json.dumps(r) + "\n" for r in records[:3])
    cut = json.dumps(records[3])[:40]  # the run being written at the kill; rerun after resuming
    rest = "".join(json.dumps(r) + "\n" for r in records[3:][::-1])
    resumed.write_text(first + cut + rest)
    with pytest.warns(UserWarning, match="cut-off"):
        got = S.load_records(resumed)
    assert S.dumps(S.summarize(got)) == S.dumps(S.summarize(S.load_records(full)))


# ---- comparison ---------------------------------------------------------------------------------
def _summary(k: int, km: float, collisions: int = 0, runs: int = 50) -> dict:
    """A summary of one planner 'p' in one family 'f' with known counts."""
    rs = []
    for i in range(runs):
        rs.append(rec("p", "f", i, km=km / runs, auto_km=km / runs, takeovers=["ttc"] * (k // runs + (i < k % runs)),
                      collision=i < collisions))
    return S.summarize(rs)


def _entry(entries, scope, metric):
    return next(e for e in entries if e["scope"] == scope and e["metric"] == metric)


def test_compare_flags_big_jump_not_small_nor_identical():
    old = _summary(10, 1000.0)
    big = S.compare(_summary(40, 1000.0), old)
    e = _entry(big, "planner", "takeovers_per_100km")
    assert e["flagged"] and e["status"] == "regression" and e["p_regression"] < 1e-4
    assert (e["new"], e["old"], e["new_count"], e["old_count"]) == (4.0, 1.0, 40, 10)
    assert _entry(big, "family", "takeovers_per_100km")["flagged"]
    assert big[0]["flagged"]  # regressions first
    small = _entry(S.compare(_summary(13, 1000.0), old), "planner", "takeovers_per_100km")
    assert not small["flagged"] and small["status"] == "unchanged"
    same = S.compare(old, old)
    assert not any(e["flagged"] for e in same) and {e["status"] for e in same} == {"unchanged"}
    # exposure matters: 20 takeovers over twice the distance is the same rate
    assert not _entry(S.compare(_summary(20, 2000.0), old), "planner", "takeovers_per_100km")["flagged"]


def test_compare_exact_conditional_test_values():
    # equal exposure, 5 vs 0: p = 0.5^5 = 0.03125 (flagged); 4 vs 0: 0.0625 (not)
    e5 = _entry(S.compare(_summary(5, 100.0), _summary(0, 100.0)), "planner", "takeovers_per_100km")
    assert e5["p_regression"] == pytest.approx(0.03125) and e5["flagged"]
    e4 = _entry(S.compare(_summary(4, 100.0), _summary(0, 100.0)), "planner", "takeovers_per_100km")
    assert e4["p_regression"] == pytest.approx(0.0625) and not e4["flagged"]
    # an improvement is reported, not flagged
    imp = _entry(S.compare(_summary(0, 100.0), _summary(8, 100.0)), "planner", "takeovers_per_100km")
    assert imp["status"] == "improvement" and not imp["flagged"] and imp["p_improvement"] == pytest.approx(0.5 ** 8)


def test_compare_collision_rate_fisher():
    old = _summary(0, 100.0, collisions=0)
    e = _entry(S.compare(_summary(0, 100.0, collisions=10), old), "planner", "collision_rate")
    assert e["flagged"] and e["new"] == pytest.approx(0.2) and e["old"] == 0.0
    # 10/50 vs 0/50, one-sided Fisher: all 10 collisions fall in the new 50 of the 100 runs
    assert e["p_regression"] == pytest.approx(math.comb(50, 10) / math.comb(100, 10), rel=1e-5)
    e1 = _entry(S.compare(_summary(0, 100.0, collisions=1), old), "planner", "collision_rate")
    assert not e1["flagged"] and e1["p_regression"] == pytest.approx(0.5)
    better = _entry(S.compare(old, _summary(0, 100.0, collisions=10)), "planner", "collision_rate")
    assert better["status"] == "improvement" and not better["flagged"]


def test_compare_only_shared_groups():
    a = S.summarize([rec("p", "f"), rec("q", "f")])
    b = S.summarize([rec("p", "f"), rec("p", "g")])
    got = S.compare(a, b)
    assert {(e["scope"], e["planner"], e["family"]) for e in got} == {("planner", "p", None), ("family", "p", "f")}


# ---- files --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def written(tmp_path_factory, records):
    out = tmp_path_factory.mktemp("suite")
    (out / "runs/cut_in/000/idm").mkdir(parents=True)
    (out / "runs/cut_in/000/idm/report.html").write_text("<html></html>")
    summary = S.summarize(records, {"name": "stress"})
    previous = S.summarize([r if r["planner"] != "idm" else rec("idm", r["family"], r["variant"], km=1000.0,
                                                                          auto_km=800.0, takeovers=[])
                            for r in records])
    paths = R.write_suite_report(out, records, summary, previous)
    return out, paths, summary


def test_files_written(written):
    out, paths, summary = written
    assert set(paths) == set(R.FILES)
    for kind, p in paths.items():
        assert p == out / R.FILES[kind] and p.stat().st_size > 0
    assert paths["takeover_rate"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    on_disk = json.loads(paths["summary"].read_text())
    assert on_disk["comparison"]["regressions"] >= 1
    assert {k: v for k, v in on_disk.items() if k != "comparison"} == summary
    md = paths["markdown"].read_text()
    assert md.index("## Significant regressions") < md.index("## Per planner: takeovers")
    assert "[report](runs/cut_in/000/idm/report.html)" in md
    assert "runs/cut_in/001/idm/report.html" not in md  # no report written for that run: no link
    assert "RuntimeError: boom" in md and "![takeover_rate](takeover_rate.png)" in md
    assert "∞" in md  # driveirl's red_light: no takeover, no finite upper bound


def test_paired_comparison_in_summary_and_report(written, records):
    """driveirl and idm share cut_in/0, cut_in/1 and red_light/0 (idm's red_light/1 errored):
    driveirl 1 takeover on 3 x 8 km, idm 3; the pair is in ranking order, its sentence in the report."""
    out, paths, summary = written
    (pair,) = summary["paired"]
    assert (pair["a"], pair["b"]) == tuple(summary["ranking"]) == ("driveirl", "idm")
    assert pair["variants"] == 3
    assert pair["outcomes"] == {"both_fail": 1, "only_a": 0, "only_b": 1, "neither": 1, "p_mcnemar": 1.0}
    r = pair["takeover_rate_ratio"]
    assert (r["takeovers_a"], r["takeovers_b"]) == (1, 3) and r["ratio"] == pytest.approx(1 / 3)
    assert r["p"] == pytest.approx(0.625)  # binomtest(1, 4, 1/2), two-sided
    md = paths["markdown"].read_text()
    assert "## Paired comparisons" in md and pair["sentence"] in md
    assert "no significant difference in takeover rate" in pair["sentence"]


def test_html_self_contained(written):
    _, paths, _ = written
    page = paths["html"].read_text()
    assert not re.search(r"https?://|<link|<script[^>]*\bsrc=|@import|url\(", page)  # inline scripts only
    srcs = re.findall(r'src="([^"]+)"', page)
    assert len(srcs) == 2 and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert base64.b64decode(srcs[0].split(",", 1)[1])[:4] == b"\x89PNG"
    assert '<a href="runs/cut_in/000/idm/report.html">' in page
    hrefs = re.findall(r'href="([^"]+)"', page)
    assert hrefs == ["runs/cut_in/000/idm/report.html"]
    assert "Significant regressions" in page and "<table>" in page


def test_empty_suite(tmp_path):
    s = S.summarize([])
    assert s["totals"]["runs"] == 0 and s["planners"] == {} and s["errors"] == []
    paths = R.write_suite_report(tmp_path, [], s, previous=s)
    assert json.loads(paths["summary"].read_text())["comparison"]["entries"] == []
    assert "No finished runs." in paths["markdown"].read_text()


@pytest.mark.parametrize("text, needle", [
    ("[1", "not a readable summary.json"),
    ('{"planners": 3}', "expected mappings 'planners' and 'families'"),
    ('{"planners": {"p": {"takeovers": "many"}}}', "a group without numbers"),
    ('{"planners": {}, "families": {"p": {"f": [1]}}}', "a group without numbers"),
])
def test_a_previous_summary_is_checked_before_use(tmp_path, text, needle):
    good = tmp_path / "good.json"
    good.write_text(json.dumps(_summary(5, 100.0)))
    assert S.load_summary(good) == _summary(5, 100.0)
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    with pytest.raises(S.SummaryError, match=needle):
        S.load_summary(bad)
    with pytest.raises(S.SummaryError, match="not a readable"):
        S.load_summary(tmp_path / "missing.json")


def test_chart_bars_tell_zero_from_missing():
    """A zero-height bar is invisible and a missing bar looks like a zero: a 0 is drawn as a
    thick line labelled "0", a missing value (no ok run, no autonomous distance) as "n/a"."""
    from matplotlib.figure import Figure

    records = [rec("idm", "cut_in", 0, takeovers=[], nuplan=0.0),
               rec("idm", "red_light", 0, status="error", error="boom"),
               rec("driveirl", "cut_in", 0, takeovers=["ttc"], nuplan=0.5),
               rec("driveirl", "red_light", 0, auto_km=0.0, takeovers=[], nuplan=0.75)]
    s = S.summarize(records)

    def texts(value, labels):
        ax = Figure().add_subplot()
        R._bars(ax, s, value, with_all=True, labels=labels)
        return sorted(t.get_text() for t in ax.texts), len(ax.lines)

    rate = lambda g: g["takeovers_per_100km"]["value"]  # noqa: E731
    # idm: 0 on cut_in and all, n/a on red_light (error only); driveirl: n/a on red_light (no km)
    assert texts(rate, "zero") == (["0", "0", "n/a", "n/a"], 2)
    # nuPlan: idm 0 (cut_in, all) and n/a (red_light); driveirl 0.50, 0.75, mean 0.62
    assert texts(lambda g: g["mean_nuplan_score"], "all") == (["0", "0", "0.50", "0.62", "0.75", "n/a"], 2)
    assert R._takeover_figure(s)[:4] == R._scores_figure(s)[:4] == b"\x89PNG"
