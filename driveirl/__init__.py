"""DriveIRL: the planner library (numpy + torch; nothing in ``driveirl/`` imports SUMO).

Layers, each importing only from the ones above it:

- the top: ``api`` (the contract between harness and planner), ``geometry`` (planar geometry,
  route progress), ``runlog`` (the per-step record of a drive), ``argtypes`` and ``yamlfile``
  (command-line and config-file helpers); they import nothing else of ``driveirl``;
- ``planning``: the paper's pipeline, from proposals to the chosen trajectory;
- ``baselines``: rule-based planners (IDM, constant speed) on the same contract;
- ``learning``: demonstrations, labels, augmentation, the feature cache, the loss and the
  training loop of the scoring network;
- ``evaluation``: car-following replay on NGSIM, the paper's experiments, the bench and the
  expert-projection oracle;
- ``registry`` (planner names -> planners) and ``cli`` (the ``driveirl`` command) sit on all of them.

Assets: ``checkpoints/`` (the shipped scoring networks), ``learning/configs/`` (training configs),
``evaluation/experiments/`` (the paper's tables), ``learning/data/ngsim_i80/`` (NGSIM pairs).
"""
