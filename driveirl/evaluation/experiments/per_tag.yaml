name: per_tag
kind: per_tag
title: "L2 (w/ yaw) per scenario tag (paper appendix; here open-loop on the test split)"
train_config: driveirl/learning/configs/train_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
  - {label: Without focal, train: {focal_gamma: 0.0}}
  - {label: Balanced set + without focal, train: {balance: true, focal_gamma: 0.0}}
paper_columns: [All, Straight, Right, Left, Stopped, Slow, Intersec., Close, ASV]
paper:
  Base (ours): [2.29, 2.15, 4.50, 4.24, 0.37, 2.22, 3.54, 3.33, 1.73]
  Without focal: [2.39, 2.24, 5.76, 5.09, 0.50, 2.12, 3.69, 3.52, 1.74]
  Balanced set + without focal: [2.28, 2.12, 5.16, 5.07, 0.34, 2.12, 3.67, 3.54, 1.57]
notes: >-
  Ours: for every test-split window (both sources, unperturbed), the average L2 + 2.5 |yaw error|
  over the 8 s horizon between the candidate the model ranks first (of the safe set) and the
  expert's future, averaged per tag (tags over the 11 s window, appendix definitions). The
  paper's numbers are closed-loop over 10 s scenarios. Our closed-loop runs are 25-150 s long
  and have no per-window tags, so the closed-loop L2 of these models is in the balancing table.
