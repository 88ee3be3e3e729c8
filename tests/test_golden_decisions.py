"""The planner makes the golden decisions (issue 19): on every recorded input the same choice
(the same index, or a proposal bit-identical to the golden one: duplicates tie to 1e-6 and the
index among them is arbitrary), the same safe mask, and scores within 1e-4. Inputs were
recorded from closed-loop runs of every scenario family (tools/record_golden_decisions.py); no
SUMO here, only the planner."""
from pathlib import Path

import numpy as np
import pytest

from driveirl.evaluation import golden
from driveirl.registry import make_planner

GOLDEN = Path(__file__).parent / "golden" / "driveirl_decisions.pkl.xz"
SCORE_TOL = 1e-4


@pytest.fixture(scope="module")
def blob():
    return golden.load(GOLDEN)


def test_the_golden_set_covers_every_family_with_enough_inputs(blob):
    families = {s["name"].split("/")[0] for s in blob["sequences"]}
    scenarios = {p.stem for p in (Path(__file__).parents[1] / "scenarios").glob("*.yaml")}
    assert families == scenarios
    assert sum(len(s["inputs"]) for s in blob["sequences"]) >= 500


@pytest.mark.parametrize("config", ["driveirl", "driveirl_no_filter"])
def test_the_planner_makes_the_golden_decisions(blob, config):
    spec = blob["planners"][config]
    mismatches = []
    for seq, want in zip(blob["sequences"], blob["results"][config]):
        got = golden.decisions(lambda: make_planner(spec["planner"], spec["options"]), golden.decode(seq), proposals=True)
        for i, (g, w) in enumerate(zip(got, want)):
            where = f"{seq['name']} input {i}"
            same = g["chosen"] == w["chosen"] or (  # a duplicate of the golden choice: the same trajectory
                g["chosen"] >= 0 and w["chosen"] >= 0
                and np.array_equal(g["proposals_xy"][g["chosen"]], g["proposals_xy"][w["chosen"]]))
            if not same or g["status"] != w["status"]:
                mismatches.append(f"{where}: chose {g['chosen']} ({g['status']}), golden {w['chosen']} ({w['status']})")
            elif not np.array_equal(g["safe"], w["safe"]):
                mismatches.append(f"{where}: safe mask differs at {np.flatnonzero(g['safe'] != w['safe']).tolist()}")
            elif w["scores"] is not None:
                fin = np.isfinite(w["scores"])
                if not np.array_equal(fin, np.isfinite(g["scores"])) or \
                        np.abs(g["scores"][fin] - w["scores"][fin]).max(initial=0.0) > SCORE_TOL:
                    mismatches.append(f"{where}: scores differ by more than {SCORE_TOL}")
    assert not mismatches, f"{len(mismatches)} decisions changed, e.g. " + "; ".join(mismatches[:5])
