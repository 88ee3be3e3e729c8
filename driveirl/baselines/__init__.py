"""Rule-based baseline planners on the same ``api.Planner`` contract as DriveIRL (the paper's
Table 3): ``idm`` (IDM behind the nearest road user ahead, nuPlan's parameters),
``constant_speed`` (the lower bound), and ``route_follower``, the plumbing they share; and
``pdm_closed``, PDM-Closed (Dauner et al., CoRL 2023: IDM proposals along offset centrelines,
LQR-simulated, scored with nuPlan's metrics), with ``pdm_route`` (its route corridor),
``pdm_tracker`` (LQR + kinematic bicycle) and ``pdm_scorer`` (the metrics).

Imports: the top of ``driveirl`` and ``planning``; never ``learning``, ``evaluation`` or SUMO.
"""
