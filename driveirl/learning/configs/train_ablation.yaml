# The base model of the ablation tables (`driveirl experiment`, issue 7): train_default.yaml on a
# reduced budget so that ~20 variants train on 2 cores in about an hour: at most 2,000 evenly
# spaced windows per source (every split; ~2,400 train windows, 2 augmented draws each) and one
# cosine cycle of the paper's schedule (7 epochs = the first restart period, lr 1e-3 -> 1e-4).
# The shipped model (train_default.yaml: all 10,320 train windows, 20 epochs) is the one the
# baselines table evaluates.
name: driveirl_ablation_base
seed: 0
split_seed: 0
stride_s: 1.0
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
max_windows_per_source: 2000
augment: low
augment_copies: 2
epochs: 7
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
out: results/experiments/models/ablation_base.pt
note: >-
  Ablation budget: at most 2000 windows per source, 7 epochs (one cosine cycle), see
  driveirl/learning/configs/train_ablation.yaml.
