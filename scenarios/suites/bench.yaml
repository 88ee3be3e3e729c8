# Throughput benchmark suite for `cosim bench-suite` (simulated s per wall s, 1 vs 2 workers):
# 24 full-length runs, enough that worker start-up and the last straggler do not dominate.
name: bench
seed: 11
workers: 2
run_timeout_s: 600
worst_reports: 0
overrides: {outputs: {replay: false, report: false}}
planners:
  - {name: driveirl}
  - {name: idm}
families:
  - {scenario: ../cut_in.yaml, variants: 6}
  - {scenario: ../hard_brake.yaml, variants: 6}
