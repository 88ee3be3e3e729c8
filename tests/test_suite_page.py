"""The suite report's interactive part (cosim/reports/suite_page.py, viewer/suite.js): the data
builder on synthetic records with known answers (counts, missing values, links only where a
report exists, decimation, worst-first order, the size cap), and the page of a small synthetic
suite folder (records and RunLog files saved with RunLog.save; no SUMO) in a real browser
(Debian's chromium driven by playwright): no console error, no request beyond the file, sorting
by a header, the filter box and the selects, the run links, and a variant's overlay with one path
per planner. The browser tests skip, with the reason, without playwright or chromium."""
from __future__ import annotations

import dataclasses
import json
import re
import shutil

import numpy as np
import pytest

from cosim.reports import suite_page as P
from cosim.reports import suite_report as R
from cosim.reports import suite_summary as S
from driveirl.runlog import MODE_EXPERT
from tests.test_metrics import make_log

PLANNERS = ["driveirl", "idm", "constant_speed"]
VARIANTS = [("cut_in", 0), ("cut_in", 1), ("hard_brake", 0), ("hard_brake", 1)]
TAKEOVERS = {"cut_in/000/idm": [(4.0, "ttc"), (12.0, "ttc")], "cut_in/001/constant_speed": [(8.0, "gap")]}
NUPLAN = {"driveirl": 0.9, "idm": 0.6, "constant_speed": 0.3}
ERROR = "hard_brake/001/idm"  # an error run: no metrics, no log
REPORTS = ("cut_in/000/idm", "hard_brake/000/driveirl")  # the runs with a report.html of their own
T = 200  # 20 s at 0.1 s


def drive(k: int, takeovers) -> object:
    """Planner k's synthetic drive: along +x at 8 + k m/s, k m to the side; SUMO's expert drives
    2 s after each takeover."""
    v = 8.0 + k
    t = np.arange(T) * 0.1
    log = make_log(np.stack([100.0 + v * t, 50.0 + k + 0 * t], 1), ego_v=v)
    mode = np.asarray(log.ego_mode).copy()
    for t_s, _ in takeovers:
        mode[int(t_s * 10):int(t_s * 10) + 20] = MODE_EXPERT
    return dataclasses.replace(log, ego_mode=mode)


def record(family: str, variant: int, planner: str) -> dict:
    rid = f"{family}/{variant:03d}/{planner}"
    base = {"run_id": rid, "family": family, "variant": variant, "planner": planner, "run_dir": f"runs/{rid}",
            "wall_s": 2.25}
    if rid == ERROR:
        return dict(base, status="error", error="RuntimeError: SUMO died", error_kind="run")
    tks = TAKEOVERS.get(rid, [])
    k = PLANNERS.index(planner)
    reasons: dict = {}
    for _, r in tks:
        reasons[r] = reasons.get(r, 0) + 1
    return dict(base, status="ok", error=None, seed=7 + variant, sim_s=20.0, metrics={
        "safety": 1.0 - 0.25 * bool(tks), "comfort": 1.0, "progress": 1.0, "nuplan_score": NUPLAN[planner] - 0.01 * variant,
        "l2_yaw_m": None if planner == "driveirl" and variant == 1 else 0.5 + k, "collision": False,
        "min_ttc_s": None if not tks else 0.8, "distance_m": 20.0 * (8 + k), "autonomous_distance_m": 18.0 * (8 + k),
        "takeover_count": len(tks), "takeover_reasons": reasons},
        takeovers=[{"t_s": t_s, "x_m": 100.0 + (8 + k) * t_s, "y_m": 50.0 + k, "reason": r, "detail": ""}
                   for t_s, r in tks])


RECORDS = [record(f, v, p) for f, v in VARIANTS for p in PLANNERS]
COLOURS = {p: P.PALETTE[i] for i, p in enumerate(sorted(PLANNERS))}  # the summary's planner order


def logs() -> dict:
    return {r["run_dir"]: drive(PLANNERS.index(r["planner"]), TAKEOVERS.get(r["run_id"], []))
            for r in RECORDS if r["run_id"] != ERROR}


