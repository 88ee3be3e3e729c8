"""Record the golden planner decisions (tests/golden/driveirl_decisions.pkl.xz) with real SUMO.

For every scenario family in scenarios/*.yaml, two variants (variant draws 0 and 1) are driven
in closed loop by the shipped DriveIRL planner; every ``--every``-th planning step of the first
``--duration`` s is recorded, at most ``--per-run`` inputs a run. Then each sequence is replayed
(driveirl.evaluation.golden.decisions) through each planner configuration below and its
decisions are stored next to the inputs. ``tests/test_golden_decisions.py`` replays the same
inputs and checks that today's planner still makes them.

Rerun only for a deliberate behaviour change, in its own commit with its evidence:
    python tools/record_golden_decisions.py

A new scenario family is added to the golden set without touching the recorded ones (their
inputs and decisions stay as they are):
    python tools/record_golden_decisions.py --add highway_cut_in highway_merge

A new shipped model keeps the recorded inputs and replaces only their decisions (the inputs are
planner inputs from closed loop; which model drove there does not matter for what they test):
    python tools/record_golden_decisions.py --rescore
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.closed_loop.runner import simulate  # noqa: E402
from cosim.scenarios.schema import load_scenario  # noqa: E402
from driveirl.evaluation import golden  # noqa: E402
from driveirl.registry import make_planner  # noqa: E402

OUT = ROOT / "tests" / "golden" / "driveirl_decisions.pkl.xz"
CONFIGS = {  # name -> (planner, options): the shipped planner, and its network on every proposal
    "driveirl": ("driveirl", {}),
    "driveirl_no_filter": ("driveirl", {"safety_filter": False}),
}
PLANNERS = {k: {"planner": n, "options": o} for k, (n, o) in CONFIGS.items()}  # as the golden file stores them


class Recorder:
    """Wraps a planner; keeps every ``every``-th input it plans on (at most ``limit``)."""

    def __init__(self, planner, name: str, every: int, limit: int):
        self.planner, self.name, self.every, self.limit = planner, name, every, limit
        self.encoder: golden.SequenceEncoder | None = None
        self.calls = 0

    def reset(self, map, route) -> None:
        self.encoder = golden.SequenceEncoder(self.name, map, route)
        self.planner.reset(map, route)

    def plan(self, inp):
        if self.calls % self.every == 0 and len(self.encoder.inputs) < self.limit:
            self.encoder.add(inp)
        self.calls += 1
        return self.planner.plan(inp)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--every", type=int, default=5, help="record every N-th planning step (default 5)")
    p.add_argument("--per-run", type=int, default=36, help="at most this many inputs per run (default 36)")
    p.add_argument("--duration", type=float, default=40.0, help="[s] simulate at most this long per run (default 40)")
    p.add_argument("--variants", type=int, default=2, help="variants per family (default 2)")
    p.add_argument("--out", type=Path, default=OUT)
    p.add_argument("--add", nargs="+", metavar="FAMILY", help="record only these families (scenarios/FAMILY.yaml) "
                   "and append them to the existing golden file, whose sequences and decisions are kept")
    p.add_argument("--rescore", action="store_true", help="keep the golden file's inputs and record today's "
                   "planner's decisions on them (a new shipped model)")
    a = p.parse_args(argv)
    if a.rescore:
        old = golden.load(a.out)
        return _save(a.out, old["sequences"], _decide(old["sequences"]))
    paths = sorted((ROOT / "scenarios").glob("*.yaml"))
    old = None
    if a.add:
        old = golden.load(a.out)
        have = {s["name"].split("/")[0] for s in old["sequences"]}
        missing = [f for f in a.add if not (ROOT / "scenarios" / f"{f}.yaml").is_file()]
        if missing or set(a.add) & have:
            p.error(f"--add: no scenarios/{missing[0]}.yaml" if missing else
                    f"--add: {sorted(set(a.add) & have)[0]} is in the golden set already (rerun without --add)")
        paths = [ROOT / "scenarios" / f"{f}.yaml" for f in sorted(a.add)]
    sequences = []
    for path in paths:
        for v in range(a.variants):
            sc = load_scenario(path, variant=v)
            sc = sc.model_copy(update={"duration_s": min(sc.duration_s, a.duration)})
            rec = Recorder(make_planner("driveirl", {}), f"{sc.name}/{v:03d}", a.every, a.per_run)
            t0 = time.perf_counter()
            simulate(sc, "driveirl", built=rec)
            sequences.append(rec.encoder.encoded())
            print(f"{rec.name}: {len(rec.encoder.inputs)} inputs ({time.perf_counter() - t0:.0f} s)", flush=True)
    results = _decide(sequences)
    if old is not None:
        if old["planners"] != PLANNERS:
            p.error("--add: the golden file's planner configurations differ from CONFIGS (rerun without --add)")
        sequences = old["sequences"] + sequences
        results = {k: old["results"][k] + results[k] for k in CONFIGS}
    return _save(a.out, sequences, results)


def _decide(sequences: list[dict]) -> dict[str, list]:
    """Every configuration's decisions on every sequence."""
    return {cfg: [golden.decisions(lambda: make_planner(name, options), golden.decode(s)) for s in sequences]
            for cfg, (name, options) in CONFIGS.items()}


def _save(out: Path, sequences: list[dict], results: dict) -> int:
    golden.save(out, sequences, PLANNERS, results)
    n = sum(len(s["inputs"]) for s in sequences)
    print(f"{out.relative_to(ROOT)}: {n} inputs in {len(sequences)} sequences, {out.stat().st_size / 1e6:.1f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
