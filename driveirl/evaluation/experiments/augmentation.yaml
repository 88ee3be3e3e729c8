name: augmentation
title: "Augmentation of the initial state (paper: comparison between augmentation schemes)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Base (low noise), train: {}}
  - {label: No noise, train: {augment: none}}
  - {label: High noise, train: {augment: high}}
paper:
  Base (low noise): [0.925, 0.840, 0.988, 2.290, 0.001, 0.015]
  No noise: [0.850, 0.850, 0.956, 2.289, 0.005, 0.055]
  High noise: [0.917, 0.845, 0.986, 2.525, 0.002, 0.016]
  Low past + present: [0.921, 0.817, 0.982, 2.302, 0.005, 0.019]
notes: >-
  Low noise: 1.2 m longitudinal, 0.8 m lateral, 0.1 rad, 0.1 m/s (std); high noise 2.5, 1.5,
  0.3, 0.2; speed clamped at 0; two pre-drawn perturbed copies per train window. With no noise
  each window is seen unperturbed (one copy). The paper's "Low past + present" row (perturbing
  the past too) is not reproduced.
