"""Rule-based baseline planners on the same ``api.Planner`` contract as DriveIRL (the paper's
Table 3): ``idm`` (IDM behind the nearest road user ahead, nuPlan's parameters),
``constant_speed`` (the lower bound), and ``route_follower``, the plumbing they share.

Imports: the top of ``driveirl`` and ``planning``; never ``learning``, ``evaluation`` or SUMO.
"""
