"""Scenario files (``scenarios/*.yaml``): ``schema`` (typed, validated scenario, suite and record
configs), ``variation`` (bounded distributions and variant draws), ``events`` (scripted cut-ins,
braking, stops, pedestrians and signals as trigger x action, driven once per step).

Imports: ``driveirl.api``, ``cosim.sumo`` (events act on the simulation); no other cosim package.
"""