# ---- the data builder ---------------------------------------------------------------------------
def test_rows_values_missing_and_links():
    reports = {f"runs/{rid}/report.html" for rid in REPORTS}
    d = P.build(RECORDS, PLANNERS, reports.__contains__, lambda rd: None)
    assert d["columns"] == list(P.COLUMNS) and len(d["runs"]) == len(RECORDS) == 12
    rows = {r[0]: dict(zip(P.COLUMNS, r)) for r in d["runs"]}
    assert [r[0] for r in d["runs"]] == sorted(rows)
    idm = rows["cut_in/000/idm"]
    assert (idm["takeovers"], idm["reasons"], idm["safety"], idm["nuplan"], idm["l2_yaw_m"]) == (2, "ttc 2", 0.75, 0.6, 1.5)
    assert (idm["min_ttc_s"], idm["autonomous_km"], idm["wall_s"], idm["collision"]) == (0.8, 0.162, 2.2, False)
    assert idm["report"] == "runs/cut_in/000/idm/report.html"
    assert [k for k, r in rows.items() if r["report"]] == sorted(REPORTS)  # links only where a report exists
    err = rows[ERROR]
    assert err["status"] == "error" and err["error"] == "RuntimeError: SUMO died"
    assert all(err[k] is None for k in ("takeovers", "reasons", "safety", "nuplan", "autonomous_km", "collision", "report"))
    assert rows["cut_in/001/driveirl"]["l2_yaw_m"] is None and rows["cut_in/000/driveirl"]["min_ttc_s"] is None
    assert rows["cut_in/000/driveirl"]["reasons"] == ""
    assert d["colours"] == {"driveirl": P.PALETTE[0], "idm": P.PALETTE[1], "constant_speed": P.PALETTE[2]}
    assert d["overlays"] == [] and "fewer than two of their runs kept a log.npz" in d["note"]


def test_a_number_that_is_not_finite_is_missing():
    r = record("cut_in", 0, "idm")
    r["metrics"]["min_ttc_s"] = float("inf")
    assert dict(zip(P.COLUMNS, P.run_row(r, lambda p: True)))["min_ttc_s"] is None


def test_overlays_worst_first_decimated_with_takeovers():
    d = P.build(RECORDS, PLANNERS, lambda p: False, logs().get)
    keys = [o["key"] for o in d["overlays"]]
    # cut_in/000: 2 takeovers; cut_in/001: 1; hard_brake/001 has a run without metrics (lowest)
    assert keys == ["cut_in/000", "cut_in/001", "hard_brake/001", "hard_brake/000"]
    assert d["overlay_counts"] == {"variants": 4, "shown": 4, "capped": False, "max_bytes": P.MAX_OVERLAY_BYTES}
    first = d["overlays"][0]
    assert [t["planner"] for t in first["traces"]] == sorted(PLANNERS)
    assert len(d["overlays"][2]["traces"]) == 2  # the idm run of hard_brake/001 has no log
    idm = next(t for t in first["traces"] if t["planner"] == "idm")
    assert (idm["t0"], idm["dt"]) == (0.0, 0.5) and len(idm["x"]) == len(idm["v"]) == len(idm["m"]) == T // 5
    assert idm["x"][:3] == [1000, 1045, 1090] and set(idm["y"]) == {510} and set(idm["v"]) == {90}  # 0.1 m, 0.1 m/s
    assert idm["m"][8:12] == "1111" and idm["m"][:8] == "0" * 8  # the expert drove 4-6 s
    assert idm["tk"] == [[4.0, 1360, 510, 90, "ttc"], [12.0, 2080, 510, 90, "ttc"]]
    assert json.loads(json.dumps(d)) == d  # plain JSON


def test_the_size_cap_keeps_the_worst_and_reads_no_log_past_it():
    one = len(P.to_json(P.build(RECORDS, PLANNERS, lambda p: False, logs().get)["overlays"][0])) + 1
    store, read = logs(), []

    def load(rd):
        read.append(rd)
        return store.get(rd)

    d = P.build(RECORDS, PLANNERS, lambda p: False, load, max_bytes=int(one * 1.5))
    assert [o["key"] for o in d["overlays"]] == ["cut_in/000"]
    assert d["overlay_counts"]["capped"] and "left out to keep the page small" in d["note"]
    assert {rd.split("/")[2] for rd in read} == {"000", "001"} and len(read) == 6  # two variants' logs, not more


