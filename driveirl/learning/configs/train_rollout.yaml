# DriveIRL training with one DAgger-style round on the NGSIM pairs (issue 4, session 6; NOT
# shipped): train_default.yaml plus `rollout_aug`. The session-4 model (driveirl_round0.pt, trained
# by train_default.yaml; shipped until session 7) drives every NGSIM train pair in closed loop as
# `driveirl eval-cf` does; each window gets one more sample with the ego state and 1 s history
# of that rollout, labelled like every other sample (the safe candidate with the least average
# L2 to the human's future). The paper's initial-state augmentation perturbs the ego by ~1 m;
# in closed loop the policy drifts 3-10 m behind the human, so it never saw how to catch up.
# eval-cf 4.62 / 4.90 m on irl-val / irl-test (session-4 model 6.30 / 6.35), but on paper_test 7
# takeovers and a collision (session-4 model 4, none; the tracker before its session-7 fix): docs/training.md.
name: driveirl_rollout
seed: 0
split_seed: 0
stride_s: 1.0
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
rollout_aug: {planner: driveirl, options: {checkpoint: driveirl/checkpoints/driveirl_round0.pt}}
augment: low
augment_copies: 2
accel_aug_mps2: 1.0
accel_aug_prob: 1.0
accel_aug_kinematic: true
epochs: 20
batch_size: 64
lr: 0.001
t0_epochs: 7
eta_min: 0.0001
scheduler_step: batch
focal_gamma: 2.0
balance: false
cache_dir: results/cache/train_features
workers: 2
threads: 2
out: results/cache/driveirl_rollout.pt
