# A small, fast suite for tests: three variants of the straight-road follow scenario, two planners.
name: tiny
seed: 3
workers: 2
run_timeout_s: 120
worst_reports: 0
overrides: {duration_s: 10.0, warmup_s: 5.0, outputs: {replay: false}}   # the lead brakes at 6 s
planners:
  - {name: idm}
  - {name: constant_speed}
families:
  - {scenario: ../scenarios/straight_follow.yaml, variants: 3}
