"""Learning the scoring network by maximum-entropy inverse RL (paper Sec. 3.4 and 4).

- ``data``   demonstrations: SUMO-expert run logs and the NGSIM I-80 pairs cut into windows,
  their map context and the train / val / test split;
- ``train``  the training pipeline: candidates and labels, augmentation, the sharded feature
  cache, the focal max-entropy loss and the training loop (``driveirl train``).

Imports: the top of ``driveirl`` and ``planning`` (candidates are made exactly as the planner
makes them); the closed-loop rollouts of DAgger rounds use ``evaluation.carfollow`` and the
``registry``, imported where they run. Never SUMO.
"""
