# The test suite of the paper's baselines table (`driveirl experiment baselines`, issue 7): four
# randomized variants of each of the nine 25-150 s families plus one whole-corridor drive, from a
# suite seed used nowhere else (not in training, the nightly or the smoke suite). The planners
# here are placeholders: `driveirl experiment` replaces them with each table row's planner.
name: paper_test
seed: 4242
workers: 2
run_timeout_s: 1800
worst_reports: 3
segments: true                  # each run's segment L2 too, at most 4 segments a run (the table's segment L2 column; docs/metrics.md)
overrides: {outputs: {replay: false}}
planners:
  - {name: driveirl}
families:
  - {scenario: ../cut_in.yaml, variants: 4}
  - {scenario: ../hard_brake.yaml, variants: 4}
  - {scenario: ../stop_and_go.yaml, variants: 4}
  - {scenario: ../start_from_stop.yaml, variants: 4}
  - {scenario: ../pickup_dropoff.yaml, variants: 4}
  - {scenario: ../pedestrian_crossing.yaml, variants: 4}
  - {scenario: ../turn_right.yaml, variants: 4}
  - {scenario: ../turn_left.yaml, variants: 4}
  - {scenario: ../dense_traffic.yaml, variants: 4}
  - {scenario: ../strip_route.yaml, variants: 1}
