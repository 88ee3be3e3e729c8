# CI smoke suite (.ci/run): a few short variants of four families (the strip and the freeway) for DriveIRL, IDM, constant speed and PDM-Closed;
# 25-60 s on 2 cores (33 s and 25 s measured on the shared development VM). Checks
# the whole suite path: workers, results.jsonl, summary.json and the takeover-rate report.
name: smoke
seed: 7
workers: 2
run_timeout_s: 300
worst_reports: 1
overrides: {duration_s: 8.0, warmup_s: 20.0}
planners:
  - {name: driveirl}
  - {name: idm}
  - {name: constant_speed}
  - {name: pdm_closed}
families:
  - {scenario: ../cut_in.yaml, variants: 1}
  - {scenario: ../hard_brake.yaml, variants: 1}
  - {scenario: ../pedestrian_crossing.yaml, variants: 1, overrides: {duration_s: 16.0}}
  - {scenario: ../highway_cut_in.yaml, variants: 1}
