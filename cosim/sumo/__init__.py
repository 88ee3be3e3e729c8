"""Everything that speaks SUMO: ``backend`` (one simulation, libsumo or sumo-gui over TraCI),
``convert`` (front bumper / compass angle <-> box centre / yaw), ``mapping`` (a network read into
the planner's MapContext and Route), ``networks`` (the shipped networks and their rebuild).

Imports: ``driveirl.api`` / ``geometry``, ``cosim.scenarios.schema``.
"""
