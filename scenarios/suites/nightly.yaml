# The nightly stress suite: randomized variants of every scenario family for DriveIRL with and
# without its safety filter, IDM, constant speed and PDM-Closed, and the regression scenarios
# (scenarios/regressions/: failures cosim search found) once each (930 runs, at most 50,850
# simulated s: an estimated 85-100 min on 2 cores from docs/suite.md's throughput, not re-measured); .github/workflows/nightly.yml runs it on a
# schedule and publishes the report. Compare with the previous night: --compare PREV/summary.json
name: nightly
seed: 2026
workers: 2
run_timeout_s: 1800
worst_reports: 5
overrides: {outputs: {replay: false, figures: false}}  # per-run reports are their tables; the worst runs get full ones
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
  - {scenario: ../highway_cut_in.yaml, variants: 14}
  - {scenario: ../highway_merge.yaml, variants: 14}
  - {scenario: ../highway_queue_tail.yaml, variants: 14}
  - {scenario: ../regressions/cut_in_t0000_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0013_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0014_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0018_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0019_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0022_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0024_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0026_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0028_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0029_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0030_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0032_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0033_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0035_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_t0039_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0006_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0013_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0015_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0016_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0024_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0027_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0030_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0033_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0034_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0035_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0042_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0045_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0047_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0050_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0051_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0052_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0053_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0063_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0076_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0086_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0099_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0115_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0125_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0144_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0147_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0149_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0154_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0159_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0186_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0189_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_tpe0_t0191_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0015_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0064_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0082_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0083_ttc.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0101_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0140_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/cut_in_random0_t0157_no_safe_proposal.yaml, variants: 1}
