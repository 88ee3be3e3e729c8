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
            "turn_right", "turn_left", "dense_traffic", "strip_route"}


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
