"""Rule-based baseline planners on the same ``api.Planner`` contract as DriveIRL: IDM along the
route and constant speed (``idm``).

Imports: the top of ``driveirl`` and ``planning``; never ``learning``, ``evaluation`` or SUMO.
"""
