"""Learning the scoring network by maximum-entropy inverse RL (paper Sec. 3.4 and 4), in the
order ``driveirl train`` runs it (``train``'s docstring tells the whole pipeline):

- ``data/``    demonstrations: SUMO-expert run logs and NGSIM I-80 pairs cut into windows, their
  map context and the train / val / test split; ``configs/`` the training configs;
- ``config``   ``TrainConfig``, read and checked field by field;
- ``labels``   one window's candidates (exactly as the planner makes them), the expert projected
  onto the label set, the features;
- ``augment``  the perturbed initial pose, the acceleration offset, DAgger rollout scenes;
- ``cache``    the sharded feature cache: jobs, keys, spawn workers;
- ``samples``  a split's cached samples as arrays, reduced budgets, the label filter;
- ``loss``     the focal max-entropy NLL per scene and a split's evaluation;
- ``train``    the training loop and the checkpoint it writes.

Imports: the top of ``driveirl`` and ``planning``; the closed-loop rollouts of DAgger rounds
use ``evaluation.carfollow`` and the ``registry``, imported where they run (``augment``,
``cache``). Never SUMO.
"""
