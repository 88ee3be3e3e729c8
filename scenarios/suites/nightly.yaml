# The nightly stress suite: randomized variants of every scenario family for DriveIRL with and
# without its safety filter, IDM, constant speed and PDM-Closed (645 runs, at most 41,950 simulated s: an
# estimated 60-75 min on 2 cores, the 4-planner throughput of docs/suite.md scaled, PDM-Closed's slower
# plan() included, not re-measured); .github/workflows/nightly.yml runs it on a
# schedule and publishes the report. Compare with the previous night: --compare PREV/summary.json
name: nightly
seed: 2026
workers: 2
run_timeout_s: 1800
worst_reports: 5
overrides: {outputs: {replay: false}}
planners:
  - {name: driveirl}
  - {name: driveirl, label: driveirl_nofilter, options: {safety_filter: false}}
  - {name: idm}
  - {name: constant_speed}
  - {name: pdm_closed}
families:
  - {scenario: ../cut_in.yaml, variants: 14}
  - {scenario: ../hard_brake.yaml, variants: 14}
  - {scenario: ../stop_and_go.yaml, variants: 14}
  - {scenario: ../start_from_stop.yaml, variants: 14}
  - {scenario: ../pickup_dropoff.yaml, variants: 14}
  - {scenario: ../pedestrian_crossing.yaml, variants: 14}
  - {scenario: ../turn_right.yaml, variants: 14}
  - {scenario: ../turn_left.yaml, variants: 14}
  - {scenario: ../dense_traffic.yaml, variants: 14}
  - {scenario: ../strip_route.yaml, variants: 3}
