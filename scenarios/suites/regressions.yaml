# Regressions: the distinct failures `cosim search` found for the shipped DriveIRL planner (with
# its safety filter), each a scenario with the search's drawn values fixed (scenarios/regressions/,
# written by the search's found/ and copied here). A planner change that fixes one shows as fewer
# takeovers here; one that brings a failure back shows in the nightly suite, which runs them too.
# Found by: cosim search scenarios/cut_in.yaml --planner driveirl --budget 40 --workers 2 --seed 1
#   (TPE, objective takeover; 15 distinct failures in 40 trials, against 2 in 40 random variants).
name: regressions
seed: 3
workers: 2
run_timeout_s: 900
worst_reports: 3
overrides: {outputs: {replay: false, figures: false}}  # per-run reports are their tables; the worst runs get full ones
planners:
  - {name: driveirl}
  - {name: idm}
families:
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