def test_variants_of_one_planner_are_not_overlaid():
    d = P.build([record("cut_in", 0, "idm")], ["idm"], lambda p: False, logs().get)
    assert d["overlays"] == [] and d["note"].startswith("No variant was run by more than one planner")


# ---- the files ----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def suite_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("suite")
    for rd, log in logs().items():
        (out / rd).mkdir(parents=True)
        log.save(out / rd / "log.npz")
    for rid in REPORTS:
        (out / "runs" / rid / "report.html").write_text(f"<!DOCTYPE html><title>{rid}</title><p>run {rid}</p>")
    summary = S.summarize(RECORDS, {"name": "synthetic"})
    R.write_suite_report(out, RECORDS, summary)
    return out


def embedded(page: str) -> dict:
    return json.loads(re.search(r'<script type="application/json" id="sp-data">(.*?)</script>', page, re.S).group(1))


def test_report_files(suite_dir):
    md = (suite_dir / "report.md").read_text()
    assert P.MARKDOWN_LINE in md and "<script" not in md
    assert md.index(P.MARKDOWN_LINE) < md.index("## Per planner: takeovers")
    page = (suite_dir / "report.html").read_text()
    assert page.count(P.HEADING) == 1 and P.SLOT not in page
    assert page.index(P.HEADING) < page.index("Per planner: takeovers")
    data = embedded(page)
    assert len(data["runs"]) == 12 and len(data["overlays"]) == 4
    assert data["colours"] == COLOURS  # as the figures' bars: tab10 in the summary's planner order
    assert sum(r[-1] is not None for r in data["runs"]) == len(REPORTS)
    # self-contained: inline scripts and styles only, images as data URIs, no address to fetch
    assert not re.search(r"https?://|<link|@import|url\(|<script[^>]*\bsrc=", page)
    assert all(s.startswith("data:image/png;base64,") for s in re.findall(r'src="([^"]+)"', page))


# ---- the page in a browser ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[test]')")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("chromium is not installed (apt-get install chromium)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        yield b
        b.close()


@pytest.fixture
def page(browser, suite_dir):
    """The suite's report.html loaded, with its console errors and every request it made."""
    pg = browser.new_page(viewport={"width": 1280, "height": 1000})
    pg.errors, pg.requests = [], []
    pg.on("console", lambda m: pg.errors.append(m.text) if m.type == "error" else None)
    pg.on("pageerror", lambda e: pg.errors.append(str(e)))
    pg.on("request", lambda r: pg.requests.append(r.url))
    pg.goto((suite_dir / "report.html").as_uri())
    pg.wait_for_selector("#sp[data-ready='1']", timeout=30_000)
    yield pg
    pg.close()


def rows(page) -> list[str]:
    return page.eval_on_selector_all(".sp-table tbody tr", "trs => trs.map(t => t.dataset.run)")


def test_loads_without_error_or_request(page, suite_dir):
    assert rows(page) == sorted(r["run_id"] for r in RECORDS)
    assert page.inner_text(".sp-count") == "12 of 12 runs"
    assert page.errors == [] and page.requests == [(suite_dir / "report.html").as_uri()]


def test_clicking_a_header_sorts(page):
    page.click(".sp-table th[data-col='nuplan']")
    got = rows(page)
    assert got[0] == "cut_in/001/constant_speed" and got[-1] == ERROR  # lowest first (ties by run id); missing last
    page.click(".sp-table th[data-col='nuplan']")
    got = rows(page)
    assert got[0] == "cut_in/000/driveirl" and got[-1] == ERROR  # highest first; missing still last
    assert page.get_attribute(".sp-table th[data-col='nuplan']", "aria-sort") == "descending"
    page.click(".sp-table th[data-col='takeovers']")
    assert rows(page)[:3] == ["cut_in/000/constant_speed", "cut_in/000/driveirl", "cut_in/001/driveirl"]
    page.click(".sp-table th[data-col='takeovers']")
    assert rows(page)[:2] == ["cut_in/000/idm", "cut_in/001/constant_speed"]  # numerically: 2 before 1
    page.click(".sp-table th[data-col='planner']")
    assert rows(page)[0].endswith("/constant_speed") and page.errors == []


