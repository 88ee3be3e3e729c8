name: trajectory_set
title: "Trajectory-set quality in closed loop (paper appendix A.1: Expert, Expert projection, Base)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Expert, planner: {name: expert}}
  - {label: Expert projection, planner: {name: expert_projection}}
  - {label: Expert projection (no safety filter), planner: {name: expert_projection, options: {safety_filter: false}}}
  - {label: Base (ours), train: {}}
paper:
  Expert: [1.000, 0.962, 1.000, 0.000, 0.000, 0.000]
  Expert Projection: [0.984, 0.880, 0.996, 0.309, 0.000, 0.000]
  Base (ours): [0.968, 0.851, 0.989, 1.216, 0.000, 0.004]
notes: >-
  Expert projection (driveirl/evaluation/oracle.py): DriveIRL's proposals, prediction and safety filter,
  with the score replaced by an oracle that picks, at every replan, the safe proposal with the
  least average L2 to the expert run's future from the same time; the ceiling of any scorer on
  this trajectory set. Without the filter every proposal is eligible. The paper's numbers are
  6 s scenarios; ours are the 25-60 s ablation suite runs. The Expert's collision (stop_and_go/001,
  at 26.8 s) is SUMO's own: its EIDM driver accelerates at 1.3 m/s^2 past the scripted lead while
  the lead, at 3 m/s, changes lanes out of its way (continuous lane changes of 2 s, so the lead's
  heading is 0.4 rad off the lane); the lead's rear is still in the ego's lane, 2 m ahead of the
  ego's centre.
