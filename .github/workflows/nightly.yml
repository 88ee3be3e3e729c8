# Nightly stress suite: every scenario family, randomized variants, four planners; publishes the
# takeover-rate report as an artifact and flags significant regressions against the previous night;
# the job fails when any run ended in an error (the report is still published).
name: nightly-stress-suite
on:
  schedule:
    - cron: "0 6 * * *"   # 06:00 UTC every day
  workflow_dispatch: {}

jobs:
  suite:
    runs-on: ubuntu-latest
    timeout-minutes: 360
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
      - name: Install (CPU torch, SUMO from PyPI)
        run: |
          python -m pip install --upgrade pip
          pip install torch==2.13.0 --index-url https://download.pytorch.org/whl/cpu
          pip install -e .
      - name: Previous night's summary (for the regression check)
        uses: dawidd6/action-download-artifact@v6
        continue-on-error: true
        with:
          workflow: nightly.yml
          name: nightly-report
          path: previous
          if_no_artifact_found: warn
      - name: Run the nightly suite
        run: |
          COMPARE=""
          if [ -f previous/summary.json ]; then COMPARE="--compare previous/summary.json"; fi
          cosim suite scenarios/suites/nightly.yaml --out results/suites/nightly --workers "$(nproc)" --fail-on-error $COMPARE
      - name: Publish the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: nightly-report
          path: |
            results/suites/nightly/summary.json
            results/suites/nightly/report.md
            results/suites/nightly/report.html
            results/suites/nightly/*.png
            results/suites/nightly/results.jsonl
            results/suites/nightly/suite.yaml
            results/suites/nightly/runs/**/report.html
            results/suites/nightly/runs/**/metrics.json
          retention-days: 30
