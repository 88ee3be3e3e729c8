# A two-row experiment for tests/test_experiment.py: the tiny training config (NGSIM only, < 1
# min) and IDM, on the tiny test suite.
name: tiny
title: "Tiny experiment (tests)"
train_config: driveirl/learning/configs/train_tiny.yaml
suite: tests/suites/tiny.yaml
rows:
  - {label: Tiny DriveIRL, train: {epochs: 1}}
  - {label: IDM, planner: {name: idm}}
paper:
  IDM: [0.891, 0.898, 0.987, 4.478, 0.005, 0.019]
