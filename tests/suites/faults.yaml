# Runs that fail in every way a run can: a planner that raises, one that kills its own process
# (as a SUMO crash inside libsumo would), one that hangs; the IDM runs must still finish.
name: faults
seed: 1
workers: 2
run_timeout_s: 15
worst_reports: 0
overrides: {duration_s: 3.0, warmup_s: 5.0}
planners:
  - {name: idm}
  - {name: "tests.planners:Broken", label: raises}
  - {name: "tests.planners:Crash", label: dies}
  - {name: "tests.planners:Sleepy", label: hangs}
families:
  - {scenario: ../scenarios/straight_follow.yaml, variants: 1}
