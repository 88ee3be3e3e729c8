# The shipped model (issue 23, speed coverage): the Strip model (driveirl_strip.pt, the shipped
# one of sessions 7-13) fine-tuned again, by train_finetune.yaml's recipe (one 7-epoch cosine
# cycle at a third of the paper's learning rate, with the session-4 model's NGSIM rollouts), on
# data that reaches highway speed. The Strip model saw the Strip (15.6 m/s limit) and congested
# NGSIM I-80 only, and behind a 22-26 m/s leader it settles near 17 m/s. Added sources:
#  * highway_cf: the synthetic highway car-following pairs (`cosim highway-cf`: 300 pairs of
#    60 s, SUMO leaders with speed changes at 14-28.5 m/s and hard brakes, followed by the
#    NGSIM-calibrated expert; split 3:1:1 by pair id like NGSIM, so eval-cf --split irl-test on
#    them is held out), windows every 2 s;
#  * freeway: SUMO-expert recordings on networks/freeway (`cosim record
#    scenarios/record/record_freeway.yaml`): free flow, cut-ins, merges, queue tails at 0-29 m/s.
name: driveirl_highway
seed: 0
split_seed: 0
stride_s: 1.0
sources:
  sumo_expert: {dir: results/cache/demos/sumo_expert, record_config: scenarios/record/record_default.yaml}
  ngsim: {stride_s: 1.0}
  highway_cf: {kind: pairs, path: results/cache/highway_cf, stride_s: 2.0}
  freeway: {kind: sumo_expert, dir: results/cache/demos/freeway, record_config: scenarios/record/record_freeway.yaml}
rollout_aug: {planner: driveirl, options: {checkpoint: driveirl/checkpoints/driveirl_round0.pt}}
init_checkpoint: driveirl/checkpoints/driveirl_strip.pt
augment: low
augment_copies: 2
accel_aug_mps2: 1.0
accel_aug_prob: 1.0
accel_aug_kinematic: true
epochs: 7
batch_size: 64
lr: 0.0003
t0_epochs: 7
eta_min: 0.00001
scheduler_step: batch
focal_gamma: 2.0
balance: false
cache_dir: results/cache/train_features
workers: 2
threads: 2
out: driveirl/checkpoints/driveirl_default.pt
