# Tiny training run (tests, smoke checks): a few hundred windows of the vendored NGSIM pairs
# (needs nothing recorded), < 1 min on 2 cores.
name: driveirl_tiny
seed: 0
split_seed: 0
sources:
  ngsim: {stride_s: 2.0, max_pairs: 12}
augment: low
augment_copies: 1
epochs: 4
batch_size: 32
lr: 0.001
t0_epochs: 7
eta_min: 0.0001
scheduler_step: batch
focal_gamma: 2.0
cache_dir: results/cache/train_features_tiny
workers: 2
threads: 2
out: results/cache/driveirl_tiny.pt
