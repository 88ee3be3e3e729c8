name: features
title: "Feature ablation (paper: importance of each feature; the row names the feature removed)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
  - {label: No TTC, train: {features: {enabled: [acc_info, max_jerk, max_lat_accel, past_coupling, speed_limit]}}}
  - {label: No ACCInfo, train: {features: {enabled: [ttc, max_jerk, max_lat_accel, past_coupling, speed_limit]}}}
  - {label: No MaxJerk, train: {features: {enabled: [ttc, acc_info, max_lat_accel, past_coupling, speed_limit]}}}
  - {label: No MaxLatAccel, train: {features: {enabled: [ttc, acc_info, max_jerk, past_coupling, speed_limit]}}}
  - {label: No PastCoupling, train: {features: {enabled: [ttc, acc_info, max_jerk, max_lat_accel, speed_limit]}}}
  - {label: No SpeedLimit, train: {features: {enabled: [ttc, acc_info, max_jerk, max_lat_accel, past_coupling]}}}
paper:
  Base (ours): [0.925, 0.840, 0.988, 2.290, 0.001, 0.015]
  No TTC: [0.865, 0.790, 0.958, 2.679, 0.055, 0.070]
  No ACCInfo: [0.862, 0.817, 0.959, 2.832, 0.004, 0.035]
  No MaxJerk: [0.863, 0.825, 0.960, 2.201, 0.001, 0.029]
  No MaxLatAccel: [0.917, 0.821, 0.982, 2.299, 0.005, 0.011]
  No PastCoupling: [0.901, 0.697, 0.979, 2.905, 0.005, 0.011]
  No SpeedLimit: [0.881, 0.809, 0.987, 2.483, 0.002, 0.028]
notes: >-
  Every row is evaluated with the safety filter on (the deployed planner). A removed feature is
  absent from the network (its encoder, attention slot and head are not built); the feature
  cache is shared with the base model.
