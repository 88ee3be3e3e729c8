"""The scenario library: every family in scenarios/ loads with its defaults and with sampled
variants (deterministic per variant, within each distribution's bounds) and drives in closed loop."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from cosim.closed_loop.runner import simulate
from cosim.scenarios.schema import ScenarioError, load_scenario
from cosim.scenarios.variation import VariationError, distributions, resolve, variant_rng

FAMILIES = sorted(Path("scenarios").glob("*.yaml"))
EXPECTED = {"cut_in", "hard_brake", "stop_and_go", "start_from_stop", "pickup_dropoff", "pedestrian_crossing",
            "turn_right", "turn_left", "dense_traffic", "strip_route", "highway_cut_in", "highway_merge",
            "highway_queue_tail"}


def test_the_library_has_every_family():
    assert EXPECTED <= {p.stem for p in FAMILIES}


@pytest.mark.parametrize("path", FAMILIES, ids=lambda p: p.stem)
def test_family_loads_and_varies(path):
    raw = yaml.safe_load(path.read_text())
    assert distributions(raw), f"{path.name} has no randomizable parameter"
    default = load_scenario(path)
    assert default.name == path.stem
    a, b = load_scenario(path, variant=3), load_scenario(path, variant=3)
    assert a == b  # deterministic per variant
    variants = {load_scenario(path, variant=i).model_dump_json() for i in range(4)}
    assert len(variants) == 4


@pytest.mark.parametrize("path", FAMILIES, ids=lambda p: p.stem)
def test_family_drives_in_closed_loop(path):
    sc = load_scenario(path, {"duration_s": 3.0, "warmup_s": min(load_scenario(path).warmup_s, 20.0)})
    out = simulate(sc, "idm", {})
    assert out.log.n_steps > 10 and out.teleports == 0 and out.end_reason in ("duration", "route_end")


def test_distributions_draw_within_bounds_and_defaults():
    tree = {"a": {"uniform": [2.0, 4.0]}, "b": {"normal": {"mean": 5.0, "std": 10.0, "low": 3.0, "high": 8.0}},
            "c": {"choice": ["x", "y", "z"], "default": "y"}, "d": [1, {"uniform": [0, 1], "default": 0.25}]}
    assert resolve(tree) == {"a": 3.0, "b": 5.0, "c": "y", "d": [1, 0.25]}
    draws = [resolve(tree, np.random.default_rng(i)) for i in range(200)]
    assert all(2.0 <= d["a"] <= 4.0 and 3.0 <= d["b"] <= 8.0 and d["c"] in "xyz" for d in draws)
    assert {d["b"] for d in draws} >= {3.0, 8.0}  # the normal is clipped at its bounds
    assert resolve(tree, variant_rng("s", 1)) == resolve(tree, variant_rng("s", 1)) != resolve(tree, variant_rng("s", 2))
    assert sorted(distributions(tree)) == ["a", "b", "c", "d.1"]


@pytest.mark.parametrize("bad, where", [
    ({"x": {"uniform": [1]}}, "x.uniform"),
    ({"x": {"uniform": [3, 1]}}, "x.uniform"),
    ({"x": {"normal": {"mean": 1, "std": 1}}}, "x.normal"),
    ({"x": {"choice": []}}, "x.choice"),
    ({"x": {"uniform": [0, 1], "default": 5}}, "x.default"),
])
def test_malformed_distributions_name_their_field(bad, where):
    with pytest.raises(VariationError, match=f"field '{where}"):
        resolve(bad)


def test_a_bad_distribution_in_a_file_is_a_one_line_scenario_error(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("name: s\nnetwork: straight\nduration_s: {uniform: [5, 1]}\nego: {route: main}\n")
    with pytest.raises(ScenarioError, match=r"s.yaml: field 'duration_s.uniform'"):
        load_scenario(p)


MINIMAL = "name: s\nnetwork: straight\nduration_s: 5\nego: {route: main}\n"


@pytest.mark.parametrize("text, message", [
    # a misspelt required key is reported as the unknown key it is, not as the missing one
    (MINIMAL.replace("duration_s", "duraton_s"), "field 'duraton_s': unknown key, did you mean 'duration_s'?"),
    (MINIMAL.replace("{route: main}", "{route: main, sped_mps: 3}"), "field 'ego.sped_mps': unknown key, did you mean 'speed_mps'?"),
    (MINIMAL + "takeover: {ttc: 2}\n", "field 'takeover.ttc': unknown key, did you mean 'ttc_s'?"),
    (MINIMAL + "events: [{trigger: {type: time, at: 2}, action: {type: cut_in, gapm: 5}}]\n",
     "field 'events.0.trigger.at': unknown key, did you mean 'at_s'? (and 1 more)"),
    (MINIMAL + "traffic: {vehicle_types: [{id: car, car_following: {acel: 2}}]}\n",
     "field 'traffic.vehicle_types.0.car_following.acel': unknown key, did you mean 'accel'?"),
    (MINIMAL + "zzz: 1\n", "field 'zzz': unknown key (expected one of duration_s, ego, events, name, network, "
                           "outputs, planner, seed, step_s, takeover, traffic, warmup_s)"),
])
def test_an_unknown_key_is_named_with_its_closest_known_key(tmp_path, text, message):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    with pytest.raises(ScenarioError) as err:
        load_scenario(p)
    assert str(err.value) == f"{p}: {message}"


def test_an_unknown_suite_key_is_named_with_its_closest_known_key(tmp_path):
    from cosim.suite import SuiteError, load_suite

    p = tmp_path / "suite.yaml"
    p.write_text("name: x\nplaners: [{name: idm}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1}]\n")
    with pytest.raises(SuiteError) as err:
        load_suite(p)
    assert str(err.value) == f"{p}: field 'planers': unknown key, did you mean 'planners'?"
    p.write_text("name: x\nplanners: [{name: idm}]\nfamilies: [{scenario: scenarios/cut_in.yaml, variants: 1, "
                 "overrides: {duraton_s: 5}}]\n")
    with pytest.raises(SuiteError, match=r"field 'families.0': scenarios/cut_in.yaml: field 'duraton_s': unknown key, "
                                         r"did you mean 'duration_s'\?$"):
        load_suite(p)
