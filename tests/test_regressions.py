"""The regression scenarios (scenarios/regressions/: failures `cosim search` found, values fixed)
load as plain scenarios with nothing left to draw, and their suite runs each of them once."""
from pathlib import Path

import pytest

from cosim.scenarios.schema import load_scenario
from cosim.scenarios.variation import distributions
from cosim.suite import load_suite
from driveirl.yamlfile import read_yaml

ROOT = Path(__file__).parents[1]
FILES = sorted((ROOT / "scenarios" / "regressions").glob("*.yaml"))


def test_there_are_regressions():
    assert FILES


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_a_regression_is_a_fixed_scenario(path):
    assert distributions(read_yaml(path, ValueError)) == []
    sc = load_scenario(path)
    assert sc.duration_s > 0


def test_the_regression_suite_runs_every_regression_once():
    suite, files = load_suite(ROOT / "scenarios" / "suites" / "regressions.yaml")
    assert sorted(files) == FILES
    assert all(f.variants == 1 for f in suite.families)
