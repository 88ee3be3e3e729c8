name: architecture
title: "Architecture (paper: comparison between model architectures)"
train_config: driveirl/learning/configs/train_ablation.yaml
suite: scenarios/suites/paper_ablation.yaml
rows:
  - {label: Base (ours), train: {}}
  - {label: Monofeature FC, train: {model: {arch: monofeature_fc}}}
  - {label: Siloed FC, train: {model: {arch: siloed_fc}}}
  - {label: No input norm, train: {model: {input_norm: false}}}
  - {label: Attention no masking, train: {model: {attention_mask: false}}}
paper:
  Base (ours): [0.925, 0.840, 0.988, 2.290, 0.001, 0.015]
  Monofeature FC: [0.816, 0.715, 0.922, 3.084, 0.009, 0.020]
  Siloed FC: [0.900, 0.784, 0.964, 2.394, 0.018, 0.021]
  No input norm: [0.880, 0.817, 0.957, 2.496, 0.003, 0.016]
  Attention no masking: [0.910, 0.835, 0.983, 2.285, 0.004, 0.012]
notes: >-
  Base: per-feature BatchNorm, one LSTM (20) per feature, a 120-wide embedding, 2-head
  self-attention with zero-masked queries, a residual and one tanh head per feature, summed with
  learned weights. Monofeature FC: every feature flattened and concatenated into one MLP
  (256, 112). Siloed FC: one MLP (64) per feature, no interaction.
