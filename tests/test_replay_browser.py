"""report.html's interactive replay in a real browser (Debian's chromium driven by playwright):
the page of a short real run loads without a console error, the slider moves the ego, hovering a
road user names it, a takeover marker jumps the replay to its time; a 7,200-step page stays
light and quick to draw. Screenshots go to $REPLAY_SCREENSHOTS, else a pytest tmp folder
(``replay_screenshots*``, its path printed). Skipped, with the reason, without playwright or
chromium."""
from __future__ import annotations

import dataclasses
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

try:
    from playwright.sync_api import sync_playwright
except ImportError:
    pytest.skip("playwright is not installed (pip install -e '.[test]')", allow_module_level=True)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None:
    pytest.skip("chromium is not installed (apt-get install chromium)", allow_module_level=True)

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """A real 9 s run: the lead brakes at 6 s, the constant-speed ego is taken over (TTC) at ~8 s."""
    from cosim.run import run_scenario
    from cosim.scenarios.schema import load_scenario

    out = tmp_path_factory.mktemp("run")
    sc = load_scenario(ROOT / "tests/scenarios/straight_follow.yaml", {"duration_s": 9.0})
    record = run_scenario(sc, "constant_speed", {}, out / "run", expert_cache=out / "cache")
    assert record["takeovers"], "the scenario should end in a takeover"
    return out / "run"


@pytest.fixture(scope="module")
def shots(tmp_path_factory):
    folder = Path(os.environ["REPLAY_SCREENSHOTS"]) if os.environ.get("REPLAY_SCREENSHOTS") \
        else tmp_path_factory.mktemp("replay_screenshots")
    folder.mkdir(parents=True, exist_ok=True)
    print(f"replay screenshots in {folder}")
    return folder


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


def open_page(browser, path: Path):
    """The page loaded and drawn, with a list that collects its console errors."""
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.resolve().as_uri())
    page.wait_for_selector("#rv[data-ready='1']", timeout=30_000)
    return page, errors


def ego(page) -> dict:
    return page.eval_on_selector("canvas.rv-map", "c => ({...c.dataset})")


def drawn(page) -> None:
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def test_loads_and_the_slider_moves_the_ego(browser, run_dir, shots):
    page, errors = open_page(browser, run_dir / "report.html")
    n = page.evaluate("rvViewer.state().n")
    log_steps = json.loads((run_dir / "metrics.json").read_text())["steps"]
    assert n == log_steps and ego(page)["step"] == "0"
    page.screenshot(path=str(shots / "t_start.png"))
    page.select_option(".rv-speed", "4")
    page.click(".rv-play")  # plays at 4x real time ...
    page.wait_for_function("rvViewer.state().step >= 10")
    page.click(".rv-play")  # ... and pauses
    paused = page.evaluate("rvViewer.state()")
    assert not paused["playing"] and paused["step"] < n - 1
    page.evaluate("rvViewer.setStep(0)")
    drawn(page)
    start = ego(page)
    page.focus(".rv-slider")
    page.keyboard.press("End")  # the slider to its end, as a user would
    drawn(page)
    end = ego(page)
    assert end["step"] == str(n - 1) and float(end["egoX"]) > float(start["egoX"]) + 50  # it drove along +x
    assert (end["egoPx"], end["egoPy"]) == (start["egoPx"], start["egoPy"])  # following: the ego stays put
    page.uncheck("text=follow ego")
    page.focus(".rv-slider")
    for _ in range(20):
        page.keyboard.press("ArrowLeft")
    drawn(page)
    back = ego(page)
    assert back["step"] == str(n - 21) and float(back["egoPx"]) < float(end["egoPx"]) - 20  # not following: it moves
    page.screenshot(path=str(shots / "t_end_free_view.png"))
    assert errors == []


def test_hovering_a_road_user_shows_its_id(browser, run_dir, shots):
    page, errors = open_page(browser, run_dir / "report.html")
    page.evaluate("rvViewer.setStep(40)")
    drawn(page)
    users = page.evaluate("rvViewer.agentsOnScreen()")
    assert users, "a road user should be in view at t = 4 s"
    box = page.locator("canvas.rv-map").bounding_box()
    u = users[0]
    page.mouse.move(box["x"] + u["px"], box["y"] + u["py"])
    tip = page.locator(".rv-tip")
    tip.wait_for(state="visible")
    assert tip.inner_text().startswith(u["id"] + " · " + u["kind"]) and "m/s" in tip.inner_text()
    page.screenshot(path=str(shots / "t_4s_hover.png"))
    page.mouse.move(box["x"] + 5, box["y"] + box["height"] - 5)
    tip.wait_for(state="hidden")
    assert errors == []


