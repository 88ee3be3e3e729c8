# The closed-loop test suite of the paper's ablation tables (`driveirl experiment features`, ..;
# issue 7): two randomized variants of each of the nine short families (dense_traffic cut to
# 60 s), from its own suite seed; about 1.5 min per planner on 2 cores, so that ~20 trained
# variants fit a few hours. The planners are placeholders replaced by each row's.
name: paper_ablation
seed: 4243
workers: 2
run_timeout_s: 900
worst_reports: 1
overrides: {outputs: {replay: false}}
planners:
  - {name: driveirl}
families:
  - {scenario: ../cut_in.yaml, variants: 2}
  - {scenario: ../hard_brake.yaml, variants: 2}
  - {scenario: ../stop_and_go.yaml, variants: 2}
  - {scenario: ../start_from_stop.yaml, variants: 2}
  - {scenario: ../pickup_dropoff.yaml, variants: 2}
  - {scenario: ../pedestrian_crossing.yaml, variants: 2}
  - {scenario: ../turn_right.yaml, variants: 2}
  - {scenario: ../turn_left.yaml, variants: 2}
  - {scenario: ../dense_traffic.yaml, variants: 2, overrides: {duration_s: 60}}
