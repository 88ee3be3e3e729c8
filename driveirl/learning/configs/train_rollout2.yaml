# A second DAgger round (session 6, not shipped): train_rollout.yaml plus the rollouts of its
# own model (round 1, results/cache/driveirl_rollout.pt). eval-cf 4.618 m on irl-val and 4.932 m
# on irl-test against 4.623 / 4.904 m for round 1: no gain (docs/training.md).
name: driveirl_rollout2
seed: 0
split_seed: 0
stride_s: 1.0
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
rollout_aug:
  - {planner: driveirl, options: {checkpoint: driveirl/checkpoints/driveirl_round0.pt}}
  - {planner: driveirl, options: {checkpoint: results/cache/driveirl_rollout.pt}}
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
out: results/cache/driveirl_rollout2.pt