def test_filter_box_and_selects(page):
    page.fill(".sp-filter", "cut_in")
    assert len(rows(page)) == 6 and page.inner_text(".sp-count") == "6 of 12 runs"
    page.select_option(".sp-planner", "idm")
    assert rows(page) == ["cut_in/000/idm", "cut_in/001/idm"]
    page.fill(".sp-filter", "ttc")  # the takeover reasons are searched too
    assert rows(page) == ["cut_in/000/idm"]
    page.fill(".sp-filter", "")
    page.select_option(".sp-planner", "")
    page.select_option(".sp-status", "error")
    assert rows(page) == [ERROR]
    page.select_option(".sp-status", "")
    page.select_option(".sp-family", "hard_brake")
    page.fill(".sp-filter", "sumo died")  # every word, in the error message
    assert rows(page) == [ERROR] and page.errors == []


def test_run_rows_link_to_their_reports(page, suite_dir):
    links = page.eval_on_selector_all(".sp-table tbody a", "as => as.map(a => a.getAttribute('href'))")
    assert links == [f"runs/{rid}/report.html" for rid in sorted(REPORTS)]
    assert all((suite_dir / h).is_file() for h in links)
    page.click(".sp-table tr[data-run='cut_in/000/idm'] a")
    page.wait_for_load_state()
    assert page.url == (suite_dir / "runs/cut_in/000/idm/report.html").as_uri()
    assert "run cut_in/000/idm" in page.inner_text("body")


def overlay(page) -> dict:
    return page.eval_on_selector("canvas.sp-path", "c => ({...c.dataset})")


def colours_drawn(page, selector: str) -> dict:
    """How many pixels of each planner's colour the canvas holds."""
    return page.evaluate("""([sel, colours]) => {
        const c = document.querySelector(sel), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        const out = {};
        for (const [p, hex] of Object.entries(colours)) {
            const rgb = [1, 3, 5].map(i => parseInt(hex.slice(i, i + 2), 16));
            let n = 0;
            for (let i = 0; i < d.length; i += 4)
                if (Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 30) n++;
            out[p] = n;
        }
        return out;
    }""", [selector, COLOURS])


def test_a_variant_overlay_draws_one_path_per_planner(page, suite_dir):
    assert overlay(page) == {"variant": "cut_in/000", "paths": "3", "takeovers": "2", "zoom": "1"}  # the worst
    assert all(n > 50 for n in colours_drawn(page, "canvas.sp-path").values())
    assert all(n > 50 for n in colours_drawn(page, "canvas.sp-speed").values())
    page.select_option(".sp-variant", "hard_brake/001")
    assert overlay(page)["variant"] == "hard_brake/001" and overlay(page)["paths"] == "2"  # idm's run has no log
    drawn = colours_drawn(page, "canvas.sp-path")
    assert drawn["idm"] == 0 and drawn["driveirl"] > 50 and drawn["constant_speed"] > 50
    page.click(".sp-table tr[data-run='cut_in/001/driveirl'] td:nth-child(2)")  # a row shows its variant
    assert overlay(page) == {"variant": "cut_in/001", "paths": "3", "takeovers": "1", "zoom": "1"}
    assert page.eval_on_selector_all("tr.sp-selected", "ts => ts.map(t => t.dataset.run)") == \
        [f"cut_in/001/{p}" for p in sorted(PLANNERS)]
    assert page.input_value(".sp-variant") == "cut_in/001"
    box = page.locator("canvas.sp-path").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, -300)
    page.wait_for_function("document.querySelector('canvas.sp-path').dataset.zoom !== '1'")
    page.dblclick("canvas.sp-path")
    assert overlay(page)["zoom"] == "1"
    shots = suite_dir / "screenshots"
    shots.mkdir(exist_ok=True)
    page.locator("#sp").screenshot(path=str(shots / "suite_page.png"))
    assert page.errors == []
