# The earlier reduced-budget run (shipped until the full train_default.yaml run was timed at
# 32 min on an idle machine): train_default.yaml on 2,560 evenly spaced train windows.
# `cosim record scenarios/record/record_default.yaml`) + the vendored NGSIM I-80 pairs.
name: driveirl_shipped
seed: 0
split_seed: 0
stride_s: 1.0            # [s] training window stride (recording indexes 0.5 s; 1.0 s halves the epoch time on 2 cores)
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
augment: low            # low | high | none (initial-state perturbation of train windows)
augment_copies: 2       # K pre-drawn augmented copies per train window in the feature cache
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
threads: 1
out: results/cache/driveirl_shipped_reduced.pt
# REDUCED BUDGET (what the shipped checkpoint was trained with): the full default run did not fit
# the 60 min budget on the shared 2-core machine (~4 s per 64-scene batch under contention), so
# the same data, cache and schedule train on an evenly spaced subset of the train windows.
max_train_windows: 2560
max_val_windows: 1280
note: >-
  Reduced budget: trained on 2560 of the 10320 train windows (evenly spaced, both augmented
  draws cached) and validated on 1280 of 2942 val windows, 20 epochs, 1 torch thread, because
  the full default config (driveirl/learning/configs/train_default.yaml) did not fit 60 min on the shared
  2-core machine.
