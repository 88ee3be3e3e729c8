"""Copy the distinct failures of finished ``cosim search`` folders into scenarios/regressions/ and
list the new ones in scenarios/suites/regressions.yaml (and the nightly suite), once each:

    python tools/promote_regressions.py results/searches/cut_in/driveirl_takeover_tpe_seed0 [...]

Review the files and the suites' comment lines (which search found them) before committing.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.search.regressions import promote  # noqa: E402

SUITES = (ROOT / "scenarios/suites/regressions.yaml", ROOT / "scenarios/suites/nightly.yaml")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("searches", nargs="+", type=Path)
    args = ap.parse_args()
    files = [f for s in args.searches for f in promote(s, ROOT / "scenarios/regressions")]
    for suite in SUITES:
        text = suite.read_text()
        lines = [f"  - {{scenario: ../regressions/{f.name}, variants: 1}}\n" for f in files if f"../regressions/{f.name}," not in text]
        suite.write_text(text.rstrip("\n") + "\n" + "".join(lines))
        print(f"{suite.relative_to(ROOT)}: {len(lines)} new regression(s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
