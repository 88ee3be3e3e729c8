# The development suite of issue 7: where planner, tracker and training changes are chosen
# before the test suite (paper_test.yaml, seed 4242) is run once to report them. Three
# randomized variants of each of the nine short families (dense_traffic cut to 60 s) from a suite
# seed used nowhere else. About 5 min per planner on 2 idle cores.
name: paper_dev
seed: 4244
workers: 2
run_timeout_s: 900
worst_reports: 1
overrides: {outputs: {replay: false}}
planners:
  - {name: driveirl}
families:
  - {scenario: ../cut_in.yaml, variants: 3}
  - {scenario: ../hard_brake.yaml, variants: 3}
  - {scenario: ../stop_and_go.yaml, variants: 3}
  - {scenario: ../start_from_stop.yaml, variants: 3}
  - {scenario: ../pickup_dropoff.yaml, variants: 3}
  - {scenario: ../pedestrian_crossing.yaml, variants: 3}
  - {scenario: ../turn_right.yaml, variants: 3}
  - {scenario: ../turn_left.yaml, variants: 3}
  - {scenario: ../dense_traffic.yaml, variants: 3, overrides: {duration_s: 60}}
