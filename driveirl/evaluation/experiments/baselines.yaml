name: baselines
title: "Baselines on the test suite (paper: baselines on the test set)"
suite: scenarios/suites/paper_test.yaml
eval_cf: {split: irl-test}
rows:
  - {label: Expert, planner: {name: expert}}
  - {label: Base + Safety (ours), checkpoint: default}
  - {label: Base (ours), checkpoint: default, options: {safety_filter: false}}
  - {label: IDM, planner: {name: idm}}
  - {label: IDM (NGSIM-calibrated; ours), planner: {name: idm_ngsim}}
  - {label: PDM-Closed (ours), planner: {name: pdm_closed}}
  - {label: CS lane follow, planner: {name: constant_speed}}
paper:
  Expert: [1.000, 0.984, 1.000, 0.000, 0.000, 0.000]
  Base + Safety (ours): [0.930, 0.815, 0.971, 2.204, 0.001, 0.006]
  Base (ours): [0.916, 0.830, 0.986, 2.351, 0.003, 0.017]
  IDM: [0.891, 0.898, 0.987, 4.478, 0.005, 0.019]
  CS lane follow: [0.669, 0.992, 0.902, 3.963, 0.161, 0.166]
notes: >-
  The shipped model (driveirl/checkpoints/driveirl_default.pt, train_highway.yaml: the Strip
  model of train_finetune.yaml - the train_default.yaml model, 10,320 train windows and 20 epochs,
  fine-tuned for 7 epochs with its own closed-loop rollouts on the NGSIM train pairs - fine-tuned
  for 7 more epochs with highway data: synthetic highway car-following pairs and freeway
  recordings, 36,819 train samples). Expert: SUMO's human-like EIDM driver drives the ego (the reference of
  every other row's L2). IDM at nuPlan defaults with this project's preview governor; the NGSIM-calibrated
  IDM (reference/NOTES.md's pooled calibration) is our extra row; CS: constant speed along the
  lane. eval-cf: closed-loop car-following replay on the NGSIM pairs of the
  trainer's test split (never trained on).
