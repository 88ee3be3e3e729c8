# DriveIRL training with the issue-4 car-following fixes (session 2; not shipped: the shipped
# default has the acceleration augmentation since session 4 but not the label filter, which was
# better on NGSIM car-following, worse on the strip scenarios; docs/training.md): the session-2
# train_default.yaml plus
#  * the label filter: train samples whose projected label (the safe candidate nearest the
#    expert by average L2) ends more than 5 m from the expert at the 8 s horizon are dropped
#    (on the augmented NGSIM draws such labels end on average 10.7 m BEHIND the human: the
#    safety filter's braking world rules out the human's short time gaps, and the model copied
#    that lag);
#  * the acceleration augmentation: the ego's current acceleration and its 1 s history get one
#    offset ~ U(-1, 1) m/s^2 per train draw (history speeds / positions kept consistent), so
#    the choice cannot just copy the current acceleration and the model learns to recover.
# Everything else (data, split, pose augmentation, loss, schedule, batch, 20 epochs) as in
# train_default.yaml. See docs/training.md.
name: driveirl_cf_fix
seed: 0
split_seed: 0
stride_s: 1.0            # [s] training window stride (recording indexes 0.5 s; 1.0 s halves the epoch time on 2 cores)
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
augment: low            # low | high | none (initial-state perturbation of train windows)
augment_copies: 2       # K pre-drawn augmented copies per train window in the feature cache
label_max_end_m: 5.0    # [m] drop train samples whose label ends > 5 m from the expert at 8 s (null = off)
label_max_l2_m: null    # [m] drop train samples whose label's average L2 exceeds this (null = off)
accel_aug_mps2: 1.0     # [m/s^2] offset ~ U(-1, 1) on the ego's current + history acceleration (0 = off)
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
out: results/cache/driveirl_cf_fix.pt   # not shipped: see docs/training.md
