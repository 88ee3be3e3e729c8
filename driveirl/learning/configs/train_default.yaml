# Default DriveIRL training (issue 4): SUMO-expert demonstrations (record them first with
# `cosim record scenarios/record/record_default.yaml`) + the vendored NGSIM I-80 pairs.
# The paper's setup plus one addition (ours, issue 4 / 7): the acceleration augmentation below,
# which keeps the network from copying the ego's current acceleration (docs/training.md).
# Its session-4 run (driveirl_round0.pt) was the shipped model until session 7; the shipped one
# now fine-tunes it on its own closed-loop rollouts: train_finetune.yaml.
name: driveirl_default
seed: 0
split_seed: 0
stride_s: 1.0            # [s] training window stride (recording indexes 0.5 s; 1.0 s halves the epoch time on 2 cores)
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
augment: low            # low | high | none (initial-state perturbation of train windows)
augment_copies: 2       # K pre-drawn augmented copies per train window in the feature cache
accel_aug_mps2: 1.0     # [m/s^2] offset ~ U(-1, 1) on the ego's current + 1 s history acceleration (0 = off)
accel_aug_prob: 1.0     # probability per train draw
accel_aug_kinematic: true  # history speeds / positions consistent with the offset
epochs: 20
batch_size: 64
lr: 0.001
t0_epochs: 7
eta_min: 0.0001
scheduler_step: batch   # CosineAnnealingWarmRestarts stepped per batch with fractional epochs
focal_gamma: 2.0
balance: false          # upsample rare tags (appendix "Data balancing")
cache_dir: results/cache/train_features
workers: 2
threads: 2
out: driveirl/checkpoints/driveirl_round0.pt
