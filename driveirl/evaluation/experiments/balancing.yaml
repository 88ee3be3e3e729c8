name: balancing
title: "Data balancing (paper appendix: upsampled rare tags, with and without focal loss)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
  - {label: Balanced set + base, train: {balance: true}}
  - {label: Without focal, train: {focal_gamma: 0.0}}
  - {label: Balanced set + without focal, train: {balance: true, focal_gamma: 0.0}}
paper:
  Base (ours): [0.925, 0.840, 0.988, 2.290, 0.001, 0.015]
  Balanced set + base: [0.913, 0.828, 0.984, 2.209, 0.005, 0.022]
  Without focal: [0.910, 0.831, 0.976, 2.393, 0.004, 0.018]
  Balanced set + without focal: [0.922, 0.851, 0.981, 2.280, 0.002, 0.014]
notes: >-
  Balancing repeats the train windows carrying a rare tag each epoch (right / left x4, close /
  asv x2; the augmentation draws vary the copies), val and test unchanged.
