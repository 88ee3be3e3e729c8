"""The README's claims about the project's own tooling: its test command prints pytest's
summary line, and every place that states the smoke suite's run time states the same one."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TEST_COMMAND = "python -m pytest -q"
SMOKE_TIME = "25-60 s on 2 cores"  # measured: 33 s and 25 s on the shared 2-core development VM


def test_the_readme_test_command_prints_the_pass_summary():
    """pyproject's addopts must not add a second -q: `pytest -q -q` drops the summary line."""
    readme = (ROOT / "README.md").read_text()
    assert f"&& {TEST_COMMAND}\n" in readme and f"\n{TEST_COMMAND}\n" in (ROOT / ".ci/run").read_text()
    out = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/test_geometry.py"],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert re.search(r"^\d+ passed.* in [\d.]+s$", out.stdout.strip().splitlines()[-1]), out.stdout


def test_the_smoke_suite_run_time_is_stated_once_the_same():
    for path in ("README.md", "docs/suite.md", "scenarios/suites/smoke.yaml", ".ci/run"):
        text = " ".join((ROOT / path).read_text().split())
        assert SMOKE_TIME in text, path
        assert not re.search(r"about 3 minutes|about 35 s", text), path
