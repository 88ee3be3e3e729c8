# The Strip model (issue 4, session 7; the shipped driveirl_default.pt until train_highway.yaml
# fine-tuned it on highway data): one DAgger round as a fine-tune. The session-4 model
# (driveirl_round0.pt, trained by train_default.yaml) drives every NGSIM train pair in closed
# loop as `driveirl eval-cf` does (`rollout_aug`, the same samples as train_rollout.yaml);
# training then starts from that model's weights (`init_checkpoint`) and runs one 7-epoch
# cosine cycle at a third of the paper's learning rate on the aggregated data (SUMO expert +
# NGSIM + the rollout samples). eval-cf 4.61 / 4.94 m on irl-val / irl-test (session-4 model
# 6.30 / 6.35), val NLL 2.92, top-1 0.465 (0.428). The checkpoint's metadata calls it
# driveirl_finetune_a: it was trained from this config under that name (output
# results/cache/driveirl_finetune_a.pt, the session-4 model then at driveirl_default.pt; the
# rollout shards are keyed by the checkpoint's sha256, so they are the same). docs/training.md.
name: driveirl_finetune
seed: 0
split_seed: 0
stride_s: 1.0
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
rollout_aug: {planner: driveirl, options: {checkpoint: driveirl/checkpoints/driveirl_round0.pt}}
init_checkpoint: driveirl/checkpoints/driveirl_round0.pt
augment: low
augment_copies: 2
accel_aug_mps2: 1.0
accel_aug_prob: 1.0
accel_aug_kinematic: true
epochs: 7               # one warm-restart cycle (t0_epochs) from the trained weights
batch_size: 64
lr: 0.0003              # the paper's 1e-3 swung val top-1 between 0.36 and 0.47 and collided twice on paper_dev
t0_epochs: 7
eta_min: 0.00001
scheduler_step: batch
focal_gamma: 2.0
balance: false
cache_dir: results/cache/train_features
workers: 2
threads: 2
out: driveirl/checkpoints/driveirl_strip.pt   # shipped as driveirl_default.pt in sessions 7-13
