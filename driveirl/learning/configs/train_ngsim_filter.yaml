# Session-5 attempt at issue 4's car-following target (docs/training.md, NOT shipped: eval-cf
# got worse, 7.23 / 6.93 m on irl-val / irl-test against the shipped 6.30 / 6.35 m).
# train_default.yaml plus: the NGSIM pairs at twice the windows (stride 0.5 s) and the label
# filter on the NGSIM samples only, which drops augmented draws whose projected label ends more
# than 5 m from the human at 8 s (a different, slower manoeuvre). SUMO-expert demonstrations
# re-recorded on the current network (`cosim record scenarios/record/record_default.yaml`).
name: driveirl_ngsim_filter
seed: 0
split_seed: 0
stride_s: 1.0            # [s] training window stride (recording indexes 0.5 s; 1.0 s halves the epoch time on 2 cores)
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 0.5}   # the real human drivers at twice the windows: car following weighs more
augment: low            # low | high | none (initial-state perturbation of train windows)
augment_copies: 2       # K pre-drawn augmented copies per train window in the feature cache
accel_aug_mps2: 1.0     # [m/s^2] offset ~ U(-1, 1) on the ego's current + 1 s history acceleration (0 = off)
accel_aug_prob: 1.0     # probability per train draw
accel_aug_kinematic: true  # history speeds / positions consistent with the offset
label_max_end_m: 5.0    # [m] drop train samples whose label ends farther than this from the expert at 8 s ...
label_filter_sources: [ngsim]  # ... on the NGSIM pairs only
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
out: results/cache/driveirl_ngsim_filter.pt
