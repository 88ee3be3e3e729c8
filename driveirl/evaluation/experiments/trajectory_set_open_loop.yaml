name: trajectory_set_open_loop
kind: trajectory_set
title: "Trajectory-set quality, open loop (paper appendix A.1, on the test split windows)"
train_config: driveirl/learning/configs/train_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
paper:
  Base (ours): [0.968, 0.851, 0.989, 1.216, 0.000, 0.004]
  Expert: [1.000, 0.962, 1.000, 0.000, 0.000, 0.000]
  Expert Projection: [0.984, 0.880, 0.996, 0.309, 0.000, 0.000]
notes: >-
  Expert projection: the safe candidate nearest the expert's future (average L2), the label the
  model is trained on; Base: the candidate the model ranks first. Both over the candidates' 8 s
  horizon on the test-split windows, unperturbed. The closed-loop counterpart is the
  trajectory_set table.