def test_takeover_marker_and_criteria_link_jump_the_replay(browser, run_dir, shots):
    record = json.loads((run_dir / "metrics.json").read_text())
    t_takeover = record["takeovers"][0]["t_s"]
    page, errors = open_page(browser, run_dir / "report.html")
    page.click(".rv-mk-takeover")
    drawn(page)
    assert float(ego(page)["t"]) == pytest.approx(t_takeover)
    page.screenshot(path=str(shots / "t_takeover.png"))
    page.evaluate("rvViewer.setStep(0)")
    page.click(f'a[href="#t={t_takeover:.2f}"] >> nth=0')  # the criteria table's first-failure link
    drawn(page)
    assert float(ego(page)["t"]) == pytest.approx(t_takeover)
    plot = page.locator(".rv-plots canvas").first.bounding_box()
    page.mouse.click(plot["x"] + 64 + 0.5 * (plot["width"] - 76), plot["y"] + 20)  # the middle of the time axis
    drawn(page)
    t_end = page.evaluate("rvViewer.state().n - 1") * 0.1
    assert float(ego(page)["t"]) == pytest.approx(t_end / 2, abs=0.15)
    page.locator("text=Verdicts and their criteria").scroll_into_view_if_needed()
    page.screenshot(path=str(shots / "criteria.png"))
    assert errors == []


def test_a_long_run_stays_light_and_smooth(browser, tmp_path, shots):
    """7,200 steps (a 720 s strip_route run) with 40 road users, a plan every step and DriveIRL's
    105 proposals every 0.5 s: the page stays under 25 MB and a frame draws in a few ms."""
    from cosim.reports import replay_data as D
    from cosim.reports.run_report import viewer_html
    from tests.test_metrics import make_log

    T, N, P, H = 7200, 40, 105, 9
    t = np.arange(T) * 0.1
    ego = np.stack([np.full(T, 7.8), 10.0 + 0.36 * np.arange(T)], -1)  # up the Strip's northbound lanes
    rng = np.random.default_rng(0)
    agents = ego[:, None, :] + rng.uniform(-60, 60, (1, N, 2)) + rng.normal(0, 0.2, (T, N, 2))
    log = make_log(ego, ego_yaw=np.pi / 2, agents_xy=agents, agents_v=3.6)
    steps = np.arange(0, T, 5, dtype=np.int32)
    ahead = np.arange(H) * 3.6
    props = ego[steps, None, None, :] + np.stack([rng.uniform(-3, 3, (1, P, 1)) * ahead / ahead[-1],
                                                  np.broadcast_to(ahead, (1, P, H))], -1)
    log = dataclasses.replace(
        log, network="strip", plan_xy=ego[:, None, :] + np.stack([np.zeros(81), np.arange(81) * 0.36], -1)[None],
        plan_status=np.full(T, "nominal"), proposal_step=steps, proposals_xy=props.astype(np.float32),
        proposals_safe=rng.uniform(size=(len(steps), P)) < 0.7, proposals_chosen=np.zeros(len(steps), np.int32))
    inf = np.full(T, np.inf)
    data = D.build({"scenario": "long", "takeovers": [{"t_s": 400.0, "reason": "ttc", "x_m": 7.8, "y_m": 154.0}]},
                   log, None, D.net_shapes("strip"), ttc=inf, gap=inf)
    page_path = tmp_path / "long.html"
    page_path.write_text(f'<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>{viewer_html(data)}</body></html>')
    size_mb = page_path.stat().st_size / 1e6
    assert size_mb < 25.0, size_mb
    page, errors = open_page(browser, page_path)
    ms = page.evaluate("rvViewer.benchDraw(3000, 200)")
    print(f"7,200-step page: {size_mb:.1f} MB, {ms:.1f} ms a frame")
    assert ms < 50.0, ms  # smooth playback needs ~16 ms; a loaded 2-core CI machine gets this margin
    page.evaluate("rvViewer.setStep(4000)")
    drawn(page)
    page.screenshot(path=str(shots / "long_run.png"))
    assert errors == []
