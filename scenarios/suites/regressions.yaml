# Regressions: the distinct failures `cosim search` found for the shipped DriveIRL planner (with
# its safety filter), each a scenario with the search's drawn values fixed (scenarios/regressions/,
# written by the search's found/ and copied here). A planner change that fixes one shows as fewer
# takeovers here; one that brings a failure back shows in the nightly suite, which runs them too.
# Found by (docs/search.md, "Regressions"):
#   cosim search scenarios/cut_in.yaml --planner driveirl --budget 40 --workers 2 --seed 1
#     (the Strip model; 15 distinct failures in 40 TPE trials, against 2 in 40 random variants)
#   cosim search scenarios/{cut_in,pedestrian_crossing}.yaml --planner driveirl --budget 200 --workers 2 --seed 0
#     --baseline-random (the shipped highway model): cut_in 31 (TPE) + 7 (random), pedestrian_crossing
#     49 + 33; hard_brake none. Files named <scenario>_<sampler><seed>_<trial>_<reason>.yaml.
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
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0006_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0016_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0018_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0020_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0022_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0023_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0024_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0025_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0026_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0032_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0034_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0046_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0053_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0054_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0056_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0057_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0059_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0060_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0064_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0073_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0092_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0094_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0096_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0100_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0106_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0108_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0109_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0114_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0119_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0120_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0128_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0135_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0140_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0141_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0145_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0147_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0151_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0159_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0165_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0166_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0170_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0173_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0174_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0177_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0178_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0185_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0190_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0192_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_tpe0_t0199_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0007_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0011_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0017_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0018_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0020_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0026_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0031_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0036_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0043_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0050_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0054_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0064_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0066_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0096_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0104_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0105_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0107_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0112_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0115_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0117_hard_brake.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0122_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0136_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0142_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0154_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0155_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0156_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0162_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0167_ttc.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0173_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0177_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0187_crosswalk_yield.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0191_no_safe_proposal.yaml, variants: 1}
  - {scenario: ../regressions/pedestrian_crossing_random0_t0195_crosswalk_yield.yaml, variants: 1}
