"""One closed-loop run: ``runner`` (read SUMO, fire events, plan, monitor, track, step), ``ego``
(kinematic bicycle model and tracking controller), ``takeover`` (the safety driver), ``drivable``
(distance outside the drivable area).

Imports: ``driveirl``, ``cosim.scenarios``, ``cosim.sumo``, ``cosim.metrics``; not the reports.
"""
