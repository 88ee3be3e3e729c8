name: loss
title: "Loss and demonstration (paper: comparison between loss functions)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
  - {label: GT as demo, train: {demo: ground_truth}}
  - {label: Possibly unsafe demo, train: {label_set: all}}
  - {label: Demo w/ weighted yaw, train: {projection: l2_yaw}}
  - {label: Without focal loss, train: {focal_gamma: 0.0}}
paper:
  Base (ours): [0.925, 0.840, 0.988, 2.290, 0.001, 0.015]
  GT as demo: [0.910, 0.553, 0.992, 2.870, 0.012, 0.029]
  Possibly unsafe demo: [0.873, 0.823, 0.977, 2.518, 0.036, 0.049]
  Demo w/ weighted yaw: [0.932, 0.839, 0.984, 2.530, 0.005, 0.018]
  Without focal loss: [0.910, 0.831, 0.976, 2.393, 0.004, 0.018]
notes: >-
  Base: the label is the safe candidate nearest the expert in average L2, the softmax runs over
  the safe candidates. GT as demo: the expert's own future (on the candidates' 8 s grid) is added
  to the safe set as the label. Possibly unsafe demo: projection and softmax over every candidate,
  before the safety filter. Weighted yaw: projection by L2 + 2.5 |yaw error|. Without focal
  loss: gamma 0 (plain max-ent NLL). The options change the train split only; val NLL / top-1
  are always measured against the base label over the safe set.
